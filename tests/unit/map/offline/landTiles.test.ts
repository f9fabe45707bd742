import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Topology } from 'topojson-specification';
import { coastlineRuns, ringArea, touchesCut, wrapCopies } from '../../../../src/geo/coastline/antimeridian';
import { landPolygons } from '../../../../src/geo/coastline/landTopology';
import {
  COAST,
  FILL,
  FILL_AND_COAST,
  PIECE_STRIDE,
  clipRing,
  clipRun,
  pieceKind,
  pieceLatLngs,
  tileLand,
} from '../../../../src/map/offline/landTiles';

const length = (run: readonly (readonly number[])[]) => {
  let s = 0;
  for (let i = 1; i < run.length; i++) s += Math.hypot(run[i][0] - run[i - 1][0], run[i][1] - run[i - 1][1]);
  return s;
};

describe('clipRing / clipRun', () => {
  it('clips a square to a rectangle (area of the overlap)', () => {
    const sq = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    expect(Math.abs(ringArea(clipRing(sq, { west: 5, south: -5, east: 15, north: 5 })))).toBeCloseTo(25, 9);
    expect(clipRing(sq, { west: 20, south: 20, east: 30, north: 30 })).toEqual([]);
  });

  it('clips a polyline to the runs inside the box', () => {
    const box = { west: 0, south: 0, east: 10, north: 10 };
    expect(
      clipRun(
        [
          [-5, 5],
          [15, 5],
        ],
        box,
      ),
    ).toEqual([
      [
        [0, 5],
        [10, 5],
      ],
    ]);
    // Wholly inside: one run, unchanged.
    const inside = [
      [1, 1],
      [2, 2],
      [3, 1],
    ];
    expect(clipRun(inside, box)).toEqual([inside]);
    // In, out, in again: two runs.
    const runs = clipRun(
      [
        [2, 2],
        [2, 20],
        [8, 20],
        [8, 2],
      ],
      box,
    );
    expect(runs).toEqual([
      [
        [2, 2],
        [2, 10],
      ],
      [
        [8, 10],
        [8, 2],
      ],
    ]);
  });
});

describe('tileLand on land-50m', () => {
  const polys = landPolygons(
    JSON.parse(readFileSync('node_modules/world-atlas/land-50m.json', 'utf8')) as Topology,
  );
  const all = [...polys, ...wrapCopies(polys)];
  const land = tileLand(polys, 10);

  it('keeps every piece within one cell (fills within the small overlap)', () => {
    for (let i = 0; i < land.pieceCount; i++) {
      const [, , , w, s, e, n] = land.pieces.subarray(i * PIECE_STRIDE, (i + 1) * PIECE_STRIDE);
      if (pieceKind(land, i) === FILL_AND_COAST) continue;
      const cx = Math.floor((w + e) / 2 / 10);
      const cy = Math.floor((s + n) / 2 / 10);
      expect(w).toBeGreaterThanOrEqual(cx * 10 - 0.021);
      expect(e).toBeLessThanOrEqual(cx * 10 + 10.021);
      expect(s).toBeGreaterThanOrEqual(cy * 10 - 0.021);
      expect(n).toBeLessThanOrEqual(cy * 10 + 10.021);
    }
  });

  it('keeps the land area and the coastline length (to the fills’ overlap and edges along cell lines)', () => {
    let areaIn = 0;
    let coastIn = 0;
    for (const p of all) {
      for (const r of p) areaIn += Math.abs(ringArea(r)) * (r === p[0] ? 1 : -1);
      for (const run of touchesCut(p) ? coastlineRuns(p) : p) coastIn += length(run);
    }
    let areaOut = 0;
    let coastOut = 0;
    for (let i = 0; i < land.pieceCount; i++) {
      const kind = pieceKind(land, i);
      const rings = pieceLatLngs(land, i).map((r) => r.map(([lat, lng]) => [lng, lat]));
      if (kind !== COAST) rings.forEach((r, k) => (areaOut += Math.abs(ringArea(r)) * (k === 0 ? 1 : -1)));
      if (kind === FILL_AND_COAST) for (const r of rings) coastOut += length([...r, r[0]]);
      if (kind === COAST) for (const r of rings) coastOut += length(r);
    }
    // A coast edge lying on a cell line belongs to both cells (drawn twice, harmlessly).
    expect(coastOut / coastIn).toBeGreaterThanOrEqual(1 - 1e-9);
    expect(coastOut / coastIn).toBeLessThan(1.001);
    expect(areaOut / areaIn).toBeGreaterThan(1);
    expect(areaOut / areaIn).toBeLessThan(1.01);
    expect(land.pieceCount).toBeGreaterThan(polys.length);
    expect(
      [FILL, COAST].every((k) =>
        Array.from({ length: land.pieceCount }, (_, i) => pieceKind(land, i)).includes(k as 1 | 2),
      ),
    ).toBe(true);
  });
});
