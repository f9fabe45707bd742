/**
 * The ship's outline on the map (pure): an L × B hull with a pointed bow, rotated to the heading,
 * as lat/lng corners; or, when the hull would be too small to see, a fixed-size heading arrow.
 *
 * Body frame: x forward (along the heading), y to starboard, metres, origin at the ship's
 * reference position (the snapshot's lat/lng, taken as midships). Each corner is placed with the
 * geodesy's computeOffset at distance √(x²+y²) and heading ψ + atan2(y, x), so the outline is right
 * in any quadrant; corner longitudes are unwrapped to within 180° of the centre's longitude, so an
 * outline on the antimeridian never spans the globe.
 *
 * Web-Mercator scale (Leaflet's EPSG:3857 and Google Maps, 256-px tiles, R = 6 378 137 m):
 *   metres per pixel = 2πR·cos φ / (256·2^zoom).
 */
import type { Geodesy, LatLngDeg } from '../geo/geodesy';
import { EARTH_RADIUS_M, sphericalGeodesy } from '../geo/spherical';
import { unwrapLngDeg } from './trail';
import { hullBody } from '../sim/hullShape';
import { degToRad, radToDeg } from '../units/units';

// The outline's shape lives in sim/ (collisions and groundings use the same one).
export { BOW_FRACTION, hullBody } from '../sim/hullShape';

/** The hull is drawn when its length on screen exceeds this many pixels; otherwise the symbol. */
export const MIN_HULL_PX = 12;
/** Length of the fixed-size heading symbol, pixels. */
export const SYMBOL_LENGTH_PX = 24;

/** Places body-frame points (x forward, y starboard, metres) around `center` on heading ψ. */
export function bodyToLatLng(
  center: LatLngDeg,
  headingDeg: number,
  body: readonly (readonly [number, number])[],
  geodesy: Geodesy = sphericalGeodesy,
): LatLngDeg[] {
  return body.map(([x, y]) => {
    const d = Math.hypot(x, y);
    if (d === 0) return { lat: center.lat, lng: center.lng };
    const p = geodesy.computeOffset(center, d, headingDeg + radToDeg(Math.atan2(y, x)));
    return { lat: p.lat, lng: unwrapLngDeg(p.lng, center.lng) };
  });
}

/** The hull outline as lat/lng corners: [stern port, port shoulder, stem, starboard shoulder, stern starboard]. */
export function hullOutline(
  center: LatLngDeg,
  headingDeg: number,
  lengthM: number,
  breadthM: number,
  geodesy: Geodesy = sphericalGeodesy,
): LatLngDeg[] {
  return bodyToLatLng(center, headingDeg, hullBody(lengthM, breadthM), geodesy);
}

/** A heading arrow (arrowhead with a notched stern) `lengthPx` long at the given map scale. */
export function headingSymbol(
  center: LatLngDeg,
  headingDeg: number,
  metresPerPixel: number,
  lengthPx: number = SYMBOL_LENGTH_PX,
  geodesy: Geodesy = sphericalGeodesy,
): LatLngDeg[] {
  const l = lengthPx * metresPerPixel;
  const body: [number, number][] = [
    [l / 2, 0],
    [-l / 2, 0.3 * l],
    [-l / 4, 0],
    [-l / 2, -0.3 * l],
  ];
  return bodyToLatLng(center, headingDeg, body, geodesy);
}

/** Web-Mercator metres per screen pixel at `latDeg` and (possibly fractional) `zoom`. */
export function metresPerPixel(latDeg: number, zoom: number): number {
  return (2 * Math.PI * EARTH_RADIUS_M * Math.cos(degToRad(latDeg))) / (256 * Math.pow(2, zoom));
}

/** True when a hull `lengthM` long is more than `minPx` pixels on screen: draw it to scale. */
export function shouldDrawHull(lengthM: number, mpp: number, minPx: number = MIN_HULL_PX): boolean {
  return lengthM / mpp > minPx;
}

/** The outline to draw for a ship: its hull to scale when big enough on screen, else the heading symbol. */
export function shipOutline(
  center: LatLngDeg,
  headingDeg: number,
  lengthM: number,
  breadthM: number,
  zoom: number,
  geodesy: Geodesy = sphericalGeodesy,
): { kind: 'hull' | 'symbol'; points: LatLngDeg[] } {
  const mpp = metresPerPixel(center.lat, zoom);
  return shouldDrawHull(lengthM, mpp)
    ? { kind: 'hull', points: hullOutline(center, headingDeg, lengthM, breadthM, geodesy) }
    : { kind: 'symbol', points: headingSymbol(center, headingDeg, mpp, SYMBOL_LENGTH_PX, geodesy) };
}
