import { readFileSync } from 'node:fs';
import { geoArea } from 'd3-geo';
import { describe, expect, it } from 'vitest';
import type { Topology } from 'topojson-specification';

import {
  coastlineRuns,
  cutPolygon,
  lngExtent,
  ringArea,
  touchesCut,
  wrapCopies,
  type PlanarPolygon,
} from '../../../../src/geo/coastline/antimeridian';
import { landPolygons } from '../../../../src/geo/coastline/landTopology';

/** A d3-wound (clockwise in lng/lat) rectangle ring from west to east (east may be < west across 180°). */
function rect(west: number, south: number, east: number, north: number): number[][] {
  const e = east < west ? east + 360 : east;
  const ring: number[][] = [];
  // densify the long edges so the ring follows parallels closely
  ring.push([west, south]);
  ring.push([west, north]);
  for (let x = west + 0.5; x < e; x += 0.5) ring.push([x > 180 ? x - 360 : x, north]);
  ring.push([east, north]);
  ring.push([east, south]);
  for (let x = e - 0.5; x > west; x -= 0.5) ring.push([x > 180 ? x - 360 : x, south]);
  ring.push([west, south]);
  return ring;
}

function span(p: PlanarPolygon): number {
  const [a, b] = lngExtent(p);
  return b - a;
}

const area = (ps: PlanarPolygon[]) =>
  ps.reduce(
    (s, p) => s + Math.abs(ringArea(p[0])) - p.slice(1).reduce((h, r) => h + Math.abs(ringArea(r)), 0),
    0,
  );

describe('antimeridian cut', () => {
  it('a Fiji-like island across 180° becomes two pieces, none spanning more than 180°', () => {
    const ps = cutPolygon([rect(179.2, -16.9, -179.6, -16.1)]);
    expect(ps.length).toBe(2);
    for (const p of ps) {
      expect(span(p)).toBeLessThan(180);
      for (const ring of p) for (const [x] of ring) expect(Math.abs(x)).toBeLessThanOrEqual(180);
    }
    expect(area(ps)).toBeCloseTo(1.2 * 0.8, 1);
  });

  it('a Chukotka-like peninsula across 180° is cut into a western and an eastern part', () => {
    const ps = cutPolygon([rect(170, 64, -170, 70)]);
    expect(ps.length).toBe(2);
    const extents = ps.map(lngExtent).sort((a, b) => a[0] - b[0]);
    expect(extents[0][0]).toBeCloseTo(-180, 6);
    expect(extents[0][1]).toBeCloseTo(-170, 6);
    expect(extents[1][0]).toBeCloseTo(170, 6);
    expect(extents[1][1]).toBeCloseTo(180, 6);
    for (const p of ps) expect(span(p)).toBeLessThan(180);
  });

  it('leaves a polygon away from 180° whole', () => {
    const ps = cutPolygon([rect(88, 21, 92, 23)]);
    expect(ps.length).toBe(1);
    expect(area(ps)).toBeCloseTo(8, 1);
  });

  it('rewinds a polygon wound the wrong way (area > half the sphere) instead of drawing the world', () => {
    const wrong = rect(10, 10, 11, 11).slice().reverse();
    expect(geoArea({ type: 'Polygon', coordinates: [wrong] })).toBeGreaterThan(2 * Math.PI);
    const ps = cutPolygon([wrong]);
    expect(ps.length).toBe(1);
    expect(area(ps)).toBeCloseTo(1, 1);
  });

  it('keeps a hole with its island when the island is cut', () => {
    const outer = rect(178, -20, -178, -16);
    const hole = rect(178.5, -19, 179.5, -17).slice().reverse();
    const ps = cutPolygon([outer, hole]);
    expect(ps.length).toBe(2);
    const west = ps.find((p) => lngExtent(p)[0] > 0)!;
    expect(west.length).toBe(2);
    expect(area(ps)).toBeCloseTo(16 - 2, 0);
  });

  it('the coastline of a cut island leaves out the cut edge along 180°', () => {
    const ps = cutPolygon([rect(179.2, -16.9, -179.6, -16.1)]);
    for (const p of ps) {
      expect(touchesCut(p)).toBe(true);
      const runs = coastlineRuns(p);
      expect(runs.length).toBeGreaterThan(0);
      for (const run of runs)
        for (let i = 1; i < run.length; i++)
          expect(Math.abs(run[i][0]) === 180 && Math.abs(run[i - 1][0]) === 180).toBe(false);
    }
    expect(touchesCut(cutPolygon([rect(88, 21, 92, 23)])[0])).toBe(false);
  });

  it('wrapCopies repeats polygons near 180° on the other side', () => {
    const ps = cutPolygon([rect(170, 64, -170, 70)]);
    const copies = wrapCopies(ps);
    const ext = copies.map(lngExtent).sort((a, b) => a[0] - b[0]);
    expect(ext[0][0]).toBeCloseTo(-190, 6); // western part shifted −360
    expect(ext[1][1]).toBeCloseTo(190, 6); // eastern part shifted +360
  });
});

describe('Natural Earth land-110m and land-50m after the cut', () => {
  for (const res of ['110m', '50m']) {
    it(`${res}: no ring edge jumps across the map except the closure along a pole`, () => {
      const topo = JSON.parse(readFileSync(`node_modules/world-atlas/land-${res}.json`, 'utf8')) as Topology;
      const ps = landPolygons(topo);
      expect(ps.length).toBeGreaterThan(100);
      let wide = 0;
      for (const p of ps) {
        if (span(p) > 180) wide++;
        for (const ring of p) {
          for (let i = 1; i < ring.length; i++) {
            const [x0, y0] = ring[i - 1];
            const [x1, y1] = ring[i];
            if (Math.abs(x1 - x0) > 180) {
              expect(Math.abs(y0)).toBeCloseTo(90, 6);
              expect(Math.abs(y1)).toBeCloseTo(90, 6);
            }
          }
        }
      }
      // Only a polygon that surrounds a pole (Antarctica) may span the whole width;
      // Eurasia reaches from Portugal to 180°, just over 180° of longitude.
      expect(wide).toBeLessThanOrEqual(2);
      const antarctica = ps.filter((p) => span(p) > 359);
      expect(antarctica.length).toBe(1);
      expect(Math.min(...antarctica[0][0].map(([, y]) => y))).toBeLessThan(-89.9);
    });
  }
});
