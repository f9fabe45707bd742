import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { TRACK_CSV_HEADER, trackCsvRow } from '../../../src/io/trackCsv';
import type { ShipSnapshot } from '../../../src/sim/ship';

// Each case spawns tsx (≈1 s each on a loaded machine): well past Vitest's 5 s default.
const SLOW = 60_000;

const dir = mkdtempSync(join(tmpdir(), 'mts-cli-'));
function simulate(...args: string[]) {
  return spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/simulate.ts', ...args], {
    encoding: 'utf8',
  });
}

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

describe('simulate CLI', () => {
  it(
    'reproduces the closed-form heading of a 35° turn within 0.01° over 1000 s (instantaneous rudder)',
    () => {
      const s = structuredClone(example);
      s.ships[0].rudder.rateDegPerS = 1e9; // effectively instantaneous
      const file = join(dir, 'instant.json');
      writeFileSync(file, JSON.stringify(s));
      const out = join(dir, 'instant.csv');
      const r = simulate(file, '--out', out, '--every', '1');
      expect(r.status, r.stderr).toBe(0);
      const lines = readFileSync(out, 'utf8').trim().split('\n');
      expect(lines[0]).toBe(TRACK_CSV_HEADER);
      expect(lines.length).toBe(1 + 1001); // t = 0 … 1000 inclusive
      const U = (15.5 * 1852) / 3600;
      const K = (1.4 * U) / 320;
      const T = (2.9 * 320) / U;
      const d = (35 * Math.PI) / 180;
      let maxErr = 0;
      for (const line of lines.slice(1)) {
        const [t, , , , , , heading, rot] = line.split(',').map(Number);
        const psi = (K * d * (t - T * (1 - Math.exp(-t / T))) * 180) / Math.PI;
        const err = Math.abs(((heading - (psi % 360) + 540) % 360) - 180);
        maxErr = Math.max(maxErr, err);
        const r = (K * d * (1 - Math.exp(-t / T)) * 180) / Math.PI;
        expect(Math.abs(rot - r)).toBeLessThan(1e-5);
      }
      expect(maxErr).toBeLessThan(0.01);
    },
    SLOW,
  );

  it(
    'writes to stdout without --out, one row per ship per --every seconds',
    () => {
      const r = simulate('examples/vlcc-35-turn.json', '--every', '250');
      expect(r.status, r.stderr).toBe(0);
      const rows = r.stdout.trim().split('\n');
      expect(rows.map((l) => l.split(',')[0])).toEqual([
        't_s',
        '0.000',
        '250.000',
        '500.000',
        '750.000',
        '1000.000',
      ]);
      // the rudder ramps at 1.76 °/s: 35° reached at ~19.9 s, held afterwards
      expect(rows[2].split(',')[8]).toBe('35.0000');
    },
    SLOW,
  );

  it(
    'bad scenario, missing file and bad flags: message on stderr, exit 2, nothing written',
    () => {
      const bad = structuredClone(example);
      bad.ships[0].speedKn = 0;
      const file = join(dir, 'bad.json');
      writeFileSync(file, JSON.stringify(bad));
      const out = join(dir, 'never.csv');
      let r = simulate(file, '--out', out);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(
        'ships[0].speedKn: must be ≥ 0.1 kn (a ship slower than that does not answer its rudder) (got 0)',
      );
      expect(existsSync(out)).toBe(false);
      r = simulate(join(dir, 'missing.json'));
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/cannot read .*missing\.json: ENOENT/);
      r = simulate('examples/vlcc-35-turn.json', '--every', '0.07');
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('--every: must be a positive multiple of dtS');
      expect(r.stdout).toBe('');
      r = simulate('examples/vlcc-35-turn.json', '--frobnicate');
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('unknown flag --frobnicate');
    },
    SLOW,
  );

  it('never prints the excluded end of a range after rounding (heading 360, longitude −180, −0)', () => {
    const base = {
      index: 0,
      name: 'a',
      modelType: 'nomoto',
      tS: 0,
      latDeg: 0,
      courseDeg: 0,
      rotDegPerS: 0,
      rudderDeg: 0,
      rudderCommandDeg: 0,
      speedKn: 1,
      driftDeg: 0,
      distanceRunM: 0,
      lengthM: 1,
      breadthM: 1,
    };
    const row = trackCsvRow({
      ...base,
      lngDeg: -179.999999999,
      northM: -0.0001,
      eastM: 0,
      headingDeg: 359.9999999,
    } as ShipSnapshot).split(',');
    expect(row[3]).toBe('180.00000000');
    expect(row[4]).toBe('0.000');
    expect(row[6]).toBe('0.000000');
  });
});
