/**
 * The position system: every ship moves on the sphere by its step's north/east displacement —
 * by our own spherical formulas (geo/spherical.ts, allocation-free), or through an injected
 * geodesy (Google's: LatLng objects in and out, a few small allocations per step).
 */
import type { Geodesy } from '../../../geo/geodesy';
import { offsetAllRad, wrapLngRad } from '../../../geo/spherical';
import { degToRad, radToDeg } from '../../../units/units';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class PositionSystem implements StepSystem {
  constructor(
    private readonly store: ShipStore,
    private readonly geodesy: Geodesy | undefined,
  ) {}

  run(): void {
    const c = this.store.cols;
    if (this.geodesy) this.moveByGeodesy(this.geodesy);
    else offsetAllRad(c.count, c.latRad, c.lngRad, c.stepNorthM, c.stepEastM, c.distanceRunM);
  }

  private moveByGeodesy(geodesy: Geodesy): void {
    const c = this.store.cols;
    for (let i = 0; i < c.count; i++) {
      const dN = c.stepNorthM[i];
      const dE = c.stepEastM[i];
      const d = Math.sqrt(dN * dN + dE * dE);
      if (!(d > 0)) continue;
      const to = geodesy.computeOffset(
        { lat: radToDeg(c.latRad[i]), lng: radToDeg(c.lngRad[i]) },
        d,
        radToDeg(Math.atan2(dE, dN)),
      );
      c.latRad[i] = degToRad(to.lat);
      c.lngRad[i] = wrapLngRad(degToRad(to.lng));
      c.distanceRunM[i] += d;
    }
  }
}
