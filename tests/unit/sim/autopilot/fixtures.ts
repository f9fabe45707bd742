/** Ships, routes and runners shared by the autopilot tests (not a test file itself). */
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import { createMmgModel } from '../../../../src/sim/presets/index';
import { IDX_PSI, type ShipModel, type ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world/world';
import { offsetRad } from '../../../../src/geo/spherical';
import type { Waypoint } from '../../../../src/sim/autopilot/index';

export const RAD = Math.PI / 180;

export function shipSpec(
  name: string,
  model: ShipModel,
  lengthM: number,
  breadthM: number,
  rudderRateDegPerS: number,
  start: { latDeg?: number; lngDeg?: number; headingDeg?: number } = {},
): ShipSpec {
  return {
    name,
    model,
    lengthM,
    breadthM,
    start: {
      latRad: degToRad(start.latDeg ?? 1.2),
      lngRad: degToRad(start.lngDeg ?? 103.8),
      headingRad: degToRad(start.headingDeg ?? 0),
    },
    rudder: { rateRadPerS: degToRad(rudderRateDegPerS), maxRad: degToRad(35) },
  };
}

/** The seed paper's VLCC: K′ 1.4, T′ 2.9, L 320 m, 15.5 kn, rudder 1.76 °/s (K 0.035/s, T 116 s). */
export const vlcc = (start = {}) =>
  shipSpec(
    'VLCC',
    new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: 320, speedMps: knToMps(15.5) }),
    320,
    58,
    1.76,
    start,
  );

/** A quick ship: K′ 2.0, T′ 1.2, L 120 m, 18 kn, rudder 2.3 °/s (K 0.15/s, T 16 s). */
export const quickShip = (start = {}) =>
  shipSpec(
    'Quick',
    new NomotoModel({ kPrime: 2, tPrime: 1.2, lengthM: 120, speedMps: knToMps(18) }),
    120,
    20,
    2.3,
    start,
  );

/** The KVLCC2 MMG preset at 15.5 kn, rudder 1.76 °/s. */
export const kvlcc2 = (start = {}) =>
  shipSpec('KVLCC2', createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5) }), 320, 58, 1.76, start);

export const SHIPS = { vlcc, quickShip, kvlcc2 } as const;

/** Heading (deg, unwrapped) of ship 0 after each step, `seconds` long. */
export function runHeadings(world: World, seconds: number): number[] {
  const out: number[] = [];
  const n = Math.round(seconds / world.dtS);
  for (let k = 0; k < n; k++) {
    world.step();
    out.push(world.state(0)[IDX_PSI] / RAD);
  }
  return out;
}

/** Waypoints from `start`: each leg a course (deg) and a length (m), chained on the sphere. */
export function chainRoute(
  startLatDeg: number,
  startLngDeg: number,
  legs: readonly (readonly [number, number])[],
): Waypoint[] {
  const out: Waypoint[] = [];
  let lat = startLatDeg * RAD;
  let lng = startLngDeg * RAD;
  const p = [0, 0];
  for (const [courseDeg, lengthM] of legs) {
    offsetRad(lat, lng, lengthM, Math.cos(courseDeg * RAD), Math.sin(courseDeg * RAD), p);
    lat = p[0];
    lng = p[1];
    out.push({ latRad: lat, lngRad: lng });
  }
  return out;
}

const R_EARTH = 6378137;
type V3 = [number, number, number];
const unit = (latRad: number, lngRad: number): V3 => [
  Math.cos(latRad) * Math.cos(lngRad),
  Math.cos(latRad) * Math.sin(lngRad),
  Math.sin(latRad),
];
const cross = (a: V3, b: V3): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: V3): V3 => {
  const l = Math.sqrt(dot(a, a));
  return [a[0] / l, a[1] / l, a[2] / l];
};

/**
 * Cross-track (m, + = starboard) and along-track fraction of P on the great circle A→B, with
 * n-vectors — independent of the guidance's own formulas (bearings and Napier's rules).
 */
export function legPosition(a: Waypoint, b: Waypoint, p: Waypoint): { xteM: number; fraction: number } {
  const A = unit(a.latRad, a.lngRad);
  const B = unit(b.latRad, b.lngRad);
  const P = unit(p.latRad, p.lngRad);
  const n = norm(cross(A, B));
  const xte = -R_EARTH * Math.asin(dot(P, n)); // n points to port of A→B
  const proj = norm([P[0] - dot(P, n) * n[0], P[1] - dot(P, n) * n[1], P[2] - dot(P, n) * n[2]]);
  const along = Math.atan2(dot(cross(A, proj), n), dot(A, proj));
  const legAngle = Math.atan2(dot(cross(A, B), n), dot(A, B));
  return { xteM: xte, fraction: along / legAngle };
}

/** Great-circle distance (m) by n-vectors. */
export function distanceM(a: Waypoint, b: Waypoint): number {
  const A = unit(a.latRad, a.lngRad);
  const B = unit(b.latRad, b.lngRad);
  return R_EARTH * Math.atan2(Math.sqrt(dot(cross(A, B), cross(A, B))), dot(A, B));
}
