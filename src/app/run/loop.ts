/**
 * The animation loop, kept outside the engine: each requestAnimationFrame turns wall-clock time ×
 * time scale into whole fixed steps (FixedStepAccumulator), runs them, then hands the frame to the
 * views. Order per frame: inputs (gamepads are polled here) → steps → views. The world itself
 * never sees a clock.
 */
import { FixedStepAccumulator } from './accumulator';
import type { World } from '../../sim/world/world';

export const TIME_SCALES = [1, 2, 5, 10, 50, 100] as const;

export function isTimeScale(scale: number): boolean {
  return (TIME_SCALES as readonly number[]).includes(scale);
}

/** The next time scale up (+1) or down (−1) the list, staying at its ends. */
export function nextTimeScale(current: number, by: 1 | -1): number {
  const i = (TIME_SCALES as readonly number[]).indexOf(current);
  return TIME_SCALES[Math.max(0, Math.min(TIME_SCALES.length - 1, i + by))];
}

/**
 * Says a stall once: a stall is a run of frames that drop simulated time, each within
 * STALL_QUIET_MS of the one before (a background window whose frames the browser throttles to
 * about one a second drops a little on every frame: one notice for all of them, not one a second).
 * It ends after STALL_QUIET_MS of frames on time; the next drop after that is a new stall.
 */
export const STALL_QUIET_MS = 3000;

export class StallGate {
  private lastDropMs = -Infinity;

  constructor(private readonly quietMs = STALL_QUIET_MS) {}

  /** A frame at `nowMs` dropped time: true when it begins a new stall (say so), false within one. */
  dropped(nowMs: number): boolean {
    const begins = !(nowMs - this.lastDropMs <= this.quietMs);
    this.lastDropMs = nowMs;
    return begins;
  }
}

export interface LoopHooks {
  /** Before stepping: poll inputs so their commands apply in this frame. */
  beforeSteps(nowMs: number): void;
  /** After each single step (e.g. to record a CSV row on whole seconds). */
  afterStep(world: World): void;
  /** After the frame's steps: views read the world's snapshot. */
  afterSteps(nowMs: number, stepsRun: number): void;
  /** A frame came so late that simulated time had to be dropped (hidden tab): once per stall (StallGate). */
  dropped(droppedS: number, caughtUpS: number): void;
  /** Something in a frame threw; the loop goes on with the next frame. */
  failed?(error: unknown): void;
}

export class SimLoop {
  timeScale = 1;
  paused = false;
  world: World | null = null;
  private acc: FixedStepAccumulator | null = null;
  private lastMs: number | null = null;
  private readonly stall = new StallGate();

  constructor(
    private readonly hooks: LoopHooks,
    /**
     * Catch-up bound, in wall-clock seconds per frame: a frame later than this (a hidden tab, a
     * stalled machine) runs only this much × time scale, and the rest is dropped and reported.
     */
    private readonly maxFrameS = 1,
    /** Hard bound on steps per frame whatever the time scale (×100 × 1 s / 0.05 s = 2000). */
    private readonly maxSubsteps = 2000,
  ) {}

  /** Starts the frame loop (it runs with or without a world, so inputs stay live). */
  run(): void {
    const frame = (nowMs: number) => {
      // Schedule first: a view that throws must not stop the simulation for good.
      requestAnimationFrame(frame);
      try {
        this.frame(nowMs);
      } catch (e) {
        this.hooks.failed?.(e);
      }
    };
    requestAnimationFrame(frame);
  }

  setWorld(world: World | null): void {
    this.world = world;
    this.acc = world ? new FixedStepAccumulator(world.dtS, this.maxSubsteps) : null;
  }

  private frame(nowMs: number): void {
    const wallS = this.lastMs === null ? 0 : Math.max(0, (nowMs - this.lastMs) / 1000);
    this.lastMs = nowMs;
    this.hooks.beforeSteps(nowMs);
    let stepsRun = 0;
    const w = this.world;
    if (w && this.acc && !this.paused) {
      const lateS = Math.max(0, wallS - this.maxFrameS);
      const r = this.acc.advance((wallS - lateS) * this.timeScale);
      for (let k = 0; k < r.steps; k++) {
        // A hook may pause the run mid-frame (a trial that has just ended): stop at that step.
        if (this.paused) break;
        w.step();
        this.hooks.afterStep(w);
        stepsRun++;
      }
      const droppedS = r.droppedS + lateS * this.timeScale;
      if (droppedS > 0 && this.stall.dropped(nowMs)) this.hooks.dropped(droppedS, r.steps * w.dtS);
    }
    this.hooks.afterSteps(nowMs, stepsRun);
  }
}
