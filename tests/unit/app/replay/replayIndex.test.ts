import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  checkpointBytes,
  REPLAY_CHECKPOINT_BUDGET_BYTES,
  REPLAY_CHECKPOINTS_MAX,
  REPLAY_CHECKPOINTS_MIN,
  ReplayIndex,
} from '../../../../src/app/replay/replayIndex';
import { buildWorld, validateScenario } from '../../../../src/io/scenario';
import type { World } from '../../../../src/sim/world/world';
import { encodePackedCheckpoint, packCheckpoint } from '../../../../src/sim/packed/index';
import { SHIP_COLUMN_NAMES } from '../../../../src/sim/shipColumns';
import { KVLCC2_SHIP, NOMOTO_SHIP, WIND_AND_CURRENT } from '../record/recordingScenario';

const END_S = 1200;
const EVERY_S = 60;

/** recording.test's two ships with other commands; the KVLCC2 on a heading autopilot. */
const scenario = validateScenario({
  version: 1,
  name: 'replay index',
  dtS: 0.05,
  durationS: END_S,
  environment: WIND_AND_CURRENT,
  ships: [
    {
      ...NOMOTO_SHIP,
      rudderCommands: [
        { atS: 0, deg: 20 },
        { atS: 137.3, deg: -15 },
        { atS: 610, deg: 5 },
      ],
      engineCommands: [{ atS: 400, order: 'slow_ahead' }],
    },
    {
      ...KVLCC2_SHIP,
      engineCommands: [{ atS: 700, order: 'half_ahead' }],
      autopilot: { mode: 'heading', headingDeg: 120 },
    },
  ],
});

/** The run state's bits (histories aside: a replay's follow from its schedule). */
const bits = (w: World) => encodePackedCheckpoint(packCheckpoint(w, { history: false }));

/** An uninterrupted run's bits at each of `steps`. */
function reference(steps: readonly number[]): Map<number, string> {
  const w = buildWorld(scenario);
  const out = new Map<number, string>();
  for (const s of [...new Set(steps)].sort((a, b) => a - b)) {
    while (w.stepCount < s) w.step();
    out.set(s, bits(w));
  }
  return out;
}

/**
 * Each of `jumps`, in order on one shown world: it lands on that step, re-simulates at most one
 * interval, and gives the uninterrupted run's bits there.
 */
function expectExactJumps(index: ReplayIndex, jumps: readonly number[]): void {
  const ref = reference(jumps);
  const shown = buildWorld(scenario);
  for (const s of jumps) {
    const n = index.seek(shown, s);
    expect(shown.stepCount).toBe(s);
    expect(n).toBeLessThanOrEqual(index.everySteps);
    expect(bits(shown)).toBe(ref.get(s));
  }
}

describe('ReplayIndex', () => {
  it('a jump to any step, forward or back, gives the bits of the uninterrupted run there', () => {
    const endStep = END_S / 0.05;
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: endStep }), { minLength: 1, maxLength: 6 }), (jumps) => {
        const index = new ReplayIndex(scenario, END_S, {}, EVERY_S);
        // Partly indexed in the background, as on the page.
        index.indexSome(endStep / 3);
        expectExactJumps(index, jumps);
      }),
      { numRuns: 8 },
    );
  });

  it('keeps one checkpoint per interval, and clamps a jump to the replay', () => {
    const index = new ReplayIndex(scenario, END_S, {}, EVERY_S);
    expect(index.indexSome(1e9)).toBe(true);
    expect(index.checkpointCount).toBe(END_S / EVERY_S + 1);
    const shown = buildWorld(scenario);
    index.seek(shown, 1e12);
    expect(shown.stepCount).toBe(index.endStep);
    index.seek(shown, -5);
    expect(shown.stepCount).toBe(0);
  });

  it('capped: thins to every other checkpoint (interval doubled) and every jump stays exact', () => {
    const endStep = END_S / 0.05;
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 7 }),
        fc.array(fc.integer({ min: 0, max: endStep }), { minLength: 1, maxLength: 5 }),
        (cap, jumps) => {
          const index = new ReplayIndex(scenario, END_S, {}, EVERY_S, cap);
          // indexed in slices: never more than the cap, always evenly spaced from step 0
          while (!index.indexSome(2_000)) {
            expect(index.checkpointCount).toBeLessThanOrEqual(cap);
            expect(index.checkpointCount).toBe(Math.floor(index.indexedStep / index.everySteps) + 1);
          }
          // 21 checkpoints at 60 s into `cap`: the interval doubled until they fit
          const doublings = Math.log2(index.everySteps / (EVERY_S / 0.05));
          expect(Number.isInteger(doublings) && doublings >= 1).toBe(true);
          expect(Math.floor(endStep / (index.everySteps / 2)) + 1).toBeGreaterThan(cap);
          expectExactJumps(index, jumps);
        },
      ),
      { numRuns: 6 },
    );
  });

  it('bounds the checkpoints by memory: a fleet keeps fewer, a single ship at most the maximum', () => {
    const one = new ReplayIndex(scenario, END_S);
    expect(one.maxCheckpoints).toBe(REPLAY_CHECKPOINTS_MAX);
    const fleet = validateScenario({
      ...scenario,
      environment: undefined,
      ships: Array.from({ length: 3000 }, (_, i) => ({
        ...scenario.ships[0],
        name: `S${i}`,
        start: { ...scenario.ships[0].start, latDeg: 1 + i * 1e-3 },
      })),
    });
    const big = new ReplayIndex(fleet, 10);
    const cp = checkpointBytes(packCheckpoint(buildWorld(fleet), { history: false }));
    // At least every column and state vector (4 numbers) of every ship.
    expect(cp).toBeGreaterThan(3000 * (SHIP_COLUMN_NAMES.length + 4) * 8);
    expect(big.maxCheckpoints).toBe(
      Math.max(REPLAY_CHECKPOINTS_MIN, Math.floor(REPLAY_CHECKPOINT_BUDGET_BYTES / cp)),
    );
    expect(big.maxCheckpoints * cp).toBeLessThanOrEqual(
      Math.max(REPLAY_CHECKPOINT_BUDGET_BYTES, REPLAY_CHECKPOINTS_MIN * cp),
    );
  });
});
