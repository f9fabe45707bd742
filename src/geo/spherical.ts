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
import { degToRad, radToDeg } from '../units/units';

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
): void {
  for (let i = 0; i < count; i++) {
    const dN = northM[i];
    const dE = eastM[i];
    const d = Math.sqrt(dN * dN + dE * dE);
    if (!(d > 0)) continue;
    const lat = latRad[i];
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
}
