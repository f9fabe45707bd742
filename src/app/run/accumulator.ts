/**
 * Fixed-step accumulator (the cannon-es World.step idea, kept outside the engine as in matter.js's
 * Runner): wall-clock frame time × time scale is turned into whole simulation steps of `dtS`. A frame
 * that comes very late (hidden tab) is caught up with at most `maxSubsteps`; the rest is dropped
 * and reported, so the page never freezes catching up. Pure: it is handed times, it reads no clock.
 */
export interface AccumulatorResult {
  /** Whole steps to run now. */
  readonly steps: number;
  /** Simulated seconds dropped because the frame needed more than maxSubsteps. */
  readonly droppedS: number;
}

export class FixedStepAccumulator {
  private accS = 0;

  constructor(
    readonly dtS: number,
    readonly maxSubsteps: number,
  ) {}

  /** Adds `simDtS` seconds of simulated time wanted and returns how many steps to run. */
  advance(simDtS: number): AccumulatorResult {
    if (!(simDtS > 0)) return { steps: 0, droppedS: 0 };
    this.accS += simDtS;
    // Tolerate rounding so ten frames of dt/10 make exactly one step.
    let steps = Math.floor(this.accS / this.dtS + 1e-9);
    let droppedS = 0;
    if (steps > this.maxSubsteps) {
      droppedS = (steps - this.maxSubsteps) * this.dtS;
      steps = this.maxSubsteps;
      this.accS = 0;
    } else {
      this.accS = Math.max(0, this.accS - steps * this.dtS);
    }
    return { steps, droppedS };
  }
}
