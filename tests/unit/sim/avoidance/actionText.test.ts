/** The Traffic table's "Action" text from a ship's avoidance state. */
import { describe, expect, it } from 'vitest';
import {
  AvoidanceState,
  MODE_MANOEUVRING,
  MODE_STAND_ON,
  SIT_CROSSING_GIVE_WAY,
  SIT_CROSSING_STAND_ON,
  SIT_HEAD_ON,
  avoidanceActionText,
} from '../../../../src/sim/avoidance';
import { degToRad, knToMps } from '../../../../src/units/units';

describe('avoidanceActionText', () => {
  it('names what she does and the course she steers; the speed only when she slowed', () => {
    const s = new AvoidanceState();
    s.resize(4);
    expect(avoidanceActionText(s, 0)).toBe('');
    s.mode[1] = MODE_STAND_ON;
    expect(avoidanceActionText(s, 1)).toBe('stand on');
    s.mode[2] = MODE_MANOEUVRING;
    s.situation[2] = SIT_CROSSING_GIVE_WAY;
    s.courseRad[2] = degToRad(45);
    s.speedMps[2] = knToMps(12);
    expect(avoidanceActionText(s, 2, knToMps(12))).toBe('give way → 045°');
    s.speedMps[2] = knToMps(6);
    expect(avoidanceActionText(s, 2, knToMps(12))).toBe('give way → 045°, 6.0 kn');
    s.situation[2] = SIT_HEAD_ON;
    s.courseRad[2] = degToRad(-0.2);
    expect(avoidanceActionText(s, 2)).toBe('head-on → 000°'); // no ordered speed given: no speed
    s.situation[2] = SIT_CROSSING_STAND_ON;
    s.courseRad[2] = degToRad(359.7);
    expect(avoidanceActionText(s, 2)).toBe('stand-on, acting → 000°');
  });
});
