import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { SimLoop } from '../../../../../src/app/run/loop';
import { WorldWorkerHost } from '../../../../../bench/page/worker/worldWorkerHost';
import { WorldWorkerClient, type WorldWorkerLike } from '../../../../../bench/page/worker/worldWorkerClient';
import {
  SNAPSHOT_BUFFERS,
  columnsOver,
  snapshotBytes,
  type FromWorldWorker,
  type ToWorldWorker,
} from '../../../../../bench/page/worker/worldWorkerProtocol';
import { buildWorld, loadScenario } from '../../../../../src/io/scenario';
import { degToRad } from '../../../../../src/units/units';
import type { World } from '../../../../../src/sim/world/world';
import { benchScenario } from '../../../../../bench/page/scenario';

// Every requestAnimationFrame of this test runs on `frame(ms)`: the host's loop AND the page's, on the
// same frames (tests/unit/helpers.ts manualAnimationFrames keeps only the last callback, one loop).
let pending: ((t: number) => void)[] = [];
const g = globalThis as unknown as { requestAnimationFrame: unknown };
beforeEach(() => {
  pending = [];
  g.requestAnimationFrame = (cb: (t: number) => void) => pending.push(cb);
});
afterEach(() => {
  delete g.requestAnimationFrame;
});
function frame(ms: number): void {
  const due = pending;
  pending = [];
  for (const cb of due) cb(ms);
}

/**
 * The host and a client joined by a fake channel that delivers like a real one: later (on pump),
 * in order, and through structuredClone with the transfer list — so a sent buffer is detached on
 * the side that sent it, exactly as with a Worker.
 */
function channel() {
  const toHost: { msg: ToWorldWorker; transfer: Transferable[] }[] = [];
  const toPage: { msg: FromWorldWorker; transfer: Transferable[] }[] = [];
  const sent: ArrayBuffer[] = [];
  const returned = new Set<ArrayBuffer>();
  // A clock that moves 1 ms each time it is read: long ticks send snapshots mid-tick too.
  let clock = 0;
  const host = new WorldWorkerHost({
    post: (msg, transfer = []) => {
      if (msg.type === 'snapshot') sent.push(msg.buffer);
      toPage.push({ msg, transfer });
    },
    clockMs: () => clock++,
  });
  const fake: WorldWorkerLike = {
    postMessage: (msg, opts) => toHost.push({ msg, transfer: opts?.transfer ?? [] }),
    onmessage: null,
    onerror: null,
    terminate: () => {},
  };
  const client = new WorldWorkerClient(fake);
  const pump = () => {
    while (toHost.length || toPage.length) {
      for (const m of toHost.splice(0)) {
        const msg = structuredClone(m.msg, { transfer: m.transfer });
        if (msg.type === 'giveBack') returned.add(msg.buffer);
        host.handle(msg);
      }
      for (const m of toPage.splice(0))
        fake.onmessage!({ data: structuredClone(m.msg, { transfer: m.transfer }) } as MessageEvent);
    }
  };
  return { host, client, pump, sent, returned };
}

/** The same file on the main thread: its World under the page's SimLoop. */
function mainThread(json: string) {
  const world = buildWorld(loadScenario(json));
  const loop = new SimLoop({ beforeSteps() {}, afterStep() {}, afterSteps() {}, dropped() {} });
  loop.setWorld(world);
  loop.run();
  return { world, loop };
}

function columnBytes(world: World): Uint8Array {
  const n = world.shipCount;
  const buffer = new ArrayBuffer(snapshotBytes(n));
  world.columns(columnsOver(buffer, n, []));
  return new Uint8Array(buffer);
}

function stateBytes(world: World): Uint8Array[] {
  const s = world.exportState(true);
  return [...Object.values(s.columns), ...s.states, s.modelRevPerS].map(
    (a) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength),
  );
}

const example = (name: string) =>
  readFileSync(join(import.meta.dirname, '../../../../../examples', name), 'utf8');

describe('world in a worker (issue 10.5 trial)', () => {
  const files: [string, string][] = [
    ['300 generated Nomoto ships (the bench scenario: batch kernel)', JSON.stringify(benchScenario(300))],
    ['MMG in a beam wind (generic RK4, environment)', example('kvlcc2-beam-wind-30kn.json')],
    ['MMG on a route (autopilot)', example('route-mmg.json')],
    ['a turn in a current', example('vlcc-turn-in-current.json')],
  ];
  it.each(files)(
    'gives the main-thread World bit for bit after the same frames and commands: %s',
    async (_name, json) => {
      const { client, pump, host } = channel();
      const main = mainThread(json);
      const loaded = client.load(json, { timeScale: 10, paused: false });
      pump();
      expect((await loaded).shipCount).toBe(main.world.shipCount);
      main.loop.timeScale = 10;
      // Irregular frames (a late one, a burst, a stall past the catch-up bound), scale changes,
      // live rudder orders and a pause, given to both between the same two frames.
      let t = 1000;
      const times: number[] = [];
      for (let k = 0; k < 240; k++) times.push((t += [16.7, 33.4, 5.1, 16.6, 71, 0, 16.7][k % 7]));
      for (let k = 150; k < times.length; k++) times[k] += 1500;
      times.forEach((ms, k) => {
        frame(ms);
        pump();
        client.latest();
        pump();
        if (k === 40 || k === 170) {
          client.setRudderCommandDeg(0, k === 40 ? 20 : -35);
          main.world.setRudderCommand(0, degToRad(k === 40 ? 20 : -35));
        }
        if (k === 90) {
          client.setTimeScale(100);
          main.loop.timeScale = 100;
        }
        if (k === 120 || k === 130) {
          client.setPaused(k === 120);
          main.loop.paused = k === 120;
        }
        pump();
      });
      const shown = client.latest()!.snapshot;
      expect(main.world.stepCount).toBeGreaterThan(2000);
      expect(shown.stepCount).toBe(main.world.stepCount);
      expect(new Uint8Array(shown.message.buffer)).toEqual(columnBytes(main.world));
      expect(stateBytes(host.currentWorld!)).toEqual(stateBytes(main.world));
      expect(host.currentWorld!.commandHistory(0)).toEqual(main.world.commandHistory(0));
    },
  );

  it('recycles a ring of buffers (none allocated per frame) and never reuses one it has sent', () => {
    const { client, pump, sent, returned } = channel();
    void client.load(JSON.stringify(benchScenario(20)), { timeScale: 10, paused: false });
    pump();
    for (let k = 1; k <= 200; k++) {
      frame(k * 16.7);
      pump();
      // the page draws every other frame only (a slow page): the ring still suffices
      if (k % 2 === 0) client.latest();
      pump();
    }
    expect(client.received).toBeGreaterThan(100);
    // Every buffer the host sent was one the page gave back, but for its first SNAPSHOT_BUFFERS;
    // and each is detached once sent (transferred, not copied).
    expect(sent.filter((b) => !returned.has(b))).toHaveLength(SNAPSHOT_BUFFERS);
    expect(sent.every((b) => b.byteLength === 0)).toBe(true);
  });

  it('with every buffer on the page it waits, and fills the first one back with the state of that moment', () => {
    const got: FromWorldWorker[] = [];
    const host = new WorldWorkerHost({ post: (m) => void got.push(m), clockMs: () => 0 });
    host.handle({
      type: 'load',
      runId: 7,
      scenarioJson: JSON.stringify(benchScenario(5)),
      timeScale: 1,
      paused: false,
    });
    // A page that keeps every snapshot: the host sends its ring, then nothing more.
    for (let k = 0; k <= 30; k++) frame(k * 50);
    const snaps = () => got.filter((m) => m.type === 'snapshot');
    expect(snaps()).toHaveLength(SNAPSHOT_BUFFERS);
    const stepsNow = host.currentWorld!.stepCount;
    expect(snaps().at(-1)!.stepCount).toBeLessThan(stepsNow);
    // One buffer back: filled at once with the state of now, not of when the ring ran out.
    host.handle({ type: 'giveBack', runId: 7, buffer: new ArrayBuffer(snapshotBytes(5)) });
    expect(snaps()).toHaveLength(SNAPSHOT_BUFFERS + 1);
    expect(snaps().at(-1)!.stepCount).toBe(stepsNow);
    // A buffer of another run (another size) is not taken.
    host.handle({ type: 'giveBack', runId: 6, buffer: new ArrayBuffer(snapshotBytes(5)) });
    frame(31 * 50);
    expect(snaps()).toHaveLength(SNAPSHOT_BUFFERS + 1);
  });

  it('a long tick (catching up) sends a snapshot every MID_TICK_PUBLISH_MS of its stepping, a short one only at its end', () => {
    const got: Extract<FromWorldWorker, { type: 'snapshot' }>[] = [];
    let clock = 0;
    let msPerRead = 0.01;
    const host = new WorldWorkerHost({
      post: (m) => void (m.type === 'snapshot' && got.push(m)),
      clockMs: () => (clock += msPerRead),
    });
    host.handle({
      type: 'load',
      runId: 1,
      scenarioJson: JSON.stringify(benchScenario(5)),
      timeScale: 10,
      paused: false,
    });
    const give = () => {
      for (const m of got.splice(0))
        host.handle({ type: 'giveBack', runId: 1, buffer: new ArrayBuffer(m.buffer.byteLength) });
    };
    frame(0);
    give();
    frame(1000 / 60); // ~3 fast steps: one snapshot, at the end
    expect(got.map((m) => m.steps)).toEqual([3]);
    give();
    msPerRead = 1; // now each step takes ~1 ms of worker time
    frame(1000 / 60 + 500); // 100 steps: mid-tick snapshots while the ring has buffers
    const during = got.map((m) => m.steps);
    expect(during).toHaveLength(SNAPSHOT_BUFFERS);
    expect(during.every((n) => n >= 15 && n <= 20)).toBe(true);
    const last = got.at(-1)!;
    give(); // the rest of the tick's steps come with the first buffer back
    expect(during.reduce((a, b) => a + b, 0) + got[0].steps).toBe(100);
    expect(got[0].stepCount).toBe(host.currentWorld!.stepCount);
    expect(last.stepCount).toBeLessThan(host.currentWorld!.stepCount);
  });

  it('a bad scenario fails the load with the schema message naming the field', async () => {
    const { client, pump } = channel();
    const bad = JSON.parse(JSON.stringify(benchScenario(2))) as { ships: { lengthM: unknown }[] };
    bad.ships[1].lengthM = -5;
    const loaded = client.load(JSON.stringify(bad), { timeScale: 1, paused: false });
    pump();
    await expect(loaded).rejects.toThrow(/ships\[1\]\.lengthM/);
  });

  it('builds ship objects from the columns only when asked, with the world’s values', async () => {
    const json = JSON.stringify(benchScenario(3));
    const { client, pump } = channel();
    const main = mainThread(json);
    const loaded = client.load(json, { timeScale: 1, paused: false });
    pump();
    await loaded;
    for (const ms of [0, 100, 200, 300]) {
      frame(ms);
      pump();
    }
    const s = client.latest()!.snapshot;
    expect(s.stepCount).toBe(main.world.stepCount);
    const want = main.world.shipSnapshot(1);
    const got = s.ship(1)!;
    for (const k of [
      'name',
      'role',
      'latDeg',
      'lngDeg',
      'headingDeg',
      'rudderDeg',
      'sogKn',
      'cogDeg',
    ] as const)
      expect(got[k]).toBe(want[k]);
    expect(s.ship(3)).toBeUndefined();
    expect(s.ships.map((x) => x.name)).toEqual(['Bench 1', 'Bench 2', 'Bench 3']);
  });
});
