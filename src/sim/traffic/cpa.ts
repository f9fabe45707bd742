/**
 * Closest point of approach between two ships moving at constant velocity over ground (the ARPA
 * definition). With p the other ship's position relative to ours and v its velocity relative to
 * ours (both in a local north/east plane, m and m/s):
 *     TCPA = −(p·v)/|v|²   (s; negative once the CPA has passed)
 *     CPA  = |p + v·TCPA|  (m)
 * With no relative motion (|v|² below VREL2_MIN) the range never changes: TCPA = 0, CPA = |p|.
 */
import { EARTH_RADIUS_M } from '../../geo/spherical';
import { wrapRadPi } from '../../units/units';

/** |v|² below this (m²/s², i.e. 1 mm/s) counts as no relative motion. */
export const VREL2_MIN = 1e-6;

/** CPA (m) into out[0] and TCPA (s) into out[1]. */
export function cpaTcpa(pN: number, pE: number, vN: number, vE: number, out: Float64Array): void {
  const v2 = vN * vN + vE * vE;
  if (v2 < VREL2_MIN) {
    out[0] = Math.sqrt(pN * pN + pE * pE);
    out[1] = 0;
    return;
  }
  const t = -(pN * vN + pE * vE) / v2;
  const cN = pN + vN * t;
  const cE = pE + vE * t;
  out[0] = Math.sqrt(cN * cN + cE * cE);
  out[1] = t;
}

/**
 * Position of B relative to A in A's local north/east plane, m, into out[0] (north), out[1] (east).
 * Equirectangular about the mean latitude: at encounter ranges (≤ ~30 km) it differs from the
 * great-circle offset by well under a metre, and it is exact along a meridian.
 */
export function relativeNE(latA: number, lngA: number, latB: number, lngB: number, out: Float64Array): void {
  out[0] = (latB - latA) * EARTH_RADIUS_M;
  out[1] = wrapRadPi(lngB - lngA) * EARTH_RADIUS_M * Math.cos(0.5 * (latA + latB));
}
