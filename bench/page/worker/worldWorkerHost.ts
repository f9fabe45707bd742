/**
 * A World hosted off the main thread (issue 10.5's trial): the message handler of worldWorker.ts,
 * kept free of the worker's globals so Node tests drive the very same code.
 *
 * It steps the world with the page's own loop (app/run/loop.ts SimLoop: the same fixed step, the same
 * accumulator, the same catch-up bound and stall report) — SimLoop schedules its frames with
 * requestAnimationFrame, which the worker entry provides as a steady timer. So a run here gives
 * the same bits as the page's main-thread world for the same frame times and commands.
 *
 * After each tick that stepped (or took a command) it fills a free snapshot buffer with
 * World.columns() and transfers it to the page; the page hands buffers back once it has drawn a
 * newer one (worldWorkerProtocol.ts). With no free buffer it waits: the first buffer back is
 * filled at once with the state of that moment, so the page never draws an older state than it must.
 * A long tick (the worker starved of CPU, then catching up hundreds of steps) also sends a snapshot
 * every MID_TICK_PUBLISH_MS of its stepping, so the picture keeps moving while the world catches up
 * (World.columns only reads the state: the steps and their bits are the same either way).
 */
import { SimLoop } from '../../../src/app/run/loop';
import type { World } from '../../../src/sim/world/world';
import { buildWorld, loadScenario } from '../../../src/io/scenario';
import {
  SNAPSHOT_BUFFERS,
  columnsOver,
  snapshotBytes,
  type FromWorldWorker,
  type ToWorldWorker,
} from './worldWorkerProtocol';

/** Within a long tick, a snapshot at least this often (worker wall ms), when a buffer is free. */
export const MID_TICK_PUBLISH_MS = 1000 / 60;

export interface WorldHostPort {
  post(msg: FromWorldWorker, transfer?: Transferable[]): void;
  /** Wall clock, ms, comparable with the page's (performance.timeOrigin + performance.now()). */
  clockMs(): number;
}

export class WorldWorkerHost {
  private readonly loop: SimLoop;
  private world: World | null = null;
  private runId = -1;
  private capacity = 0;
  private names: string[] = [];
  private free: ArrayBuffer[] = [];
  /** Something the page has not seen yet: steps or a command since the last snapshot. */
  private dirty = false;
  private tickStartMs = 0;
  private inTick = false;
  private stepMs = 0;
  private steps = 0;

  constructor(private readonly port: WorldHostPort) {
    this.loop = new SimLoop({
      beforeSteps: () => {
        this.tickStartMs = this.port.clockMs();
        this.inTick = true;
      },
      afterStep: () => {
        this.steps++;
        this.dirty = true;
        // tickStartMs: the tick's start, or its last snapshot's (a normal tick sends one, at its end)
        if (this.port.clockMs() - this.tickStartMs >= MID_TICK_PUBLISH_MS) this.publish();
      },
      afterSteps: () => {
        this.stepMs += this.port.clockMs() - this.tickStartMs;
        this.inTick = false;
        this.publish();
      },
      dropped: (droppedS, caughtUpS) =>
        this.port.post({ type: 'dropped', runId: this.runId, droppedS, caughtUpS }),
      failed: (e) => this.fail(e),
    });
    this.loop.run();
  }

  /** The hosted world (read it only between messages; for tests). */
  get currentWorld(): World | null {
    return this.world;
  }

  /** Handles one message from the page. */
  handle(m: ToWorldWorker): void {
    try {
      switch (m.type) {
        case 'load':
          return this.load(m);
        case 'timeScale':
          this.loop.timeScale = m.scale;
          return;
        case 'pause':
          this.loop.paused = m.paused;
          this.changed();
          return;
        case 'rudder':
          if (!this.world) return;
          this.world.setRudderCommand(m.index, m.commandRad);
          this.changed();
          return;
        case 'giveBack':
          // Buffers of an earlier run (another size) are left to the garbage collector.
          if (m.runId === this.runId && m.buffer.byteLength === snapshotBytes(this.capacity)) {
            this.free.push(m.buffer);
            if (this.dirty) this.publish();
          }
          return;
      }
    } catch (e) {
      this.fail(e);
    }
  }

  private load(m: Extract<ToWorldWorker, { type: 'load' }>): void {
    this.loop.setWorld(null);
    this.world = null;
    this.runId = m.runId;
    const world = buildWorld(loadScenario(m.scenarioJson));
    const n = world.shipCount;
    this.capacity = n;
    this.names = [];
    const modelTypes: string[] = [];
    for (let i = 0; i < n; i++) {
      this.names.push(world.spec(i).name);
      modelTypes.push(world.spec(i).model.type);
    }
    this.free = [];
    for (let k = 0; k < SNAPSHOT_BUFFERS; k++) this.free.push(new ArrayBuffer(snapshotBytes(n)));
    this.world = world;
    this.loop.timeScale = m.timeScale;
    this.loop.paused = m.paused;
    this.loop.setWorld(world);
    this.port.post({
      type: 'loaded',
      runId: m.runId,
      shipCount: n,
      dtS: world.dtS,
      names: this.names,
      modelTypes,
    });
    this.changed();
  }

  private changed(): void {
    this.dirty = true;
    this.publish();
  }

  /** Sends the world's state now in a free buffer (none free: when the next comes back). */
  private publish(): void {
    const w = this.world;
    if (!w || !this.dirty) return;
    const buffer = this.free.pop();
    if (!buffer) return;
    if (this.inTick) {
      // the stepping so far in this tick; filling the buffer is not stepping
      const t = this.port.clockMs();
      this.stepMs += t - this.tickStartMs;
      this.tickStartMs = t;
    }
    const cols = w.columns(columnsOver(buffer, this.capacity, this.names));
    this.port.post(
      {
        type: 'snapshot',
        runId: this.runId,
        tS: cols.tS,
        stepCount: cols.stepCount,
        count: cols.count,
        buffer,
        paused: this.loop.paused,
        filledAtMs: this.port.clockMs(),
        stepMs: this.stepMs,
        steps: this.steps,
      },
      [buffer],
    );
    this.dirty = false;
    this.stepMs = 0;
    this.steps = 0;
    if (this.inTick) this.tickStartMs = this.port.clockMs();
  }

  private fail(e: unknown): void {
    this.port.post({ type: 'failed', runId: this.runId, error: e instanceof Error ? e.message : String(e) });
  }
}
