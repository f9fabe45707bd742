import { describe, expect, it } from 'vitest';
import { IDX_U, IDX_V, MmgModel, solvePropRevs, type MmgParams } from '../../../../src/sim/models/mmg';
import { KVLCC2, createMmgModel } from '../../../../src/sim/presets/index';
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R, type ShipSpec } from '../../../../src/sim/ship';
import { World } from '../../../../src/sim/world/world';
import { Rk4 } from '../../../../src/sim/models/rk4';
import { rudderAfter } from '../../../../src/sim/models/rudder';
import { degToRad, knToMps, mpsToKn } from '../../../../src/units/units';
import { ParameterError } from '../../../../src/sim/validation';

const U = knToMps(15.5);

function spec(model: MmgModel, commands: { atS: number; deg: number }[], rateDegPerS = 1.76): ShipSpec {
  return {
    name: 'KVLCC2',
    model,
    lengthM: 320,
    breadthM: 58,
    start: { latRad: degToRad(22.2), lngRad: degToRad(91.8), headingRad: 0 },
    rudder: { rateRadPerS: degToRad(rateDegPerS), maxRad: degToRad(35) },
    rudderCommands: commands.map((c) => ({ atS: c.atS, rad: degToRad(c.deg) })),
  };
}

/** The KVLCC2 with the single-propeller asymmetry switched off (γ_R⁺ = γ_R⁻, C_2⁺ = C_2⁻). */
const SYMMETRIC: MmgParams = { ...KVLCC2, gammaRMinus: KVLCC2.gammaRPlus, c2Minus: KVLCC2.c2Plus };

describe('MMG KVLCC2 model', () => {
  it('solves propeller revolutions that balance surge at U (straight, δ = 0)', () => {
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    expect(m.propRevPerS).toBeCloseTo(solvePropRevs(KVLCC2, U), 12);
    expect(m.propRevPerS).toBeGreaterThan(1);
    expect(m.propRevPerS).toBeLessThan(2.5);
    const y = new Float64Array(6);
    m.initState(y, 0.3);
    const dy = new Float64Array(6);
    m.derivatives(y, 0, dy);
    expect(Math.abs(dy[IDX_U])).toBeLessThan(1e-12);
    expect(dy[IDX_V]).toBe(0);
    expect(dy[IDX_R]).toBe(0);
    expect(dy[IDX_NORTH]).toBeCloseTo(U * Math.cos(0.3), 12);
    expect(dy[IDX_EAST]).toBeCloseTo(U * Math.sin(0.3), 12);
  });

  it('keeps the approach speed on a straight run at δ = 0 (within 0.01 kn over 600 s)', () => {
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    const w = new World({ dtS: 0.05 });
    w.addShip(spec(m, []));
    let maxDev = 0;
    for (let k = 0; k < 12000; k++) {
      w.step();
      maxDev = Math.max(maxDev, Math.abs(mpsToKn(m.speedMps(w.state(0) as Float64Array)) - 15.5));
    }
    expect(maxDev).toBeLessThan(0.01);
    const y = w.state(0);
    expect(y[IDX_PSI]).toBe(0);
    expect(y[IDX_NORTH]).toBeCloseTo(600 * U, 6);
  });

  it('turns to starboard (r > 0, drift β > 0) with positive rudder, with the rudder force to port', () => {
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    const y = new Float64Array(6);
    m.initState(y, 0);
    const f = m.forces(y, degToRad(10));
    expect(f.rudderNormalN).toBeGreaterThan(0);
    expect(f.yRudderN).toBeLessThan(0);
    expect(f.nRudderNm).toBeGreaterThan(0);
    const dy = new Float64Array(6);
    m.derivatives(y, degToRad(10), dy);
    expect(dy[IDX_R]).toBeGreaterThan(0);
    const w = new World({ dtS: 0.1 });
    w.addShip(spec(m, [{ atS: 0, deg: 35 }]));
    w.steps(3000);
    const s = w.state(0) as Float64Array;
    expect(s[IDX_R]).toBeGreaterThan(0);
    expect(m.driftRad(s)).toBeGreaterThan(0);
    expect(s[IDX_EAST]).toBeGreaterThan(0);
    // Speed loss in the turn.
    expect(m.speedMps(s)).toBeLessThan(0.6 * U);
  });

  it('is an exact mirror port/starboard with the propeller asymmetry terms off', () => {
    const m = new MmgModel(SYMMETRIC, { speedMps: U });
    const run = (deg: number) => {
      const w = new World({ dtS: 0.1 });
      w.addShip(
        spec(m, [
          { atS: 0, deg },
          { atS: 200, deg: -deg / 2 },
        ]),
      );
      w.steps(5000);
      return Float64Array.from(w.state(0));
    };
    const a = run(35);
    const b = run(-35);
    expect(b[IDX_NORTH]).toBeCloseTo(a[IDX_NORTH], 6);
    expect(b[IDX_EAST]).toBeCloseTo(-a[IDX_EAST], 6);
    expect(b[IDX_PSI]).toBeCloseTo(-a[IDX_PSI], 12);
    expect(b[IDX_R]).toBeCloseTo(-a[IDX_R], 12);
    expect(b[IDX_U]).toBeCloseTo(a[IDX_U], 12);
    expect(b[IDX_V]).toBeCloseTo(-a[IDX_V], 12);
  });

  it('has the known single-propeller asymmetry with the published γ_R± and C_2±: port turn slightly tighter', () => {
    // γ_R⁺ = 0.640 (β_R > 0, starboard turn) > γ_R⁻ = 0.395 straightens more flow onto the rudder in a
    // starboard turn, lowering α_R: the starboard steady turn is wider and slower to turn.
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    const steady = (deg: number) => {
      const w = new World({ dtS: 0.1 });
      w.addShip(spec(m, [{ atS: 0, deg }]));
      w.steps(15000);
      return Math.abs(w.state(0)[IDX_R]);
    };
    const rs = steady(35);
    const rp = steady(-35);
    expect(rp).toBeGreaterThan(rs);
    expect(rp / rs).toBeLessThan(1.1);
  });

  it('RK4 converges at 4th order: the error falls ~16× when dt halves', () => {
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    // Smooth input (no rudder-rate kinks inside steps), one-sided so that β_R and β_P keep their
    // sign (γ_R± and C_2± switch, and |β_P| has a kink, where they change sign): δ = 35°(1 − e^(−t/15 s)).
    const final = (dt: number, T: number) => {
      const y = new Float64Array(6);
      m.initState(y, 0);
      const rk = new Rk4(6);
      let t = 0;
      const f = (tau: number, s: Float64Array, ds: Float64Array) =>
        m.derivatives(s, degToRad(35) * (1 - Math.exp(-(t + tau) / 15)), ds);
      const steps = Math.round(T / dt);
      for (let k = 0; k < steps; k++) {
        rk.step(f, y, dt);
        t = (k + 1) * dt;
      }
      return y;
    };
    const T = 300;
    const ref = final(0.125, T);
    const err = (dt: number) => {
      const y = final(dt, T);
      return Math.hypot(y[IDX_NORTH] - ref[IDX_NORTH], y[IDX_EAST] - ref[IDX_EAST]);
    };
    const e1 = err(4);
    const e2 = err(2);
    const e3 = err(1);
    expect(e1 / e2).toBeGreaterThan(12);
    expect(e1 / e2).toBeLessThan(20);
    expect(e2 / e3).toBeGreaterThan(12);
    expect(e2 / e3).toBeLessThan(20);
  });

  it('RK4 with the exact rudder ramp also converges in the World (35° turn, rate-limited rudder)', () => {
    const m = createMmgModel({ preset: 'KVLCC2', speedMps: U });
    const pos = (dt: number) => {
      const w = new World({ dtS: dt });
      // A rate whose ramp ends on a step boundary of every dt used: 35°/1.75°/s = 20 s.
      w.addShip(spec(m, [{ atS: 0, deg: 35 }], 1.75));
      w.steps(Math.round(400 / dt));
      const y = w.state(0);
      return [y[IDX_NORTH], y[IDX_EAST]];
    };
    const ref = pos(0.0625);
    const e = (dt: number) => {
      const p = pos(dt);
      return Math.hypot(p[0] - ref[0], p[1] - ref[1]);
    };
    const e1 = e(2);
    const e2 = e(1);
    expect(e1 / e2).toBeGreaterThan(12);
    expect(e1 / e2).toBeLessThan(20);
  });

  it('refuses a preset with other dimensions, an unknown preset and incomplete params, naming the field', () => {
    expect(() => createMmgModel({ preset: 'KVLCC2', speedMps: U, lengthM: 300 })).toThrow(
      /lengthM: must be 320 m/,
    );
    expect(() => createMmgModel({ preset: 'KVLCC2', speedMps: U, lengthM: 320, breadthM: 60 })).toThrow(
      /breadthM: must be 58 m/,
    );
    expect(() => createMmgModel({ preset: 'KVLCC2', speedMps: U, lengthM: 320, breadthM: 58 })).not.toThrow();
    expect(() => createMmgModel({ preset: 'NOPE', speedMps: U })).toThrow(/preset: unknown MMG preset/);
    const { tR: _tR, ...partial } = KVLCC2;
    expect(() => createMmgModel({ params: partial, speedMps: U })).toThrow(/params\.tR: is missing/);
    expect(() => createMmgModel({ params: { ...KVLCC2, foo: 1 }, speedMps: U })).toThrow(/params\.foo/);
    expect(() => createMmgModel({ preset: 'KVLCC2', speedMps: 0 })).toThrow(ParameterError);
    const full = createMmgModel({ params: { ...KVLCC2 }, speedMps: U, lengthM: 320, breadthM: 58 });
    expect(full.propRevPerS).toBeCloseTo(solvePropRevs(KVLCC2, U), 12);
  });

  it('evaluates derivatives with the rudder as the world gives it (exact ramp)', () => {
    // Sanity: rudderAfter is what the World feeds to derivatives; a 1.76 °/s rudder reaches 35° in ~19.9 s.
    expect(rudderAfter(0, degToRad(35), degToRad(1.76), 10)).toBeCloseTo(degToRad(17.6), 12);
  });
});
