/**
 * Spherical-earth geodesy with the formulas and radius of Google's geometry library
 * (google.maps.geometry.spherical: computeOffset, computeDistanceBetween, computeHeading).
 *
 * Sphere radius R = 6 378 137 m (Google's EARTH_RADIUS). With φ latitude, λ longitude, θ heading
 * clockwise from north, d distance, δ = d/R:
 *   offset:   φ2 = asin(sinφ1·cosδ + cosφ1·sinδ·cosθ)
 *             λ2 = λ1 + atan2(sinθ·sinδ·cosφ1, cosδ − sinφ1·sinφ2)
 *   distance: haversine, d = 2R·asin(√(sin²(Δφ/2) + cosφ1·cosφ2·sin²(Δλ/2)))
 *   heading:  θ = atan2(sinΔλ·cosφ2, cosφ1·sinφ2 − sinφ1·cosφ2·cosΔλ), in [−180, 180) as Google returns it.
 * The radian functions are the hot path of the simulation; the degree wrappers give the shapes
 * of Google's functions for the Geodesy interface.
 */
import type { Geodesy, LatLngDeg } from './geodesy';
import { degToRad, radToDeg, wrapRadPi } from '../units/units';

export const EARTH_RADIUS_M = 6378137;

/** Longitude in radians wrapped to (−π, π]. */
export function wrapLngRad(lng: number): number {
  if (lng > Math.PI || lng <= -Math.PI) {
    const twoPi = 2 * Math.PI;
    lng = lng - twoPi * Math.floor((lng + Math.PI) / twoPi);
    if (lng <= -Math.PI) lng += twoPi;
  }
  return lng;
}

/**
 * Whether a move of `distanceM` from latitude `latRad` can reach a pole: its length is at least
 * half the distance to the pole. There the closed-form offset above loses the crossing (its
 * latitude comes back through asin and its longitude from an atan2 of two vanishing terms, so a
 * ship sailing north bounced between two points beside the pole), and the local north turns
 * under the traveller: such moves go by polarOffsetRad. Everywhere else the closed form is kept,
 * bit for bit.
 */
export function nearPole(latRad: number, distanceM: number): boolean {
  return (HALF_PI - Math.abs(latRad)) * EARTH_RADIUS_M <= 2 * distanceM;
}

const HALF_PI = Math.PI / 2;
const polarScratch = [0, 0, 0];

/**
 * Offset along a great circle by unit vectors, good at and over a pole: `out[0]` latitude,
 * `out[1]` longitude in (−π, π], `out[2]` how far the great circle's heading turned on the way
 * (heading at the end − heading at the start, in (−π, π]): π for a move over the pole along a
 * meridian, about Δλ·sinφ elsewhere. A ship that passes a pole adds it to her heading, so she
 * sails on along the same great circle (the heading flips by 180° over the pole).
 */
export function polarOffsetRad(
  latRad: number,
  lngRad: number,
  distanceM: number,
  cosH: number,
  sinH: number,
  out: number[] | Float64Array,
): void {
  const delta = distanceM / EARTH_RADIUS_M;
  const cosD = Math.cos(delta);
  const sinD = Math.sin(delta);
  const sinLat = Math.sin(latRad);
  const cosLat = Math.cos(latRad);
  const sinLng = Math.sin(lngRad);
  const cosLng = Math.cos(lngRad);
  // Start point P, its local north N and east E (defined by the longitude, even on the pole).
  const px = cosLat * cosLng;
  const py = cosLat * sinLng;
  const pz = sinLat;
  const nx = -sinLat * cosLng;
  const ny = -sinLat * sinLng;
  const nz = cosLat;
  const ex = -sinLng;
  const ey = cosLng;
  // Direction of travel T, the end point Q = P·cosδ + T·sinδ and the direction there T·cosδ − P·sinδ.
  const tx = cosH * nx + sinH * ex;
  const ty = cosH * ny + sinH * ey;
  const tz = cosH * nz;
  const qx = px * cosD + tx * sinD;
  const qy = py * cosD + ty * sinD;
  const qz = pz * cosD + tz * sinD;
  const ux = tx * cosD - px * sinD;
  const uy = ty * cosD - py * sinD;
  const uz = tz * cosD - pz * sinD;
  const rho = Math.hypot(qx, qy);
  const lat2 = Math.atan2(qz, rho);
  // Exactly on the pole the longitude is the one she came by (any would do; this one is stable).
  const lng2 = rho > 0 ? Math.atan2(qy, qx) : lngRad;
  const sinLat2 = Math.sin(lat2);
  const cosLat2 = Math.cos(lat2);
  const sinLng2 = Math.sin(lng2);
  const cosLng2 = Math.cos(lng2);
  const north2 = -ux * sinLat2 * cosLng2 - uy * sinLat2 * sinLng2 + uz * cosLat2;
  const east2 = -ux * sinLng2 + uy * cosLng2;
  out[0] = lat2;
  out[1] = wrapLngRad(lng2);
  out[2] = wrapRadPi(Math.atan2(east2, north2) - Math.atan2(sinH, cosH));
}

/**
 * Offset in radians. `out[0]` = latitude, `out[1]` = longitude in (−π, π].
 * cosH/sinH are the cosine and sine of the heading, so a caller that has the north/east
 * displacement components needs no trigonometry for the direction.
 */
export function offsetRad(
  latRad: number,
  lngRad: number,
  distanceM: number,
  cosH: number,
  sinH: number,
  out: Float64Array | number[],
): void {
  if (nearPole(latRad, distanceM)) {
    polarOffsetRad(latRad, lngRad, distanceM, cosH, sinH, polarScratch);
    out[0] = polarScratch[0];
    out[1] = polarScratch[1];
    return;
  }
  const delta = distanceM / EARTH_RADIUS_M;
  const cosD = Math.cos(delta);
  const sinD = Math.sin(delta);
  const sinLat = Math.sin(latRad);
  const cosLat = Math.cos(latRad);
  let sinLat2 = cosD * sinLat + sinD * cosLat * cosH;
  if (sinLat2 > 1) sinLat2 = 1;
  else if (sinLat2 < -1) sinLat2 = -1;
  const dLng = Math.atan2(sinD * cosLat * sinH, cosD - sinLat * sinLat2);
  out[0] = Math.asin(sinLat2);
  out[1] = wrapLngRad(lngRad + dLng);
}

/** Great-circle (haversine) distance in metres between two points given in radians. */
export function distanceRad(lat1: number, lng1: number, lat2: number, lng2: number): number {
  const sDLat = Math.sin((lat2 - lat1) / 2);
  const sDLng = Math.sin((lng2 - lng1) / 2);
  const h = sDLat * sDLat + Math.cos(lat1) * Math.cos(lat2) * sDLng * sDLng;
  return 2 * EARTH_RADIUS_M * Math.asin(Math.sqrt(Math.min(1, h)));
}

/** Initial great-circle heading in radians, (−π, π], clockwise from north. */
export function headingRad(lat1: number, lng1: number, lat2: number, lng2: number): number {
  const dLng = lng2 - lng1;
  return Math.atan2(
    Math.sin(dLng) * Math.cos(lat2),
    Math.cos(lat1) * Math.sin(lat2) - Math.sin(lat1) * Math.cos(lat2) * Math.cos(dLng),
  );
}

/** Longitude in degrees wrapped to (−180, 180]. */
export function wrapLngDeg(lngDeg: number): number {
  return radToDeg(wrapLngRad(degToRad(lngDeg)));
}

const scratch = [0, 0];

/** Our own implementation of the Geodesy interface (the default everywhere). */
export const sphericalGeodesy: Geodesy = {
  computeOffset(from: LatLngDeg, distanceM: number, headingDeg: number): LatLngDeg {
    const h = degToRad(headingDeg);
    offsetRad(degToRad(from.lat), degToRad(from.lng), distanceM, Math.cos(h), Math.sin(h), scratch);
    return { lat: radToDeg(scratch[0]), lng: radToDeg(scratch[1]) };
  },
  computeDistanceBetween(a: LatLngDeg, b: LatLngDeg): number {
    return distanceRad(degToRad(a.lat), degToRad(a.lng), degToRad(b.lat), degToRad(b.lng));
  },
  computeHeading(from: LatLngDeg, to: LatLngDeg): number {
    const h = radToDeg(
      headingRad(degToRad(from.lat), degToRad(from.lng), degToRad(to.lat), degToRad(to.lng)),
    );
    return h >= 180 ? h - 360 : h; // [−180, 180) like Google's (due south is −180)
  },
};

/**
 * `offsetRad` for many points at once, in place — the simulation's position pass over its
 * columns: point i moves by the north/east displacement (northM[i], eastM[i]) along the great
 * circle of that direction, and its distance d is added to runM[i]. Points with d = 0 stay.
 * turnRad[i] is how far the point's heading must turn to go on along its great circle: 0 but for
 * moves that can reach a pole (nearPole; π over the pole); the count of those is returned.
 * The same expressions as offsetRad (tests check the bits agree); a separate loop because the
 * hot path of a many-ship step cannot afford a call per point.
 */
export function offsetAllRad(
  count: number,
  latRad: Float64Array,
  lngRad: Float64Array,
  northM: Float64Array,
  eastM: Float64Array,
  runM: Float64Array,
  turnRad: Float64Array,
): number {
  let nearPoles = 0;
  for (let i = 0; i < count; i++) {
    turnRad[i] = 0;
    const dN = northM[i];
    const dE = eastM[i];
    const d = Math.sqrt(dN * dN + dE * dE);
    if (!(d > 0)) continue;
    const lat = latRad[i];
    if (nearPole(lat, d)) {
      polarOffsetRad(lat, lngRad[i], d, dN / d, dE / d, polarScratch);
      latRad[i] = polarScratch[0];
      lngRad[i] = polarScratch[1];
      turnRad[i] = polarScratch[2];
      runM[i] += d;
      nearPoles++;
      continue;
    }
    const delta = d / EARTH_RADIUS_M;
    const cosD = Math.cos(delta);
    const sinD = Math.sin(delta);
    const sinLat = Math.sin(lat);
    const cosLat = Math.cos(lat);
    let sinLat2 = cosD * sinLat + sinD * cosLat * (dN / d);
    if (sinLat2 > 1) sinLat2 = 1;
    else if (sinLat2 < -1) sinLat2 = -1;
    const dLng = Math.atan2(sinD * cosLat * (dE / d), cosD - sinLat * sinLat2);
    latRad[i] = Math.asin(sinLat2);
    let lng = lngRad[i] + dLng;
    if (lng > Math.PI || lng <= -Math.PI) {
      const twoPi = 2 * Math.PI;
      lng = lng - twoPi * Math.floor((lng + Math.PI) / twoPi);
      if (lng <= -Math.PI) lng += twoPi;
    }
    lngRad[i] = lng;
    runM[i] += d;
  }
  return nearPoles;
}
