/**
 * The ambient system: the sea current where each ship is and the wind now, sampled once at the
 * start of the step and steady over it (the model kernels and drift read them).
 */
import type { CurrentField } from '../../environment/current';
import type { WindField } from '../../environment/wind';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class AmbientSystem implements StepSystem {
  private readonly vec = new Float64Array(2);

  constructor(
    private readonly store: ShipStore,
    private readonly current: CurrentField | null,
    private readonly wind: WindField | null,
  ) {}

  run(tS: number): void {
    const s = this.store;
    const v = this.vec;
    if (this.current) {
      const c = s.cols;
      for (let i = 0; i < c.count; i++) {
        this.current.velocityAt(c.latRad[i], c.lngRad[i], v);
        c.currentNorthMps[i] = v[0];
        c.currentEastMps[i] = v[1];
      }
    }
    let windN = 0;
    let windE = 0;
    if (this.wind) {
      this.wind.velocityAt(tS, v);
      windN = v[0];
      windE = v[1];
    }
    s.windNorthMps = windN;
    s.windEastMps = windE;
  }
}
