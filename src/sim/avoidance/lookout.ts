/**
 * The "Lookout" line for an own ship steered by hand: per target at risk, the situation and what
 * the rules ask of her — decision support, as an ARPA would give it; the ship is not steered.
 * Numbers are shown in the units a watchkeeper reads (NM, minutes) through units.ts.
 */
import { metresToNm, radToDeg, sToMin, wrapRadPi } from '../../units/units';
import { cpaTcpa } from '../traffic/cpa';
import type { LookoutPicture } from './picture';
import type { AvoidanceSettings } from './settings';
import {
  SIT_CROSSING_GIVE_WAY,
  SIT_CROSSING_STAND_ON,
  SIT_HEAD_ON,
  SIT_OVERTAKEN,
  SIT_OVERTAKING,
  courseOverGround,
  situationOf,
} from './situation';

/** Where a target lies from the bow, in a watchkeeper's words ("starboard bow", "port quarter", "ahead"). */
export function sectorWords(relativeBearingRad: number): string {
  const deg = Math.abs(radToDeg(wrapRadPi(relativeBearingRad)));
  if (deg <= 6) return 'ahead';
  if (deg >= 174) return 'astern';
  const side = relativeBearingRad > 0 ? 'starboard' : 'port';
  if (deg <= 67.5) return `${side} bow`;
  if (deg <= 112.5) return `${side} beam`;
  return `${side} quarter`;
}

/** The line for one situation (SIT_*), the target's bearing from our bow and her TCPA (s). */
export function lookoutText(
  situation: number,
  relativeBearingRad: number,
  tcpaS: number,
  s: AvoidanceSettings,
): string {
  const where = sectorWords(relativeBearingRad);
  const on = where === 'ahead' || where === 'astern' ? where : `on ${where}`;
  const standOn =
    tcpaS <= s.standOnActS
      ? 'if she does not give way, act yourself (Rule 17(a)(ii)) — not to port for a ship on your port side'
      : 'keep course and speed';
  switch (situation) {
    case SIT_HEAD_ON:
      return `Head-on, target ${on}: both give way (Rule 14) — alter to starboard, pass port to port`;
    case SIT_CROSSING_GIVE_WAY:
      return `Crossing, target ${on}: give way (Rule 15/16) — alter to starboard`;
    case SIT_CROSSING_STAND_ON:
      return `Crossing, target ${on}: stand on (Rule 17) — ${standOn}`;
    case SIT_OVERTAKING:
      return `Overtaking, target ${on}: keep out of her way (Rule 13) — pass well clear on either side`;
    case SIT_OVERTAKEN:
      return `Being overtaken, target ${on}: stand on (Rule 17) — ${standOn}`;
    default:
      return '';
  }
}

const ct = new Float64Array(2);

/**
 * One line per target at risk (CPA < safeCpaM, 0 < TCPA ≤ horizonS), most urgent first, each
 * ending with its CPA and TCPA: what the page's "Lookout" line shows.
 */
export function lookoutLines(pic: LookoutPicture, s: AvoidanceSettings): string[] {
  const ownCourse = courseOverGround(pic.ownVNorth, pic.ownVEast, pic.ownHeadingRad);
  const risky: { tcpaS: number; line: string }[] = [];
  for (let k = 0; k < pic.count; k++) {
    cpaTcpa(pic.relNorth[k], pic.relEast[k], pic.vNorth[k] - pic.ownVNorth, pic.vEast[k] - pic.ownVEast, ct);
    const cpaM = ct[0];
    const tcpaS = ct[1];
    if (!(cpaM < s.safeCpaM && tcpaS > 0 && tcpaS <= s.horizonS)) continue;
    const course = courseOverGround(pic.vNorth[k], pic.vEast[k], pic.headingRad[k]);
    const situation = situationOf(pic.relNorth[k], pic.relEast[k], ownCourse, course);
    const bearing = wrapRadPi(Math.atan2(pic.relEast[k], pic.relNorth[k]) - ownCourse);
    const text = lookoutText(situation, bearing, tcpaS, s);
    const numbers = `CPA ${metresToNm(cpaM).toFixed(2)} NM in ${sToMin(tcpaS).toFixed(1)} min`;
    risky.push({ tcpaS, line: `${text} (${numbers})` });
  }
  risky.sort((a, b) => a.tcpaS - b.tcpaS);
  return risky.map((r) => r.line);
}
