/**
 * A study's output files from its runs' results (sorted by variant, then run, so the bytes do not
 * depend on which thread or machine ran what): summary.json, runs.csv, events.csv and
 * density.geojson (DESIGN.md "Study"). Column and field names are a contract; keep them exactly.
 * Pure: strings in, strings out.
 */
import { radToDeg } from '../../units/units';
import { meanWithInterval, pairedDifference, type Estimate } from '../../sim/study/stats';
import { EVENTS_CSV_HEADER } from '../eventsCsv';
import { csvTextCell, fixed } from '../trackCsv';
import type { LoadedStudy } from './studyFile';
import { studyGrid, type RunResult } from './studyRun';

export const CONFIDENCE = 0.95;

/** A threshold's column name: near_miss_926. */
export const nearMissColumn = (m: number) => `near_miss_${m}`;

/** The results of one variant, by run; throws when one is missing (a caller's mistake). */
function byVariant(study: LoadedStudy, results: readonly RunResult[]): RunResult[][] {
  const out = study.variants.map(() => new Array<RunResult>(study.file.runs));
  for (const r of results) out[r.variant][r.run] = r;
  out.forEach((rs, v) => {
    for (let i = 0; i < study.file.runs; i++)
      if (!rs[i]) throw new Error(`no result for variant ${v}, run ${i}`);
  });
  return out;
}

interface Metrics {
  shipHours: number[];
  collisions: number[];
  groundings: number[];
  /** Per threshold: counts, per 1 000 ship-hours, per hour. */
  nearMiss: { count: number[]; per1000ShipHours: number[]; perHour: number[] }[];
}

function metrics(study: LoadedStudy, runs: readonly RunResult[]): Metrics {
  const hours = study.file.durationS / 3600;
  return {
    shipHours: runs.map((r) => r.shipHours),
    collisions: runs.map((r) => r.collisions),
    groundings: runs.map((r) => r.groundings),
    nearMiss: study.file.nearMissM.map((_, t) => ({
      count: runs.map((r) => r.nearMisses[t]),
      per1000ShipHours: runs.map((r) => (r.shipHours > 0 ? (1000 * r.nearMisses[t]) / r.shipHours : 0)),
      perHour: runs.map((r) => r.nearMisses[t] / hours),
    })),
  };
}

const sum = (xs: readonly number[]) => xs.reduce((a, b) => a + b, 0);

type Select = (m: Metrics) => number[];

/** The same estimate (a mean, or a paired difference) of every metric. */
function estimates(thresholds: readonly number[], f: (select: Select) => Estimate) {
  return {
    shipHours: f((m) => m.shipHours),
    collisions: f((m) => m.collisions),
    groundings: f((m) => m.groundings),
    nearMiss: thresholds.map((d, t) => ({
      distanceM: d,
      count: f((m) => m.nearMiss[t].count),
      per1000ShipHours: f((m) => m.nearMiss[t].per1000ShipHours),
      perHour: f((m) => m.nearMiss[t].perHour),
    })),
  };
}

/** summary.json: per variant the totals, then means over runs with their intervals, and the paired difference from the first variant. */
export function summaryJson(study: LoadedStudy, results: readonly RunResult[]): string {
  const f = study.file;
  const per = byVariant(study, results);
  const ms = per.map((runs) => metrics(study, runs));
  const variants = study.variants.map((v, i) => ({
    name: v.name,
    runs: f.runs,
    totals: {
      shipHours: sum(ms[i].shipHours),
      collisions: sum(ms[i].collisions),
      groundings: sum(ms[i].groundings),
      nearMisses: f.nearMissM.map((d, t) => ({ distanceM: d, count: sum(ms[i].nearMiss[t].count) })),
    },
    perRun: estimates(f.nearMissM, (select) => meanWithInterval(select(ms[i]), CONFIDENCE)),
    differenceFromFirst:
      i === 0
        ? null
        : estimates(f.nearMissM, (select) => pairedDifference(select(ms[0]), select(ms[i]), CONFIDENCE)),
  }));
  return (
    JSON.stringify(
      {
        version: 1,
        name: f.name,
        runs: f.runs,
        firstSeed: f.firstSeed,
        durationS: f.durationS,
        nearMissM: f.nearMissM,
        gridM: f.gridM,
        confidence: CONFIDENCE,
        interval: 'Student t over runs; differences paired by seed',
        variants,
      },
      null,
      2,
    ) + '\n'
  );
}

/** runs.csv: one row per run of every variant. */
export function runsCsv(study: LoadedStudy, results: readonly RunResult[]): string {
  const header = [
    'variant',
    'run',
    'seed',
    'ship_hours',
    'collisions',
    'groundings',
    ...study.file.nearMissM.map(nearMissColumn),
  ];
  const lines = [header.join(',')];
  for (const runs of byVariant(study, results))
    for (const r of runs)
      lines.push(
        [
          csvTextCell(study.variants[r.variant].name),
          r.run,
          r.seed,
          fixed(r.shipHours, 6),
          r.collisions,
          r.groundings,
          ...r.nearMisses,
        ].join(','),
      );
  return lines.join('\n') + '\n';
}

/** events.csv: `variant,run,` and the events CSV's columns, every run's events in order. */
export function studyEventsCsv(study: LoadedStudy, results: readonly RunResult[]): string {
  const lines = [`variant,run,${EVENTS_CSV_HEADER}`];
  for (const runs of byVariant(study, results))
    for (const r of runs) {
      const prefix = `${csvTextCell(study.variants[r.variant].name)},${r.run},`;
      for (const e of r.events) lines.push(prefix + e);
    }
  return lines.join('\n') + '\n';
}

const deg = (rad: number) => Number(radToDeg(rad).toFixed(8));

/** density.geojson: one square Polygon per cell with anything in it, per variant, summed over runs. */
export function densityGeojson(study: LoadedStudy, results: readonly RunResult[]): string {
  const f = study.file;
  const features: unknown[] = [];
  byVariant(study, results).forEach((runs, v) => {
    const grid = studyGrid(study);
    for (const r of runs) grid.add(r.density);
    for (const c of grid.sorted()) {
      const [s, w, n, e] = grid.bounds(c.row, c.col).map(deg);
      const properties: Record<string, string | number> = {
        variant: study.variants[v].name,
        row: c.row,
        col: c.col,
        ship_hours: Number(c.shipHours.toFixed(6)),
        near_misses: c.nearMisses[0],
        collisions: c.collisions,
        groundings: c.groundings,
      };
      f.nearMissM.forEach((d, t) => (properties[`near_misses_${d}`] = c.nearMisses[t]));
      features.push({
        type: 'Feature',
        geometry: {
          type: 'Polygon',
          coordinates: [
            [
              [w, s],
              [e, s],
              [e, n],
              [w, n],
              [w, s],
            ],
          ],
        },
        properties,
      });
    }
  });
  return JSON.stringify({ type: 'FeatureCollection', features }) + '\n';
}
