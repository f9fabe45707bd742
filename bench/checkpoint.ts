/**
 * Checkpoints (sim/packed/index.ts): restoring a long run from its checkpoint against
 * re-simulating it from t = 0 (2 h and 6 h of one driven VLCC — the checkpoint's cost does not
 * grow with the run, the replay's does); a replay timeline's jump in a 6 h run (replayIndex.ts:
 * at most 5 simulated minutes re-simulated) against the same full replay; and the session
 * checkpoint of 1 000- and 5 000-ship traffic fleets (benchFleet).
 * Call `benchCheckpoint()` from bench/run.ts.
 */
import { ReplayIndex } from '../src/app/replay/replayIndex';
import { recordedAtCheckpoint, restoredWorld, takeRunCheckpoint } from '../src/app/persist/runRestore';
import {
  decodePackedCheckpoint,
  encodePackedCheckpoint,
  packCheckpoint,
  packedByteLength,
  restoreCheckpoint,
} from '../src/sim/packed/index';
import { buildWorld, validateScenario, type Scenario } from '../src/io/scenario';
import { drivenVlccFile, trafficFleetFile } from '../tests/scenarioFiles';
import { bestCpuSecondsPerCall, type BenchRow } from './harness';

/** `hours` of one driven VLCC (a rudder command every 20 simulated minutes). */
const driven = (hours: number): Scenario => validateScenario(drivenVlccFile(hours, 'driven'));

/** An own ship and `count` generated traffic ships, each on a route autopilot. */
const traffic = (count: number): Scenario => validateScenario(trafficFleetFile(count));

export function benchCheckpoint(): BenchRow[] {
  const rows: BenchRow[] = [];
  for (const hours of [2, 6]) {
    const s = driven(hours);
    const steps = Math.round((hours * 3600) / s.dtS);
    const full = buildWorld(s);
    full.steps(steps);
    const text = encodePackedCheckpoint(packCheckpoint(full));
    const replay = bestCpuSecondsPerCall(() => buildWorld(s).steps(steps), 1, 3);
    const restore = bestCpuSecondsPerCall(
      () => restoreCheckpoint(buildWorld(s), decodePackedCheckpoint(text)),
      20,
      3,
    );
    rows.push({ name: `restore ${hours} h run: replay from t = 0`, value: replay * 1e3, unit: 'ms' });
    rows.push({ name: `restore ${hours} h run: from its checkpoint`, value: restore * 1e3, unit: 'ms' });
    rows.push({ name: `restore ${hours} h run: replay / checkpoint`, value: replay / restore, unit: '×' });
  }
  const six = driven(6);
  const index = new ReplayIndex(six, 6 * 3600);
  index.indexSome(Infinity);
  const shown = buildWorld(six);
  // The worst jump: to just before the next checkpoint, from elsewhere.
  let k = 0;
  const jump = bestCpuSecondsPerCall(
    () => index.seek(shown, ((k++ * 37) % 72) * index.everySteps + index.everySteps - 1),
    20,
    3,
  );
  rows.push({ name: 'replay jump in a 6 h run (worst: 5 min re-simulated)', value: jump * 1e3, unit: 'ms' });
  for (const n of [1000, 5000]) rows.push(...benchFleet(n));
  return rows;
}

/**
 * The session checkpoint of an n-ship fleet (n − 1 traffic ships on route pilots): packed into
 * typed arrays, handed to IndexedDB as a structured clone, restored into a world built without
 * pilots — against one world step. (The rows "before" — the unpacked checkpoint format, a diff of
 * every pilot encoded as JSON — are gone with that format.)
 */
function benchFleet(n: number): BenchRow[] {
  const s = traffic(n - 1);
  const w = buildWorld(s);
  w.steps(200);
  const label = `checkpoint ${n.toLocaleString('en').replace(',', ' ')} ships`;
  const step = bestCpuSecondsPerCall(() => w.step(), 5, 3);
  const pack = bestCpuSecondsPerCall(() => packCheckpoint(w), 3, 3);
  const newSave = bestCpuSecondsPerCall(() => structuredClone(packCheckpoint(w)), 3, 3);
  const cp = takeRunCheckpoint(w, s, false, 0);
  const stored = structuredClone(cp);
  const newRestore = bestCpuSecondsPerCall(
    () => restoredWorld(stored, recordedAtCheckpoint(stored), stored.stepCount),
    1,
    3,
  );
  return [
    { name: `${label}: world step (reference)`, value: step * 1e3, unit: 'ms' },
    { name: `${label}: save after (pack)`, value: pack * 1e3, unit: 'ms' },
    { name: `${label}: save after (pack + structured clone)`, value: newSave * 1e3, unit: 'ms' },
    { name: `${label}: save after / world step`, value: newSave / step, unit: '×' },
    { name: `${label}: size after (typed arrays)`, value: packedByteLength(cp.data) / 1e6, unit: 'MB' },
    {
      name: `${label}: restore after (unpack + build without pilots + restore)`,
      value: newRestore * 1e3,
      unit: 'ms',
    },
  ];
}
