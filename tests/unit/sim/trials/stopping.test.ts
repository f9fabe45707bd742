import { describe, expect, it } from 'vitest';
import { Rk4 } from '../../../../src/sim/models/rk4';
import { ASTERN_THRUST_RATIO, IDX_U, MmgModel } from '../../../../src/sim/models/mmg';
import { KVLCC2 } from '../../../../src/sim/presets/index';
import { createMmgModel } from '../../../../src/sim/presets/index';
import { runStoppingTrial, stoppingMetrics, stoppingTrialPlan } from '../../../../src/sim/trials/index';
import { World } from '../../../../src/sim/world/world';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import type { ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

const U = knToMps(15.5);
const mmgSpec = (): ShipSpec => ({
  ...vlccSpec({ commands: [] }),
  model: createMmgModel({ preset: 'KVLCC2', speedMps: U }),
});

describe('stopping metrics', () => {
  it('a straight track with constant deceleration gives head reach U²/2a and time U/a', () => {
    const a = 0.02;
    const psi = degToRad(30);
    const tS: number[] = [];
    const northM: number[] = [];
    const eastM: number[] = [];
    const speed: number[] = [];
    for (let t = 0; t <= U / a + 20; t += 0.5) {
      const s = U * t - 0.5 * a * t * t;
      tS.push(t);
      northM.push(s * Math.cos(psi));
      eastM.push(s * Math.sin(psi));
      speed.push(U - a * t); // negative after the stop: headway through zero
    }
    const m = stoppingMetrics(
      { tS, northM, eastM, headingRad: tS.map(() => psi), speedMps: speed },
      { lengthM: 320 },
    );
    expect(m.timeToDeadInWaterS).toBeCloseTo(U / a, 9);
    // Linear interpolation between 0.5 s samples of a parabola near its vertex: error ≤ a·h²/8.
    expect(Math.abs((m.headReachM as number) - (U * U) / (2 * a))).toBeLessThan((a * 0.25) / 8 + 1e-9);
    // The track turns back inside the last sample step: the path is a little longer there.
    expect(m.trackReachM).toBeCloseTo(m.headReachM as number, 2);
    expect(Math.abs(m.lateralDeviationM as number)).toBeLessThan(1e-9);
    expect(m.imo[0].limit).toBe(15 * 320);
  });
});

describe('MMG astern', () => {
  it('astern thrust is −(1 − t_P)·ρn²D⁴·ratio·k₀ and the rudder gets no slipstream', () => {
    const model = new MmgModel(KVLCC2, { speedMps: U });
    const n = -model.fullRevPerS;
    model.setPropRevs(n);
    const y = new Float64Array(6);
    model.initState(y, 0);
    const f = model.forces(y, 0);
    const p = KVLCC2;
    const expected = -(1 - p.tP) * p.rhoKgPerM3 * n * n * p.propDiameterM ** 4 * ASTERN_THRUST_RATIO * p.kt0;
    expect(f.xPropN).toBeCloseTo(expected, 6);
    expect(f.xPropN).toBeLessThan(0);
  });

  it('a crash stop from U with the astern revolutions at once matches the surge closed form', () => {
    // v = r = δ = 0 stay 0 by symmetry, so (m + m_x) u̇ = −A u² − B with A = ½ρLd R′₀ and B the
    // astern thrust: t_stop = M/√(AB)·atan(u₀√(A/B)), s_stop = M/(2A)·ln(1 + A u₀²/B).
    const p = KVLCC2;
    const model = new MmgModel(p, { speedMps: U });
    const n = -model.fullRevPerS;
    model.setPropRevs(n);
    const y = new Float64Array(6);
    model.initState(y, 0);
    const M = p.rhoKgPerM3 * p.displacementM3 + p.mxPrime * 0.5 * p.rhoKgPerM3 * p.lengthM ** 2 * p.draftM;
    const A = 0.5 * p.rhoKgPerM3 * p.lengthM * p.draftM * p.r0Prime;
    const B = (1 - p.tP) * p.rhoKgPerM3 * n * n * p.propDiameterM ** 4 * ASTERN_THRUST_RATIO * p.kt0;
    const tStop = (M / Math.sqrt(A * B)) * Math.atan(U * Math.sqrt(A / B));
    const sStop = (M / (2 * A)) * Math.log(1 + (A * U * U) / B);
    const rk = new Rk4(6);
    const dt = 0.5;
    let t = 0;
    let prevU = y[IDX_U];
    let prevN = y[0];
    while (y[IDX_U] > 0 && t < 5000) {
      prevU = y[IDX_U];
      prevN = y[0];
      rk.step((_tau, s, d) => model.derivatives(s, 0, d), y, dt);
      t += dt;
    }
    const f = prevU / (prevU - y[IDX_U]);
    expect(t - dt + f * dt).toBeCloseTo(tStop, 1);
    expect(prevN + f * (y[0] - prevN)).toBeCloseTo(sStop, 0);
    expect(Math.abs(y[1])).toBeLessThan(1e-20); // east: the ship ran straight
  });

  it('sternway: the resistance opposes the motion (decelerates a ship going astern with the engine stopped)', () => {
    const model = new MmgModel(KVLCC2, { speedMps: U });
    model.setPropRevs(0);
    const y = new Float64Array(6);
    model.initState(y, 0);
    y[IDX_U] = -2;
    const d = new Float64Array(6);
    model.derivatives(y, 0, d);
    expect(d[IDX_U]).toBeGreaterThan(0);
  });
});

describe('stopping trial', () => {
  it('KVLCC2: dead in water within the IMO track reach, straight (no transverse thrust is modelled)', () => {
    const r = runStoppingTrial(mmgSpec());
    const m = r.metrics;
    expect(m.timeToDeadInWaterS).toBeGreaterThan(300);
    expect(m.timeToDeadInWaterS).toBeLessThan(900);
    expect(m.trackReachOverL).toBeGreaterThan(4);
    expect(m.trackReachOverL).toBeLessThan(15);
    expect(m.imo[0].pass).toBe(true);
    expect(Math.abs(m.lateralDeviationM as number)).toBeLessThan(1e-6);
    // The record ends at dead in water: the last headway sample is ≤ 0, the one before > 0.
    const k = r.track.tS.length - 1;
    expect(r.track.speedMps[k - 1] * Math.cos(r.track.driftRad[k - 1])).toBeGreaterThan(0);
  });

  it('in a following current the head reach over ground grows by about drift × time', () => {
    const still = runStoppingTrial(mmgSpec()).metrics;
    const c = knToMps(1);
    const drifted = runStoppingTrial(mmgSpec(), {
      environment: { current: new UniformCurrent(0, c) },
    }).metrics;
    expect(drifted.timeToDeadInWaterS).toBeCloseTo(still.timeToDeadInWaterS as number, 6);
    expect(drifted.headReachM).toBeCloseTo(
      (still.headReachM as number) + c * (still.timeToDeadInWaterS as number),
      3,
    );
  });

  it('Nomoto ships: refused with the statement, in the plan and in the world', () => {
    expect(() => stoppingTrialPlan(vlccSpec({ commands: [] }))).toThrow(
      /astern is not modelled for Nomoto ships/,
    );
    const w = new World();
    w.addShip(vlccSpec({ commands: [] }));
    expect(() => w.setEngineOrder(0, 'full_astern')).toThrow(
      /order: astern is not modelled for Nomoto ships/,
    );
    w.setEngineOrder(0, 'stop');
    w.steps(100);
    expect(w.shipSnapshot(0).speedKn).toBeLessThan(15.5);
  });
});
