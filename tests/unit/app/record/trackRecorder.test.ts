import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { TRAFFIC_ROWS_BUDGET, TrackRecorder } from '../../../../src/app/record/trackRecorder';
import { buildWorld, validateScenario, type Scenario } from '../../../../src/io/scenario';
import { TRACK_CSV_HEADER } from '../../../../src/io/trackCsv';
import { FIXTURE_RUNS, fixtureText } from './trackRecorderRuns';

const root = new URL('../../../../', import.meta.url);

function headOn(): Scenario {
  return validateScenario(JSON.parse(readFileSync(new URL('examples/encounter-head-on.json', root), 'utf8')));
}

/** Runs `s` for `seconds` through a recorder. */
function record(s: Scenario, seconds: number, rec: TrackRecorder): TrackRecorder {
  const world = buildWorld(s);
  rec.start(world);
  const steps = Math.round(seconds / world.dtS);
  for (let k = 0; k < steps; k++) {
    world.step();
    rec.afterStep(world);
  }
  return rec;
}

/** Many traffic ships: the head-on pair's target copied n times (a few metres apart). */
function fleet(n: number): Scenario {
  const s = headOn();
  const target = s.ships[1];
  const ships = [s.ships[0]];
  for (let i = 0; i < n; i++)
    ships.push({
      ...target,
      name: `T${i}`,
      start: { ...target.start, latDeg: target.start.latDeg + i * 1e-3 },
    });
  return validateScenario({ version: 1, dtS: s.dtS, ships });
}

describe('TrackRecorder', () => {
  it.each(FIXTURE_RUNS.map((f) => [f.name, f] as const))(
    'exports byte for byte what the recorder of rows as strings exported (fixture %s)',
    (name, f) => {
      // fixtures/trackRecorder-*.txt: written by trackRecorderRuns.ts with the string recorder (f943114)
      const before = readFileSync(new URL(`fixtures/trackRecorder-${name}.txt`, import.meta.url), 'utf8');
      expect(fixtureText(f.run())).toBe(before);
    },
  );

  it('holds a 1 s row of a ship under way in a few bytes (not a ~110-character string)', () => {
    const rec = record(fleet(9), 1800, new TrackRecorder(1));
    expect(rec.rowCount).toBe(10 * 1801);
    expect(rec.byteSize / rec.rowCount).toBeLessThan(24);
  });

  it('under its caps gives the CLI track CSV byte for byte (golden head-on run, 2 400 s)', () => {
    const s = headOn();
    const rec = record(s, s.durationS ?? 0, new TrackRecorder(1));
    expect(rec.csv()).toBe(readFileSync(new URL('tests/golden/encounter-head-on.csv', root), 'utf8'));
    expect(rec.note()).toBeNull();
  });

  it('thins a ship at its cap: rows evenly spaced, never more than the cap, and says so', () => {
    // own cap 50 rows, traffic 40 rows shared by 4 ships (10 each): a 400 s run at 1 s
    const rec = record(fleet(4), 400, new TrackRecorder(1, { ownCap: 50, trafficBudget: 40 }));
    const lines = rec.csv().trimEnd().split('\n');
    expect(lines[0]).toBe(TRACK_CSV_HEADER);
    const times = new Map<string, number[]>();
    for (const l of lines.slice(1)) {
      const [t, name] = l.split(',');
      times.set(name, [...(times.get(name) ?? []), Number(t)]);
    }
    const own = times.get('Own') as number[];
    expect(own.length).toBeLessThanOrEqual(50);
    // 401 rows at 1 s, cap 50: thinned at t = 50, 100, 200 and 400 → every 16 s, from t = 0
    expect(own.slice(0, 3)).toEqual([0, 16, 32]);
    expect(new Set(own.slice(1).map((t, k) => t - own[k])).size).toBe(1);
    for (let i = 0; i < 4; i++) {
      const tr = times.get(`T${i}`) as number[];
      expect(tr.length).toBeLessThanOrEqual(10);
      expect(new Set(tr.slice(1).map((t, k) => t - tr[k]))).toEqual(new Set([64]));
    }
    // time order, then ship order, as the CLI writes
    const t = lines.slice(1).map((l) => Number(l.split(',')[0]));
    expect(t).toEqual([...t].sort((a, b) => a - b));
    expect(rec.note()).toContain('own ship Own every 16 s');
    expect(rec.note()).toContain('4 traffic ship(s) down to one row every 64 s');
  });

  it('keeps memory bounded over a long run (rows stop growing)', () => {
    const rec = new TrackRecorder(1, { ownCap: 100, trafficBudget: 200 });
    record(fleet(2), 3000, rec);
    const rows = rec.csv().trimEnd().split('\n').length - 1;
    expect(rows).toBeLessThanOrEqual(100 + 200);
    expect(rows).toBeGreaterThan(150);
  });

  it('keeps the traffic budget hard however many ships (1 000 traffic ships share 20 000 rows)', () => {
    const rec = record(fleet(1000), 150, new TrackRecorder(1));
    const lines = rec.csv().trimEnd().split('\n').slice(1);
    const traffic = lines.filter((l) => l.split(',')[1] !== 'Own').length;
    expect(traffic).toBeLessThanOrEqual(TRAFFIC_ROWS_BUDGET);
    // every ship keeps its start row, and rows up to its share
    expect(traffic).toBeGreaterThan(TRAFFIC_ROWS_BUDGET / 2);
    expect(lines.filter((l) => l.startsWith('0.000,')).length).toBe(1001);
  });
});
