/**
 * One target as a watchkeeper sees her from positions and velocities over ground: the situation of
 * Rules 13–15 from the own ship's point of view (as small integer codes, for typed arrays), the
 * role it gives the own ship, and whether a velocity of ours would cross ahead of her (Rule 15).
 * Plane: x north, y east, m and m/s; courses clockwise from north, rad.
 */
import { classifyEncounter } from '../traffic/colregs';

export const SIT_NONE = 0;
/** Rule 14: both alter to starboard. */
export const SIT_HEAD_ON = 1;
/** Rule 15: she is on our starboard side; we give way. */
export const SIT_CROSSING_GIVE_WAY = 2;
/** Rules 15, 17: she is on our port side; we stand on. */
export const SIT_CROSSING_STAND_ON = 3;
/** Rule 13: we come up on her from abaft her beam; we keep out of her way. */
export const SIT_OVERTAKING = 4;
/** Rule 13 seen from the other side: she overtakes us; we stand on. */
export const SIT_OVERTAKEN = 5;

/** Below this speed over ground (m/s) the course over ground means nothing: the heading (her aspect) stands in. */
export const MIN_COURSE_SPEED_MPS = 0.25;

/** Course over ground, rad; the heading when (nearly) stopped. */
export function courseOverGround(vNorth: number, vEast: number, headingRad: number): number {
  return vNorth * vNorth + vEast * vEast < MIN_COURSE_SPEED_MPS * MIN_COURSE_SPEED_MPS
    ? headingRad
    : Math.atan2(vEast, vNorth);
}

/** The situation code of a target at (dN, dE) from us, our course and hers (rad). */
export function situationOf(dN: number, dE: number, ownCourseRad: number, targetCourseRad: number): number {
  switch (classifyEncounter(dN, dE, ownCourseRad, targetCourseRad)) {
    case 'head-on':
      return SIT_HEAD_ON;
    case 'crossing-give-way':
      return SIT_CROSSING_GIVE_WAY;
    case 'crossing-stand-on':
      return SIT_CROSSING_STAND_ON;
    case 'overtaking':
      return SIT_OVERTAKING;
    case 'overtaken':
      return SIT_OVERTAKEN;
  }
}

/** Situations in which the rules make the own ship keep out of the way. */
export function isGiveWay(situation: number): boolean {
  return situation === SIT_HEAD_ON || situation === SIT_CROSSING_GIVE_WAY || situation === SIT_OVERTAKING;
}

/** Situations in which the own ship stands on (Rule 17). */
export function isStandOn(situation: number): boolean {
  return situation === SIT_CROSSING_STAND_ON || situation === SIT_OVERTAKEN;
}

/**
 * True when we, moving at (ovN, ovE), would cross her track ahead of her within `horizonS`: the
 * moment our offset across her track changes sign, we are on her bow side of her. She is at
 * (pN, pE) from us, moving at (tvN, tvE). A (nearly) stopped target has no track to cross.
 */
export function crossesAhead(
  pN: number,
  pE: number,
  tvN: number,
  tvE: number,
  ovN: number,
  ovE: number,
  horizonS: number,
): boolean {
  const speed = Math.sqrt(tvN * tvN + tvE * tvE);
  if (speed < MIN_COURSE_SPEED_MPS) return false;
  const uN = tvN / speed;
  const uE = tvE / speed;
  // us relative to her, and our velocity relative to hers
  const rN = -pN;
  const rE = -pE;
  const wN = ovN - tvN;
  const wE = ovE - tvE;
  const across = -rN * uE + rE * uN;
  const acrossRate = -wN * uE + wE * uN;
  if (Math.abs(acrossRate) < 1e-9) return false;
  const t = -across / acrossRate;
  if (!(t > 0 && t <= horizonS)) return false;
  return (rN + wN * t) * uN + (rE + wE * t) * uE > 0;
}
