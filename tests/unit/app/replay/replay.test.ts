import { describe, expect, it } from 'vitest';
import { createReplay, lastCommandS, replaySource } from '../../../../src/app/replay/replay';
import { Controller } from '../../../../src/app/run/controller';
import { nullMapView } from '../../../../src/map/nullMapView';
import { manualAnimationFrames } from '../../helpers';
import { validateScenario, type Scenario } from '../../../../src/io/scenario';
import { vlccFileShip } from '../../../scenarioFiles';

const ship = (rudderAtS: number[], engineAtS: number[] = []) =>
  vlccFileShip({
    name: 'Trial ship',
    rudderCommands: rudderAtS.map((atS) => ({ atS, deg: 10 })),
    ...(engineAtS.length ? { engineCommands: engineAtS.map((atS) => ({ atS, order: 'stop' })) } : {}),
  });

const file = (ships: object[]): Scenario =>
  validateScenario({ version: 1, name: 'replay', dtS: 0.05, ships });

/** No run yet: the loaded file is what "Replay run" replays. */
const idle = { recorded: () => null };

describe('replaySource: a loaded file without a duration', () => {
  it('replays to ten minutes after its last command, an engine command included', () => {
    // A stopping trial: the rudder at t = 0, Stop engine at t = 900 s.
    const s = file([ship([0], [900])]);
    expect(lastCommandS(s)).toBe(900);
    expect(replaySource(idle, s)?.endS).toBe(1500);
    // The rudder's last command later than the engine's: the rudder's counts.
    expect(replaySource(idle, file([ship([0, 1200], [900])]))?.endS).toBe(1800);
    expect(replaySource(idle, file([ship([])]))?.endS).toBe(600);
  });

  it('takes every ship into account, and does not throw on a huge fleet', () => {
    const one = file([ship([0, 30])]);
    // 100 000 ships of 5 commands each (built by hand: the schema allows fewer), the last
    // command on the last ship: 500 000 times, more than a call's argument list takes.
    const ships = Array.from({ length: 100_000 }, (_, i) => ({
      ...one.ships[0],
      rudderCommands: [10, 20, 30, 40, i === 99_999 ? 4000 : 50].map((atS) => ({ atS, rad: 0.1 })),
    }));
    const huge = { ...one, ships } as unknown as Scenario;
    expect(replaySource(idle, huge)?.endS).toBe(4600);
  });
});

describe('createReplay: the replay is one run', () => {
  // The page's controller in Node (stand-in views), frames by hand, a stand-in for window's timers.
  const { frame } = manualAnimationFrames();
  (globalThis as { window?: unknown }).window ??= globalThis;

  function openReplay() {
    const c = new Controller({
      map: () => nullMapView,
      notify() {},
      queueChanged() {},
      follow() {},
      timeScaleChanged() {},
      mapSize: () => ({ widthPx: 600, heightPx: 500 }),
    });
    c.setTimeScale(50);
    const scenario = file([ship([0])]);
    const replay = createReplay({
      controller: c,
      source: () => ({ scenario, endS: 60 }),
      beforeOpen() {},
      geodesy: () => undefined,
      notify() {},
    });
    replay.handlers.open();
    return { c, replay };
  }

  it('follows its run: playing shows the run’s time, and it pauses at its end', () => {
    const { c, replay } = openReplay();
    expect(replay.tick()).toMatchObject({ open: true, tS: 0, endS: 60, playing: false });
    replay.handlers.playPause();
    for (let ms = 0; ms <= 2000 && c.state === 'running'; ms += 100) {
      frame(ms);
      replay.tick();
    }
    const v = replay.tick();
    expect(v.open).toBe(true);
    expect(v.playing).toBe(false);
    expect(v.tS).toBeCloseTo(60, 9);
    replay.handlers.close();
  });

  it('ends when another run replaces its run (a Start: a new run id), not by comparing worlds', () => {
    const { c, replay } = openReplay();
    const replayRun = c.runId;
    expect(replayRun).toBeGreaterThan(0);
    c.startScenario(file([ship([0])]), 0, true);
    expect(c.runId).not.toBe(replayRun);
    expect(replay.tick().open).toBe(false);
  });
});
