import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { SeriesStore } from '../../../src/charts/ringBuffer';

/** Pushes n samples at t = 0, 1, 2, … with column values from `f(i)`. */
function fill(store: SeriesStore, n: number, f: (i: number) => number[]): void {
  const row = new Float64Array(store.columns);
  for (let i = 0; i < n; i++) {
    const v = f(i);
    for (let c = 0; c < store.columns; c++) row[c] = v[c];
    store.push(i, row);
  }
}

function polyline(store: SeriesStore, c: number): { t: number[]; v: number[] } {
  const cap = 4 * (store.historyCapacity + 1);
  const t = new Float64Array(cap);
  const v = new Float64Array(cap);
  const k = store.historyPolyline(c, t, v);
  return { t: Array.from(t.subarray(0, k)), v: Array.from(v.subarray(0, k)) };
}

describe('SeriesStore', () => {
  it('stays bounded after a million pushes', () => {
    const store = new SeriesStore({ columns: 3, windowCapacity: 2400, historyCapacity: 1024 });
    const bytes = store.byteLength;
    const row = new Float64Array(3);
    for (let i = 0; i < 1_000_000; i++) {
      row[0] = i * 0.01;
      row[1] = Math.sin(i * 1e-3);
      row[2] = (i % 1000) - 500;
      store.push(i * 0.05, row);
    }
    expect(store.count).toBe(1_000_000);
    expect(store.byteLength).toBe(bytes);
    expect(store.windowLength).toBe(2400);
    expect(store.historyLength).toBeLessThanOrEqual(1025);
    expect(store.historyLength).toBeGreaterThanOrEqual(512);
    expect(store.stride).toBe(1024); // 1e6 / 1024 ≈ 977 → the next power of two
    expect(polyline(store, 1).t.length).toBeLessThanOrEqual(4 * 1025);
    // Memory per series: (window 4 × 2400 + history (2 + 6 × 3) × 1025) × 8 bytes, whatever the run length.
    expect(bytes).toBe((4 * 2400 + (2 + 6 * 3) * 1025) * 8);
  });

  it('keeps exactly the latest samples in the window, oldest first', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 50 }), fc.integer({ min: 0, max: 400 }), (cap, n) => {
        const store = new SeriesStore({ columns: 2, windowCapacity: cap, historyCapacity: 8 });
        fill(store, n, (i) => [i * 2, -i]);
        const len = Math.min(n, cap);
        expect(store.windowLength).toBe(len);
        for (let i = 0; i < len; i++) {
          const k = n - len + i;
          expect(store.windowT(i)).toBe(k);
          expect(store.windowValue(0, i)).toBe(k * 2);
          expect(store.windowValue(1, i)).toBe(-k);
        }
      }),
    );
  });

  it('history covers the run from its first sample to the latest, in order, losing no sample', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 16 }).map((h) => 2 * h),
        fc.integer({ min: 1, max: 3000 }),
        (cap, n) => {
          const store = new SeriesStore({ columns: 1, windowCapacity: 4, historyCapacity: cap });
          fill(store, n, (i) => [Math.sin(i / 7) * 100]);
          const len = store.historyLength;
          expect(len).toBeLessThanOrEqual(cap + 1);
          expect(store.bucketStartT(0)).toBe(0);
          expect(store.bucketEndT(len - 1)).toBe(n - 1);
          expect(store.firstT).toBe(0);
          expect(store.lastT).toBe(n - 1);
          let covered = 0;
          for (let i = 0; i < len; i++) {
            const t0 = store.bucketStartT(i);
            const t1 = store.bucketEndT(i);
            expect(t1).toBeGreaterThanOrEqual(t0);
            if (i > 0) expect(t0).toBe(store.bucketEndT(i - 1) + 1); // contiguous, no sample lost
            covered += t1 - t0 + 1;
          }
          expect(covered).toBe(n);
          const p = polyline(store, 0);
          expect(p.t[0]).toBe(0);
          expect(p.v[0]).toBe(0);
          expect(p.t[p.t.length - 1]).toBe(n - 1);
          expect(p.v[p.v.length - 1]).toBeCloseTo(Math.sin((n - 1) / 7) * 100, 12);
          for (let i = 1; i < p.t.length; i++) expect(p.t[i]).toBeGreaterThan(p.t[i - 1]);
        },
      ),
    );
  });

  it('history preserves every bucket’s minimum and maximum (and the run’s extremes)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 1, maxLength: 600 }),
        (values) => {
          const store = new SeriesStore({ columns: 1, windowCapacity: 8, historyCapacity: 6 });
          fill(store, values.length, (i) => [values[i]]);
          // The extremes as numbers: a bucket of 0 and −0 keeps whichever sample came first, while
          // Math.min prefers −0 (`+ 0` makes −0 into 0, and changes nothing else).
          for (let b = 0; b < store.historyLength; b++) {
            const slice = values.slice(store.bucketStartT(b), store.bucketEndT(b) + 1);
            expect(store.bucketMin(0, b) + 0).toBe(Math.min(...slice) + 0);
            expect(store.bucketMax(0, b) + 0).toBe(Math.max(...slice) + 0);
          }
          const p = polyline(store, 0);
          expect(Math.min(...p.v) + 0).toBe(Math.min(...values) + 0);
          expect(Math.max(...p.v) + 0).toBe(Math.max(...values) + 0);
          // Every polyline point is a real sample at its real time.
          for (let i = 0; i < p.t.length; i++) expect(p.v[i]).toBe(values[p.t[i]]);
        },
      ),
    );
  });

  it('accepts equal times, rejects earlier or non-finite ones, and clears', () => {
    const store = new SeriesStore({ columns: 1, windowCapacity: 4, historyCapacity: 4 });
    store.push(1, [1]);
    store.push(1, [2]);
    expect(() => store.push(0.5, [3])).toThrow(RangeError);
    expect(() => store.push(Number.NaN, [3])).toThrow(RangeError);
    expect(store.count).toBe(2);
    store.clear();
    expect(store.count).toBe(0);
    expect(store.windowLength).toBe(0);
    expect(store.historyLength).toBe(0);
    expect(store.firstT).toBeNaN();
    store.push(0, [5]);
    expect(store.windowT(0)).toBe(0);
    expect(store.bucketStartT(0)).toBe(0);
  });

  it('ignores NaN values in the extremes but keeps them in the window', () => {
    const store = new SeriesStore({ columns: 1, windowCapacity: 4, historyCapacity: 2 });
    store.push(0, [Number.NaN]);
    expect(store.bucketMin(0, 0)).toBeNaN();
    store.push(1, [3]);
    store.push(2, [Number.NaN]);
    store.push(3, [-1]);
    expect(store.windowValue(0, 2)).toBeNaN();
    const mins = Array.from({ length: store.historyLength }, (_, b) => store.bucketMin(0, b));
    expect(Math.min(...mins.filter(Number.isFinite))).toBe(-1);
  });

  it('rejects bad options', () => {
    expect(() => new SeriesStore({ columns: 0, windowCapacity: 4, historyCapacity: 4 })).toThrow(RangeError);
    expect(() => new SeriesStore({ columns: 1, windowCapacity: 0, historyCapacity: 4 })).toThrow(RangeError);
    expect(() => new SeriesStore({ columns: 1, windowCapacity: 4, historyCapacity: 3 })).toThrow(RangeError);
  });
});
