/** The "Lookout" line for a hand-steered own ship: situation, what the rules ask, CPA and TCPA. */
import { describe, expect, it } from 'vitest';

import {
  DEFAULT_AVOIDANCE,
  SIT_CROSSING_STAND_ON,
  SIT_OVERTAKEN,
  lookoutLines,
  lookoutText,
  sectorWords,
} from '../../../../src/sim/avoidance';
import { degToRad, knToMps } from '../../../../src/units/units';
import { pictureOf, type PlaneShip } from './fixtures';

const S = DEFAULT_AVOIDANCE;
const U = knToMps(15);
const own: PlaneShip = { n: 0, e: 0, courseRad: 0, speedMps: U };
/** A target meeting us (north at U) at the point reached after tcpaS. */
const meeting = (courseDeg: number, speedMps: number, tcpaS: number): PlaneShip => {
  const c = degToRad(courseDeg);
  return {
    n: U * tcpaS - speedMps * Math.cos(c) * tcpaS,
    e: -speedMps * Math.sin(c) * tcpaS,
    courseRad: c,
    speedMps,
  };
};

describe('lookout', () => {
  it('a crossing ship on the starboard bow: give way, alter to starboard, with CPA and TCPA', () => {
    const lines = lookoutLines(pictureOf([own, meeting(270, U, 900)], 0), S);
    expect(lines).toEqual([
      'Crossing, target on starboard bow: give way (Rule 15/16) — alter to starboard (CPA 0.00 NM in 15.0 min)',
    ]);
  });

  it('head-on, overtaking; most urgent first; targets not at risk left out', () => {
    const ships = [
      own,
      meeting(180, U, 600),
      { n: 4000, e: 200, courseRad: 0, speedMps: knToMps(5) }, // slow, ahead: we overtake her in 13 min
      meeting(270, U, 1500), // beyond the horizon
    ];
    const lines = lookoutLines(pictureOf(ships, 0), S);
    expect(lines).toHaveLength(2);
    expect(lines[0]).toBe(
      'Head-on, target ahead: both give way (Rule 14) — alter to starboard, pass port to port (CPA 0.00 NM in 10.0 min)',
    );
    expect(lines[1]).toMatch(
      /^Overtaking, target ahead: keep out of her way \(Rule 13\) — pass well clear on either side \(CPA 0\.11 NM in 13\.0 min\)$/,
    );
  });

  it('stand on: keep course and speed until standOnActS, then the Rule 17(a)(ii) reminder, never to port', () => {
    expect(lookoutText(SIT_CROSSING_STAND_ON, degToRad(-40), 600, S)).toBe(
      'Crossing, target on port bow: stand on (Rule 17) — keep course and speed',
    );
    expect(lookoutText(SIT_CROSSING_STAND_ON, degToRad(-40), 300, S)).toBe(
      'Crossing, target on port bow: stand on (Rule 17) — if she does not give way, act yourself (Rule 17(a)(ii)) — not to port for a ship on your port side',
    );
    expect(lookoutText(SIT_OVERTAKEN, degToRad(150), 600, S)).toBe(
      'Being overtaken, target on starboard quarter: stand on (Rule 17) — keep course and speed',
    );
  });

  it('sectors from the bow', () => {
    expect(sectorWords(0)).toBe('ahead');
    expect(sectorWords(degToRad(30))).toBe('starboard bow');
    expect(sectorWords(degToRad(-90))).toBe('port beam');
    expect(sectorWords(degToRad(-120))).toBe('port quarter');
    expect(sectorWords(degToRad(179))).toBe('astern');
  });
});
