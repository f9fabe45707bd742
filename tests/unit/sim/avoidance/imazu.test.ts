/**
 * The 22 Imazu situations (imazu.ts): the own ship's first decision, when the targets come inside
 * the horizon (TCPA 1190 s, 310 s after the start), is the one the rules fix: the situation of each
 * target, the event, an alteration never to port, to starboard (or a speed reduction) where she
 * gives way to a head-on or crossing ship, standing on where she only stands on, and one velocity
 * that clears every target that is not already inside safeCpaM.
 */
import { describe, expect, it } from 'vitest';

import {
  ACTION_KEEP,
  ACTION_STEER,
  AvoidanceState,
  DEFAULT_AVOIDANCE,
  EVENT_AVOID_CROSSING,
  EVENT_AVOID_HEAD_ON,
  EVENT_AVOID_OVERTAKING,
  EVENT_NONE,
  MODE_STAND_ON,
} from '../../../../src/sim/avoidance';
import { classifyEncounter } from '../../../../src/sim/traffic/colregs';
import { after, alteration, cpaOf, cpaWithin, decideOnce } from './fixtures';
import { IMAZU_CASES, imazuShips } from './imazu';

const S = DEFAULT_AVOIDANCE;
const FIRST_LOOK_S = 310;
const EVENT_OF = {
  'head-on': EVENT_AVOID_HEAD_ON,
  'crossing-give-way': EVENT_AVOID_CROSSING,
  overtaking: EVENT_AVOID_OVERTAKING,
} as const;

describe('Imazu (1987) situations: the own ship first decision', () => {
  it('has all 22 cases, with one to three targets', () => {
    expect(IMAZU_CASES.map((c) => c.n)).toEqual(Array.from({ length: 22 }, (_, i) => i + 1));
    for (const c of IMAZU_CASES) expect(c.headingsDeg.length).toBe(c.situations.length);
  });

  for (const c of IMAZU_CASES) {
    it(`case ${c.n}: ${c.situations.join(', ')}`, () => {
      const ships = imazuShips(c, FIRST_LOOK_S);
      const o = ships[0];
      // every ship meets at one point: all at risk now
      ships.slice(1).forEach((t, k) => {
        const r = cpaOf(o, t);
        expect(r.cpaM).toBeLessThan(1);
        expect(r.tcpaS).toBeCloseTo(1500 - FIRST_LOOK_S, 6);
        expect(classifyEncounter(t.n - o.n, t.e - o.e, o.courseRad, t.courseRad)).toBe(c.situations[k]);
      });
      const state = new AvoidanceState();
      const d = decideOnce(ships, 0, S, { state, tS: FIRST_LOOK_S });
      const giveWay = c.situations.filter((x) => x !== 'crossing-stand-on');
      if (giveWay.length === 0) {
        // Rule 17(a)(i): stand on
        expect(d.action).toBe(ACTION_KEEP);
        expect(d.event).toBe(EVENT_NONE);
        expect(state.mode[0]).toBe(MODE_STAND_ON);
        return;
      }
      expect(d.action).toBe(ACTION_STEER);
      const allowed = giveWay.map((x) => EVENT_OF[x as keyof typeof EVENT_OF]);
      expect(allowed).toContain(d.event);
      expect(c.situations[d.other - 1]).not.toBe('crossing-stand-on');
      const alt = alteration(d, 0);
      expect(alt).toBeGreaterThanOrEqual(0); // never to port: every case has a ship ahead or on the starboard side
      if (giveWay.some((x) => x !== 'overtaking')) expect(alt > 0 || d.speedMps < o.speedMps).toBe(true);
      const a = after(o, d);
      ships.slice(1).forEach((t) => {
        if (Math.hypot(t.n - o.n, t.e - o.e) >= S.safeCpaM) {
          expect(cpaWithin(a, t, S.horizonS)).toBeGreaterThanOrEqual(S.safeCpaM);
        }
      });
    });
  }
});
