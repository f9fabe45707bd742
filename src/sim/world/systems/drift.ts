/**
 * The drift system: over the ground, a ship moves by its motion through the water plus the
 * current where it was at the start of the step (the ambient system's columns).
 */
import { IDX_EAST, IDX_NORTH } from '../../ship';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class DriftSystem implements StepSystem {
  /** `inCurrent`: whether the world has a current (without one, nothing drifts). */
  constructor(
    private readonly store: ShipStore,
    private readonly inCurrent: boolean,
  ) {}

  run(_tS: number, dtS: number): void {
    if (!this.inCurrent) return;
    const { cols: c, states } = this.store;
    for (let i = 0; i < c.count; i++) {
      const dN = c.currentNorthMps[i] * dtS;
      const dE = c.currentEastMps[i] * dtS;
      const y = states[i];
      y[IDX_NORTH] += dN;
      y[IDX_EAST] += dE;
      c.stepNorthM[i] += dN;
      c.stepEastM[i] += dE;
    }
  }
}
