/**
 * The study command end to end on a small study (a dozen ships, ten minutes, three runs, two
 * variants): the same bytes on one worker thread and on two, the same bytes after an interrupted
 * study is rerun, the runs being simulate's runs, and bad study files refused naming the field.
 */
import { getIssues } from '@placemarkio/check-geojson';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { STUDY_OWN_SHIP } from '../io/study/studyFixtures';

const SLOW = 120_000;
const dir = mkdtempSync(join(tmpdir(), 'mts-study-'));
const OUTPUTS = ['summary.json', 'runs.csv', 'events.csv', 'density.geojson', 'report.html'];

const scenario = {
  version: 1,
  dtS: 0.5,
  traffic: {
    seed: 1,
    count: 12,
    area: { south: 6.0, west: 109.0, north: 6.06, east: 109.06 },
    speedKn: { min: 10, max: 16 },
    // with a lookout, so the events hold avoidance decisions too (merged as simulate merges them)
    avoidance: { rules: 'colreg' },
  },
  ships: [STUDY_OWN_SHIP],
};
const study = {
  version: 1,
  name: 'Small test study',
  scenario,
  runs: 3,
  firstSeed: 5,
  durationS: 600,
  variants: [{ name: 'today' }, { name: 'more', traffic: { count: 18 } }],
  nearMissM: [926, 1852],
  gridM: 1000,
};

function write(name: string, data: unknown): string {
  const p = join(dir, name);
  writeFileSync(p, typeof data === 'string' ? data : JSON.stringify(data));
  return p;
}
const cliArgs = (name: string, args: string[]) => ['--import', 'tsx', `src/cli/${name}.ts`, ...args];
const cli = (name: string, args: string[]) =>
  spawnSync(process.execPath, cliArgs(name, args), { encoding: 'utf8', timeout: SLOW });
const outputs = (out: string) => OUTPUTS.map((f) => readFileSync(join(out, f), 'utf8'));

const studyFile = write('study.json', study);
let reference: string[] | null = null;
/** The study on one worker thread (once; the other tests compare with it). */
function referenceOutputs(): string[] {
  if (reference) return reference;
  const out = join(dir, 'one');
  const r = cli('study', [studyFile, '--out', out, '--workers', '1']);
  expect(r.status, r.stderr).toBe(0);
  reference = outputs(out);
  return reference;
}

describe('study', () => {
  it(
    'writes the same bytes on one worker thread and on two; the files are what they say',
    () => {
      const one = referenceOutputs();
      const out = join(dir, 'two');
      const r = cli('study', [studyFile, '--out', out, '--workers', '2']);
      expect(r.status, r.stderr).toBe(0);
      expect(r.stderr).toMatch(/6\/6 runs, .* ship-steps\/s, done/);
      const two = outputs(out);
      OUTPUTS.forEach((f, k) => expect(two[k], f).toBe(one[k]));

      const [summaryText, runs, events, density] = one;
      const lines = runs.trimEnd().split('\n');
      expect(lines[0]).toBe('variant,run,seed,ship_hours,collisions,groundings,near_miss_926,near_miss_1852');
      expect(lines.slice(1).map((l) => l.split(',').slice(0, 4).join(','))).toEqual([
        'today,0,5,2.166667',
        'today,1,6,2.166667',
        'today,2,7,2.166667',
        'more,0,5,3.166667',
        'more,1,6,3.166667',
        'more,2,7,3.166667',
      ]);
      expect(events.split('\n')[0]).toBe('variant,run,t_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg');
      expect(getIssues(density)).toEqual([]);
      const summary = JSON.parse(summaryText);
      // the summary's means are the runs' own numbers
      const nm926 = lines.slice(1, 4).map((l) => Number(l.split(',')[6]));
      const mean = nm926.reduce((a, b) => a + b, 0) / 3;
      expect(summary.variants[0].perRun.nearMiss[0].count.mean).toBeCloseTo(mean, 12);
      expect(summary.variants[0].differenceFromFirst).toBeNull();
      expect(summary.variants[1].differenceFromFirst.shipHours.mean).toBeCloseTo(1, 9);
      // the density grid holds every ship-hour and every near miss of its variant
      const cells = JSON.parse(density).features.map(
        (f: { properties: Record<string, number | string> }) => f.properties,
      );
      const today = cells.filter((p: Record<string, unknown>) => p.variant === 'today');
      const sum = (k: string) => today.reduce((s: number, p: Record<string, number>) => s + p[k], 0);
      expect(sum('ship_hours')).toBeCloseTo(3 * 2.166667, 3);
      expect(sum('near_misses_926')).toBe(summary.variants[0].totals.nearMisses[0].count);
    },
    SLOW,
  );

  it(
    "a run's events are simulate's events for the scenario with that run's seed",
    () => {
      const one = referenceOutputs();
      const seeded = write('seed6.json', { ...scenario, traffic: { ...scenario.traffic, seed: 6 } });
      const ev = join(dir, 'seed6-events.csv');
      const r = cli('simulate', [seeded, '--duration', '600', '--out', '/dev/null', '--events', ev]);
      expect(r.status, r.stderr).toBe(0);
      const fromSimulate = readFileSync(ev, 'utf8').trimEnd().split('\n').slice(1);
      const fromStudy = one[2]
        .trimEnd()
        .split('\n')
        .filter((l) => l.startsWith('today,1,'))
        .map((l) => l.slice('today,1,'.length));
      expect(fromSimulate.length).toBeGreaterThan(0);
      expect(fromSimulate.some((l) => l.includes(',avoid_'))).toBe(true);
      expect(fromStudy).toEqual(fromSimulate);
    },
    SLOW,
  );

  it(
    'an interrupted study rerun with the same folder keeps its finished runs and gives the same files',
    async () => {
      const one = referenceOutputs();
      const out = join(dir, 'resumed');
      // interrupt it (SIGKILL, no goodbye) once a run or two are kept
      const child = spawn(process.execPath, cliArgs('study', [studyFile, '--out', out, '--workers', '1']));
      const runsDir = join(out, 'runs');
      const kept = () => (existsSync(runsDir) ? readdirSync(runsDir).filter((f) => f.endsWith('.json')) : []);
      const exited = new Promise((r) => child.on('exit', r));
      while (kept().length < 1) await new Promise((r) => setTimeout(r, 20));
      child.kill('SIGKILL');
      await exited;
      const before = kept().length;
      expect(before).toBeLessThan(6);
      expect(existsSync(join(out, 'summary.json'))).toBe(false);
      const r = cli('study', [studyFile, '--out', out, '--workers', '2']);
      expect(r.status, r.stderr).toBe(0);
      expect(r.stderr).toContain(`${before} of 6 runs kept`);
      OUTPUTS.forEach((f, k) => expect(outputs(out)[k], f).toBe(one[k]));

      // and again with runs taken away by hand: only those are done again
      for (const f of ['v0-r1.json', 'v1-r2.json']) rmSync(join(runsDir, f));
      rmSync(join(out, 'summary.json'));
      const again = cli('study', [studyFile, '--out', out, '--workers', '1']);
      expect(again.status, again.stderr).toBe(0);
      expect(again.stderr).toContain('4 of 6 runs kept');
      OUTPUTS.forEach((f, k) => expect(outputs(out)[k], f).toBe(one[k]));
    },
    SLOW,
  );

  it(
    'refuses the runs of another study in the folder',
    () => {
      referenceOutputs();
      const other = write('other.json', { ...study, firstSeed: 9 });
      const r = cli('study', [other, '--out', join(dir, 'one')]);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('holds runs of another study');
    },
    SLOW,
  );

  it(
    'refuses a bad study file naming the field: exit 2, nothing written',
    () => {
      // every rule is checked in io/study/studyFile.test.ts; here, the command's side of it
      const cases: [unknown, string][] = [
        [{ ...study, runs: 0 }, 'runs: must be ≥ 1 (got 0)'],
        [
          { ...study, variants: [{ name: 'a' }, { name: 'big', traffic: { count: 0 } }] },
          'variants[1] ("big"): traffic.count: must be ≥ 1 (got 0)',
        ],
        [{ ...study, scenario: 'missing.json' }, 'scenario: cannot read'],
      ];
      for (const [data, message] of cases) {
        const out = join(dir, 'bad');
        const r = cli('study', [write('bad.json', data), '--out', out]);
        expect(r.status, `${message}: ${r.stderr}`).toBe(2);
        expect(r.stderr).toContain('study: invalid study file:');
        expect(r.stderr).toContain(message);
        expect(existsSync(out), message).toBe(false);
      }
    },
    SLOW,
  );
});
