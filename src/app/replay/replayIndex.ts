/**
 * A replay's timeline index: the recorded run simulated once ahead on a world of its own, with an
 * exact checkpoint (sim/packed/index.ts) every REPLAY_CHECKPOINT_EVERY_S of simulated time kept
 * in memory. A jump to any time restores the nearest checkpoint at or before it into the shown
 * world and steps on from there — at most one interval of steps, whatever the run's length — and
 * gives the very bits an uninterrupted replay has at that step (tests/unit/app/replay/replayIndex.test.ts).
 * Indexing goes in slices (indexSome) so the page stays responsive; a jump beyond the indexed part
 * indexes up to it first.
 *
 * The checkpoints are bounded (a 24 h replay of 1 000 ships at one every 300 s would hold ~290 of
 * ~0.4 MB): at most `maxCheckpoints` (REPLAY_CHECKPOINT_BUDGET_BYTES over one checkpoint's size,
 * within REPLAY_CHECKPOINTS_MIN…MAX); when one more is due, every other one is dropped and the
 * interval doubles, so they stay evenly spaced from step 0 (checkpoints[k] at k·everySteps) and a
 * jump still starts from the nearest kept one at or before it — exact, only longer.
 */
import { buildWorld, type BuildOptions, type Scenario } from '../../io/scenario';
import type { World } from '../../sim/world/world';
import {
  packCheckpoint,
  packedByteLength,
  restoreCheckpoint,
  type PackedCheckpoint,
} from '../../sim/packed/index';

/** Simulated time between a replay's checkpoints at first, s (a jump simulates at most this much). */
export const REPLAY_CHECKPOINT_EVERY_S = 300;
/** The memory the checkpoints may take together, bytes (estimated from the first one). */
export const REPLAY_CHECKPOINT_BUDGET_BYTES = 64 * 1024 * 1024;
/** However big a checkpoint, this many are kept (longer jumps rather than fewer places to jump from). */
export const REPLAY_CHECKPOINTS_MIN = 16;
/** However small, no more than this many (a one-ship replay needs no finer index). */
export const REPLAY_CHECKPOINTS_MAX = 96;

/** A checkpoint's approximate size in memory, bytes: its typed arrays, plus the pilots' shapes. */
export function checkpointBytes(cp: PackedCheckpoint): number {
  // the shapes: ~2 bytes a character of their JSON; a few hundred for the objects and the arrays' headers
  return 1024 + packedByteLength(cp) + 2 * JSON.stringify(cp.pilots.shapes).length;
}

export class ReplayIndex {
  readonly endStep: number;
  /** The most checkpoints kept (see the top of the file). */
  readonly maxCheckpoints: number;
  private every: number;
  private readonly world: World;
  /** checkpoints[k] is at step k·everySteps. */
  private checkpoints: PackedCheckpoint[] = [];

  /**
   * `endS`: the replay's length, s; `options`: as the shown world was built (same geodesy);
   * `maxCheckpoints`: overrides the bound (tests).
   */
  constructor(
    readonly scenario: Scenario,
    endS: number,
    options: BuildOptions = {},
    everyS = REPLAY_CHECKPOINT_EVERY_S,
    maxCheckpoints?: number,
  ) {
    this.world = buildWorld(scenario, options);
    this.every = Math.max(1, Math.round(everyS / scenario.dtS));
    this.endStep = Math.max(0, Math.round(endS / scenario.dtS));
    const first = packCheckpoint(this.world, { history: false });
    this.checkpoints.push(first);
    this.maxCheckpoints = Math.max(
      2,
      Math.floor(
        maxCheckpoints ??
          Math.min(
            REPLAY_CHECKPOINTS_MAX,
            Math.max(REPLAY_CHECKPOINTS_MIN, REPLAY_CHECKPOINT_BUDGET_BYTES / checkpointBytes(first)),
          ),
      ),
    );
  }

  /** Steps between the checkpoints kept now (doubles each time they are thinned). */
  get everySteps(): number {
    return this.every;
  }

  /** Steps indexed so far. */
  get indexedStep(): number {
    return this.world.stepCount;
  }

  get done(): boolean {
    return this.world.stepCount >= this.endStep;
  }

  get checkpointCount(): number {
    return this.checkpoints.length;
  }

  /** Indexes at most `maxSteps` further steps (one background slice); true once done. */
  indexSome(maxSteps: number): boolean {
    const w = this.world;
    const stop = Math.min(this.endStep, w.stepCount + Math.max(0, Math.floor(maxSteps)));
    while (w.stepCount < stop) {
      w.step();
      if (w.stepCount % this.every !== 0) continue;
      if (this.checkpoints.length >= this.maxCheckpoints) {
        // full: keep checkpoints 0, 2, 4, … (at multiples of the doubled interval)
        this.checkpoints = this.checkpoints.filter((_, k) => k % 2 === 0);
        this.every *= 2;
        if (w.stepCount % this.every !== 0) continue;
      }
      this.checkpoints.push(packCheckpoint(w, { history: false }));
    }
    return this.done;
  }

  /**
   * Puts `target` — a world built from the same scenario and options, steered by nothing else —
   * at step `step` (clamped to the replay): from the nearest checkpoint at or before it, or from
   * where it is when that is between the two. Returns the steps simulated for the jump.
   */
  seek(target: World, step: number): number {
    const s = Math.max(0, Math.min(this.endStep, Math.round(step)));
    if (this.world.stepCount < s) this.indexSome(s - this.world.stepCount);
    const k = Math.min(Math.floor(s / this.everySteps), this.checkpoints.length - 1);
    const from = k * this.everySteps;
    if (!(target.stepCount >= from && target.stepCount <= s)) restoreCheckpoint(target, this.checkpoints[k]);
    const n = s - target.stepCount;
    for (let i = 0; i < n; i++) target.step();
    return n;
  }
}
