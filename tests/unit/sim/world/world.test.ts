import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { World } from '../../../../src/sim/world/world';
import { FixedStepAccumulator } from '../../../../src/app/run/accumulator';
import { EARTH_RADIUS_M, distanceRad, sphericalGeodesy } from '../../../../src/geo/spherical';
import { Rk4 } from '../../../../src/sim/models/rk4';
import { nomotoIndices } from '../../../../src/sim/models/nomoto';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

// A manoeuvre with a turn, a reversal and midships: 300 s.
const commands = [
  { atS: 0, deg: 35 },
  { atS: 80, deg: -20 },
  { atS: 200, deg: 0 },
];

function runFrom(latDeg: number, lngDeg: number, headingDeg: number, seconds = 300, instantRudder = false) {
  const w = new World({ dtS: 0.05 });
  w.addShip(vlccSpec({ latDeg, lngDeg, headingDeg, commands, rateDegPerS: instantRudder ? Infinity : 1.76 }));
  const track: { n: number; e: number; lat: number; lng: number; h: number }[] = [];
  for (let k = 0; k < seconds / 0.05; k++) {
    w.step();
    if (k % 100 === 99) {
      const s = w.state(0);
      const p = w.positionRad(0);
      track.push({ n: s[0], e: s[1], lat: p.latRad, lng: p.lngRad, h: w.shipSnapshot(0).headingDeg });
    }
  }
  return track;
}

/**
 * Independent reference: Nomoto (instantaneous rudder) with the geographic position integrated as
 * an ODE on the sphere, by RK4 at a finer step. Samples every 5 s like runFrom.
 */
function sphericalKinematics(latDeg: number, lngDeg: number, headingDeg: number, seconds: number) {
  const U = knToMps(15.5);
  const { kPerS: K, tS: T } = nomotoIndices({ kPrime: 1.4, tPrime: 2.9, lengthM: 320, speedMps: U });
  const R = EARTH_RADIUS_M;
  const y = new Float64Array([degToRad(headingDeg), 0, degToRad(latDeg), degToRad(lngDeg)]);
  const rk = new Rk4(4);
  const dt = 0.01;
  const out: { lat: number; lng: number }[] = [];
  let delta = 0;
  const f = (_tau: number, s: Float64Array, d: Float64Array) => {
    d[0] = s[1];
    d[1] = (K * delta - s[1]) / T;
    d[2] = (U * Math.cos(s[0])) / R;
    d[3] = (U * Math.sin(s[0])) / (R * Math.cos(s[2]));
  };
  const n = Math.round(seconds / dt);
  for (let k = 0; k < n; k++) {
    const t = k * dt;
    for (const c of commands) if (t >= c.atS - 1e-9) delta = degToRad(c.deg);
    rk.step(f, y, dt);
    if ((k + 1) % 500 === 0) out.push({ lat: y[2], lng: y[3] });
  }
  return out;
}

describe('world', () => {
  const reference = runFrom(22.2, 91.8, 30, 300, true);

  it('gives the same north/east track anywhere on Earth, and the right track on the sphere (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -80, max: 80, noNaN: true }),
        fc.oneof(
          fc.double({ min: -180, max: 180, noNaN: true }),
          fc.double({ min: 179.9, max: 180, noNaN: true }),
          fc.double({ min: -180, max: -179.9, noNaN: true }),
        ),
        (lat, lng) => {
          const track = runFrom(lat, lng, 30, 300, true);
          const exact = sphericalKinematics(lat, lng, 30, 300);
          for (let i = 0; i < track.length; i++) {
            const p = track[i];
            // Same north/east (local tangent plane of the start) as the reference run within 1 mm.
            if (Math.abs(p.n - reference[i].n) > 1e-3 || Math.abs(p.e - reference[i].e) > 1e-3) return false;
            // On the sphere the heading is from *local* north (meridians converge), so the true track
            // solves dφ/dt = U·cosψ/R, dλ/dt = U·sinψ/(R·cosφ): the stepped position is within 1 mm.
            const q = exact[i];
            if (distanceRad(p.lat, p.lng, q.lat, q.lng) > 1e-3) return false;
            if (p.lng <= -Math.PI || p.lng > Math.PI) return false;
          }
          return true;
        },
      ),
      { numRuns: 40 },
    );
  });

  it('covers all four quadrants and the antimeridian explicitly', () => {
    for (const [lat, lng] of [
      [40, 120],
      [40, -75],
      [-35, 18],
      [-33.9, -70.7],
      [0, 179.999],
      [-16.5, -179.999],
    ]) {
      const t = runFrom(lat, lng, 90, 300, true);
      const exact = sphericalKinematics(lat, lng, 90, 300);
      // Every 5 s sample on the sphere within 1 mm of the independent spherical ODE solution.
      t.forEach((p, i) => expect(distanceRad(p.lat, p.lng, exact[i].lat, exact[i].lng)).toBeLessThan(1e-3));
      const p = t.at(-1)!;
      expect(p.lng > -Math.PI && p.lng <= Math.PI).toBe(true);
    }
  });

  it('crossing the antimeridian eastward flips longitude to −180…', () => {
    const w = new World();
    w.addShip(vlccSpec({ latDeg: -16, lngDeg: 179.99, headingDeg: 90, commands: [] }));
    w.steps(Math.round(300 / 0.05)); // 300 s at 7.97 m/s ≈ 2.4 km ≈ 0.022° of longitude
    const s = w.shipSnapshot(0);
    // 300 s × 7.974 m/s = 2392 m = 0.02235° of longitude at 16° S: 179.99 + 0.02235 − 360.
    expect(s.lngDeg).toBeCloseTo(-179.98765, 4);
    expect(s.latDeg).toBeCloseTo(-16, 3);
  });

  it('keeps headings in [0, 360) for every snapshot (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -720, max: 720, noNaN: true }),
        fc.integer({ min: -35, max: 35 }),
        (h0, deg) => {
          const w = new World();
          w.addShip(vlccSpec({ headingDeg: h0, commands: [{ atS: 0, deg }] }));
          for (let k = 0; k < 60; k++) {
            w.steps(50);
            const h = w.shipSnapshot(0).headingDeg;
            if (!(h >= 0 && h < 360)) return false;
          }
          return true;
        },
      ),
      { numRuns: 60 },
    );
  });

  it('chopping the same simulated time into random frames gives the identical trajectory (property)', () => {
    const direct = new World({ dtS: 0.05 });
    direct.addShip(vlccSpec({ commands }));
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0.001, max: 0.5, noNaN: true }), { minLength: 50, maxLength: 400 }),
        fc.constantFrom(1, 2, 5, 10, 50, 100),
        (frames, scale) => {
          const w = new World({ dtS: 0.05 });
          w.addShip(vlccSpec({ commands }));
          const acc = new FixedStepAccumulator(0.05, 1e9);
          let totalS = 0;
          for (const f of frames) {
            w.steps(acc.advance(f * scale).steps);
            totalS += f * scale;
          }
          // The reference runs the whole steps in the total simulated time, counted on its own
          // (not from w.stepCount), so an accumulator that made too many or too few steps fails.
          const expectedSteps = Math.floor(totalS / 0.05 + 1e-9);
          if (w.stepCount !== expectedSteps) return false;
          const ref = new World({ dtS: 0.05 });
          ref.addShip(vlccSpec({ commands }));
          ref.steps(expectedSteps);
          const a = w.state(0);
          const b = ref.state(0);
          return (
            a.every((v, i) => v === b[i]) &&
            w.positionRad(0).latRad === ref.positionRad(0).latRad &&
            w.positionRad(0).lngRad === ref.positionRad(0).lngRad
          );
        },
      ),
      { numRuns: 40 },
    );
  });

  it('records live rudder commands so the run can be replayed exactly', () => {
    const live = new World();
    live.addShip(vlccSpec({ commands: [] }));
    live.steps(100);
    live.setRudderCommand(0, degToRad(20));
    live.steps(333);
    live.setRudderCommand(0, degToRad(-10));
    live.steps(500);
    const replay = new World();
    replay.addShip({ ...vlccSpec({ commands: [] }), rudderCommands: live.commandHistory(0) });
    replay.steps(933);
    expect(Array.from(replay.state(0))).toEqual(Array.from(live.state(0)));
    expect(live.commandHistory(0).map((c) => c.atS)).toEqual([5, 21.650000000000002]);
  });

  it('moves many ships independently and deterministically', () => {
    const w = new World();
    for (let i = 0; i < 50; i++)
      w.addShip(
        vlccSpec({
          latDeg: -60 + i * 2.4,
          lngDeg: -170 + i * 7,
          commands: [{ atS: 0, deg: (i % 7) * 5 - 15 }],
        }),
      );
    w.steps(2000);
    const solo = new World();
    solo.addShip(
      vlccSpec({
        latDeg: -60 + 13 * 2.4,
        lngDeg: -170 + 13 * 7,
        commands: [{ atS: 0, deg: (13 % 7) * 5 - 15 }],
      }),
    );
    solo.steps(2000);
    expect(w.shipSnapshot(13)).toEqual({ ...solo.shipSnapshot(0), index: 13 });
  });

  it('an injected Geodesy (as Google’s would be) gives the same positions as the built-in path', () => {
    const a = new World();
    const b = new World({ geodesy: sphericalGeodesy });
    a.addShip(vlccSpec({ latDeg: -33, lngDeg: 179.95, headingDeg: 100 }));
    b.addShip(vlccSpec({ latDeg: -33, lngDeg: 179.95, headingDeg: 100 }));
    a.steps(4000);
    b.steps(4000);
    expect(b.shipSnapshot(0).latDeg).toBeCloseTo(a.shipSnapshot(0).latDeg, 10);
    expect(b.shipSnapshot(0).lngDeg).toBeCloseTo(a.shipSnapshot(0).lngDeg, 10);
  });

  it('rejects a bad ship with a message naming the field', () => {
    const w = new World();
    expect(() => w.addShip({ ...vlccSpec(), breadthM: 0 })).toThrow('breadthM: must be > 0 (got 0)');
    expect(() => w.addShip({ ...vlccSpec(), rudder: { rateRadPerS: 0, maxRad: 0.6 } })).toThrow(
      'rudder.rateRadPerS',
    );
    expect(() => new World({ dtS: -1 })).toThrow('dtS: must be > 0');
  });
});

describe('fixed-step accumulator', () => {
  it('drops what a very late frame cannot catch up, and says how much', () => {
    const acc = new FixedStepAccumulator(0.05, 200);
    expect(acc.advance(0.016).steps).toBe(0);
    expect(acc.advance(0.04).steps).toBe(1);
    const late = acc.advance(60); // a hidden tab for a minute
    expect(late.steps).toBe(200);
    expect(late.droppedS).toBeCloseTo(60 - 200 * 0.05, 1);
    expect(acc.advance(0.05).steps).toBe(1);
  });
});

describe('world snapshot: wind and current at the ship', () => {
  it('present only with an environment; wind from, current to, in knots and degrees', async () => {
    const { UniformCurrent } = await import('../../../../src/sim/environment/current');
    const { WindField } = await import('../../../../src/sim/environment/wind');
    const plain = new World();
    plain.addShip(vlccSpec());
    const s = plain.shipSnapshot(0);
    expect('windKn' in s || 'currentKn' in s).toBe(false);
    const w = new World({
      environment: {
        current: new UniformCurrent(degToRad(135), knToMps(2)),
        wind: new WindField(degToRad(300), knToMps(20), knToMps(5), 7),
      },
    });
    w.addShip(vlccSpec());
    w.steps(100);
    const e = w.shipSnapshot(0);
    expect(e.currentKn).toBeCloseTo(2, 12);
    expect(e.currentToDeg).toBeCloseTo(135, 9);
    expect(e.windFromDeg).toBeCloseTo(300, 9);
    expect(Math.abs((e.windKn as number) - 20)).toBeLessThanOrEqual(5 + 1e-9);
    expect(e.windKn).not.toBe(20); // gusting
  });
});

describe('speed through the water', () => {
  it('Nomoto after Half Ahead: the engine-ordered speed it makes; MMG: its model’s U', async () => {
    const { createMmgModel } = await import('../../../../src/sim/presets/index');
    const w = new World({ dtS: 0.5 });
    w.addShip(vlccSpec({ commands: [] }));
    w.addShip({
      ...vlccSpec({ commands: [] }),
      model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5) }),
    });
    w.setEngineOrder(0, 'half_ahead');
    w.setEngineOrder(1, 'half_ahead');
    w.steps(4000);
    const nomoto = w.speedThroughWaterMps(0);
    expect(nomoto).toBeLessThan(knToMps(15.5) * 0.9);
    expect(nomoto).toBeGreaterThan(knToMps(15.5) * 0.75);
    expect(nomoto).toBeCloseTo(knToMps(w.shipSnapshot(0).speedKn), 12);
    const mmg = w.speedThroughWaterMps(1);
    expect(mmg).toBe(w.spec(1).model.speedMps(w.state(1) as Float64Array));
    expect(mmg).toBeLessThan(knToMps(15.5) * 0.95);
  });
});
