/**
 * The page's link to the NMEA bridge (`npm run nmea-bridge`): every frame the run's latest snapshot
 * goes through the NMEA scheduler (io/nmea/scheduler.ts, driven by SIMULATED time, so a run at ×10
 * reports at ×10) and the sentences due go to the bridge over one WebSocket. Off unless an address
 * is given. The link reports its state (for the status light) and reconnects by itself with a
 * growing delay (1, 2, 4, 8 s, then every 10 s) when the bridge cannot be reached or goes away.
 *
 * Bounded, never flooding the socket:
 * - one scheduler call per new snapshot, and the scheduler sends at most one set per ship per call:
 *   after a hidden tab or a stall (the loop's catch-up is itself bounded, app/run/loop.ts) the bridge
 *   gets the ships' latest state once, not the backlog;
 * - while the socket still holds more than MAX_BUFFERED_BYTES unsent (a slow bridge), the frame's
 *   sentences are skipped and counted instead of queued;
 * - while not connected nothing is produced; on (re)connecting the scheduler starts afresh, so the
 *   plotter gets every ship's static data (AIS type 5) at once.
 */
import { NmeaScheduler } from '../../io/nmea/scheduler';
import type { WorldSnapshot } from '../../sim/ship';

/** Unsent bytes in the socket above which a frame's sentences are skipped (≈ 1 000 sentences). */
export const MAX_BUFFERED_BYTES = 64 * 1024;

/** The delay before reconnect attempt `n` (0-based): 1, 2, 4, 8 s, then 10 s. */
export function reconnectDelayMs(n: number): number {
  return Math.min(10_000, 1000 * 2 ** Math.min(n, 4));
}

export type NmeaLinkState = 'off' | 'connecting' | 'connected' | 'retrying' | 'refused';

export interface NmeaLinkStatus {
  readonly state: NmeaLinkState;
  readonly url: string | null;
  /** What the status light says, in words. */
  readonly message: string;
  /** True when this status is a connection lost or never made (worth telling the user loudly). */
  readonly problem: boolean;
}

/** The part of a browser WebSocket the link uses (tests hand in their own). */
export interface SocketLike {
  readonly readyState: number;
  readonly bufferedAmount: number;
  onopen: ((ev: unknown) => void) | null;
  onclose: ((ev: unknown) => void) | null;
  onerror: ((ev: unknown) => void) | null;
  send(data: string): void;
  close(): void;
}

export interface NmeaLinkOptions {
  status(s: NmeaLinkStatus): void;
  /** Opens a socket (default: the browser's WebSocket). May throw (e.g. a CSP refusal). */
  connect?(url: string): SocketLike;
}

const OPEN = 1;

export class NmeaLink {
  private url: string | null = null;
  private socket: SocketLike | null = null;
  private scheduler = new NmeaScheduler();
  private lastSnapshot: WorldSnapshot | null = null;
  private lastShipCount = -1;
  private attempt = 0;
  private wasConnected = false;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private current: NmeaLinkStatus = { state: 'off', url: null, message: 'NMEA bridge off', problem: false };
  /** Sentences handed to the socket, and skipped because it was not keeping up. */
  readonly stats = { sent: 0, skipped: 0, connects: 0 };

  constructor(private readonly opts: NmeaLinkOptions) {}

  get status(): NmeaLinkStatus {
    return this.current;
  }

  /** Connects to `url` (already checked, io/nmea/bridgeUrl.ts), or switches the link off (null). */
  setUrl(url: string | null): void {
    if (url === this.url && this.current.state !== 'refused') return;
    this.stop();
    this.url = url;
    this.attempt = 0;
    this.wasConnected = false;
    if (url === null) this.report('off', 'NMEA bridge off', false);
    else this.open();
  }

  /** An address that could not be used: the light says why, and nothing is tried. */
  refuse(message: string): void {
    this.stop();
    this.url = null;
    this.report('refused', message, true);
  }

  /** Once per frame: the new snapshot (if any) becomes the sentences due, sent to the bridge. */
  tick(snapshot: WorldSnapshot | null): void {
    if (!snapshot || snapshot === this.lastSnapshot) return;
    this.lastSnapshot = snapshot;
    const ws = this.socket;
    if (!ws || ws.readyState !== OPEN) return;
    // Another run (ships added or removed) starts the cycle afresh: new names go out at once.
    if (snapshot.count !== this.lastShipCount) {
      this.lastShipCount = snapshot.count;
      this.scheduler = new NmeaScheduler();
    }
    const lines = this.scheduler.update(snapshot);
    if (lines.length === 0) return;
    if (ws.bufferedAmount > MAX_BUFFERED_BYTES) {
      this.stats.skipped += lines.length;
      return;
    }
    ws.send(lines.join('\r\n'));
    this.stats.sent += lines.length;
  }

  private open(): void {
    const url = this.url;
    if (url === null) return;
    this.report('connecting', `NMEA bridge: connecting to ${url}…`, false);
    let ws: SocketLike;
    try {
      ws = (this.opts.connect ?? ((u: string) => new WebSocket(u) as unknown as SocketLike))(url);
    } catch (e) {
      this.refuse(`NMEA bridge: the page may not connect to ${url} (${(e as Error).message})`);
      return;
    }
    this.socket = ws;
    ws.onopen = () => {
      if (this.socket !== ws) return;
      this.attempt = 0;
      this.wasConnected = true;
      this.stats.connects++;
      this.scheduler = new NmeaScheduler();
      this.lastShipCount = -1;
      this.lastSnapshot = null;
      this.report('connected', `NMEA bridge: connected to ${url}, sending NMEA 0183 and AIS`, false);
    };
    // A failed attempt fires error then close; a dropped connection fires close: retry on close.
    ws.onerror = () => {};
    ws.onclose = () => {
      if (this.socket !== ws) return;
      this.socket = null;
      this.retryLater();
    };
  }

  private retryLater(): void {
    const url = this.url;
    if (url === null) return;
    const delay = reconnectDelayMs(this.attempt++);
    const inS = `retrying in ${Math.round(delay / 1000)} s`;
    const message = this.wasConnected
      ? `NMEA bridge: the connection to ${url} dropped; ${inS}`
      : `NMEA bridge: cannot connect to ${url}: is the bridge running (npm run nmea-bridge)? ${inS[0].toUpperCase()}${inS.slice(1)}`;
    this.report('retrying', message, true);
    this.timer = setTimeout(() => {
      this.timer = null;
      this.open();
    }, delay);
  }

  private stop(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const ws = this.socket;
    this.socket = null;
    if (ws) {
      ws.onopen = ws.onclose = ws.onerror = null;
      ws.close();
    }
  }

  private report(state: NmeaLinkState, message: string, problem: boolean): void {
    this.current = { state, url: this.url, message, problem };
    this.opts.status(this.current);
  }
}
