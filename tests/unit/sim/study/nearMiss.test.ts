/**
 * Near-miss counting against a brute force over every pair and every 1 s sample: random straight
 * tracks (fast-check) and a real run's 1 s track CSV.
 */
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadScenario } from '../../../../src/io/scenario';
import { runTrackCsv } from '../../../../src/io/trackCsv';
import { relativeNE } from '../../../../src/sim/traffic/cpa';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { countNearMissesBruteForce, NearMissCounter } from '../../../../src/sim/study/nearMiss';
import { EARTH_RADIUS_M } from '../../../../src/geo/spherical';
import { degToRad } from '../../../../src/units/units';

const rel = new Float64Array(2);
const separation = (latA: number, lngA: number, latB: number, lngB: number) => {
  relativeNE(latA, lngA, latB, lngB, rel);
  return Math.hypot(rel[0], rel[1]);
};

/** Feeds positions sample by sample (lat, lng in rad per ship) to a counter; its counts. */
function counted(lat: number[][], lng: number[][], thresholdsM: number[]): number[] {
  const counter = new NearMissCounter(thresholdsM);
  const kin = new ShipKinematics();
  for (let s = 0; s < lat.length; s++) {
    kin.resize(lat[s].length);
    for (let i = 0; i < lat[s].length; i++)
      kin.set(i, {
        latRad: lat[s][i],
        lngRad: lng[s][i],
        vNorth: 0,
        vEast: 0,
        headingRad: 0,
        lengthM: 100,
        breadthM: 16,
      });
    counter.check(kin, s);
  }
  return counter.counts;
}

describe('NearMissCounter', () => {
  it('counts a pair once per encounter and again only after it opened past 1.5 d', () => {
    // ship 1 east of ship 0 at these ranges, m, one sample a second
    const ranges = [3000, 1500, 900, 1100, 950, 1400, 900, 1600, 2000, 800, 700, 3000];
    const lat0 = degToRad(1.2);
    const lat = ranges.map(() => [lat0, lat0]);
    const lng = ranges.map((r) => [0, r / (EARTH_RADIUS_M * Math.cos(lat0))]);
    // d = 1000: below at 900 (1), hovers below 1.5 km, opens at 1600, below again at 800 (2)
    // d = 2000: below at 1500 (1), never past 3 km until the last sample
    expect(counted(lat, lng, [1000, 2000])).toEqual([2, 1]);
  });

  it('refuses no thresholds and a threshold ≤ 0', () => {
    expect(() => new NearMissCounter([])).toThrow(/at least one/);
    expect(() => new NearMissCounter([926, 0])).toThrow(/nearMissM/);
  });

  it('agrees with a brute force over every pair and sample (random straight tracks)', () => {
    const ship = fc.record({
      northM: fc.double({ min: -4000, max: 4000, noNaN: true }),
      eastM: fc.double({ min: -4000, max: 4000, noNaN: true }),
      vNorth: fc.double({ min: -12, max: 12, noNaN: true }),
      vEast: fc.double({ min: -12, max: 12, noNaN: true }),
      // a gentle weave, so pairs close and open more than once
      weaveM: fc.double({ min: 0, max: 800, noNaN: true }),
      periodS: fc.integer({ min: 20, max: 200 }),
    });
    fc.assert(
      fc.property(
        fc.array(ship, { minLength: 2, maxLength: 7 }),
        fc.integer({ min: 30, max: 400 }),
        fc.uniqueArray(fc.integer({ min: 50, max: 2500 }), { minLength: 1, maxLength: 3 }),
        fc.double({ min: -60, max: 60, noNaN: true }),
        (ships, samples, thresholdsM, latDeg) => {
          const lat0 = degToRad(latDeg);
          const lat: number[][] = [];
          const lng: number[][] = [];
          for (let s = 0; s < samples; s++) {
            lat.push([]);
            lng.push([]);
            for (const p of ships) {
              const n = p.northM + p.vNorth * s;
              const e = p.eastM + p.vEast * s + p.weaveM * Math.sin((2 * Math.PI * s) / p.periodS);
              lat[s].push(lat0 + n / EARTH_RADIUS_M);
              lng[s].push(e / (EARTH_RADIUS_M * Math.cos(lat0)));
            }
          }
          const brute = countNearMissesBruteForce(
            samples,
            ships.length,
            (s, i, j) => separation(lat[s][i], lng[s][i], lat[s][j], lng[s][j]),
            thresholdsM,
          );
          expect(counted(lat, lng, thresholdsM)).toEqual(brute);
        },
      ),
      { numRuns: 150 },
    );
  });

  it("agrees with a brute force over a real run's 1 s track CSV", () => {
    const scenario = loadScenario(readFileSync('examples/encounter-crossing.json', 'utf8'));
    const lines: string[] = [];
    const counter = new NearMissCounter([926, 1852, 5000]);
    const kin = new ShipKinematics();
    const dtS = scenario.dtS;
    const every = Math.round(1 / dtS);
    runTrackCsv(scenario, scenario.durationS ?? 2000, 1, (l) => lines.push(l), {
      afterStep: (w) => {
        if (w.stepCount % every !== 0) return;
        kin.readWorld(w);
        counter.check(kin, w.tS);
      },
    });
    const [header, ...rows] = lines;
    const col = header.split(',');
    const [ti, la, ln] = ['t_s', 'lat_deg', 'lng_deg'].map((c) => col.indexOf(c));
    const byTime = new Map<string, [number, number][]>();
    for (const r of rows) {
      const c = r.split(',');
      const at = byTime.get(c[ti]) ?? [];
      at.push([degToRad(Number(c[la])), degToRad(Number(c[ln]))]);
      byTime.set(c[ti], at);
    }
    const samples = [...byTime.values()];
    const brute = countNearMissesBruteForce(
      samples.length,
      samples[0].length,
      (s, i, j) => separation(samples[s][i][0], samples[s][i][1], samples[s][j][0], samples[s][j][1]),
      [926, 1852, 5000],
    );
    expect(brute.some((c) => c > 0)).toBe(true);
    expect(counter.counts).toEqual(brute);
  });
});
