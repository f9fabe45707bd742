/**
 * Route following (src/sim/autopilot/routeGuidance.ts through RoutePilot and World.setAutopilot):
 * on the middle half of every leg the cross-track error stays under 0.1 L, and every waypoint is
 * passed inside its acceptance circle, for Nomoto and MMG ships, with 90° and 120° course changes;
 * a route across the antimeridian; the wheel-over plan; the acceptance/bisector rules.
 * Cross-track is measured here with n-vectors, independently of the guidance's own formulas.
 */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import {
  RouteGuidance,
  headingGains,
  planTurn,
  routePilotFor,
  steeringProfile,
  type RouteOptions,
  type Waypoint,
} from '../../../../src/sim/autopilot/index';
import { IDX_EAST, IDX_NORTH, IDX_PSI, type ShipSpec } from '../../../../src/sim/ship';
import { MAX_CRAB_RAD, headingForCourse } from '../../../../src/sim/autopilot/currentCompensation';
import { RAD, SHIPS, chainRoute, distanceM, legPosition } from './fixtures';

/** Legs in ship lengths: 90° starboard, 120° starboard, 40° port, 110° port course changes. */
const LEGS_L: readonly (readonly [number, number])[] = [
  [0, 40],
  [90, 40],
  [210, 40],
  [170, 40],
  [60, 40],
];

function routeRun(spec: ShipSpec, waypoints: Waypoint[], seconds: number) {
  const w = new World({ dtS: 0.05 });
  w.addShip(spec);
  const pilot = routePilotFor(w, 0, waypoints);
  w.setAutopilot(0, pilot);
  const start = { latRad: spec.start.latRad, lngRad: spec.start.lngRad };
  const froms = [start, ...waypoints.slice(0, -1)];
  const midXte = waypoints.map(() => 0);
  const midSamples = waypoints.map(() => 0);
  const closest = waypoints.map(() => Infinity);
  const track: { lat: number; lng: number; n: number; e: number; psi: number }[] = [];
  const n = Math.round(seconds / w.dtS);
  for (let k = 0; k < n; k++) {
    w.step();
    const p = w.positionRad(0);
    waypoints.forEach((wp, i) => (closest[i] = Math.min(closest[i], distanceM(wp, p))));
    const s = pilot.status();
    const leg = s.activeWaypoint;
    if (leg >= 0) {
      const { xteM, fraction } = legPosition(froms[leg], waypoints[leg], p);
      if (fraction >= 0.25 && fraction <= 0.75) {
        midXte[leg] = Math.max(midXte[leg], Math.abs(xteM));
        midSamples[leg]++;
      }
    }
    if (k % 200 === 0) {
      const y = w.state(0);
      track.push({ lat: p.latRad, lng: p.lngRad, n: y[IDX_NORTH], e: y[IDX_EAST], psi: y[IDX_PSI] });
    }
  }
  const acceptance = waypoints.map((_, i) => pilot.guidance.planOf(i)?.acceptanceM ?? NaN);
  return { pilot, midXte, midSamples, closest, acceptance, track, world: w };
}

function expectGoodRoute(spec: ShipSpec, r: ReturnType<typeof routeRun>, waypoints: Waypoint[]) {
  const L = spec.lengthM;
  const R = steeringProfile(spec).turnRadiusM;
  expect(r.pilot.guidance.passed).toEqual(waypoints.map((_, i) => i));
  expect(r.pilot.guidance.done).toBe(true);
  waypoints.forEach((_, i) => {
    expect(r.midSamples[i], `leg ${i} sampled`).toBeGreaterThan(100);
    expect(r.midXte[i], `leg ${i}: cross-track on its middle half`).toBeLessThan(0.1 * L);
    expect(r.closest[i], `waypoint ${i}: passed inside its acceptance circle`).toBeLessThanOrEqual(
      r.acceptance[i],
    );
    // The circle is not inflated to make that pass: at most L plus the corner a turn of the
    // design radius cuts at 120° (R·(sec 60° − 1) = R), with margin for the reference's
    // acceleration and braking (measured: ≤ L + 1.7 R).
    expect(r.acceptance[i]).toBeLessThanOrEqual(2 * L + 2 * R);
  });
}

describe('route following: 90°, 120°, 40°, 110° course changes, legs of 40 L', () => {
  const cases = [
    ['VLCC (Nomoto)', SHIPS.vlcc, 9000],
    ['quick ship (Nomoto)', SHIPS.quickShip, 3000],
    ['KVLCC2 (MMG)', SHIPS.kvlcc2, 9500],
  ] as const;
  for (const [name, make, seconds] of cases) {
    it(`${name}: cross-track < 0.1 L on the middle half of each leg, every waypoint inside its circle`, () => {
      const spec = make();
      const L = spec.lengthM;
      const wps = chainRoute(
        1.2,
        103.8,
        LEGS_L.map(([c, n]) => [c, n * L] as const),
      );
      const r = routeRun(spec, wps, seconds);
      expectGoodRoute(spec, r, wps);
      // After the last waypoint it holds the last leg's course (60°).
      const last = r.track[r.track.length - 1];
      expect(Math.abs(((((last.psi / RAD - 60) % 360) + 540) % 360) - 180)).toBeLessThan(0.5);
    }, 300_000);
  }
});

describe('route across the antimeridian', () => {
  const legs = [
    [75, 40],
    [135, 40],
    [45, 40],
  ] as const;
  it('VLCC from 179.85°E to west longitudes: same quality, and the same north/east track as at 0°E', () => {
    const spec = SHIPS.vlcc({ latDeg: -16.5, lngDeg: 179.85, headingDeg: 75 });
    const wps = chainRoute(
      -16.5,
      179.85,
      legs.map(([c, n]) => [c, n * 320] as const),
    );
    expect(wps.some((w) => w.lngRad < 0)).toBe(true);
    const r = routeRun(spec, wps, 5000);
    expectGoodRoute(spec, r, wps);
    expect(r.track.some((p) => p.lng > 0) && r.track.some((p) => p.lng < 0)).toBe(true);
    // The same route laid out from 0°E gives the same manoeuvre.
    const spec0 = SHIPS.vlcc({ latDeg: -16.5, lngDeg: 0, headingDeg: 75 });
    const r0 = routeRun(
      spec0,
      chainRoute(
        -16.5,
        0,
        legs.map(([c, n]) => [c, n * 320] as const),
      ),
      5000,
    );
    r.track.forEach((p, i) => {
      expect(Math.abs(p.n - r0.track[i].n)).toBeLessThan(0.01);
      expect(Math.abs(p.e - r0.track[i].e)).toBeLessThan(0.01);
    });
  }, 300_000);
});

describe('wheel-over and waypoint passing', () => {
  it('planned wheel-over: R·tan(Δχ/2) plus run-on, growing with the course change', () => {
    const spec = SHIPS.vlcc();
    const p = steeringProfile(spec);
    const g = headingGains(p, spec.rudder, 0.5);
    const plans = [10, 45, 90, 120].map((deg) => planTurn(deg * RAD, g, 0.5, p.speedMps));
    for (let i = 1; i < plans.length; i++)
      expect(plans[i].wheelOverM).toBeGreaterThan(plans[i - 1].wheelOverM);
    // The reference turns no faster than the design rate, so the distance is at least the
    // tangent length of an arc of the design radius.
    [10, 45, 90, 120].forEach((deg, i) =>
      expect(plans[i].wheelOverM).toBeGreaterThan(p.turnRadiusM * Math.tan((deg * RAD) / 2)),
    );
    expect(planTurn(0, g, 0.5, p.speedMps).wheelOverM).toBe(0);
  });

  it('in a current faster than sin 60° of the ship speed the plan crabs at most 60°, as the pilot steers', () => {
    const spec = SHIPS.vlcc();
    const p = steeringProfile(spec);
    const g = headingGains(p, spec.rudder, 0.5);
    const u = 5;
    // 4.9 m/s across the arriving leg towards the turn side: asin(0.98) = 78.5° uncapped. Along the
    // new leg (90° on) it is a following current, no crab. So the heading turns from −60° to 90°:
    // the reference takes as long as a still-water turn of 150°, not of 168.5°.
    const inCurrent = planTurn(90 * RAD, g, 0.5, u, { along: 0, cross: 4.9 });
    const steered = (90 * RAD - headingForCourse(0, u, 0, 4.9)) / RAD;
    expect(steered).toBeCloseTo(90 + MAX_CRAB_RAD / RAD, 9);
    const stillWater = planTurn(steered * RAD, g, 0.5, u);
    expect(Math.abs(inCurrent.durationS - stillWater.durationS)).toBeLessThanOrEqual(0.5);
    const uncapped = planTurn((90 + Math.asin(0.98) / RAD) * RAD, g, 0.5, u);
    expect(uncapped.durationS - inCurrent.durationS).toBeGreaterThan(5);
  });

  it('a waypoint missed by its circle is passed on crossing the bisector (not before)', () => {
    const spec = SHIPS.vlcc();
    const wps = chainRoute(1.2, 103.8, [
      [0, 8000],
      [90, 8000],
    ]);
    const p = steeringProfile(spec);
    const gains = headingGains(p, spec.rudder, 0.5);
    const g = (options: RouteOptions = { acceptanceRadiusM: 1, wheelOver: false }) => {
      const guidance = new RouteGuidance(wps, p, gains, 0.5, spec.lengthM, options);
      guidance.update(spec.start.latRad, spec.start.lngRad, 0); // leg 0 starts at the ship
      return guidance;
    };
    const at = (northM: number, eastM: number) =>
      chainRoute(wps[0].latRad / RAD, wps[0].lngRad / RAD, [
        [0, Math.max(northM, 0)],
        [180, Math.max(-northM, 0)],
        [90, Math.max(eastM, 0)],
        [270, Math.max(-eastM, 0)],
      ])[3];
    // The bisector of the 0°→90° corner is the line north = −east through the waypoint.
    const before = g();
    const p1 = at(-300, 100);
    before.update(p1.latRad, p1.lngRad, 0);
    expect(before.passed).toEqual([]);
    const after = g();
    const p2 = at(-100, 300);
    after.update(p2.latRad, p2.lngRad, 0);
    expect(after.passed).toEqual([0]);
    // And with the default rules the same point 300 m short is inside the wheel-over.
    const wo = g({});
    wo.update(p1.latRad, p1.lngRad, 0);
    expect(wo.passed).toEqual([0]);
  });

  it('without the wheel-over the VLCC overshoots the 120° turn (what the wheel-over is for)', () => {
    const spec = SHIPS.vlcc();
    const wps = chainRoute(1.2, 103.8, [
      [0, 40 * 320],
      [120, 40 * 320],
    ]);
    const w = new World({ dtS: 0.05 });
    w.addShip(spec);
    w.setAutopilot(0, routePilotFor(w, 0, wps, { wheelOver: false }));
    let worst = 0;
    for (let k = 0; k < 4000 / 0.05; k++) {
      w.step();
      const p = w.positionRad(0);
      const { xteM, fraction } = legPosition(wps[0], wps[1], p);
      if (fraction > 0 && fraction < 0.5) worst = Math.max(worst, -xteM); // port of leg 1: overshoot
    }
    expect(worst).toBeGreaterThan(0.5 * 320);
  });
});
