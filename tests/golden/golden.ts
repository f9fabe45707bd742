/** Golden runs: every example scenario's track CSV, stored and compared byte for byte. */
import { readFileSync, readdirSync } from 'node:fs';
import { basename, join } from 'node:path';
import { loadScenario } from '../../src/io/scenario';
import { runTrackCsv } from '../../src/io/trackCsv';
import { eventsCsv, mergedEvents } from '../../src/io/eventsCsv';
import { landIndex10m } from '../../src/cli/landIndexNode';
import { EncounterMonitor } from '../../src/sim/traffic/encounters';

export const EXAMPLES_DIR = 'examples';
export const GOLDEN_DIR = 'tests/golden';
/** One row per simulated second: fine enough to catch a change in the last printed digit. */
export const GOLDEN_EVERY_S = 1;

export function goldenExamples(): string[] {
  return readdirSync(EXAMPLES_DIR)
    .filter((f) => f.endsWith('.json'))
    .sort()
    .map((f) => join(EXAMPLES_DIR, f));
}

export function goldenPath(example: string): string {
  return join(GOLDEN_DIR, basename(example, '.json') + '.csv');
}

/** The CSV the CLI prints for this example (its own durationS, one row per second). */
export function goldenCsv(example: string): string {
  const scenario = loadScenario(readFileSync(example, 'utf8'));
  if (scenario.durationS === undefined) throw new Error(`${example}: a golden example needs durationS`);
  const lines: string[] = [];
  // with the coastline, as the CLI runs it (generated traffic is drawn on water)
  runTrackCsv(scenario, scenario.durationS, GOLDEN_EVERY_S, (l) => lines.push(l), { land: landIndex10m() });
  return lines.join('\n') + '\n';
}

/** Examples with traffic or encounter settings also keep their events CSV (`--events`). */
export function hasGoldenEvents(example: string): boolean {
  const scenario = loadScenario(readFileSync(example, 'utf8'));
  return scenario.traffic !== undefined || scenario.encounters !== undefined;
}

export function goldenEventsPath(example: string): string {
  return join(GOLDEN_DIR, basename(example, '.json') + '.events.csv');
}

/** The events CSV the CLI writes for this example with `--events`. */
export function goldenEventsCsv(example: string): string {
  const scenario = loadScenario(readFileSync(example, 'utf8'));
  const land = landIndex10m();
  const monitor = new EncounterMonitor(scenario.encounters, { land });
  const world = runTrackCsv(scenario, scenario.durationS ?? 0, GOLDEN_EVERY_S, () => {}, {
    land,
    afterStep: (w) => monitor.afterStep(w),
  });
  return eventsCsv(mergedEvents(monitor.log, world.avoidanceLog()), (i) => world.spec(i).name);
}
