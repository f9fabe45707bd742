/**
 * The coastline as the avoidance search sees it: "does the straight run from A to B meet land?".
 * Passed in, so the decision stays pure and tests can draw their own coasts; `landIndexCoastline`
 * backs it with the LandIndex the grounding check uses.
 */
import { EARTH_RADIUS_M } from '../../geo/spherical';
import type { LandIndex } from '../traffic/landIndex';

export interface Coastline {
  /** True when the straight run from (latA, lngA) to (latB, lngB), rad, meets land. */
  segmentMeetsLand(latARad: number, lngARad: number, latBRad: number, lngBRad: number): boolean;
}

/** Probe spacing along a run, m: well under a ship length, so no headland narrower than this is missed. */
export const DEFAULT_PROBE_STEP_M = 100;

/**
 * A Coastline from a LandIndex, probing points every `stepM` along the run (the index has no
 * public segment query; runs are ≤ ~20 km, so a few hundred point look-ups at most).
 */
export function landIndexCoastline(land: LandIndex, stepM: number = DEFAULT_PROBE_STEP_M): Coastline {
  if (!(stepM > 0)) throw new RangeError(`stepM must be > 0 (got ${stepM})`);
  return {
    segmentMeetsLand(latA, lngA, latB, lngB) {
      const dN = (latB - latA) * EARTH_RADIUS_M;
      const dE = (lngB - lngA) * EARTH_RADIUS_M * Math.cos(0.5 * (latA + latB));
      const n = Math.max(1, Math.ceil(Math.sqrt(dN * dN + dE * dE) / stepM));
      for (let k = 0; k <= n; k++) {
        const f = k / n;
        if (land.containsPoint(latA + (latB - latA) * f, lngA + (lngB - lngA) * f)) return true;
      }
      return false;
    },
  };
}
