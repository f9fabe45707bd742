/**
 * One run of a study: the world the CLI's `simulate` builds from the run's scenario (buildWorld
 * with the coastline), stepped for the study's duration, with the encounter monitor (the events
 * CSV's collisions and groundings, on its check cadence, and the avoidance decisions as simulate
 * merges them) and the near-miss counter fed the same
 * ship kinematics at each check; ship time, near misses, collisions and groundings tallied on the
 * density grid. Deterministic: the same study, variant and run give the same result, in any
 * thread. Pure (no Node, no DOM): the CLI hands it the land index.
 */
import { EncounterMonitor } from '../../sim/traffic/encounters';
import { ShipKinematics } from '../../sim/traffic/kinematics';
import type { LandIndex } from '../../sim/traffic/landIndex';
import { DensityGrid, type DensityCell } from '../../sim/study/densityGrid';
import { NearMissCounter } from '../../sim/study/nearMiss';
import { degToRad } from '../../units/units';
import { eventsCsvRow, mergedEvents } from '../eventsCsv';
import { buildWorld } from '../scenario';
import { runScenario, StudyError, type LoadedStudy } from './studyFile';

export interface RunResult {
  readonly variant: number;
  readonly run: number;
  readonly seed: number;
  readonly ships: number;
  readonly shipSteps: number;
  readonly shipHours: number;
  readonly collisions: number;
  readonly groundings: number;
  /** Per study threshold (nearMissM order). */
  readonly nearMisses: readonly number[];
  /** The events CSV's rows (without the header). */
  readonly events: readonly string[];
  /** The run's density cells, by row then column. */
  readonly density: readonly DensityCell[];
}

/** The grid every run and variant of a study shares: anchored at the scenario's first ship's start. */
export function studyGrid(study: LoadedStudy): DensityGrid {
  const start = study.variants[0].scenario.ships[0].start;
  return new DensityGrid(
    degToRad(start.latDeg),
    degToRad(start.lngDeg),
    study.file.gridM,
    study.file.nearMissM.length,
  );
}

/** Runs one run; `onSteps(shipSteps)` is told the ship-steps done now and then (progress). */
export function runStudyRun(
  study: LoadedStudy,
  variant: number,
  run: number,
  land: LandIndex | null,
  onSteps: (shipSteps: number) => void = () => {},
): RunResult {
  const scenario = runScenario(study, variant, run);
  const world = buildWorld(scenario, { land });
  const monitor = new EncounterMonitor(scenario.encounters, { land, recordPairs: false });
  let every: number;
  try {
    every = monitor.stepsPerCheck(scenario.dtS);
  } catch (e) {
    throw new StudyError([`variants[${variant}]: encounters.${(e as Error).message}`]);
  }
  const nearMiss = new NearMissCounter(study.file.nearMissM);
  const grid = studyGrid(study);
  const kin = new ShipKinematics();
  const n = world.shipCount;
  const totalSteps = Math.round(study.file.durationS / scenario.dtS);
  const hoursPerCheck = (every * scenario.dtS) / 3600;
  const check = (counted: boolean) => {
    kin.readWorld(world);
    const seen = monitor.check(kin, world.tS);
    const misses = nearMiss.check(kin, world.tS);
    if (counted)
      for (let i = 0; i < n; i++) grid.cellAt(kin.latRad[i], kin.lngRad[i]).shipHours += hoursPerCheck;
    for (const m of misses) grid.cellAt(m.latRad, m.lngRad).nearMisses[m.threshold]++;
    for (const e of seen) {
      if (e.kind === 'collision') grid.cellAt(degToRad(e.latDeg), degToRad(e.lngDeg)).collisions++;
      if (e.kind === 'grounding') grid.cellAt(degToRad(e.latDeg), degToRad(e.lngDeg)).groundings++;
    }
  };
  check(false); // t = 0, as simulate's monitor sees it; ship time is counted per interval after it
  const stepsPerReport = Math.max(1, Math.floor(200_000 / Math.max(1, n)));
  for (let k = 1; k <= totalSteps; k++) {
    world.step();
    if (world.stepCount % every === 0) check(true);
    if (k % stepsPerReport === 0) onSteps(stepsPerReport * n);
  }
  onSteps((totalSteps % stepsPerReport) * n);
  const name = (i: number) => world.spec(i).name;
  const log = monitor.log;
  return {
    variant,
    run,
    seed: study.file.firstSeed + run,
    ships: n,
    shipSteps: totalSteps * n,
    shipHours: (n * totalSteps * scenario.dtS) / 3600,
    collisions: log.filter((e) => e.kind === 'collision').length,
    groundings: log.filter((e) => e.kind === 'grounding').length,
    nearMisses: [...nearMiss.counts],
    events: mergedEvents(log, world.avoidanceLog()).map((e) => eventsCsvRow(e, name)),
    density: grid.sorted(),
  };
}
