/**
 * The page's side of a World stepped in a Web Worker (issue 10.5's trial; worldWorker.ts,
 * worldWorkerHost.ts): sends the scenario and the commands as messages, receives the worker's
 * snapshots (transferred buffers, worldWorkerProtocol.ts) and gives the views the latest one.
 *
 * Per frame the page asks `latest()`: the newest snapshot received, and whether it is newer than
 * the one of the frame before. A snapshot is kept (its buffer not handed back) while it may still
 * be read — until a newer one has been shown — so a view that keeps the last snapshot it drew
 * never reads a buffer that has gone back to the worker.
 */
import type { ShipSnapshot, WorldSnapshot } from '../../../src/sim/ship';
import type { WorldColumns } from '../../../src/sim/worldColumns';
import { degToRad } from '../../../src/units/units';
import { columnsOver, type FromWorldWorker, type ToWorldWorker } from './worldWorkerProtocol';

type SnapshotMessage = Extract<FromWorldWorker, { type: 'snapshot' }>;

/** A snapshot of the worker's world: its columns, and a ship's object built only when asked. */
export class WorkerSnapshot implements WorldSnapshot {
  readonly tS: number;
  readonly stepCount: number;
  readonly count: number;
  readonly columns: WorldColumns;
  private all: ShipSnapshot[] | null = null;

  constructor(
    readonly message: SnapshotMessage,
    names: string[],
    private readonly modelTypes: readonly string[],
  ) {
    this.tS = message.tS;
    this.stepCount = message.stepCount;
    this.count = message.count;
    this.columns = columnsOver(message.buffer, message.count, names);
    this.columns.count = message.count;
    this.columns.tS = message.tS;
    this.columns.stepCount = message.stepCount;
  }

  /** Ship `index` from the columns (the fields World.columns carries; no engine order or ambient readout). */
  ship(index: number): ShipSnapshot | undefined {
    const c = this.columns;
    if (!Number.isInteger(index) || index < 0 || index >= c.count) return undefined;
    return {
      index,
      name: c.names[index],
      modelType: this.modelTypes[index],
      role: c.own[index] === 1 ? 'own' : 'traffic',
      tS: this.tS,
      latDeg: c.latDeg[index],
      lngDeg: c.lngDeg[index],
      northM: c.northM[index],
      eastM: c.eastM[index],
      headingDeg: c.headingDeg[index],
      courseDeg: c.courseDeg[index],
      rotDegPerS: c.rotDegPerS[index],
      rudderDeg: c.rudderDeg[index],
      rudderCommandDeg: c.rudderCommandDeg[index],
      speedKn: c.speedKn[index],
      driftDeg: c.driftDeg[index],
      distanceRunM: c.distanceRunM[index],
      lengthM: c.lengthM[index],
      breadthM: c.breadthM[index],
      sogKn: c.sogKn[index],
      cogDeg: c.cogDeg[index],
    };
  }

  get ships(): readonly ShipSnapshot[] {
    if (!this.all) {
      const all: ShipSnapshot[] = [];
      for (let i = 0; i < this.columns.count; i++) all.push(this.ship(i)!);
      this.all = all;
    }
    return this.all;
  }
}

export interface WorkerFrame {
  readonly snapshot: WorkerSnapshot;
  /** Newer than the one the previous call returned. */
  readonly fresh: boolean;
}

/** What a worker world needs of a Worker (a fake in tests). */
export interface WorldWorkerLike {
  postMessage(msg: ToWorldWorker, options?: { transfer?: Transferable[] }): void;
  onmessage: ((ev: MessageEvent<FromWorldWorker>) => void) | null;
  onerror: ((ev: ErrorEvent) => void) | null;
  terminate(): void;
}

export function startWorldWorker(): WorldWorkerLike {
  return new Worker(new URL('./worldWorker.ts', import.meta.url), { type: 'module' }) as WorldWorkerLike;
}

export class WorldWorkerClient {
  /** Snapshots received this run; the worker's stepping ms and steps they report (sums). */
  received = 0;
  workerStepMs = 0;
  workerSteps = 0;
  /** Stalls the worker reported (simulated s dropped, total). */
  droppedS = 0;
  onFailure: (message: string) => void = () => {};

  private runId = 0;
  private names: string[] = [];
  private modelTypes: readonly string[] = [];
  private shown: WorkerSnapshot | null = null;
  private pending: WorkerSnapshot | null = null;
  private loading: { ok(n: { shipCount: number; dtS: number }): void; fail(e: Error): void } | null = null;
  private waiters: ((s: WorkerSnapshot) => void)[] = [];

  constructor(private readonly worker: WorldWorkerLike = startWorldWorker()) {
    worker.onmessage = (ev) => this.receive(ev.data);
    worker.onerror = (ev) => this.failed(ev.message || 'the world worker stopped');
  }

  /** Starts a run of the scenario file's text in the worker; resolves once its world is built. */
  load(
    scenarioJson: string,
    opts: { timeScale: number; paused: boolean },
  ): Promise<{ shipCount: number; dtS: number }> {
    this.runId++;
    this.shown = null;
    this.pending = null;
    this.received = 0;
    this.workerStepMs = 0;
    this.workerSteps = 0;
    this.droppedS = 0;
    this.loading?.fail(new Error('replaced by a newer load'));
    return new Promise((ok, fail) => {
      this.loading = { ok, fail };
      this.post({ type: 'load', runId: this.runId, scenarioJson, ...opts });
    });
  }

  setTimeScale(scale: number): void {
    this.post({ type: 'timeScale', scale });
  }

  setPaused(paused: boolean): void {
    this.post({ type: 'pause', paused });
  }

  setRudderCommandDeg(index: number, deg: number): void {
    this.post({ type: 'rudder', index, commandRad: degToRad(deg) });
  }

  /** The newest snapshot (null before the first); the one it replaces goes back to the worker. */
  latest(): WorkerFrame | null {
    const next = this.pending;
    if (next) {
      this.pending = null;
      if (this.shown) this.giveBack(this.shown);
      this.shown = next;
    }
    return this.shown ? { snapshot: this.shown, fresh: next !== null } : null;
  }

  /** Resolves with the first snapshot taken while paused (e.g. after setPaused(true)). */
  nextPausedSnapshot(): Promise<WorkerSnapshot> {
    return new Promise((ok) => this.waiters.push(ok));
  }

  terminate(): void {
    this.worker.terminate();
  }

  private post(msg: ToWorldWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(msg, { transfer });
  }

  private giveBack(s: WorkerSnapshot): void {
    this.post({ type: 'giveBack', runId: s.message.runId, buffer: s.message.buffer }, [s.message.buffer]);
  }

  private receive(m: FromWorldWorker): void {
    if (m.runId !== this.runId) {
      // An earlier run's buffer: the worker drops it too (another size), nothing to hand back.
      return;
    }
    switch (m.type) {
      case 'loaded':
        this.names = [...m.names];
        this.modelTypes = m.modelTypes;
        this.loading?.ok({ shipCount: m.shipCount, dtS: m.dtS });
        this.loading = null;
        return;
      case 'snapshot': {
        const s = new WorkerSnapshot(m, this.names, this.modelTypes);
        this.received++;
        this.workerStepMs += m.stepMs;
        this.workerSteps += m.steps;
        // A newer one replaces one not drawn yet: that buffer goes straight back.
        if (this.pending) this.giveBack(this.pending);
        this.pending = s;
        if (m.paused && this.waiters.length) for (const w of this.waiters.splice(0)) w(s);
        return;
      }
      case 'dropped':
        this.droppedS += m.droppedS;
        return;
      case 'failed':
        if (this.loading) {
          this.loading.fail(new Error(m.error));
          this.loading = null;
        } else this.failed(m.error);
        return;
    }
  }

  private failed(message: string): void {
    this.loading?.fail(new Error(message));
    this.loading = null;
    this.onFailure(message);
  }
}
