import { describe, expect, it } from 'vitest';
import { NomotoModel, nomotoIndices } from '../../../../src/sim/models/nomoto';
import { World } from '../../../../src/sim/world/world';
import { IDX_PSI, IDX_R } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

const U = knToMps(15.5);
const { kPerS: K, tS: T } = nomotoIndices({ kPrime: 1.4, tPrime: 2.9, lengthM: 320, speedMps: U });
const delta = degToRad(35);

describe('Nomoto K-T model', () => {
  it('has K = K′U/L and T = T′L/U', () => {
    expect(K).toBeCloseTo((1.4 * U) / 320, 15);
    expect(T).toBeCloseTo((2.9 * 320) / U, 12);
  });

  it('matches the closed-form step response r(t) and ψ(t) with an instantaneous rudder', () => {
    const w = new World({ dtS: 0.05 });
    w.addShip(vlccSpec({ rateDegPerS: Infinity }));
    let maxPsiErr = 0;
    let maxRErr = 0;
    for (let k = 1; k <= 20000; k++) {
      w.step();
      const t = w.tS;
      const y = w.state(0);
      const r = K * delta * (1 - Math.exp(-t / T));
      const psi = K * delta * (t - T * (1 - Math.exp(-t / T)));
      maxRErr = Math.max(maxRErr, Math.abs(y[IDX_R] - r));
      maxPsiErr = Math.max(maxPsiErr, Math.abs(y[IDX_PSI] - psi));
    }
    expect(maxRErr).toBeLessThan(1e-10);
    expect(maxPsiErr).toBeLessThan(1e-8);
  });

  it('matches the closed form with a rate-limited rudder whose ramp ends mid-step (1.76 °/s to 35°)', () => {
    // δ = a·t until t_k = 35/1.76 = 19.886 s (inside a 0.05 s step), then δc:
    //   t ≤ t_k: r = Ka(t − T + T·e^(−t/T)),  ψ = Ka(t²/2 − T·t + T²(1 − e^(−t/T)))
    //   after:   r = Kδc + (r_k − Kδc)·e^(−s/T),  ψ = ψ_k + Kδc·s + (r_k − Kδc)·T·(1 − e^(−s/T)),  s = t − t_k
    const a = degToRad(1.76);
    const tk = delta / a;
    const rk = K * a * (tk - T + T * Math.exp(-tk / T));
    const psik = K * a * ((tk * tk) / 2 - T * tk + T * T * (1 - Math.exp(-tk / T)));
    const exact = (t: number) => {
      if (t <= tk) return K * a * ((t * t) / 2 - T * t + T * T * (1 - Math.exp(-t / T)));
      const s = t - tk;
      return psik + K * delta * s + (rk - K * delta) * T * (1 - Math.exp(-s / T));
    };
    const w = new World({ dtS: 0.05 });
    w.addShip(vlccSpec({ rateDegPerS: 1.76 }));
    let maxErr = 0;
    for (let k = 1; k <= 4000; k++) {
      w.step();
      maxErr = Math.max(maxErr, Math.abs(w.state(0)[IDX_PSI] - exact(w.tS)));
    }
    // Splitting the RK4 step at the end of the ramp keeps 4th order: ~1e-13 rad. Without the
    // split, the kink inside one step costs ~2e-8 rad.
    expect(maxErr).toBeLessThan(1e-10);
  });

  it('turns in a steady circle of diameter 2U/(Kδ)', () => {
    const w = new World({ dtS: 0.05 });
    w.addShip(vlccSpec({ rateDegPerS: Infinity }));
    w.steps(Math.round(2000 / 0.05)); // many T: steady
    // Over one further full turn, the north/east extent is the diameter.
    const period = (2 * Math.PI) / (K * delta);
    let minN = Infinity,
      maxN = -Infinity,
      minE = Infinity,
      maxE = -Infinity;
    for (let k = 0; k < Math.round(period / 0.05) + 1; k++) {
      w.step();
      const s = w.state(0);
      minN = Math.min(minN, s[0]);
      maxN = Math.max(maxN, s[0]);
      minE = Math.min(minE, s[1]);
      maxE = Math.max(maxE, s[1]);
    }
    const d = (2 * U) / (K * delta);
    expect(maxN - minN).toBeCloseTo(d, 0);
    expect(maxE - minE).toBeCloseTo(d, 0);
  });

  it('a starboard rudder turns to starboard, a port rudder to port', () => {
    for (const [deg, sign] of [
      [20, 1],
      [-20, -1],
    ] as const) {
      const w = new World();
      w.addShip(vlccSpec({ commands: [{ atS: 0, deg }] }));
      w.steps(600);
      expect(Math.sign(w.state(0)[IDX_R])).toBe(sign);
      expect(Math.sign(w.state(0)[IDX_PSI])).toBe(sign);
    }
  });

  it('rejects non-positive or non-finite parameters with a message naming the field', () => {
    const base = { kPrime: 1.4, tPrime: 2.9, lengthM: 320, speedMps: U };
    expect(() => new NomotoModel({ ...base, speedMps: 0 })).toThrow('speedMps: must be > 0 (got 0)');
    expect(() => new NomotoModel({ ...base, kPrime: -1 })).toThrow('kPrime: must be > 0 (got -1)');
    expect(() => new NomotoModel({ ...base, lengthM: NaN })).toThrow(
      'lengthM: must be a finite number (got NaN)',
    );
    expect(() => new NomotoModel({ ...base, tPrime: Infinity })).toThrow('tPrime');
  });
});
