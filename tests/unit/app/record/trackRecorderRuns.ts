/**
 * The runs tests/unit/app/record/trackRecorder.test.ts compares with fixtures/trackRecorder-*.txt: the
 * CSV and note() each gives through a TrackRecorder. The fixtures were written by
 * `npx tsx tests/unit/app/record/trackRecorderRuns.ts --write` with the recorder of commit f943114 (rows
 * kept as strings), before it stored rows as compact columns — so they prove the new storage
 * exports the very bytes the old one did, including thinning, late-added ships, a restart at
 * an odd step, the over-ground columns, wrapped headings and longitudes, and names that must
 * be quoted or defused.
 */
import { writeFileSync } from 'node:fs';
import { TrackRecorder } from '../../../../src/app/record/trackRecorder';
import { buildWorld, validateScenario, type Scenario } from '../../../../src/io/scenario';

const nomoto = { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 } as const;
const rudder = { rateDegPerS: 1.76, maxDeg: 35 } as const;

/** Own ships turning across 000°/360° and the antimeridian, traffic on autopilots; wind and current. */
export function mixedScenario(environment: boolean): Scenario {
  return validateScenario({
    version: 1,
    name: 'recorder fixture',
    dtS: 0.05,
    ...(environment
      ? {
          environment: {
            wind: { fromDeg: 250, speedKn: 20, gustKn: 6, seed: 3 },
            current: { setDeg: 45, driftKn: 1.5 },
          },
        }
      : {}),
    ships: [
      {
        name: 'Own, "A"',
        model: nomoto,
        lengthM: 320,
        breadthM: 58,
        speedKn: 25,
        rudder,
        start: { latDeg: -33.9, lngDeg: 179.995, headingDeg: 10 },
        rudderCommands: [
          { atS: 0, deg: -20 },
          { atS: 95.35, deg: 15 },
          { atS: 260, deg: -35 },
          { atS: 500, deg: 3.3 },
        ],
      },
      {
        name: '=HYPERLINK("x")',
        model: { type: 'mmg', preset: 'KVLCC2' },
        lengthM: 320,
        breadthM: 58,
        speedKn: 15.5,
        rudder: { rateDegPerS: 2.32, maxDeg: 35 },
        start: { latDeg: 0.0001, lngDeg: -0.0002, headingDeg: 359.99 },
        rudderCommands: [{ atS: 10, deg: 35 }],
        engineCommands: [{ atS: 300, order: 'half_ahead' }],
      },
      ...[0, 1, 2].map((i) => ({
        name: `T${i}`,
        role: 'traffic' as const,
        model: nomoto,
        lengthM: 150 + 10 * i,
        breadthM: 25,
        speedKn: 9 + i,
        rudder,
        start: { latDeg: 51.9 + 0.01 * i, lngDeg: 1.4 - 0.01 * i, headingDeg: 100 * i },
        autopilot: { mode: 'heading' as const, headingDeg: 200 + 40 * i },
      })),
    ],
  });
}

/** A traffic ship added to the running world (as generated traffic joins a run). */
function lateShip(s: Scenario): Scenario['ships'][number] {
  return { ...s.ships[2], name: '-late', start: { latDeg: 51.8, lngDeg: 1.3, headingDeg: 45 } };
}

export interface FixtureRun {
  readonly name: string;
  run(): { csv: string; note: string | null };
}

/** Steps `world` n times through `rec` (and adds the late ship at step `addAt`, if given). */
function drive(
  s: Scenario,
  rec: TrackRecorder,
  seconds: number,
  opts: { ground?: boolean; addAt?: number; restartAt?: number } = {},
): { csv: string; note: string | null } {
  const world = buildWorld(s);
  rec.start(world, opts.ground ?? false);
  const steps = Math.round(seconds / world.dtS);
  for (let k = 1; k <= steps; k++) {
    world.step();
    if (k === opts.addAt) {
      const built = buildWorld({ ...s, ships: [lateShip(s)] });
      world.addShip(built.spec(0));
    }
    if (k === opts.restartAt) rec.start(world, opts.ground ?? false);
    else rec.afterStep(world);
  }
  return { csv: rec.csv(), note: rec.note() };
}

export const FIXTURE_RUNS: readonly FixtureRun[] = [
  {
    // thinned: own ships cap 90 rows, traffic 120 rows shared; a ship joins at step 743
    name: 'thinned-ground',
    run: () =>
      drive(mixedScenario(true), new TrackRecorder(1, { ownCap: 90, trafficBudget: 120 }), 700, {
        ground: true,
        addAt: 743,
      }),
  },
  {
    // under the default caps: every row at 1 s
    name: 'exact',
    run: () => drive(mixedScenario(false), new TrackRecorder(1), 400),
  },
  {
    // rows every 2 s; the record restarted (a replay's jump) at an odd step
    name: 'every2-restart',
    run: () =>
      drive(mixedScenario(true), new TrackRecorder(2, { ownCap: 60, trafficBudget: 50 }), 500, {
        ground: true,
        restartAt: 2317,
        addAt: 3001,
      }),
  },
];

export function fixtureText(r: { csv: string; note: string | null }): string {
  return `${r.note ?? '(no note)'}\n${r.csv}`;
}

if (process.argv.includes('--write')) {
  for (const f of FIXTURE_RUNS) {
    const path = new URL(`fixtures/trackRecorder-${f.name}.txt`, import.meta.url);
    writeFileSync(path, fixtureText(f.run()));
    process.stdout.write(`wrote ${path.pathname}\n`);
  }
}
