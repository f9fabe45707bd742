/**
 * The encounter monitor reads the frame record's SI columns, not the World: they must hold, bit
 * for bit, what ShipKinematics.readWorld reads from the World (still water and with a current,
 * Nomoto and MMG ships, own and traffic).
 */
import { describe, expect, it } from 'vitest';
import { kinematicsFromFrame } from '../../../../src/app/traffic/trafficRows';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { createMmgModel } from '../../../../src/sim/presets/index';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { World } from '../../../../src/sim/world/world';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

function fleet(world: World): World {
  for (let i = 0; i < 5; i++) {
    const base = vlccSpec({
      latDeg: 10 + i * 0.01,
      lngDeg: 179.99,
      headingDeg: i * 70,
      commands: [{ atS: 0, deg: 30 - 15 * i }],
    });
    world.addShip({
      ...base,
      ...(i % 2 === 1
        ? { model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5), lengthM: 320, breadthM: 58 }) }
        : {}),
      ...(i >= 3 ? { role: 'traffic' as const } : {}),
    });
  }
  return world;
}

const fields = ['latRad', 'lngRad', 'vNorth', 'vEast', 'headingRad', 'lengthM', 'breadthM', 'own'] as const;

describe('kinematicsFromFrame', () => {
  for (const [name, make] of [
    ['still water', () => new World()],
    [
      'a current',
      () => new World({ environment: { current: new UniformCurrent(degToRad(120), knToMps(2.5)) } }),
    ],
  ] as const) {
    it(`holds exactly what readWorld reads from the World (${name})`, () => {
      const w = fleet(make());
      w.steps(400);
      const fromWorld = new ShipKinematics();
      fromWorld.readWorld(w);
      const fromFrame = kinematicsFromFrame(w.columns(), new ShipKinematics());
      expect(fromFrame.count).toBe(5);
      for (const f of fields)
        for (let i = 0; i < 5; i++) expect([f, i, fromFrame[f][i]]).toEqual([f, i, fromWorld[f][i]]);
    });
  }
});
