import { describe, expect, it } from 'vitest';
import {
  SessionCheckpoints,
  parseRunCheckpoint,
  recordedAtCheckpoint,
  restoreRun,
  restoredWorld,
  resumeScenario,
  takeRunCheckpoint,
  type RunCheckpoint,
} from '../../../../src/app/persist/runRestore';
import { loadSession, saveSession } from '../../../../src/app/persist/session';
import { buildWorld, recordedScenario, validateScenario, type Scenario } from '../../../../src/io/scenario';
import { degToRad } from '../../../../src/units/units';
import type { World } from '../../../../src/sim/world/world';
import {
  encodePackedCheckpoint,
  packCheckpoint,
  type PackedCheckpoint,
} from '../../../../src/sim/packed/index';
import { memoryStorage } from '../../helpers';
import { vlccFileShip } from '../../../scenarioFiles';

/** A file with commands before and after the reload point (t = 200 s). */
const own = validateScenario({
  version: 1,
  name: 'restore',
  dtS: 0.05,
  ships: [
    vlccFileShip({
      rudderCommands: [
        { atS: 0, deg: 10 },
        { atS: 250, deg: -25 },
      ],
    }),
  ],
});

/** Runs `w` to `step`, with live commands (as keys would give) at steps 1000 and 3000. */
function drive(w: World, step: number): void {
  while (w.stepCount < step) {
    if (w.stepCount === 1000) w.setRudderCommand(0, degToRad(-15));
    if (w.stepCount === 3000) w.setRudderCommand(0, degToRad(20));
    w.step();
  }
}

describe('restoring the page run from a checkpoint', () => {
  it('at the saved step: the very bits, and the file’s later commands still come', () => {
    const a = buildWorld(own);
    drive(a, 4000);
    const cp = takeRunCheckpoint(a, own, false, 0);
    const recorded = recordedScenario(own, a);
    const b = restoredWorld(cp, recorded, 4000);
    expect(Array.from(b.state(0))).toEqual(Array.from(a.state(0)));
    expect(b.commandHistory(0)).toEqual(a.commandHistory(0));
    drive(a, 8000);
    drive(b, 8000);
    expect(Array.from(b.state(0))).toEqual(Array.from(a.state(0)));
    // The command at 250 s (after the reload point) was applied in both.
    expect(b.rudderCommandRad(0)).toBe(degToRad(-25));
  });

  it('from an earlier checkpoint: replays the recorded commands after it', () => {
    const a = buildWorld(own);
    drive(a, 2000);
    const cp = takeRunCheckpoint(a, own, false, 0);
    drive(a, 4000); // the live command at step 3000 comes after the checkpoint
    const recorded = recordedScenario(own, a);
    const b = restoredWorld(cp, recorded, 4000);
    expect(b.stepCount).toBe(2000);
    // No live input here: the command at step 3000 comes from the recorded run alone.
    while (b.stepCount < 4000) b.step();
    // Commands after the checkpoint replay from the file's 12-digit form: ~1e-12 of a degree.
    for (let k = 0; k < 4; k++) expect(b.state(0)[k]).toBeCloseTo(a.state(0)[k], 9);
    expect(b.rudderCommandRad(0)).toBeCloseTo(degToRad(20), 12);
  });

  it('a traffic fleet on route pilots, from IndexedDB’s checkpoint alone: the very bits, no pilot built twice', () => {
    const fleet = validateScenario({
      ...own,
      traffic: {
        seed: 3,
        count: 40,
        lane: { from: { latDeg: 22.2, lngDeg: 91.85 }, to: { latDeg: 22.4, lngDeg: 92.3 }, widthM: 20000 },
        speedKn: { min: 8, max: 16 },
        lengthM: { min: 80, max: 300 },
      },
    });
    const a = buildWorld(fleet);
    drive(a, 1500);
    const cp = takeRunCheckpoint(a, fleet, false, 0);
    const b = restoredWorld(cp, recordedAtCheckpoint(cp), 1500);
    expect(b.shipCount).toBe(41);
    expect(b.autopilot(5)).not.toBeNull();
    const bits = (w: World) => encodePackedCheckpoint(packCheckpoint(w));
    expect(bits(b)).toBe(bits(a));
    drive(a, 6000);
    drive(b, 6000);
    expect(bits(b)).toBe(bits(a));
    // The file's command at 250 s came after the checkpoint, in both.
    expect(b.rudderCommandRad(0)).toBe(a.rudderCommandRad(0));
  });

  it('localStorage: a recorded run newer than its checkpoint keeps a command given just after it, at its step', () => {
    const live = buildWorld(own);
    drive(live, 2000);
    const cp = takeRunCheckpoint(live, own, false, 0);
    live.setRudderCommand(0, degToRad(-10));
    drive(live, 3500);
    const restored = restoredWorld(cp, recordedScenario(own, live), 3500);
    while (restored.stepCount < 3500) restored.step();
    expect([...restored.state(0)]).toEqual([...live.state(0)]);
    expect(recordedScenario(own, restored)).toEqual(recordedScenario(own, live));
  });

  it('resumeScenario keeps only the later scheduled commands of the run’s own scenario', () => {
    const a = buildWorld(own);
    drive(a, 4000);
    const s = resumeScenario(recordedScenario(own, a), own, 4000);
    expect(s.ships[0].rudderCommands.map((c) => c.atS)).toEqual([0, 50, 150, 250]);
  });

  it('falls back to a replay from t = 0, and says so, when the checkpoint cannot be used', () => {
    const calls: (RunCheckpoint | undefined)[] = [];
    const controller = {
      startScenario(_s: Scenario, _n: number, _p: boolean, from?: RunCheckpoint) {
        calls.push(from);
        if (from) throw new Error('checkpoint world: must be an object');
      },
    };
    const bad: RunCheckpoint = {
      scenario: own,
      stepCount: 10,
      data: {} as PackedCheckpoint,
      autopilotOn: false,
      manualDegBeforePilot: 0,
    };
    const info = restoreRun(controller, own, 10, bad, () => 0);
    expect(calls).toEqual([bad, undefined]);
    expect(info.fromCheckpoint).toBe(false);
    expect(info.note).toMatch(
      /could not be used — checkpoint world: must be an object — so it was re-simulated/,
    );
    // A checkpoint ahead of the saved run is not used at all.
    expect(restoreRun(controller, own, 5, bad, () => 0).note).toBe('');
  });

  it('the session keeps the checkpoint when it fits, and the run without it when not', () => {
    const a = buildWorld(own);
    drive(a, 100);
    const cp = takeRunCheckpoint(a, own, true, 7);
    const run = { scenario: recordedScenario(own, a), stepCount: 100, checkpoint: cp };
    const roomy = memoryStorage();
    expect(saveSession(roomy, { texts: {}, run })).toBe('all');
    const back = loadSession(roomy)!.run!.checkpoint!;
    expect(back.data).toEqual(cp.data);
    expect(back.autopilotOn).toBe(true);
    expect(back.manualDegBeforePilot).toBe(7);
    const tight = memoryStorage(roomy.getItem('mts.session.v1')!.length - 1);
    expect(saveSession(tight, { texts: {}, run })).toBe('without checkpoint: full');
    // One too big for the storage is not even encoded.
    expect(saveSession(roomy, { texts: {}, run }, 1000)).toBe('without checkpoint: too big');
    expect(loadSession(tight)!.run!.checkpoint).toBeUndefined();
    expect(loadSession(tight)!.run!.stepCount).toBe(100);
    expect(parseRunCheckpoint({ ...cp, data: 5 })).toBeNull();
  });

  it('takes a session checkpoint when due, keeps it for the same run only', () => {
    const sc = new SessionCheckpoints();
    const a = buildWorld(own);
    let taken = 0;
    const take = () => (taken++, takeRunCheckpoint(a, own, false, 0));
    expect(sc.forSave(a, take, 0)?.stepCount).toBe(0);
    drive(a, 10);
    expect(sc.forSave(a, take, 1000)?.stepCount).toBe(0); // not due yet: the last one
    expect(sc.forSave(a, take, 2500)?.stepCount).toBe(10);
    expect(taken).toBe(2);
    const other = buildWorld(own);
    expect(sc.forSave(other, () => takeRunCheckpoint(other, own, false, 0), 2600)?.stepCount).toBe(0);
    expect(sc.forSave(null, take, 2700)).toBeNull();
  });
});
