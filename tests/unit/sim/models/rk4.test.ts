import { describe, expect, it } from 'vitest';
import { Rk4 } from '../../../../src/sim/models/rk4';

describe('RK4', () => {
  // y' = -y + sin t has the exact solution y = (sin t − cos t)/2 + C e^{−t}; with y(0)=1, C = 1.5.
  const exact = (t: number) => (Math.sin(t) - Math.cos(t)) / 2 + 1.5 * Math.exp(-t);
  function solve(dt: number, tEnd: number): number {
    const rk = new Rk4(1);
    const y = new Float64Array([1]);
    let t = 0;
    const n = Math.round(tEnd / dt);
    for (let i = 0; i < n; i++) {
      const t0 = t;
      rk.step((tau, yy, d) => (d[0] = -yy[0] + Math.sin(t0 + tau)), y, dt);
      t = (i + 1) * dt;
    }
    return y[0];
  }

  it('is fourth order: halving dt cuts the error about 16×', () => {
    const e1 = Math.abs(solve(0.2, 5) - exact(5));
    const e2 = Math.abs(solve(0.1, 5) - exact(5));
    const e3 = Math.abs(solve(0.05, 5) - exact(5));
    expect(e1 / e2).toBeGreaterThan(13);
    expect(e1 / e2).toBeLessThan(19);
    expect(e2 / e3).toBeGreaterThan(14);
    expect(e2 / e3).toBeLessThan(18);
  });

  it('integrates a 2-state oscillator and keeps its energy to high accuracy', () => {
    const rk = new Rk4(2);
    const y = new Float64Array([1, 0]);
    for (let i = 0; i < 10000; i++)
      rk.step(
        (_t, s, d) => {
          d[0] = s[1];
          d[1] = -s[0];
        },
        y,
        0.01,
      );
    expect(y[0]).toBeCloseTo(Math.cos(100), 8);
    expect(y[0] ** 2 + y[1] ** 2).toBeCloseTo(1, 8);
  });
});
