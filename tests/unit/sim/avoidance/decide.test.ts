/**
 * The COLREG decision core on a flat sea: closed cases and fast-check properties (head-on both to
 * starboard passing port to port, the stand-on ship holding, never to port for a ship on the port
 * side, bold alterations, several targets, land, rotation and mirror, resume, restore).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';

import {
  ACTION_KEEP,
  ACTION_STEER,
  ALTERATION_STEPS,
  ALTERATION_STEP_RAD,
  AvoidanceDecider,
  AvoidanceDecision,
  AvoidanceState,
  DEFAULT_AVOIDANCE,
  EVENT_AVOID_CROSSING,
  EVENT_AVOID_HEAD_ON,
  EVENT_AVOID_OVERTAKING,
  EVENT_AVOID_STAND_ON,
  EVENT_NONE,
  EVENT_RESUME,
  LookoutPicture,
  MODE_MANOEUVRING,
  MODE_NONE,
  MODE_STAND_ON,
  PLAN_MARGIN,
  avoidanceSettings,
  crossesAhead,
  type Coastline,
} from '../../../../src/sim/avoidance';
import { EARTH_RADIUS_M } from '../../../../src/geo/spherical';
import { HEAD_ON_RAD, STERN_SECTOR_RAD, classifyEncounter } from '../../../../src/sim/traffic/colregs';
import { degToRad, knToMps, wrapRadPi } from '../../../../src/units/units';
import {
  after,
  alteration,
  closestWithin,
  cpaOf,
  cpaWithin,
  decideOnce,
  pictureOf,
  run,
  type PlaneShip,
} from './fixtures';

const S = DEFAULT_AVOIDANCE;
const U = knToMps(15);
const deg = degToRad;

const own = (courseRad = 0, speedMps = U): PlaneShip => ({ n: 0, e: 0, courseRad, speedMps });

/** A target that meets the own ship (north at U from the origin) with a miss distance `missM` after `tcpaS`, from bearing set by her course. */
function converging(courseRad: number, speedMps: number, tcpaS: number, missEastM = 0): PlaneShip {
  const meetN = U * tcpaS;
  return {
    n: meetN - speedMps * Math.cos(courseRad) * tcpaS,
    e: missEastM - speedMps * Math.sin(courseRad) * tcpaS,
    courseRad,
    speedMps,
  };
}

describe('settings', () => {
  it('defaults in one place; partial settings filled from them; nonsense refused', () => {
    expect(S).toEqual({ rules: 'colreg', safeCpaM: 1852, horizonS: 1200, standOnActS: 360 });
    expect(avoidanceSettings({ safeCpaM: 926 })).toEqual({ ...S, safeCpaM: 926 });
    expect(() => avoidanceSettings({ standOnActS: 2000 })).toThrow(RangeError);
    expect(() => avoidanceSettings({ safeCpaM: 0 })).toThrow(RangeError);
  });
});

describe('risk and situations', () => {
  it('no risk: keeps her orders with no event (CPA ≥ safeCpaM, or TCPA beyond the horizon, or past)', () => {
    const wide = [own(), converging(Math.PI, U, 900, 2500)];
    const far = [own(), converging(Math.PI, U, 1500)];
    const past = [own(), { ...converging(Math.PI, U, 600), n: -3000, e: 100 }];
    for (const ships of [wide, far, past]) {
      const d = decideOnce(ships, 0, S);
      expect(d.action).toBe(ACTION_KEEP);
      expect(d.event).toBe(EVENT_NONE);
    }
  });

  it('head-on (closed case): alters to starboard by the smallest 5° step that gives safeCpaM·(1 + margin)', () => {
    // 700 s apart at 15 kn each: 20° would give just over safeCpaM, 25° gives it with the margin
    const ships = [own(), converging(Math.PI, U, 700)];
    const d = decideOnce(ships, 0, S);
    expect(d.event).toBe(EVENT_AVOID_HEAD_ON);
    expect(d.other).toBe(1);
    expect(d.cpaM).toBeCloseTo(0, 6);
    expect(d.tcpaS).toBeCloseTo(700, 6);
    expect(d.speedMps).toBe(U);
    const alt = alteration(d, 0);
    expect(alt).toBeCloseTo(deg(25), 12);
    const bare = cpaOf({ ...ships[0], courseRad: deg(20) }, ships[1]).cpaM;
    expect(bare).toBeGreaterThanOrEqual(S.safeCpaM);
    expect(bare).toBeLessThan(S.safeCpaM * (1 + PLAN_MARGIN));
    expect(cpaOf(after(ships[0], d), ships[1]).cpaM).toBeGreaterThanOrEqual(S.safeCpaM * (1 + PLAN_MARGIN));
    const smaller = { ...ships[0], courseRad: alt - ALTERATION_STEP_RAD };
    expect(cpaOf(smaller, ships[1]).cpaM).toBeLessThan(S.safeCpaM * (1 + PLAN_MARGIN));
  });

  it('crossing from starboard: give way to starboard, passing astern of her (avoid_crossing)', () => {
    const ships = [own(), converging(deg(270), U, 900)];
    const d = decideOnce(ships, 0, S);
    expect(d.event).toBe(EVENT_AVOID_CROSSING);
    expect(alteration(d, 0)).toBeGreaterThan(0);
    // she heads west along her track (north of us); when we reach that track she is already west of us: we pass astern
    const a = after(ships[0], d);
    const tCross = ships[1].n / (a.speedMps * Math.cos(a.courseRad));
    const herE = ships[1].e - ships[1].speedMps * tCross;
    const ourE = a.speedMps * Math.sin(a.courseRad) * tCross;
    expect(tCross).toBeGreaterThan(0);
    expect(ourE - herE).toBeGreaterThan(0);
  });

  it('overtaking a slow ship ahead: keeps out of her way (avoid_overtaking), CPA ≥ safeCpaM', () => {
    const ships = [own(), { n: 6000, e: 0, courseRad: 0, speedMps: knToMps(5) }];
    const d = decideOnce(ships, 0, S);
    expect(d.event).toBe(EVENT_AVOID_OVERTAKING);
    expect(cpaWithin(after(ships[0], d), ships[1], S.horizonS)).toBeGreaterThanOrEqual(S.safeCpaM);
  });

  it('a speed reduction only where no course alone (starboard, at her speed) clears without crossing ahead (property)', () => {
    fc.assert(
      fc.property(fc.array(targetArb, { minLength: 1, maxLength: 3 }), (ts) => {
        const ships = [own(), ...ts.map(toTarget)];
        const d = decideOnce(ships, 0, S);
        if (d.action !== ACTION_STEER || d.speedMps >= U) return;
        const giveWayCrossing = ships.slice(1).filter((t) => {
          const r = cpaOf(ships[0], t);
          const risk = r.cpaM < S.safeCpaM && r.tcpaS > 0 && r.tcpaS <= S.horizonS;
          return risk && classifyEncounter(t.n, t.e, 0, t.courseRad) === 'crossing-give-way';
        });
        for (let k = 1; k <= ALTERATION_STEPS; k++) {
          const c = { ...ships[0], courseRad: k * ALTERATION_STEP_RAD };
          const m = Math.min(...ships.slice(1).map((t) => closestWithin(c, t, S.horizonS)));
          const ahead = giveWayCrossing.some((t) =>
            crossesAhead(t.n, t.e, velN(t), velE(t), velN(c), velE(c), S.horizonS),
          );
          // a course alone that clears with the planning margin must have been refused for crossing ahead
          if (m >= S.safeCpaM * (1 + PLAN_MARGIN)) expect(ahead).toBe(true);
        }
      }),
    );
  });
});

describe('not crossing ahead (property)', () => {
  it('crosses ahead of a crossing ship she gives way to only when no candidate clears without doing so', () => {
    fc.assert(
      fc.property(fc.array(targetArb, { minLength: 1, maxLength: 2 }), (ts) => {
        const ships = [own(), ...ts.map(toTarget)];
        const d = decideOnce(ships, 0, S);
        if (d.action !== ACTION_STEER) return;
        const giveWayCrossing = ships.slice(1).filter((t) => {
          const r = cpaOf(ships[0], t);
          const risk = r.cpaM < S.safeCpaM && r.tcpaS > 0 && r.tcpaS <= S.horizonS;
          return risk && classifyEncounter(t.n, t.e, 0, t.courseRad) === 'crossing-give-way';
        });
        const crossesAheadOfOne = (c: PlaneShip) =>
          giveWayCrossing.some((t) => crossesAhead(t.n, t.e, velN(t), velE(t), velN(c), velE(c), S.horizonS));
        const a = after(ships[0], d);
        if (!crossesAheadOfOne(a)) return;
        // then every candidate that clears (starboard side: a crossing from starboard forbids port) crosses ahead too
        for (const f of [1, 0.75, 0.5, 0.25, 0])
          for (let k = 0; k <= ALTERATION_STEPS; k++) {
            const c = { ...ships[0], courseRad: k * ALTERATION_STEP_RAD, speedMps: U * f };
            const m = Math.min(...ships.slice(1).map((t) => closestWithin(c, t, S.horizonS)));
            if (m >= S.safeCpaM * (1 + PLAN_MARGIN)) expect(crossesAheadOfOne(c)).toBe(true);
          }
      }),
      { numRuns: 300 },
    );
  });
});

describe('head-on pair (property)', () => {
  it('both decide to starboard; together they pass port to port with CPA ≥ safeCpaM', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 9000, max: 17000, noNaN: true }),
        fc.double({ min: -600, max: 600, noNaN: true }),
        fc.double({ min: 5, max: 9, noNaN: true }),
        fc.double({ min: 5, max: 9, noNaN: true }),
        (rangeM, offsetM, uA, uB) => {
          fc.pre(rangeM / (uA + uB) < S.horizonS - 1);
          const ships: PlaneShip[] = [
            { n: 0, e: 0, courseRad: 0, speedMps: uA },
            { n: rangeM, e: offsetM, courseRad: Math.PI, speedMps: uB },
          ];
          const dA = decideOnce(ships, 0, S);
          const dB = decideOnce(ships, 1, S);
          expect(dA.event).toBe(EVENT_AVOID_HEAD_ON);
          expect(dB.event).toBe(EVENT_AVOID_HEAD_ON);
          expect(alteration(dA, 0)).toBeGreaterThan(0);
          expect(alteration(dB, Math.PI)).toBeGreaterThan(0);
          const a = after(ships[0], dA);
          const b = after(ships[1], dB);
          const r = cpaOf(a, b);
          expect(r.cpaM).toBeGreaterThanOrEqual(S.safeCpaM);
          // port to port: at the CPA she lies on A's port side (and A on hers)
          const t = r.tcpaS;
          const dN = b.n + b.speedMps * Math.cos(b.courseRad) * t - a.speedMps * Math.cos(a.courseRad) * t;
          const dE = b.e + b.speedMps * Math.sin(b.courseRad) * t - a.speedMps * Math.sin(a.courseRad) * t;
          expect(wrapRadPi(Math.atan2(dE, dN) - a.courseRad)).toBeLessThan(0);
          expect(wrapRadPi(Math.atan2(-dE, -dN) - b.courseRad)).toBeLessThan(0);
        },
      ),
    );
  });
});

/** A random encounter: one target anywhere within 2 NM of a collision course, meeting within the horizon. */
const targetArb = fc.record({
  courseRad: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  speedMps: fc.double({ min: 2, max: 10, noNaN: true }),
  tcpaS: fc.double({ min: 120, max: 1150, noNaN: true }),
  missEastM: fc.double({ min: -1500, max: 1500, noNaN: true }),
});
const velN = (p: PlaneShip) => p.speedMps * Math.cos(p.courseRad);
const velE = (p: PlaneShip) => p.speedMps * Math.sin(p.courseRad);
const toTarget = (t: { courseRad: number; speedMps: number; tcpaS: number; missEastM: number }) =>
  converging(t.courseRad, t.speedMps, t.tcpaS, t.missEastM);

describe('stand-on ship (property)', () => {
  it('holds course and speed while TCPA > standOnActS, then acts (avoid_stand_on) if the give-way ship does not, never to port', () => {
    fc.assert(
      fc.property(
        fc.double({ min: deg(20), max: deg(150), noNaN: true }), // her course: crossing from our port side
        fc.double({ min: 4, max: 9, noNaN: true }),
        (courseRad, speedMps) => {
          const target = converging(courseRad, speedMps, 1100);
          fc.pre(classifyEncounter(target.n, target.e, 0, courseRad) === 'crossing-stand-on');
          const ships: PlaneShip[] = [own(), target];
          const state = new AvoidanceState();
          const decider = new AvoidanceDecider();
          let acted: AvoidanceDecision | null = null;
          let sawStandOn = false;
          for (let t = 0; t <= 1100 && !acted; t += 10) {
            const now = ships.map((p) => ({
              ...p,
              n: p.n + p.speedMps * Math.cos(p.courseRad) * t,
              e: p.e + p.speedMps * Math.sin(p.courseRad) * t,
            }));
            const tcpa = cpaOf(now[0], now[1]).tcpaS;
            const d = decideOnce(now, 0, S, { state, tS: t, decider });
            if (d.action === ACTION_STEER) {
              acted = d;
              expect(tcpa).toBeLessThanOrEqual(S.standOnActS);
              expect(d.event).toBe(EVENT_AVOID_STAND_ON);
              expect(alteration(d, 0)).toBeGreaterThanOrEqual(0);
            } else {
              expect(d.event).toBe(EVENT_NONE);
              expect(d.courseRad).toBe(0);
              expect(d.speedMps).toBe(U);
              if (state.mode[0] === MODE_STAND_ON) sawStandOn = true;
            }
          }
          const situationIsCrossing = sawStandOn || acted !== null;
          expect(situationIsCrossing).toBe(true);
          expect(acted).not.toBeNull();
        },
      ),
    );
  });

  it('holds on while the give-way ship is seen to act (and acts at standOnActS/2 if that is not enough)', () => {
    const target = converging(deg(90), U, 1000);
    const state = new AvoidanceState();
    const decider = new AvoidanceDecider();
    decideOnce([own(), target], 0, S, { state, decider }); // starts standing on, notes her velocity
    expect(state.mode[0]).toBe(MODE_STAND_ON);
    // 700 s later (TCPA 300 s) she has altered 15° to starboard but still passes too close
    const t = 700;
    const ship0 = { ...own(), n: U * t };
    const turned = { ...target, n: target.n, e: target.e + U * t, courseRad: deg(105) };
    const d1 = decideOnce([ship0, turned], 0, S, { state, decider, tS: t });
    expect(cpaOf(ship0, turned).tcpaS).toBeLessThan(S.standOnActS);
    expect(cpaOf(ship0, turned).cpaM).toBeLessThan(S.safeCpaM);
    expect(d1.action).toBe(ACTION_KEEP);
    // at TCPA < standOnActS/2 she acts anyway (Rule 17(b)), not to port
    const t2 = t + 200;
    const ship2 = { ...ship0, n: ship0.n + U * 200 };
    const turned2 = {
      ...turned,
      n: turned.n + turned.speedMps * Math.cos(turned.courseRad) * 200,
      e: turned.e + turned.speedMps * Math.sin(turned.courseRad) * 200,
    };
    expect(cpaOf(ship2, turned2).tcpaS).toBeLessThan(S.standOnActS / 2);
    const d2 = decideOnce([ship2, turned2], 0, S, { state, decider, tS: t2 });
    expect(d2.event).toBe(EVENT_AVOID_STAND_ON);
    expect(alteration(d2, 0)).toBeGreaterThanOrEqual(0);
  });
});

describe('never to port for a ship on her own port side (property)', () => {
  const onPortAtRisk = (o: PlaneShip, t: PlaneShip) => {
    const r = cpaOf(o, t);
    const onPort = wrapRadPi(Math.atan2(t.e - o.e, t.n - o.n) - o.courseRad) < 0;
    return onPort && r.cpaM < S.safeCpaM && r.tcpaS > 0 && r.tcpaS <= S.horizonS;
  };

  it('a ship at risk on her port side, alone or with up to two others: no alteration to port, first look or at the stand-on limit', () => {
    fc.assert(
      fc.property(targetArb, fc.array(targetArb, { maxLength: 2 }), (first, more) => {
        const ships = [own(), toTarget(first), ...more.map(toTarget)];
        fc.pre(onPortAtRisk(ships[0], ships[1]));
        const d = decideOnce(ships, 0, S);
        if (d.action === ACTION_STEER) expect(alteration(d, 0)).toBeGreaterThanOrEqual(0);
        // the same picture again after she has stood on since long before (her give-way ship not acting)
        const state = new AvoidanceState();
        state.resize(ships.length);
        decideOnce(ships, 0, S, { state, tS: 0 });
        const d2 = decideOnce(ships, 0, S, { state, tS: 10 });
        if (d2.action === ACTION_STEER) expect(alteration(d2, 0)).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 300 },
    );
  });
});

describe('bold alterations (property)', () => {
  it('a course alteration is the smallest 5° step that clears: under 30° only when that small one already gives safeCpaM', () => {
    fc.assert(
      fc.property(targetArb, (t) => {
        const ships = [own(), toTarget(t)];
        // in ample time: not yet at close quarters
        fc.pre(Math.hypot(ships[1].n, ships[1].e) >= 2 * S.safeCpaM && t.tcpaS >= 300);
        const d = decideOnce(ships, 0, S);
        if (d.action !== ACTION_STEER || d.speedMps !== U) return;
        const alt = alteration(d, 0);
        const a = after(ships[0], d);
        expect(cpaWithin(a, ships[1], S.horizonS)).toBeGreaterThanOrEqual(S.safeCpaM);
        if (Math.abs(alt) < deg(30) - 1e-9)
          expect(cpaWithin(a, ships[1], S.horizonS)).toBeGreaterThanOrEqual(S.safeCpaM);
        // no smaller step on the same side clears with the planning margin
        const steps = Math.round(Math.abs(alt) / ALTERATION_STEP_RAD);
        for (let k = 1; k < steps; k++) {
          const smaller = { ...ships[0], courseRad: Math.sign(alt) * k * ALTERATION_STEP_RAD };
          const clears = closestWithin(smaller, ships[1], S.horizonS) >= S.safeCpaM * (1 + PLAN_MARGIN);
          // a smaller step may clear yet cross ahead of a ship she gives way to: then it was rightly passed over
          if (clears) expect(d.event).toBe(EVENT_AVOID_CROSSING);
        }
      }),
    );
  });
});

describe('several targets (property)', () => {
  it('the chosen velocity gives every target CPA ≥ safeCpaM, unless no starboard course or speed could', () => {
    fc.assert(
      fc.property(fc.array(targetArb, { minLength: 2, maxLength: 3 }), (ts) => {
        const ships = [own(), ...ts.map(toTarget)];
        const d = decideOnce(ships, 0, S);
        if (d.action !== ACTION_STEER) return;
        const a = after(ships[0], d);
        const least = Math.min(...ships.slice(1).map((t) => cpaWithin(a, t, S.horizonS)));
        if (least >= S.safeCpaM) return;
        // fallback: then no candidate on the starboard side (always allowed) clears them all
        for (const f of [1, 0.75, 0.5, 0.25, 0])
          for (let k = 0; k <= ALTERATION_STEPS; k++) {
            const c = { ...ships[0], courseRad: k * ALTERATION_STEP_RAD, speedMps: U * f };
            const m = Math.min(...ships.slice(1).map((t) => closestWithin(c, t, S.horizonS)));
            expect(m).toBeLessThan(S.safeCpaM * (1 + PLAN_MARGIN));
          }
      }),
    );
  });
});

/** Land east of a meridian (a straight coast running north–south), in the plane around lat/lng 0. */
const coastEastOf = (eastM: number): Coastline => ({
  segmentMeetsLand: (_la, lngA, _lb, lngB) => Math.max(lngA, lngB) * EARTH_RADIUS_M >= eastM,
});

describe('land', () => {
  it('a candidate that meets land within the horizon is never chosen (property)', () => {
    fc.assert(
      fc.property(
        fc.array(targetArb, { minLength: 1, maxLength: 3 }),
        fc.double({ min: 300, max: 8000, noNaN: true }),
        (ts, coastM) => {
          const ships = [own(), ...ts.map(toTarget)];
          const coast = coastEastOf(coastM);
          const d = decideOnce(ships, 0, S, { coast });
          if (d.action !== ACTION_STEER || d.speedMps === 0) return;
          const endE = d.speedMps * Math.sin(d.courseRad) * S.horizonS;
          const endN = d.speedMps * Math.cos(d.courseRad) * S.horizonS;
          expect(coast.segmentMeetsLand(0, 0, endN / EARTH_RADIUS_M, endE / EARTH_RADIUS_M)).toBe(false);
        },
      ),
    );
  });

  it('head-on with a coast close to starboard: not the starboard turn she would make in open sea', () => {
    const ships = [own(), converging(Math.PI, U, 900)];
    const open = decideOnce(ships, 0, S);
    const hemmed = decideOnce(ships, 0, S, { coast: coastEastOf(1500) });
    expect(alteration(open, 0)).toBeGreaterThan(0);
    expect(hemmed.action).toBe(ACTION_STEER);
    // never to port in a head-on: she slows (or stops) instead
    expect(alteration(hemmed, 0)).toBeGreaterThanOrEqual(0);
    expect(hemmed.speedMps).toBeLessThan(U);
  });
});

describe('rotation and mirror', () => {
  const rotate = (p: PlaneShip, th: number): PlaneShip => ({
    n: p.n * Math.cos(th) - p.e * Math.sin(th),
    e: p.n * Math.sin(th) + p.e * Math.cos(th),
    courseRad: p.courseRad + th,
    speedMps: p.speedMps,
  });

  /** A bearing within rounding of a sector edge (dead ahead, the head-on cone, the stern light's sector, astern) flips on rotation. */
  const onSectorEdge = (ships: PlaneShip[]) =>
    ships.slice(1).some((t) => {
      const relB = Math.abs(wrapRadPi(Math.atan2(t.e, t.n) - ships[0].courseRad));
      const relA = Math.abs(wrapRadPi(Math.atan2(-t.e, -t.n) - t.courseRad));
      return [0, HEAD_ON_RAD, STERN_SECTOR_RAD, Math.PI].some(
        (b) => Math.abs(relB - b) < 1e-6 || Math.abs(relA - b) < 1e-6,
      );
    });

  it('the same encounter turned to any heading gives the same manoeuvre relative to heading (property)', () => {
    fc.assert(
      fc.property(
        fc.array(targetArb, { minLength: 1, maxLength: 3 }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        (ts, th) => {
          const ships = [own(), ...ts.map(toTarget)];
          fc.pre(!onSectorEdge(ships));
          const d0 = decideOnce(ships, 0, S);
          const d1 = decideOnce(
            ships.map((p) => rotate(p, th)),
            0,
            S,
          );
          expect(d1.action).toBe(d0.action);
          expect(d1.event).toBe(d0.event);
          expect(d1.other).toBe(d0.other);
          expect(d1.speedMps).toBeCloseTo(d0.speedMps, 9);
          expect(wrapRadPi(d1.courseRad - th)).toBeCloseTo(wrapRadPi(d0.courseRad), 9);
        },
      ),
    );
  });

  it('COLREG is not mirror-symmetric: a crossing from starboard (give way) mirrored is one from port (stand on)', () => {
    const fromStarboard = [own(), converging(deg(290), U, 900)];
    const mirrored = fromStarboard.map((p) => ({ ...p, e: -p.e, courseRad: -p.courseRad }));
    const g = decideOnce(fromStarboard, 0, S);
    const state = new AvoidanceState();
    const m = decideOnce(mirrored, 0, S, { state });
    expect(g.event).toBe(EVENT_AVOID_CROSSING);
    expect(alteration(g, 0)).toBeGreaterThan(0);
    expect(m.action).toBe(ACTION_KEEP);
    expect(m.event).toBe(EVENT_NONE);
    expect(state.mode[0]).toBe(MODE_STAND_ON);
  });
});

describe('resume', () => {
  it('back on her course only when the ship she acted for is past, the range opening and the way back clear (run)', () => {
    const ships = [own(), converging(Math.PI, U, 900)];
    const r = run(ships, [true, false], S, 2400);
    const kinds = r.events.map((e) => e.event);
    expect(kinds).toEqual([EVENT_AVOID_HEAD_ON, EVENT_RESUME]);
    const [avoid, resume] = r.events;
    expect(resume.tS).toBeGreaterThan(avoid.tS);
    expect(resume.tcpaS).toBeLessThan(0);
    expect(resume.courseRad).toBe(0);
    expect(r.minSeparationM[0][1]).toBeGreaterThanOrEqual(S.safeCpaM * 0.95);
  });

  it('no resume while TCPA > 0 (property)', () => {
    fc.assert(
      fc.property(
        fc.array(targetArb, { minLength: 1, maxLength: 3 }),
        fc.integer({ min: 1, max: 200 }),
        (ts, checks) => {
          const ships = [own(), ...ts.map(toTarget)];
          const r = run(ships, [true, ...ts.map(() => false)], S, 10 * checks);
          for (const e of r.events.filter((x) => x.event === EVENT_RESUME)) {
            expect(e.tcpaS).toBeLessThan(0);
          }
        },
      ),
      { numRuns: 40 },
    );
  });

  it('closed case: past the first ship but the way back meets a second: keeps her manoeuvre', () => {
    // manoeuvring for ship 1, which is now past and opening; ship 2 would be met on the old course
    const state = new AvoidanceState();
    state.resize(3);
    state.mode[0] = MODE_MANOEUVRING;
    state.forShip[0] = 1;
    state.courseRad[0] = deg(40);
    state.speedMps[0] = U;
    const ships: PlaneShip[] = [
      { ...own(), courseRad: deg(40) },
      { n: -2500, e: -1500, courseRad: Math.PI, speedMps: U }, // past, opening
      converging(Math.PI, U, 800, 300), // ahead on the old course; the 40° course clears her
    ];
    expect(cpaOf(ships[0], ships[1]).tcpaS).toBeLessThan(0);
    expect(cpaOf(own(), ships[2]).cpaM).toBeLessThan(S.safeCpaM);
    expect(cpaOf(ships[0], ships[2]).cpaM).toBeGreaterThanOrEqual(S.safeCpaM);
    const d = decideOnce(ships, 0, S, { state, tS: 100, baseCourseRad: 0 });
    expect(d.event).not.toBe(EVENT_RESUME);
    expect(state.mode[0]).toBe(MODE_MANOEUVRING);
    // without ship 2 she resumes
    const state2 = new AvoidanceState();
    state2.copyFrom(state);
    state2.forShip[0] = 1;
    state2.courseRad[0] = deg(40);
    const d2 = decideOnce(ships.slice(0, 2), 0, S, { state: state2, tS: 100, baseCourseRad: 0 });
    expect(d2.event).toBe(EVENT_RESUME);
    expect(d2.action).toBe(ACTION_KEEP);
    expect(d2.courseRad).toBe(0);
    expect(state2.mode[0]).toBe(MODE_NONE);
  });
});

describe('state and restore', () => {
  it('a restored copy of the state (copyFrom) makes bit-identical decisions from then on', () => {
    // ship 0 stands on for ship 1 (crossing from her port side), ship 1 gives way; ship 2 far off
    const ships = [own(), converging(deg(80), U, 1000), { n: -30000, e: 0, courseRad: Math.PI, speedMps: U }];
    const avoids = [true, true, true];
    // run 600 s, copy, then both continue: same events
    const decider = new AvoidanceDecider();
    const pic = new LookoutPicture();
    const out = new AvoidanceDecision();
    const state = new AvoidanceState();
    state.resize(3);
    const step = (st: AvoidanceState, dc: AvoidanceDecider, now: PlaneShip[], t: number) =>
      now.map((_, i) => {
        if (!avoids[i]) return [];
        dc.decide(i, pictureOf(now, i, pic), ships[i].courseRad, ships[i].speedMps, t, S, st, null, out);
        return [out.action, out.courseRad, out.speedMps, out.event, out.other, out.cpaM, out.tcpaS];
      });
    const moved = (t: number) =>
      ships.map((p) => ({
        ...p,
        n: p.n + p.speedMps * Math.cos(p.courseRad) * t,
        e: p.e + p.speedMps * Math.sin(p.courseRad) * t,
      }));
    for (let t = 100; t < 600; t += 10) step(state, decider, moved(t), t);
    // every column carries something worth restoring (a time, a stand-on ship's velocity)
    expect(state.columns().every((c) => Array.from(c.subarray(0, 3)).some((x) => x !== 0))).toBe(true);
    const restored = new AvoidanceState();
    restored.copyFrom(state);
    expect(restored.columns().map((c) => Array.from(c.subarray(0, 3)))).toEqual(
      state.columns().map((c) => Array.from(c.subarray(0, 3))),
    );
    const other = new AvoidanceDecider();
    for (let t = 600; t < 1200; t += 10) {
      const a = step(state, decider, moved(t), t);
      const b = step(restored, other, moved(t), t);
      expect(b).toEqual(a);
    }
  });

  it('resize keeps rows and clears new ones', () => {
    const s = new AvoidanceState();
    s.resize(2);
    s.mode[1] = MODE_MANOEUVRING;
    s.forShip[1] = 0;
    s.resize(40);
    expect(s.mode[1]).toBe(MODE_MANOEUVRING);
    expect(s.forShip[1]).toBe(0);
    expect(s.forShip[39]).toBe(-1);
    expect(s.count).toBe(40);
  });
});
