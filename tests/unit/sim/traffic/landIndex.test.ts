/**
 * The land index on the bundled coastline (world-atlas land-10m, decoded and cut as the offline map
 * does): point queries equal brute-force even-odd over every polygon edge (fast-check, in coastal
 * regions and across the antimeridian); a hull across 180°; grounding on a known stretch of coast —
 * the Dutch North Sea coast at Zandvoort (52.37°N, beach at ≈ 4.53°E), approached from the west.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import fc from 'fast-check';
import type { Topology } from 'topojson-specification';
import { beforeAll, describe, expect, it } from 'vitest';

import { landPolygons } from '../../../../src/geo/coastline/landTopology';
import type { PlanarPolygon } from '../../../../src/geo/coastline/antimeridian';
import { LandIndex } from '../../../../src/sim/traffic/landIndex';
import { hullMeetsLand } from '../../../../src/sim/traffic/grounding';
import { EncounterMonitor } from '../../../../src/sim/traffic/encounters';
import { NomotoModel } from '../../../../src/sim/nomoto';
import { degToRad, knToMps } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world';
import { distanceRad } from '../../../../src/geo/spherical';

const R = Math.PI / 180;
let polys: PlanarPolygon[];
let land: LandIndex;

beforeAll(() => {
  const file = createRequire(import.meta.url).resolve('world-atlas/land-10m.json');
  polys = landPolygons(JSON.parse(readFileSync(file, 'utf8')) as Topology);
  land = new LandIndex(polys);
});

/** Every edge (degrees) whose latitude span overlaps [south, north]: all a westward ray can cross. */
function edgesInBand(south: number, north: number): number[][] {
  const out: number[][] = [];
  for (const p of polys)
    for (const ring of p)
      for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
        const [xi, yi] = ring[i];
        const [xj, yj] = ring[j];
        if (Math.max(yi, yj) >= south && Math.min(yi, yj) <= north) out.push([xi, yi, xj, yj]);
      }
  return out;
}

/** Even-odd along a westward ray over the given edges: the slow reference. */
function bruteContains(edges: readonly number[][], lngDeg: number, latDeg: number): boolean {
  let inside = false;
  for (const [xi, yi, xj, yj] of edges)
    if (yi > latDeg !== yj > latDeg && lngDeg < ((xj - xi) * (latDeg - yi)) / (yj - yi) + xi)
      inside = !inside;
  return inside;
}

describe('LandIndex.containsPoint', () => {
  it('equals brute-force even-odd over all land-10m edges (coastal regions, the antimeridian)', () => {
    const regions: [number, number, number, number][] = [
      // [south, west, north, east] degrees
      [1.0, 103.5, 1.5, 104.3], // Singapore Strait
      [59.5, 4.8, 61.5, 7.5], // Norwegian fjords
      [-17.5, 177, -15.5, 180], // Fiji, west of 180
      [-17.5, -180, -15.5, -178], // Fiji, east of 180
      [70.5, 178, 71.7, 180], // Wrangel Island
      [-80, -180, -60, 180], // Antarctica
      [52, 3.5, 53, 5.5], // Dutch coast
    ];
    const bands = regions.map(([south, , north]) => edgesInBand(south, north));
    fc.assert(
      // uniform fractions (fc.double crowds near 0: points would pile up in a corner of each region)
      fc.property(
        fc.integer({ min: 0, max: regions.length - 1 }),
        fc.integer({ min: 0, max: 1_000_000 }).map((k) => k / 1_000_000),
        fc.integer({ min: 0, max: 1_000_000 }).map((k) => k / 1_000_000),
        (r, a, b) => {
          const [s, w, n, e] = regions[r];
          const lat = s + a * (n - s);
          const lng = w + b * (e - w);
          expect(land.containsPoint(lat * R, lng * R)).toBe(bruteContains(bands[r], lng, lat));
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('knows land from sea at a few places everyone knows', () => {
    expect(land.containsPoint(48.8566 * R, 2.3522 * R)).toBe(true); // Paris
    expect(land.containsPoint(1.35 * R, 103.82 * R)).toBe(true); // Singapore island
    expect(land.containsPoint(1.2 * R, 103.85 * R)).toBe(false); // Singapore Strait
    expect(land.containsPoint(30 * R, -40 * R)).toBe(false); // mid-Atlantic
    expect(land.containsPoint(-85 * R, 0)).toBe(true); // Antarctica
  });

  it('fromParts(toParts()) (the page hands the built index between workers) answers exactly as the original', () => {
    const copy = LandIndex.fromParts(land.toParts());
    expect(copy.edgeCount).toBe(land.edgeCount);
    fc.assert(
      fc.property(
        fc.double({ min: -89, max: 89, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        (lat, lng) => copy.containsPoint(lat * R, lng * R) === land.containsPoint(lat * R, lng * R),
      ),
      { numRuns: 2000, seed: 9 },
    );
    expect(hullMeetsLand(copy, 52.37 * R, 4.6 * R, 0, 100, 16)).toBe(true);
  });
});

describe('hull outline and land', () => {
  it('a hull across the antimeridian on Wrangel Island meets land; one at sea on 180° does not', () => {
    expect(hullMeetsLand(land, 71.2 * R, 179.9995 * R, 90 * R, 200, 30)).toBe(true);
    expect(hullMeetsLand(land, 0, 179.9995 * R, 90 * R, 200, 30)).toBe(false);
    expect(hullMeetsLand(land, 0, -179.9995 * R, 270 * R, 200, 30)).toBe(false);
  });

  it('grounding on the Dutch coast at Zandvoort: when the stem reaches the coastline (closed form)', () => {
    const latDeg = 52.37;
    // the coastline where the ship's track (the parallel, to ~3 m over 6 km) meets it, from the raw edges
    const crossings: number[] = [];
    for (const p of polys)
      for (const ring of p)
        for (let i = 1; i < ring.length; i++) {
          const [x1, y1] = ring[i - 1];
          const [x2, y2] = ring[i];
          if (y1 > latDeg !== y2 > latDeg) {
            const x = x1 + ((latDeg - y1) * (x2 - x1)) / (y2 - y1);
            if (x > 4.3 && x < 4.8) crossings.push(x);
          }
        }
    const coastLngDeg = Math.min(...crossings);
    expect(coastLngDeg).toBeGreaterThan(4.5); // Zandvoort beach is at ≈ 4.53°E
    expect(coastLngDeg).toBeLessThan(4.56);

    const L = 100;
    const B = 10; // slender: the first contact is at the stem to within B/2·tan(coast angle)
    const U = knToMps(10);
    const startLng = 4.45;
    const dtS = 0.05;
    const world = new World({ dtS });
    world.addShip({
      name: 'Coaster',
      model: new NomotoModel({ kPrime: 2, tPrime: 2, lengthM: L, speedMps: U }),
      lengthM: L,
      breadthM: B,
      start: { latRad: latDeg * R, lngRad: startLng * R, headingRad: degToRad(90) },
      rudder: { rateRadPerS: degToRad(2.5), maxRad: degToRad(35) },
      rudderCommands: [],
    });
    const mon = new EncounterMonitor({ checkEveryS: dtS }, { land });
    const tStem = (distanceRad(latDeg * R, startLng * R, latDeg * R, coastLngDeg * R) - L / 2) / U;
    mon.afterStep(world);
    expect(mon.log).toHaveLength(0); // starts at sea
    while (world.tS < tStem + 60) {
      world.step();
      mon.afterStep(world);
    }
    const g = mon.log.filter((e) => e.kind === 'grounding');
    expect(g).toHaveLength(1); // once, while it stays aground
    expect(g[0].ship).toBe(0);
    expect(g[0].other).toBeNull();
    expect(Math.abs(g[0].tS - tStem)).toBeLessThan(1); // ≈ 0.3 s at 5 m/s for the coast's slant over B/2
  });

  it('setLand (the page: the coastline arrives after the run started): a ship already aground is reported at the next check, once', () => {
    const world = new World({ dtS: 0.05 });
    world.addShip({
      name: 'Dune',
      model: new NomotoModel({ kPrime: 2, tPrime: 2, lengthM: 100, speedMps: 1 }),
      lengthM: 100,
      breadthM: 16,
      start: { latRad: 52.37 * R, lngRad: 4.6 * R, headingRad: 0 },
      rudder: { rateRadPerS: degToRad(2.5), maxRad: degToRad(35) },
      rudderCommands: [],
    });
    const mon = new EncounterMonitor({}, { recordPairs: false });
    mon.update(world);
    expect(mon.log).toHaveLength(0); // no coastline yet
    mon.setLand(land);
    world.step();
    mon.update(world);
    world.step();
    mon.update(world);
    expect(mon.log.map((e) => [e.kind, e.ship])).toEqual([['grounding', 0]]);
    expect(mon.pairs().count).toBe(0);
  });
});
