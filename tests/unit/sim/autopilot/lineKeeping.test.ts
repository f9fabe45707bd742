/**
 * Back on the line after a turn: two legs of 10 km with a 90° course change between them (to
 * starboard and to port); 2.5 km into the second leg the ship must be within 0.05 L of it — the
 * sluggish VLCC (Nomoto) and the KVLCC2 (MMG) alike — and stay within it to the leg's end. With
 * the turn steered along its planned track (RouteOptions.trackTurns); the reference turn steered
 * open loop leaves the KVLCC2 35 m (0.11 L) off there. Cross-track is measured with n-vectors
 * (fixtures.ts), independently of the guidance's own formulas.
 */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { routePilotFor, type RouteOptions } from '../../../../src/sim/autopilot/index';
import {
  decodePackedCheckpoint,
  encodePackedCheckpoint,
  packCheckpoint,
  restoreCheckpoint,
} from '../../../../src/sim/packed/index';
import type { ShipSpec } from '../../../../src/sim/ship';
import { SHIPS, chainRoute, legPosition } from './fixtures';

const LEG_M = 10_000;
const TRACKED: RouteOptions = { trackTurns: true };

function routeWorld(spec: ShipSpec, turnDeg: number, options: RouteOptions) {
  const w = new World({ dtS: 0.05 });
  w.addShip(spec);
  const wps = chainRoute(1.2, 103.8, [
    [0, LEG_M],
    [turnDeg, LEG_M],
  ]);
  const pilot = routePilotFor(w, 0, wps, options);
  w.setAutopilot(0, pilot);
  return { w, wps, pilot };
}

/** Sails north 10 km, then on `turnDeg` 10 km: |cross-track| of the second leg from 2.5 km on. */
function secondLegCrossTrack(spec: ShipSpec, turnDeg: number, options: RouteOptions) {
  const { w, wps, pilot } = routeWorld(spec, turnDeg, options);
  let onSecondLeg = false;
  let at2500M = NaN;
  let worstAfterM = 0;
  // 10 km legs at 15.5 kn (8 m/s): 2 500 s and a margin.
  for (let k = 0; k < 3000 / w.dtS; k++) {
    w.step();
    onSecondLeg ||= pilot.status().activeWaypoint === 1;
    const { xteM, fraction } = legPosition(wps[0], wps[1], w.positionRad(0));
    const alongM = fraction * LEG_M;
    if (!onSecondLeg || alongM < 2500) continue;
    if (Number.isNaN(at2500M)) at2500M = Math.abs(xteM);
    if (alongM > LEG_M - 500) break;
    worstAfterM = Math.max(worstAfterM, Math.abs(xteM));
  }
  return { at2500M, worstAfterM };
}

describe('back on the line 2.5 km after a 90° turn (legs of 10 km)', () => {
  for (const [name, make] of [
    ['VLCC (Nomoto)', SHIPS.vlcc],
    ['KVLCC2 (MMG)', SHIPS.kvlcc2],
  ] as const) {
    for (const turnDeg of [90, -90]) {
      it(`${name}, ${turnDeg}°: within 0.05 L 2.5 km into the next leg, and from there to its end`, () => {
        const spec = make();
        const r = secondLegCrossTrack(spec, turnDeg, TRACKED);
        expect(r.at2500M).toBeLessThan(0.05 * spec.lengthM);
        expect(r.worstAfterM).toBeLessThan(0.05 * spec.lengthM);
      }, 120_000);
    }
  }

  it('a checkpoint taken in the middle of a tracked turn restores to the same bits', () => {
    const a = routeWorld(SHIPS.kvlcc2(), 90, TRACKED);
    // 1 180 s: past the wheel-over, in the turn
    a.w.steps(1180 / 0.05);
    expect(Number.isNaN(a.pilot.guidance.turnRateRadPerS)).toBe(false);
    const text = encodePackedCheckpoint(packCheckpoint(a.w));
    const b = routeWorld(SHIPS.kvlcc2(), 90, TRACKED);
    restoreCheckpoint(b.w, decodePackedCheckpoint(text));
    a.w.steps(400 / 0.05);
    b.w.steps(400 / 0.05);
    expect(encodePackedCheckpoint(packCheckpoint(b.w))).toBe(encodePackedCheckpoint(packCheckpoint(a.w)));
  }, 120_000);
});
