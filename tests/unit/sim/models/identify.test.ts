import { describe, expect, it } from 'vitest';
import { identifyKT, simulateKt } from '../../../../src/sim/models/identify';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import { runZigzagTrial } from '../../../../src/sim/trials/index';
import { createMmgModel } from '../../../../src/sim/presets/index';
import type { ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';

const U = knToMps(15.5);
const L = 320;

function ktSpec(kPrime: number, tPrime: number, rateDegPerS = 1.76): ShipSpec {
  return {
    name: 'K-T ship',
    model: new NomotoModel({ kPrime, tPrime, lengthM: L, speedMps: U }),
    lengthM: L,
    breadthM: 58,
    start: { latRad: degToRad(22.2), lngRad: degToRad(91.8), headingRad: degToRad(300) },
    rudder: { rateRadPerS: degToRad(rateDegPerS), maxRad: degToRad(35) },
  };
}

describe('K′/T′ identification', () => {
  for (const [kp, tp] of [
    [1.4, 2.9],
    [2.0, 5.8],
    [0.9, 1.2],
  ] as const) {
    it(`recovers K′ ${kp}, T′ ${tp} of a simulated K-T ship (20°/20° zig-zag, rate-limited rudder) within 1 %`, () => {
      const r = runZigzagTrial(ktSpec(kp, tp), { rudderDeg: 20, switchDeg: 20, dtS: 0.05 });
      const tr = r.track;
      const fromHeading = identifyKT({
        tS: tr.tS,
        rudderRad: tr.rudderRad,
        headingRad: tr.headingRad,
        lengthM: L,
        speedMps: U,
      });
      expect(Math.abs(fromHeading.kPrime / kp - 1)).toBeLessThan(0.01);
      expect(Math.abs(fromHeading.tPrime / tp - 1)).toBeLessThan(0.01);
      // In fact far better than 1 %: the record is the model's own response.
      expect(Math.abs(fromHeading.kPrime / kp - 1)).toBeLessThan(1e-4);
      expect(fromHeading.rmsHeadingErrorDeg as number).toBeLessThan(0.01);
      expect(fromHeading.fittedTo).toBe('heading');
      const fromRot = identifyKT({
        tS: tr.tS,
        rudderRad: tr.rudderRad,
        rotRadPerS: tr.rotRadPerS,
        lengthM: L,
        speedMps: U,
      });
      expect(Math.abs(fromRot.kPrime / kp - 1)).toBeLessThan(0.01);
      expect(Math.abs(fromRot.tPrime / tp - 1)).toBeLessThan(0.01);
      expect(fromRot.fittedTo).toBe('rateOfTurn');
      // The linear integrated-equation estimate alone is already within 1 %.
      expect(Math.abs((fromRot.linear.kPerS * L) / U / kp - 1)).toBeLessThan(0.01);
      expect(Math.abs((fromHeading.linear.tS * U) / L / tp - 1)).toBeLessThan(0.01);
    });
  }

  it('recovers K and T from a noisy, coarsely sampled heading record within 1 %', () => {
    // Deterministic pseudo-noise (no Math.random in tests either: reproducible).
    const K = (1.4 * U) / L;
    const T = (2.9 * L) / U;
    const n = 900;
    const t = Float64Array.from({ length: n }, (_, i) => i * 1.0);
    const d = Float64Array.from(
      t,
      (ti) => degToRad(15) * Math.sign(Math.sin(ti / 90)) * Math.min(1, ti / 10),
    );
    const sim = simulateKt(t, d, K, T, 0.5, 0);
    let seed = 12345;
    const noise = () => {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      return seed / 2147483648 - 0.5;
    };
    const psi = Float64Array.from(sim.headingRad, (p) => p + degToRad(0.05) * noise());
    const fit = identifyKT({ tS: t, rudderRad: d, headingRad: psi, lengthM: L, speedMps: U });
    expect(Math.abs(fit.kPrime / 1.4 - 1)).toBeLessThan(0.01);
    expect(Math.abs(fit.tPrime / 2.9 - 1)).toBeLessThan(0.01);
    expect(fit.rmsHeadingErrorDeg as number).toBeLessThan(0.05);
  });

  it('fits an MMG KVLCC2 zig-zag with a K-T model and reports the fit error', () => {
    const spec: ShipSpec = { ...ktSpec(1, 1), model: createMmgModel({ preset: 'KVLCC2', speedMps: U }) };
    const r = runZigzagTrial(spec, { rudderDeg: 10, switchDeg: 10, dtS: 0.1 });
    const tr = r.track;
    const fit = identifyKT({
      tS: tr.tS,
      rudderRad: tr.rudderRad,
      headingRad: tr.headingRad,
      lengthM: L,
      speedMps: U,
    });
    expect(fit.kPrime).toBeGreaterThan(0.5);
    expect(fit.kPrime).toBeLessThan(5);
    expect(fit.tPrime).toBeGreaterThan(0.5);
    expect(fit.rmsHeadingErrorDeg as number).toBeLessThan(2);
    expect(fit.fitted.headingRad.length).toBe(tr.tS.length);
  });

  it('refuses records it cannot fit, saying why', () => {
    const t = Array.from({ length: 20 }, (_, i) => i);
    const zero = t.map(() => 0);
    expect(() => identifyKT({ tS: t, rudderRad: zero, headingRad: zero, lengthM: L, speedMps: U })).toThrow(
      /rudder never moved/,
    );
    expect(() => identifyKT({ tS: t, rudderRad: zero, lengthM: L, speedMps: U })).toThrow(
      /headingRad or rotRadPerS/,
    );
    expect(() =>
      identifyKT({ tS: [0, 1], rudderRad: [0, 1], headingRad: [0, 1], lengthM: L, speedMps: U }),
    ).toThrow(/10 samples/);
  });
});

describe('identification warnings', () => {
  it('holds δ0 at 0 and says why when the rudder is on one side only', async () => {
    const { identifyKT, simulateKt } = await import('../../../../src/sim/models/identify');
    const n = 2001;
    const t = Float64Array.from({ length: n }, (_, i) => i * 0.5);
    const d = Float64Array.from(t, (ti) => Math.min(ti * 0.0307, 0.6109)); // 1.76 °/s ramp to 35°
    const K = 0.0349;
    const T = 116;
    const sim = simulateKt(t, d, K, T, 0, 0);
    const fit = identifyKT({
      tS: t,
      rudderRad: d,
      headingRad: sim.headingRad,
      lengthM: 320,
      speedMps: 7.974,
    });
    expect(fit.biasFitted).toBe(false);
    expect(fit.rudderBiasDeg).toBe(0);
    expect(fit.warnings.join(' ')).toMatch(/one side only/);
    // Still recovers an exact K-T ship from a one-sided run (no bias to confuse it).
    expect(fit.kPerS / K).toBeCloseTo(1, 3);
    expect(fit.tS / T).toBeCloseTo(1, 3);
  });
});
