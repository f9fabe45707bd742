import { describe, expect, it } from 'vitest';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { MAX_SHIP_STEPS } from '../../../src/io/scenarioLimits';

const SLOW = 60_000;
const dir = mkdtempSync(join(tmpdir(), 'mts-cli-limits-'));
const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

function scenarioFile(name: string, patch: Record<string, unknown>): string {
  const file = join(dir, name);
  writeFileSync(file, JSON.stringify({ ...example, ...patch }));
  return file;
}

describe('simulate CLI: no endless run, streamed, interruptible', () => {
  it(
    'refuses a run above the ship-step limit with the numbers, and writes nothing',
    () => {
      const file = scenarioFile('long.json', { durationS: 1e7 });
      const out = join(dir, 'long.csv');
      const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/simulate.ts', file, '--out', out], {
        encoding: 'utf8',
      });
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(
        `simulate: durationS: 10000000 s at dtS = 0.05 s is 2.00e8 steps × 1 ship(s) = 2.00e8 ship-steps, more than the limit of ${(MAX_SHIP_STEPS / 1e7).toFixed(2)}e7`,
      );
      expect(r.stderr).toContain('--allow-long');
      expect(existsSync(out) || existsSync(`${out}.partial`)).toBe(false);
    },
    SLOW,
  );

  it(
    '--allow-long runs it, streaming rows and progress with an estimate; Ctrl-C stops it and says where',
    async () => {
      const file = scenarioFile('long2.json', { durationS: 1e7 });
      // node itself (not through npx), so the SIGINT reaches the simulator as a terminal's Ctrl-C does.
      const child = spawn(process.execPath, [
        '--import',
        'tsx',
        'src/cli/simulate.ts',
        file,
        '--allow-long',
        '--every',
        '10',
      ]);
      let stdout = '';
      let stderr = '';
      child.stdout.on('data', (d) => (stdout += d));
      child.stderr.on('data', (d) => (stderr += d));
      const exited = new Promise<number | null>((res) => child.on('exit', (code) => res(code)));
      // Wait (polling) for the first progress line: rows are already out before the run ends.
      for (let i = 0; i < 400 && !/% \(t = /.test(stderr); i++) await new Promise((r) => setTimeout(r, 100));
      expect(stderr).toMatch(/simulate: --allow-long: 2\.00e\+8 ship-steps/);
      expect(stderr).toMatch(/simulate: \d+\.\d% \(t = \d+ of 10000000 s\), \d+ s so far, about \d+ s left/);
      expect(stdout.split('\n').length).toBeGreaterThan(100);
      child.kill('SIGINT');
      expect(await exited).toBe(130);
      expect(stderr).toMatch(/simulate: interrupted at t = \d+\.\d{3} s of 10000000 s/);
    },
    SLOW,
  );
});
