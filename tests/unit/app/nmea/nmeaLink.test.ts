/**
 * The page's NMEA link with a socket stand-in: state changes, reconnect delays, what is sent per
 * snapshot (simulated time drives it), and the bounds (one set per snapshot, skip when the socket
 * is backed up).
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  MAX_BUFFERED_BYTES,
  NmeaLink,
  reconnectDelayMs,
  type NmeaLinkStatus,
  type SocketLike,
} from '../../../../src/app/nmea/nmeaLink';
import { buildWorld, loadScenario } from '../../../../src/io/scenario';
import { readFileSync } from 'node:fs';
import type { WorldSnapshot } from '../../../../src/sim/ship';

class FakeSocket implements SocketLike {
  readyState = 0;
  bufferedAmount = 0;
  onopen: ((ev: unknown) => void) | null = null;
  onclose: ((ev: unknown) => void) | null = null;
  onerror: ((ev: unknown) => void) | null = null;
  sent: string[] = [];
  closed = false;
  constructor(readonly url: string) {}
  send(data: string) {
    this.sent.push(data);
  }
  close() {
    this.closed = true;
  }
  open() {
    this.readyState = 1;
    this.onopen?.({});
  }
  fail() {
    this.readyState = 3;
    this.onerror?.({});
    this.onclose?.({});
  }
}

function setup() {
  const sockets: FakeSocket[] = [];
  const statuses: NmeaLinkStatus[] = [];
  const link = new NmeaLink({
    status: (s) => statuses.push(s),
    connect: (url) => {
      const s = new FakeSocket(url);
      sockets.push(s);
      return s;
    },
  });
  return { link, sockets, statuses };
}

function snapshots(seconds: number, dtEvery = 0.5): WorldSnapshot[] {
  const world = buildWorld(loadScenario(readFileSync('examples/encounter-crossing.json', 'utf8')));
  const out: WorldSnapshot[] = [];
  const every = Math.round(dtEvery / world.dtS);
  while (world.tS < seconds) {
    for (let k = 0; k < every; k++) world.step();
    out.push(world.snapshot());
  }
  return out;
}

beforeEach(() => void vi.useFakeTimers());
afterEach(() => void vi.useRealTimers());

describe('NmeaLink', () => {
  it('reconnect delays grow 1, 2, 4, 8 s then stay at 10 s', () => {
    expect([0, 1, 2, 3, 4, 5, 20].map(reconnectDelayMs)).toEqual([
      1000, 2000, 4000, 8000, 10000, 10000, 10000,
    ]);
  });

  it('is off by default and sends nothing; connecting, connected, dropped, retried, connected again', () => {
    const { link, sockets, statuses } = setup();
    expect(link.status.state).toBe('off');
    const snaps = snapshots(5);
    link.tick(snaps[0]);
    expect(sockets).toHaveLength(0);

    link.setUrl('ws://127.0.0.1:10111');
    expect(link.status.state).toBe('connecting');
    sockets[0].fail();
    expect(link.status).toMatchObject({ state: 'retrying', problem: true });
    expect(link.status.message).toContain('cannot connect to ws://127.0.0.1:10111');
    expect(link.status.message).toContain('Retrying in 1 s');
    vi.advanceTimersByTime(999);
    expect(sockets).toHaveLength(1);
    vi.advanceTimersByTime(1);
    expect(sockets).toHaveLength(2);
    sockets[1].fail();
    expect(link.status.message).toContain('Retrying in 2 s');
    vi.advanceTimersByTime(2000);
    sockets[2].open();
    expect(link.status).toMatchObject({ state: 'connected', problem: false });

    link.tick(snaps[1]);
    expect(sockets[2].sent).toHaveLength(1);
    sockets[2].fail(); // the bridge went away
    expect(link.status.message).toContain('dropped; retrying in 1 s');
    vi.advanceTimersByTime(1000);
    sockets[3].open();
    expect(link.status.state).toBe('connected');
    expect(link.stats.connects).toBe(2);
    expect(statuses.map((s) => s.state)).toEqual([
      'connecting',
      'retrying',
      'connecting',
      'retrying',
      'connecting',
      'connected',
      'retrying',
      'connecting',
      'connected',
    ]);
    link.setUrl(null);
    expect(sockets[3].closed).toBe(true);
    expect(link.status.state).toBe('off');
  });

  it('sends what the scheduler says per new snapshot: own ship once per simulated second, statics again after a reconnect', () => {
    const { link, sockets } = setup();
    link.setUrl('ws://127.0.0.1:10111');
    sockets[0].open();
    const snaps = snapshots(10); // every 0.5 s of simulated time
    for (const s of snaps) {
      link.tick(s);
      link.tick(s); // the same snapshot again (a frame without steps) sends nothing more
    }
    const lines = sockets[0].sent.join('\r\n').split('\r\n');
    const rmc = lines.filter((l) => l.startsWith('$GPRMC'));
    // 10 s of simulated time at whatever wall rate: 10 own-ship sets (t = 0.5 … 10 → seconds 0.5,1,…,10 → 10 or 11).
    expect(rmc.length).toBeGreaterThanOrEqual(10);
    expect(rmc.length).toBeLessThanOrEqual(11);
    expect(lines.filter((l) => l.startsWith('!AIVDM')).length).toBeGreaterThan(0);
    sockets[0].fail();
    vi.advanceTimersByTime(1000);
    sockets[1].open();
    link.tick(snapshots(11).at(-1)!);
    // Type 5 is two fragments: "!AIVDM,2,1,…" — sent at once to the new connection.
    expect(sockets[1].sent.join('\n')).toMatch(/!AIVDM,2,1,/);
  });

  it('a backed-up socket gets nothing more: the frame is skipped and counted', () => {
    const { link, sockets } = setup();
    link.setUrl('ws://127.0.0.1:10111');
    sockets[0].open();
    const snaps = snapshots(4);
    link.tick(snaps[0]);
    const sentBefore = sockets[0].sent.length;
    sockets[0].bufferedAmount = MAX_BUFFERED_BYTES + 1;
    for (const s of snaps.slice(1)) link.tick(s);
    expect(sockets[0].sent.length).toBe(sentBefore);
    expect(link.stats.skipped).toBeGreaterThan(0);
  });

  it('a socket the page may not open (CSP) is refused with the reason, not retried', () => {
    const statuses: NmeaLinkStatus[] = [];
    const link = new NmeaLink({
      status: (s) => statuses.push(s),
      connect: () => {
        throw new Error('Refused to connect: Content Security Policy');
      },
    });
    link.setUrl('ws://127.0.0.1:1');
    expect(link.status).toMatchObject({ state: 'refused', problem: true });
    expect(link.status.message).toContain('Content Security Policy');
    vi.advanceTimersByTime(60_000);
    expect(statuses.at(-1)!.state).toBe('refused');
  });
});
