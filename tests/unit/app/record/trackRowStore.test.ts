import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  cellInt,
  cellText,
  intText,
  TRACK_CELLS,
  TrackRowStore,
  GROUND_CELLS,
} from '../../../../src/app/record/trackRowStore';

/** The doubles next to x (one ulp down and up). */
function neighbours(x: number): number[] {
  const b = new Float64Array([x]);
  const u = new BigInt64Array(b.buffer);
  const out: number[] = [];
  for (const d of [-1n, 1n]) {
    u[0] += d;
    out.push(b[0]);
    u[0] -= d;
  }
  return out;
}

/** Values where rounding is hard: halves at the cell's decimals and their neighbours, wrap edges. */
const hardValue = (digits: number) =>
  fc
    .tuple(fc.integer({ min: -36_000_000_000, max: 36_000_000_000 }), fc.integer({ min: 0, max: 2 }))
    .map(([k, which]) => {
      const half = (k + 0.5) / 10 ** digits;
      return which === 0 ? half : neighbours(half)[which - 1];
    });

const edgeValues = [
  0,
  -0,
  1e-9,
  -1e-9,
  359.9999995,
  ...neighbours(359.9999995),
  ...neighbours(-179.999999995),
  359.9999996,
  -179.999999995,
  -180,
  180,
  179.999999995,
  -180.000000004,
  360,
  -0.00005,
  0.00005,
  1e15,
  -1e15,
  1e21,
  1e300,
  Number.NaN,
  Infinity,
  -Infinity,
  Number.MIN_VALUE,
  2 ** 49 / 1e8,
  -(2 ** 49) / 1e8,
];

describe('trackRowStore cells', () => {
  it('the integer kept for a cell writes back as the CSV formatter writes the value', () => {
    for (const f of TRACK_CELLS) {
      const check = (x: number) => {
        const n = cellInt(x, f);
        // NaN (the row kept as text) only for a cell that is no plain decimal or too large to code
        const text = cellText(x, f);
        if (Number.isNaN(n))
          expect(
            !/^-?\d+\.\d+$/.test(text) || Math.abs(Number(text)) * 10 ** f.digits >= 2 ** 49 * 0.999,
          ).toBe(true);
        else expect(intText(n, f.digits)).toBe(cellText(x, f));
      };
      for (const x of edgeValues) check(x);
      fc.assert(
        fc.property(hardValue(f.digits), (x) => check(x)),
        { numRuns: 3000 },
      );
      fc.assert(
        fc.property(fc.double({ min: -400, max: 400, noNaN: true }), (x) => check(x)),
        { numRuns: 3000 },
      );
      fc.assert(
        fc.property(fc.double(), (x) => check(x)),
        { numRuns: 1000 },
      );
    }
  });

  it('rows come back as pushed, in order, after thinning too; a row that is no plain decimal stays text', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 10, maxLength: 10 }),
          {
            minLength: 1,
            maxLength: 60,
          },
        ),
        fc.integer({ min: 0, max: 3 }),
        (rows, thinnings) => {
          const store = new TrackRowStore(GROUND_CELLS);
          const texts = rows.map((r, k) => {
            const cells = r.map((x, j) => cellText(x, TRACK_CELLS[j]));
            return { step: 7 + 20 * k, line: cells.join(',') };
          });
          rows.forEach((r, k) => expect(store.push(texts[k].step, r)).toBe(true));
          let kept = texts;
          for (let t = 0; t < thinnings; t++) {
            store.dropEveryOther();
            kept = kept.filter((_, k) => k % 2 === 0);
          }
          const back: { step: number; line: string }[] = [];
          store.forEach((step, row) =>
            back.push({
              step,
              line: TRACK_CELLS.slice(0, GROUND_CELLS)
                .map((f, j) => intText(row[j + 1], f.digits))
                .join(','),
            }),
          );
          expect(back).toEqual(kept);
          expect(store.count).toBe(kept.length);
        },
      ),
      { numRuns: 300 },
    );
    const store = new TrackRowStore(GROUND_CELLS);
    expect(store.push(0, [1, 2, 3, 4, 5, 6, 7, 8, 9, 10])).toBe(true);
    expect(store.push(20, [1, Number.NaN, 3, 4, 5, 6, 7, 8, 9, 10])).toBe(false);
    store.keepText(20, 'the row as text');
    expect(store.textAt(20)).toBe('the row as text');
    expect(store.textAt(0)).toBeUndefined();
  });

  it('a ship under way takes a few bytes a row, not a string of ~110 characters', () => {
    // 1 h at 1 s of a ship turning at varying rate: smooth values, as a recorded run gives
    const store = new TrackRowStore(GROUND_CELLS);
    for (let t = 0; t <= 3600; t++) {
      const psi = 0.3 * t + 20 * Math.sin(t / 300);
      store.push(t * 20, [
        51.9 + 7e-5 * Math.sin(t / 200),
        1.4 + 1e-4 * t,
        8 * t * Math.cos(t / 500),
        8 * t * Math.sin(t / 500),
        ((psi % 360) + 360) % 360,
        0.3 + (20 / 300) * Math.cos(t / 300),
        10 * Math.sin(t / 60),
        15.5,
        15.5 + 0.1 * Math.sin(t / 50),
        (((psi + 2) % 360) + 360) % 360,
      ]);
    }
    expect(store.byteSize / store.count).toBeLessThan(30);
  });
});
