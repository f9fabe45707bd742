/** The pilots system: each ship's autopilot, asked first in every step. */
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';
import type { World } from '../world';

/**
 * Something that steers a ship — an autopilot (src/sim/autopilot/): asked at the start of every
 * step, before any ship moves, and commands through setRudderCommand like any other source.
 */
export interface StepPilot {
  beforeStep(world: World, index: number): void;
  /**
   * The heading her orders or route ask for now, rad (NaN before she has steered): what collision
   * avoidance deviates from and returns to. A pilot without it is not steered by avoidance.
   */
  readonly orderedHeadingRad?: number;
}

export class PilotsSystem implements StepSystem {
  constructor(
    private readonly store: ShipStore,
    private readonly world: World,
  ) {}

  run(): void {
    const s = this.store;
    if (s.pilotCount === 0) return;
    const pilots = s.pilots;
    for (let i = 0; i < pilots.length; i++) pilots[i]?.beforeStep(this.world, i);
  }
}
