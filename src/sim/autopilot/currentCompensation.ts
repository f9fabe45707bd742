/**
 * Set-and-drift compensation for route following: LOS guidance gives the course to make good over
 * the ground χ; in a current the ship must head up into it by the crab angle, or it settles off
 * the leg where LOS's proportional pull balances the current (a VLCC in a 2 kn beam current:
 * ≈ 0.46 L off track). With the current c known at the ship (as a bridge's GPS and speed log give
 * set and drift), the heading ψ whose ground velocity U·(cos ψ, sin ψ) + c points along χ is
 *   ψ = χ − asin(c⊥ / U),   c⊥ = −c_N·sin χ + c_E·cos χ   (the current's component to starboard of χ),
 * and the ship's course over ground, for the guidance's own checks, is atan2(U sin ψ + c_E, U cos ψ + c_N).
 * The hull's drift angle is left to LOS, as in still water. Zero current: nothing is computed and
 * the pilot's results are bit for bit those without this module. Radians, m/s.
 */

import { degToRad } from '../../units/units';

/** Largest crab angle steered, rad (a current nearly as fast as the ship cannot be stemmed anyway). */
export const MAX_CRAB_RAD = degToRad(60);

/**
 * The crab angle for a current `crossMps` to starboard of the course at `speedMps` through the
 * water: asin(c⊥ / U), held within ±MAX_CRAB_RAD (0 when the ship makes no way). The steering and
 * the turn plan (routeGuidance.ts) both use it, so they crab alike.
 */
export function crabAngleRad(crossMps: number, speedMps: number): number {
  const ratio = speedMps > 0 ? crossMps / speedMps : 0;
  return Math.max(-MAX_CRAB_RAD, Math.min(MAX_CRAB_RAD, Math.asin(Math.max(-1, Math.min(1, ratio)))));
}

/** The heading to steer so the ground track runs along `courseRad`, for speed through water `speedMps`. */
export function headingForCourse(
  courseRad: number,
  speedMps: number,
  currentNorthMps: number,
  currentEastMps: number,
): number {
  const cross = -currentNorthMps * Math.sin(courseRad) + currentEastMps * Math.cos(courseRad);
  return courseRad - crabAngleRad(cross, speedMps);
}

/** The course over ground of a ship on `headingRad` at `speedMps` through the water in the current. */
export function courseOverGround(
  headingRad: number,
  speedMps: number,
  currentNorthMps: number,
  currentEastMps: number,
): number {
  return Math.atan2(
    speedMps * Math.sin(headingRad) + currentEastMps,
    speedMps * Math.cos(headingRad) + currentNorthMps,
  );
}
