import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { TRACK_CSV_HEADER } from '../../../src/io/trackCsv';

// Spawns tsx (≈1 s on a loaded machine, the run itself a few more): past Vitest's 5 s default.
const SLOW = 60_000;
const R = 6378137;

describe('simulate CLI over the pole', () => {
  it(
    'a ship sailing north from 88.99° at 60 kn passes the pole: latitude falls again, longitude and heading flip',
    () => {
      const dir = mkdtempSync(join(tmpdir(), 'mts-pole-'));
      const file = join(dir, 'north.json');
      writeFileSync(
        file,
        JSON.stringify({
          version: 1,
          name: 'north over the pole',
          dtS: 0.05,
          durationS: 8000,
          ships: [
            {
              name: 'Fast',
              model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
              lengthM: 100,
              breadthM: 20,
              speedKn: 60,
              rudder: { rateDegPerS: 2.3, maxDeg: 35 },
              start: { latDeg: 88.99, lngDeg: 10, headingDeg: 0 },
              rudderCommands: [],
            },
          ],
        }),
      );
      const out = join(dir, 'north.csv');
      const r = spawnSync('npx', ['tsx', 'src/cli/simulate.ts', file, '--out', out, '--every', '1000'], {
        encoding: 'utf8',
      });
      expect(r.status, r.stderr).toBe(0);
      const lines = readFileSync(out, 'utf8').trim().split('\n');
      expect(lines[0]).toBe(TRACK_CSV_HEADER);
      const U = (60 * 1852) / 3600;
      const rows = lines.slice(1).map((l) => l.split(','));
      expect(rows.map((c) => Number(c[0]))).toEqual([0, 1000, 2000, 3000, 4000, 5000, 6000, 7000, 8000]);
      for (const c of rows) {
        const [t, lat, lng, north, , heading, , , speed] = [0, 2, 3, 4, 5, 6, 7, 8, 9].map((k) =>
          Number(c[k]),
        );
        const reach = 88.99 + ((U * t) / R) * (180 / Math.PI);
        const past = reach > 90;
        expect(lat).toBeCloseTo(past ? 180 - reach : reach, 6);
        expect(lng).toBe(past ? -170 : 10);
        expect(heading).toBe(past ? 180 : 0);
        expect(speed).toBe(60);
        // north_m: the sum of the local north moves, so it runs back with the latitude past the pole
        expect(Math.abs(north - R * (lat - 88.99) * (Math.PI / 180))).toBeLessThan(2 * U * 0.05);
      }
      // at 8 000 s she is back below where she started, on the far meridian
      expect(Number(rows[8][2])).toBeLessThan(88.99);
    },
    SLOW,
  );
});
