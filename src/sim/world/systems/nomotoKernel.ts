/** The Nomoto system: every Nomoto ship by the batch kernel (sim/models/nomotoKernel.ts). */
import { stepNomotoShips } from '../../models/nomotoKernel';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class NomotoKernelSystem implements StepSystem {
  constructor(private readonly store: ShipStore) {}

  run(_tS: number, dtS: number): void {
    const s = this.store;
    stepNomotoShips(s.cols, s.states, s.nomotoLane.ships, s.nomotoLane.count, dtS);
  }
}
