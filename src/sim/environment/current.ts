/**
 * Sea current: the water's velocity over the ground, as north/east components in m/s.
 * A ship moves through the water by its model and over the ground by that motion plus the
 * current (sim/world/world.ts). Conventions: set = the direction the water flows TOWARD, clockwise
 * from true north (radians here; degrees only in the scenario file); drift = its speed.
 *
 * Two fields:
 *   - uniform: the same set and drift everywhere;
 *   - points: current measured at points, interpolated in space by inverse-distance weighting
 *     (Shepard 1968, power 2) of the north/east components — components rather than set/drift so
 *     that opposing currents cancel instead of averaging their directions. At a measuring point
 *     the field equals that point's current exactly.
 * The field is steady (no tidal time dependence): evaluated at a ship's position once per step.
 */
import { distanceRad } from '../../geo/spherical';
import { ParameterError, requireFinite } from '../validation';

export interface CurrentField {
  /** Writes the current at (lat, lng) into out[0] (north, m/s) and out[1] (east, m/s). */
  velocityAt(latRad: number, lngRad: number, out: Float64Array): void;
}

export interface CurrentPoint {
  readonly latRad: number;
  readonly lngRad: number;
  /** Direction the water flows toward, rad clockwise from north. */
  readonly setRad: number;
  readonly driftMps: number;
}

function checkDrift(field: string, driftMps: number): void {
  requireFinite(field, driftMps);
  if (driftMps < 0) throw new ParameterError(field, 'must be ≥ 0', driftMps);
}

export class UniformCurrent implements CurrentField {
  readonly northMps: number;
  readonly eastMps: number;

  constructor(
    readonly setRad: number,
    readonly driftMps: number,
  ) {
    requireFinite('setRad', setRad);
    checkDrift('driftMps', driftMps);
    this.northMps = driftMps * Math.cos(setRad);
    this.eastMps = driftMps * Math.sin(setRad);
  }

  velocityAt(_latRad: number, _lngRad: number, out: Float64Array): void {
    out[0] = this.northMps;
    out[1] = this.eastMps;
  }
}

/** Inverse-distance-weighted field through measured points (see the header). */
export class PointCurrent implements CurrentField {
  private readonly lat: Float64Array;
  private readonly lng: Float64Array;
  private readonly north: Float64Array;
  private readonly east: Float64Array;

  constructor(points: readonly CurrentPoint[]) {
    if (points.length === 0) throw new ParameterError('points', 'must list at least one point', 0);
    points.forEach((p, i) => {
      requireFinite(`points[${i}].latRad`, p.latRad);
      requireFinite(`points[${i}].lngRad`, p.lngRad);
      requireFinite(`points[${i}].setRad`, p.setRad);
      checkDrift(`points[${i}].driftMps`, p.driftMps);
    });
    this.lat = Float64Array.from(points, (p) => p.latRad);
    this.lng = Float64Array.from(points, (p) => p.lngRad);
    this.north = Float64Array.from(points, (p) => p.driftMps * Math.cos(p.setRad));
    this.east = Float64Array.from(points, (p) => p.driftMps * Math.sin(p.setRad));
  }

  velocityAt(latRad: number, lngRad: number, out: Float64Array): void {
    let w = 0;
    let n = 0;
    let e = 0;
    for (let k = 0; k < this.lat.length; k++) {
      const d = distanceRad(latRad, lngRad, this.lat[k], this.lng[k]);
      if (d < 1e-6) {
        out[0] = this.north[k];
        out[1] = this.east[k];
        return;
      }
      const wk = 1 / (d * d);
      w += wk;
      n += wk * this.north[k];
      e += wk * this.east[k];
    }
    out[0] = n / w;
    out[1] = e / w;
  }
}
