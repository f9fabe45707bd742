/**
 * The position system: every ship moves on the sphere by its step's north/east displacement —
 * by our own spherical formulas (geo/spherical.ts, allocation-free), or through an injected
 * geodesy (Google's: LatLng objects in and out, a few small allocations per step).
 *
 * A step that can reach a pole goes by our own pole-safe step whatever the geodesy (the shared
 * closed-form offset loses the crossing), and the ship's heading turns with the local north: over
 * the pole it flips by 180°, so she sails on along her great circle, her latitude falling again
 * on the far meridian. Her north/east displacement (state entries 0–1) stays the sum of her
 * local north/east moves, so past the pole it runs back as her latitude does.
 */
import type { Geodesy } from '../../../geo/geodesy';
import { nearPole, offsetAllRad, polarOffsetRad, wrapLngRad } from '../../../geo/spherical';
import { degToRad, radToDeg } from '../../../units/units';
import { IDX_PSI } from '../../ship';
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

export class PositionSystem implements StepSystem {
  /** Per ship, how far this step turned its heading (0 but beside a pole). */
  private turnRad = new Float64Array(0);
  private readonly polar = [0, 0, 0];

  constructor(
    private readonly store: ShipStore,
    private readonly geodesy: Geodesy | undefined,
  ) {}

  run(): void {
    const c = this.store.cols;
    if (this.turnRad.length < c.count) this.turnRad = new Float64Array(c.latRad.length);
    const nearPoles = this.geodesy
      ? this.moveByGeodesy(this.geodesy)
      : offsetAllRad(c.count, c.latRad, c.lngRad, c.stepNorthM, c.stepEastM, c.distanceRunM, this.turnRad);
    if (nearPoles > 0) this.turnHeadings();
  }

  private turnHeadings(): void {
    const { cols: c, states } = this.store;
    for (let i = 0; i < c.count; i++) if (this.turnRad[i] !== 0) states[i][IDX_PSI] += this.turnRad[i];
  }

  private moveByGeodesy(geodesy: Geodesy): number {
    const c = this.store.cols;
    let nearPoles = 0;
    for (let i = 0; i < c.count; i++) {
      this.turnRad[i] = 0;
      const dN = c.stepNorthM[i];
      const dE = c.stepEastM[i];
      const d = Math.sqrt(dN * dN + dE * dE);
      if (!(d > 0)) continue;
      if (nearPole(c.latRad[i], d)) {
        polarOffsetRad(c.latRad[i], c.lngRad[i], d, dN / d, dE / d, this.polar);
        c.latRad[i] = this.polar[0];
        c.lngRad[i] = this.polar[1];
        this.turnRad[i] = this.polar[2];
        nearPoles++;
      } else {
        const to = geodesy.computeOffset(
          { lat: radToDeg(c.latRad[i]), lng: radToDeg(c.lngRad[i]) },
          d,
          radToDeg(Math.atan2(dE, dN)),
        );
        c.latRad[i] = degToRad(to.lat);
        c.lngRad[i] = wrapLngRad(degToRad(to.lng));
      }
      c.distanceRunM[i] += d;
    }
    return nearPoles;
  }
}
