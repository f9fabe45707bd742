/**
 * The propeller revolutions system: after the models have stepped on this step's revolutions, the
 * revolutions move toward the order at their rate limit (sim/models/propellerRevs.ts), for the next.
 */
import { propRevsAfter } from '../../models/propellerRevs';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class PropellerRevsSystem implements StepSystem {
  constructor(private readonly store: ShipStore) {}

  run(_tS: number, dtS: number): void {
    const { cols: c, genericLane: lane } = this.store;
    const { propRevPerS, propRevCommand, propRevRate } = c;
    for (let k = 0; k < lane.count; k++) {
      const i = lane.ships[k];
      const now = propRevPerS[i];
      const ordered = propRevCommand[i];
      if (now !== ordered) propRevPerS[i] = propRevsAfter(now, ordered, propRevRate[i], dtS);
    }
  }
}
