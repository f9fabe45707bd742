/**
 * The box a set of ships fits in, for "fit the map to the traffic" (pure). Longitudes take the
 * shortest arc that holds every ship: the complement of the largest empty gap between
 * neighbouring longitudes round the globe, so ships on both sides of 180° give a box across the
 * antimeridian (west > east), not one spanning the whole world.
 */
import { degToRad } from '../../units/units';
const M_PER_DEG_LAT = (6378137 * Math.PI) / 180;

/** South/north latitudes and west/east longitudes, degrees; west > east means it crosses 180°. */
export interface GeoBounds {
  readonly south: number;
  readonly west: number;
  readonly north: number;
  readonly east: number;
}

/** The smallest box holding rows 0…n−1 of (lat, lng), or null when n = 0. */
export function boundsOfPoints(
  latDeg: ArrayLike<number>,
  lngDeg: ArrayLike<number>,
  n: number,
): GeoBounds | null {
  if (n <= 0) return null;
  let south = Infinity;
  let north = -Infinity;
  const lngs = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    south = Math.min(south, latDeg[i]);
    north = Math.max(north, latDeg[i]);
    lngs[i] = wrap180(lngDeg[i]);
  }
  lngs.sort();
  // The largest gap, counting the one from the last longitude round to the first.
  let gap = lngs[0] + 360 - lngs[n - 1];
  let west = lngs[0];
  let east = lngs[n - 1];
  for (let i = 1; i < n; i++) {
    const g = lngs[i] - lngs[i - 1];
    if (g > gap) {
      gap = g;
      west = lngs[i];
      east = lngs[i - 1];
    }
  }
  return { south, west, north, east };
}

/** Longitude span of the box, degrees (0…360), going east from `west`. */
export function lngSpanDeg(b: GeoBounds): number {
  const d = b.east - b.west;
  return d >= 0 ? d : d + 360;
}

/** The box grown about its centre so it is at least `minSpanM` high and wide (one ship, or a tight group). */
export function withMinSpan(b: GeoBounds, minSpanM: number): GeoBounds {
  const minLat = minSpanM / M_PER_DEG_LAT;
  const midLat = (b.south + b.north) / 2;
  const cos = Math.max(0.01, Math.cos(degToRad(midLat)));
  const minLng = minLat / cos;
  const latSpan = b.north - b.south;
  const lngSpan = lngSpanDeg(b);
  const dLat = latSpan < minLat ? (minLat - latSpan) / 2 : 0;
  const dLng = lngSpan < minLng ? (minLng - lngSpan) / 2 : 0;
  return {
    south: Math.max(-85, b.south - dLat),
    north: Math.min(85, b.north + dLat),
    west: wrap180(b.west - dLng),
    east: wrap180(b.east + dLng),
  };
}

/** West and east as a continuous pair (east ≥ west, east may exceed 180) for maps that want that. */
export function unwrappedLngs(b: GeoBounds): [number, number] {
  return [b.west, b.west + lngSpanDeg(b)];
}

function wrap180(lng: number): number {
  if (lng > -180 && lng <= 180) return lng;
  const x = ((((lng + 180) % 360) + 360) % 360) - 180;
  return x === -180 ? 180 : x;
}
