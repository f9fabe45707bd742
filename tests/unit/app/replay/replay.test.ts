import { describe, expect, it } from 'vitest';
import { lastCommandS, replaySource } from '../../../../src/app/replay/replay';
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
