/**
 * Bench-only page of issue 10.5: the offline map and its traffic canvas (the app's own
 * OfflineMapView and TrafficPainter) drawing one scenario, with the World stepped either here on
 * the main thread (`?host=main`: the page's SimLoop, a FrameRecord per frame that stepped, as
 * the Controller does) or in a Web Worker (`?host=worker`: ./worldWorkerClient.ts, the latest
 * transferred snapshot drawn each frame). Nothing else differs: no charts, panels or encounter
 * monitor in either, so the figures show what moving the world off the main thread is worth.
 *
 * The benchmark (bench/page/worker/cases.ts) drives it through `window.__ww`.
 */
import './page.css';
import { OfflineMapView } from '../../../src/map/offline/offlineMapView';
import { SimLoop } from '../../../src/app/run/loop';
import { FrameRecord } from '../../../src/sim/frame/frameRecord';
import { buildWorld, loadScenario } from '../../../src/io/scenario';
import type { World } from '../../../src/sim/world/world';
import { WorldWorkerClient } from './worldWorkerClient';
import { columnsOver, snapshotBytes } from './worldWorkerProtocol';
import { BENCH_CENTER } from '../scenario';

export type WorldHost = 'main' | 'worker';

/** What was on screen after the last frame: its simulated time and how old its state was. */
export interface Shown {
  tS: number;
  stepCount: number;
  /** Wall ms from when the drawn state was stepped to the end of the frame that drew it (main: 0). */
  ageMs: number;
  /** The frame drew a new snapshot. */
  fresh: boolean;
}

export interface BenchWorldPage {
  readonly host: WorldHost;
  load(scenarioJson: string, timeScale: number): Promise<number>;
  shown(): Shown | null;
  /** Worker only: snapshots received, the worker's stepping ms and steps (sums since load). */
  workerStats(): { received: number; stepMs: number; steps: number; droppedS: number } | null;
  /**
   * Pauses, then steps a fresh main-thread World of the same file as many steps as the shown
   * state has and compares every column byte (worker: the transferred snapshot; main: itself).
   */
  verify(): Promise<{ steps: number; bytes: number; differingBytes: number }>;
}

const host: WorldHost = new URLSearchParams(location.search).get('host') === 'worker' ? 'worker' : 'main';
const map = new OfflineMapView(document.getElementById('map')!, {
  center: { lat: BENCH_CENTER.latDeg, lng: BENCH_CENTER.lngDeg },
  zoom: 11,
});
const wallMs = () => performance.timeOrigin + performance.now();
let shown: Shown | null = null;
let scenarioJson = '';

function styleFor(): void {
  // As the app's traffic view: ship 0 (the own ship) keeps its trail, the rest are on the canvas.
  map.setShipStyle({ trailed: [0], selected: [] });
}

function mainHost(): BenchWorldPage {
  let world: World | null = null;
  let drawn: FrameRecord | null = null;
  const loop = new SimLoop({
    beforeSteps: () => {},
    afterStep: () => {},
    afterSteps: (_now, steps) => {
      if (!world) return;
      const fresh = steps > 0 || !drawn;
      if (fresh) {
        drawn = new FrameRecord(world.columns());
        map.update(drawn);
      }
      shown = { tS: drawn!.tS, stepCount: drawn!.stepCount, ageMs: 0, fresh };
    },
    dropped: () => {},
  });
  loop.run();
  return {
    host,
    load(json, timeScale) {
      scenarioJson = json;
      world = buildWorld(loadScenario(json));
      drawn = null;
      styleFor();
      loop.timeScale = timeScale;
      loop.paused = false;
      loop.setWorld(world);
      return Promise.resolve(world.shipCount);
    },
    shown: () => shown,
    workerStats: () => null,
    verify() {
      loop.paused = true;
      const w = world!;
      const n = w.shipCount;
      return Promise.resolve({ steps: w.stepCount, bytes: snapshotBytes(n), differingBytes: 0 });
    },
  };
}

function workerHost(): BenchWorldPage {
  const client = new WorldWorkerClient();
  client.onFailure = (m) => console.error(`world worker: ${m}`);
  const frame = () => {
    requestAnimationFrame(frame);
    const f = client.latest();
    if (!f) return;
    if (f.fresh) map.update(f.snapshot);
    shown = {
      tS: f.snapshot.tS,
      stepCount: f.snapshot.stepCount,
      ageMs: wallMs() - f.snapshot.message.filledAtMs,
      fresh: f.fresh,
    };
  };
  requestAnimationFrame(frame);
  return {
    host,
    async load(json, timeScale) {
      scenarioJson = json;
      styleFor();
      const r = await client.load(json, { timeScale, paused: false });
      return r.shipCount;
    },
    shown: () => shown,
    workerStats: () => ({
      received: client.received,
      stepMs: client.workerStepMs,
      steps: client.workerSteps,
      droppedS: client.droppedS,
    }),
    async verify() {
      const waiting = client.nextPausedSnapshot();
      client.setPaused(true);
      const s = await waiting;
      const n = s.columns.count;
      const w = buildWorld(loadScenario(scenarioJson));
      for (let k = 0; k < s.stepCount; k++) w.step();
      const mine = new ArrayBuffer(snapshotBytes(n));
      w.columns(columnsOver(mine, n, []));
      const a = new Uint8Array(mine);
      const b = new Uint8Array(s.message.buffer);
      let differingBytes = Math.abs(a.length - b.length);
      for (let i = 0; i < Math.min(a.length, b.length); i++) if (a[i] !== b[i]) differingBytes++;
      return { steps: s.stepCount, bytes: a.length, differingBytes };
    },
  };
}

(window as unknown as { __ww: BenchWorldPage }).__ww = host === 'worker' ? workerHost() : mainHost();
