/**
 * COLREG-style classification of an encounter from one ship's point of view (Rules 13–15 of the
 * International Regulations for Preventing Collisions at Sea), as decision support, like an ARPA:
 *
 *   - "overtaking"  (Rule 13): we come up on the other ship from more than 22.5° abaft her beam,
 *                   i.e. we are inside her stern sector (relative bearing of us from her > 112.5°);
 *                   we keep out of the way.
 *   - "overtaken":  she is in our stern sector (the mirror case); we stand on.
 *   - "head-on"     (Rule 14): each sees the other within HEAD_ON_DEG of dead ahead (reciprocal or
 *                   nearly reciprocal courses); both alter to starboard.
 *   - "crossing-give-way" (Rule 15): any other case with her on our starboard side.
 *   - "crossing-stand-on" (Rules 15, 17): any other case with her on our port side.
 * Bearings are relative to each ship's heading (the aspect her lights show), in radians.
 */
import { wrapRadPi } from '../../units/units';

export type EncounterClass =
  | 'head-on'
  | 'crossing-give-way'
  | 'crossing-stand-on'
  | 'overtaking'
  | 'overtaken';

/** Each ship within this of the other's bow counts as head-on (±6°: masthead lights in line). */
export const HEAD_ON_RAD = (6 * Math.PI) / 180;
/** 22.5° abaft the beam: the stern light's sector starts at 112.5° relative. */
export const STERN_SECTOR_RAD = (112.5 * Math.PI) / 180;

/**
 * The encounter as seen from ship A.
 * `dN`, `dE`: position of B relative to A, m; `headingA`, `headingB`: headings, rad.
 */
export function classifyEncounter(
  dN: number,
  dE: number,
  headingA: number,
  headingB: number,
): EncounterClass {
  const bearingAB = Math.atan2(dE, dN);
  const relB = wrapRadPi(bearingAB - headingA); // where B is, seen from A's bow
  const relA = wrapRadPi(bearingAB + Math.PI - headingB); // where A is, seen from B's bow
  if (Math.abs(relA) > STERN_SECTOR_RAD) return 'overtaking';
  if (Math.abs(relB) > STERN_SECTOR_RAD) return 'overtaken';
  if (Math.abs(relA) <= HEAD_ON_RAD && Math.abs(relB) <= HEAD_ON_RAD) return 'head-on';
  return relB > 0 ? 'crossing-give-way' : 'crossing-stand-on';
}
