import { describe, expect, it } from 'vitest';
import { restoredWorld, takeRunCheckpoint } from '../../../../src/app/persist/runRestore';
import { parseRunTail, runTail, runToRestore } from '../../../../src/app/persist/runTail';
import { buildWorld, validateScenario } from '../../../../src/io/scenario';
import { degToRad } from '../../../../src/units/units';
import type { World } from '../../../../src/sim/world/world';

/** Two ships; the file schedules a command after the checkpoint (t = 250 s). */
const file = validateScenario({
  version: 1,
  name: 'tail',
  dtS: 0.05,
  ships: [0, 1].map((k) => ({
    name: `Ship ${k}`,
    model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
    lengthM: 320,
    breadthM: 58,
    speedKn: 15.5,
    rudder: { rateDegPerS: 1.76, maxDeg: 35 },
    start: { latDeg: 22.2 - k * 0.05, lngDeg: 91.8, headingDeg: 0 },
    rudderCommands: [
      { atS: 0, deg: 10 },
      { atS: 250, deg: -25 },
    ],
    // Ship 1 steers by a pilot: its commands come again from the restored pilot, not the tail.
    ...(k === 1 ? { autopilot: { mode: 'heading', headingDeg: 40 } } : {}),
  })),
});

/** Live commands (keys) to ship 0 at steps 1500 and 4500, a telegraph order at 4600. */
function drive(w: World, step: number): void {
  while (w.stepCount < step) {
    if (w.stepCount === 1500) w.setRudderCommand(0, degToRad(-15));
    if (w.stepCount === 4500) w.setRudderCommand(0, degToRad(20));
    if (w.stepCount === 4600) w.setEngineOrder(0, 'half_ahead');
    w.step();
  }
}

const bits = (w: World) => [0, 1].map((i) => [...w.state(i)]);

describe('runTail: a reload comes back where the run was, not at its last stored checkpoint', () => {
  it('checkpoint at step 4000 + the tail to step 5200 = the uninterrupted run, bit for bit', () => {
    const live = buildWorld(file);
    expect(live.autopilot(1)).not.toBeNull();
    drive(live, 4000);
    const cp = takeRunCheckpoint(live, file, false, 0);
    drive(live, 5200);
    const tail = runTail(live, cp.stepCount);
    expect(tail.stepCount).toBe(5200);
    // Ship 0's key command at 4500 s·20, the file's at 250 s after the checkpoint (200 s), the order.
    expect(tail.rudder.map(([i, atS, deg]) => [i, atS, deg])).toEqual([
      [0, 225, 20],
      [0, 250, -25],
    ]);
    expect(tail.engine).toEqual([[0, 230, 'half_ahead']]);

    // Through localStorage's JSON, as the session keeps it.
    const back = parseRunTail(JSON.parse(JSON.stringify(tail)));
    const run = runToRestore(cp, back);
    expect(run.stepCount).toBe(5200);
    const restored = restoredWorld(cp, run.scenario, run.stepCount);
    while (restored.stepCount < run.stepCount) restored.step();
    expect(bits(restored)).toEqual(bits(live));
    expect(restored.engineOrder(0)).toBe('half_ahead');
    // And it runs on alike (the file's later commands are still scheduled).
    drive(live, 6000);
    while (restored.stepCount < 6000) restored.step();
    expect(bits(restored)).toEqual(bits(live));
  });

  it('a tail that does not cover the stored checkpoint is not used: the checkpoint alone', () => {
    const live = buildWorld(file);
    drive(live, 3000);
    const cp = takeRunCheckpoint(live, file, false, 0);
    drive(live, 3600);
    // Taken from a later checkpoint than the one the store holds (its write finished, this one's not).
    expect(runToRestore(cp, runTail(live, 3200)).stepCount).toBe(3000);
    // Older than the run's end: fine; ending before the checkpoint: not used.
    expect(runToRestore(cp, { ...runTail(live, 2000), stepCount: 2900 }).stepCount).toBe(3000);
  });

  it('a command given after the checkpoint at its very step (same gap between frames) is replayed, once', () => {
    const live = buildWorld(file);
    drive(live, 2000);
    const cp = takeRunCheckpoint(live, file, false, 0);
    // After the save's checkpoint, before the next frame: recorded at the checkpoint's time.
    live.setRudderCommand(0, degToRad(-10));
    live.setEngineOrder(0, 'slow_ahead');
    drive(live, 3000);
    const tail = runTail(live, cp.stepCount);
    expect(tail.rudder).toContainEqual([0, 100, -10]);
    expect(tail.engine).toContainEqual([0, 100, 'slow_ahead']);
    const run = runToRestore(cp, parseRunTail(JSON.parse(JSON.stringify(tail))));
    const restored = restoredWorld(cp, run.scenario, run.stepCount);
    while (restored.stepCount < run.stepCount) restored.step();
    expect(bits(restored)).toEqual(bits(live));
    expect(restored.commandHistory(0)).toEqual(live.commandHistory(0));
    expect(restored.engineHistory(0)).toEqual(live.engineHistory(0));
    // A command the checkpoint already has (given before it) is not given twice.
    const before = buildWorld(file);
    drive(before, 2000);
    before.setRudderCommand(0, degToRad(-10));
    const cp2 = takeRunCheckpoint(before, file, false, 0);
    drive(before, 2400);
    const run2 = runToRestore(cp2, runTail(before, cp2.stepCount));
    const again = restoredWorld(cp2, run2.scenario, run2.stepCount);
    while (again.stepCount < run2.stepCount) again.step();
    expect(bits(again)).toEqual(bits(before));
    expect(again.commandHistory(0)).toEqual(before.commandHistory(0));
  });

  it('paused: a command after the checkpoint at the same step is kept by a tail that ends there', () => {
    const live = buildWorld(file);
    drive(live, 2000);
    const cp = takeRunCheckpoint(live, file, false, 0);
    live.setRudderCommand(0, degToRad(30));
    const run = runToRestore(cp, runTail(live, cp.stepCount));
    expect(run.stepCount).toBe(2000);
    const restored = restoredWorld(cp, run.scenario, run.stepCount);
    expect(restored.rudderCommandRad(0)).toBe(live.rudderCommandRad(0));
    drive(live, 2600);
    while (restored.stepCount < 2600) restored.step();
    expect(bits(restored)).toEqual(bits(live));
  });

  it('parseRunTail refuses what is not a tail', () => {
    expect(parseRunTail(null)).toBeUndefined();
    expect(parseRunTail({ fromStep: 1, stepCount: 2, rudder: [[0, 1]], engine: [] })).toBeUndefined();
    expect(parseRunTail({ fromStep: 1, stepCount: 2, rudder: [], engine: [[0, 1, 'warp']] })).toBeUndefined();
    expect(parseRunTail({ fromStep: -1, stepCount: 2, rudder: [], engine: [] })).toBeUndefined();
    expect(parseRunTail({ fromStep: 1, stepCount: 2, rudder: [[0, 1, 5]], engine: [] })).toBeDefined();
  });
});
