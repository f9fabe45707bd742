/**
 * Set-and-drift compensation of the route pilot (src/sim/autopilot/currentCompensation.ts): the
 * crab angle against its closed form, and route following in a 2 kn current across the legs —
 * cross-track < 0.1 L on the middle half of every leg, Nomoto and MMG — where the uncompensated
 * pilot settles ≈ 0.4 L off. In still water the pilot is bit for bit what it was (the goldens and
 * the still-water route tests check that too).
 * Cross-track is measured with n-vectors (fixtures.ts), independently of the guidance.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { World } from '../../../../src/sim/world/world';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { routePilotFor, type RouteOptions, type Waypoint } from '../../../../src/sim/autopilot/index';
import { courseOverGround, headingForCourse } from '../../../../src/sim/autopilot/currentCompensation';
import type { ShipSpec } from '../../../../src/sim/ship';
import { knToMps } from '../../../../src/units/units';
import { RAD, SHIPS, chainRoute, legPosition } from './fixtures';

describe('crab angle', () => {
  it('the ground velocity of the heading it gives points along the course (closed form)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 1, max: 15, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0, max: 0.8, noNaN: true }),
        (course, u, set, frac) => {
          const cN = frac * u * Math.cos(set);
          const cE = frac * u * Math.sin(set);
          const psi = headingForCourse(course, u, cN, cE);
          const vN = u * Math.cos(psi) + cN;
          const vE = u * Math.sin(psi) + cE;
          // No ground velocity across the course, and the ship makes way along it.
          expect(Math.abs(-vN * Math.sin(course) + vE * Math.cos(course))).toBeLessThan(1e-9 * u);
          expect(vN * Math.cos(course) + vE * Math.sin(course)).toBeGreaterThan(0);
          const cog = courseOverGround(psi, u, cN, cE);
          expect(Math.abs(Math.atan2(Math.sin(cog - course), Math.cos(cog - course)))).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 2000, seed: 9 },
    );
  });

  it('2 kn on the beam of a 15.5 kn ship: asin(2/15.5) = 7.41° into the current; none in still water', () => {
    const u = knToMps(15.5);
    // Course north, current setting east: head to port (west of north).
    expect(headingForCourse(0, u, 0, knToMps(2)) / RAD).toBeCloseTo(-Math.asin(2 / 15.5) / RAD, 10);
    expect(headingForCourse(1.234, u, 0, 0)).toBe(1.234);
  });
});

/** Legs in ship lengths: 0°, 90°, 210°, 170°, 60° (course changes of 90°, 120°, 40°, 110°). */
const LEGS_L = [
  [0, 40],
  [90, 40],
  [210, 40],
  [170, 40],
  [60, 40],
] as const;

/** Worst |cross-track| on the middle half of each leg (by the active leg), in ship lengths. */
function worstMidXteL(spec: ShipSpec, setDeg: number, seconds: number, options: RouteOptions = {}) {
  const w = new World({
    dtS: 0.05,
    environment: { current: new UniformCurrent(setDeg * RAD, knToMps(2)) },
  });
  w.addShip(spec);
  const L = spec.lengthM;
  const wps: Waypoint[] = chainRoute(
    1.2,
    103.8,
    LEGS_L.map(([c, n]) => [c, n * L] as const),
  );
  const pilot = routePilotFor(w, 0, wps, options);
  w.setAutopilot(0, pilot);
  const froms = [{ latRad: spec.start.latRad, lngRad: spec.start.lngRad }, ...wps.slice(0, -1)];
  const worst = wps.map(() => 0);
  const samples = wps.map(() => 0);
  const n = Math.round(seconds / w.dtS);
  for (let k = 0; k < n; k++) {
    w.step();
    const leg = pilot.status().activeWaypoint;
    if (leg < 0) continue;
    const { xteM, fraction } = legPosition(froms[leg], wps[leg], w.positionRad(0));
    if (fraction >= 0.25 && fraction <= 0.75) {
      worst[leg] = Math.max(worst[leg], Math.abs(xteM) / L);
      samples[leg]++;
    }
  }
  return { worst, samples, passed: pilot.guidance.passed, legs: wps.length };
}

describe('route following in a 2 kn current', () => {
  const cases = [
    ['VLCC (Nomoto)', SHIPS.vlcc, 10_000],
    ['quick ship (Nomoto)', SHIPS.quickShip, 3500],
    ['KVLCC2 (MMG)', SHIPS.kvlcc2, 11_000],
  ] as const;
  for (const [name, make, seconds] of cases)
    for (const setDeg of [90, 300])
      it(`${name}, current setting ${setDeg}°: cross-track < 0.1 L on the middle half of every leg`, () => {
        const r = worstMidXteL(make(), setDeg, seconds);
        expect(r.passed).toEqual([0, 1, 2, 3, 4]);
        r.worst.forEach((x, i) => {
          expect(r.samples[i], `leg ${i} sampled`).toBeGreaterThan(100);
          expect(x, `leg ${i}: worst cross-track / L`).toBeLessThan(0.1);
        });
        console.log(
          `${name}, set ${setDeg}°: worst mid-leg cross-track / L`,
          r.worst.map((x) => x.toFixed(3)),
        );
      }, 300_000);

  it('without the compensation the VLCC settles well off the beam-current legs (what it is for)', () => {
    const r = worstMidXteL(SHIPS.vlcc(), 90, 10_000, { currentCompensation: false });
    console.log(
      'VLCC uncompensated, set 90°: worst mid-leg cross-track / L',
      r.worst.map((x) => x.toFixed(3)),
    );
    // Leg 0 runs north, the current sets east: 2 kn full on the beam.
    expect(r.worst[0]).toBeGreaterThan(0.3);
  }, 300_000);
});

describe('compensation at the engine-ordered speed (Nomoto)', () => {
  it('Dead Slow Ahead in a 2 kn beam current: crabbed for the speed it makes, on the leg', () => {
    // Quick ship: 18 kn approach, Dead Slow Ahead 0.4 → 7.2 kn. Crabbing for 18 kn would head
    // asin(2/18) = 6.4° into the current instead of asin(2/7.2) = 16.1°: it would settle off the leg.
    const spec = SHIPS.quickShip();
    const w = new World({ dtS: 0.1, environment: { current: new UniformCurrent(90 * RAD, knToMps(2)) } });
    w.addShip(spec);
    w.setEngineOrder(0, 'dead_slow_ahead');
    const L = spec.lengthM;
    const [wp] = chainRoute(1.2, 103.8, [[0, 200 * L]]);
    const pilot = routePilotFor(w, 0, [wp]);
    w.setAutopilot(0, pilot);
    const from = { latRad: spec.start.latRad, lngRad: spec.start.lngRad };
    let worst = 0;
    let samples = 0;
    let crabErrDeg = 0;
    for (let k = 0; k < 90_000 && pilot.status().activeWaypoint === 0; k++) {
      w.step();
      const { xteM, fraction } = legPosition(from, wp, w.positionRad(0));
      if (fraction < 0.25 || fraction > 0.75) continue;
      samples++;
      worst = Math.max(worst, Math.abs(xteM) / L);
      const u = w.speedThroughWaterMps(0);
      const expectedDeg = -Math.asin(knToMps(2) / u) / RAD;
      crabErrDeg = Math.max(crabErrDeg, Math.abs(w.shipSnapshot(0).headingDeg - 360 - expectedDeg));
    }
    console.log(
      `quick ship Dead Slow Ahead, set 90°: worst mid-leg cross-track / L ${worst.toFixed(3)}, crab error ${crabErrDeg.toFixed(2)}°`,
    );
    expect(samples).toBeGreaterThan(1000);
    expect(w.speedThroughWaterMps(0) / knToMps(7.2)).toBeCloseTo(1, 2);
    expect(worst).toBeLessThan(0.1);
    // Heading ≈ the closed-form crab for the speed made good through the water (within 1°).
    expect(crabErrDeg).toBeLessThan(1);
  }, 300_000);
});
