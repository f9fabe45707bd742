/** A study's summary and tables from made-up run results, against a hand calculation. */
import { getIssues } from '@placemarkio/check-geojson';
import { describe, expect, it } from 'vitest';
import { loadStudy } from '../../../../src/io/study/studyFile';
import type { RunResult } from '../../../../src/io/study/studyRun';
import { densityGeojson, runsCsv, summaryJson } from '../../../../src/io/study/studyOutputs';
import { STUDY_OWN_SHIP } from './studyFixtures';

const scenario = {
  version: 1,
  traffic: { seed: 1, count: 3, area: { south: 6.0, west: 109.0, north: 6.06, east: 109.06 } },
  ships: [STUDY_OWN_SHIP],
};
const study = loadStudy(
  new TextEncoder().encode(
    JSON.stringify({
      version: 1,
      name: 'hand',
      scenario,
      runs: 3,
      firstSeed: 1,
      durationS: 7200,
      variants: [{ name: 'a' }, { name: 'b', traffic: { count: 4 } }],
      nearMissM: [500, 1000],
      gridM: 1000,
    }),
  ),
  () => new Uint8Array(),
);

/** 4 ships × 2 h = 8 ship-hours a run (variant a), 10 for b. */
const result = (variant: number, run: number, nm500: number, collisions: number): RunResult => ({
  variant,
  run,
  seed: 1 + run,
  ships: variant === 0 ? 4 : 5,
  shipSteps: 0,
  shipHours: variant === 0 ? 8 : 10,
  collisions,
  groundings: 0,
  nearMisses: [nm500, 2 * nm500],
  events: [],
  density: [
    {
      row: 0,
      col: 0,
      shipHours: variant === 0 ? 8 : 10,
      collisions,
      groundings: 0,
      nearMisses: [nm500, 2 * nm500],
    },
  ],
});
// a: 2, 4, 6 near misses at 500 m; b: 3, 7, 8 (differences 1, 3, 2)
const results = [
  result(1, 2, 8, 0),
  result(0, 0, 2, 1),
  result(1, 0, 3, 0),
  result(0, 2, 6, 0),
  result(0, 1, 4, 2),
  result(1, 1, 7, 0),
];

describe('study outputs', () => {
  it('summary: means, rates and paired differences as by hand', () => {
    const s = JSON.parse(summaryJson(study, results));
    const [a, b] = s.variants;
    expect(a.totals.nearMisses[0]).toEqual({ distanceM: 500, count: 12 });
    expect(a.totals.shipHours).toBe(24);
    // 2, 4, 6: mean 4, s = 2, s/√3 = 1.154701; t(0.975, 2) = 4.302653 → ± 4.968275
    const c = a.perRun.nearMiss[0].count;
    expect(c.mean).toBe(4);
    expect(c.low).toBeCloseTo(4 - 4.968275, 5);
    expect(c.high).toBeCloseTo(4 + 4.968275, 5);
    // per 1 000 ship-hours: 250, 500, 750 → mean 500 ± 621.034; per hour (2 h): 1, 2, 3 → 2 ± 2.484138
    expect(a.perRun.nearMiss[0].per1000ShipHours.mean).toBeCloseTo(500, 9);
    expect(a.perRun.nearMiss[0].per1000ShipHours.high).toBeCloseTo(500 + 621.034, 2);
    expect(a.perRun.nearMiss[0].perHour.mean).toBe(2);
    expect(a.perRun.nearMiss[0].perHour.low).toBeCloseTo(2 - 2.484138, 5);
    expect(a.perRun.nearMiss[1].count.mean).toBe(8);
    // collisions 1, 2, 0: mean 1, s = 1 → ± 2.484138
    expect(a.perRun.collisions.high).toBeCloseTo(1 + 2.484138, 5);
    expect(a.differenceFromFirst).toBeNull();
    // b − a by seed: 1, 3, 2 → 2 ± 2.484138
    const d = b.differenceFromFirst.nearMiss[0].count;
    expect(d.mean).toBe(2);
    expect(d.low).toBeCloseTo(2 - 2.484138, 5);
    expect(d.high).toBeCloseTo(2 + 2.484138, 5);
    expect(b.differenceFromFirst.shipHours).toEqual({ mean: 2, low: 2, high: 2 });
  });

  it('runs.csv in variant and run order whatever the order of the results; density valid GeoJSON', () => {
    expect(runsCsv(study, results)).toBe(
      [
        'variant,run,seed,ship_hours,collisions,groundings,near_miss_500,near_miss_1000',
        'a,0,1,8.000000,1,0,2,4',
        'a,1,2,8.000000,2,0,4,8',
        'a,2,3,8.000000,0,0,6,12',
        'b,0,1,10.000000,0,0,3,6',
        'b,1,2,10.000000,0,0,7,14',
        'b,2,3,10.000000,0,0,8,16',
        '',
      ].join('\n'),
    );
    const geo = densityGeojson(study, results);
    expect(getIssues(geo)).toEqual([]);
    const cells = JSON.parse(geo).features.map((f: { properties: unknown }) => f.properties);
    expect(cells).toEqual([
      {
        variant: 'a',
        row: 0,
        col: 0,
        ship_hours: 24,
        near_misses: 12,
        collisions: 3,
        groundings: 0,
        near_misses_500: 12,
        near_misses_1000: 24,
      },
      {
        variant: 'b',
        row: 0,
        col: 0,
        ship_hours: 30,
        near_misses: 18,
        collisions: 0,
        groundings: 0,
        near_misses_500: 18,
        near_misses_1000: 36,
      },
    ]);
  });
});
