/** Study statistics against hand calculations and printed t tables. */
import { describe, expect, it } from 'vitest';
import {
  meanWithInterval,
  pairedDifference,
  studentTCdf,
  studentTQuantile,
} from '../../../../src/sim/study/stats';

describe('Student t', () => {
  it('matches the printed 97.5 % quantiles', () => {
    // e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2
    const table: [number, number][] = [
      [1, 12.706],
      [2, 4.303],
      [3, 3.182],
      [4, 2.776],
      [9, 2.262],
      [29, 2.045],
      [99, 1.984],
    ];
    for (const [df, t] of table) expect(studentTQuantile(0.975, df)).toBeCloseTo(t, 3);
    expect(studentTQuantile(0.975, 1)).toBeCloseTo(Math.tan(Math.PI * 0.475), 9); // Cauchy
    expect(studentTCdf(0, 5)).toBeCloseTo(0.5, 12);
  });
});

describe('mean with interval', () => {
  it('four runs of 2, 4, 4, 6 near misses: by hand', () => {
    // mean 4; s² = (4 + 0 + 0 + 4) / 3 = 8/3; s/√n = √(8/3)/2 = 0.81650; t(0.975, 3) = 3.18245
    // half width = 3.18245 × 0.81650 = 2.59845
    const e = meanWithInterval([2, 4, 4, 6]);
    expect(e.mean).toBe(4);
    expect(e.low).toBeCloseTo(4 - 2.59845, 4);
    expect(e.high).toBeCloseTo(4 + 2.59845, 4);
  });

  it('one run: a mean and no interval; identical runs: a zero-width interval', () => {
    expect(meanWithInterval([3])).toEqual({ mean: 3, low: null, high: null });
    expect(meanWithInterval([5, 5, 5])).toEqual({ mean: 5, low: 5, high: 5 });
  });

  it('paired difference: by hand', () => {
    // differences 1, 3, 2: mean 2, s = 1, s/√3 = 0.57735; t(0.975, 2) = 4.30265 → ± 2.48414
    const e = pairedDifference([10, 20, 30], [11, 23, 32]);
    expect(e.mean).toBe(2);
    expect(e.low).toBeCloseTo(2 - 2.48414, 4);
    expect(e.high).toBeCloseTo(2 + 2.48414, 4);
  });
});
