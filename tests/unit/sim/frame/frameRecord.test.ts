/**
 * The frame record: one shape for the running page, the idle preview and the CLI. Its per-ship
 * objects come from its columns alone and hold what the World says (read through the World's own
 * accessors, converted here independently); a preview made from ship objects has the same shape
 * and gives the same objects back.
 */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { FrameRecord, frameOfShips, isOwnShip, ownShipIndices } from '../../../../src/sim/frame/frameRecord';
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R } from '../../../../src/sim/ship';
import { WORLD_COLUMN_NAMES } from '../../../../src/sim/worldColumns';
import { degToRad, knToMps, mpsToKn, radToDeg, wrapDeg360 } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

function fleet(n: number): World {
  const w = new World({ environment: { current: new UniformCurrent(degToRad(200), knToMps(1.5)) } });
  for (let i = 0; i < n; i++)
    w.addShip({
      ...vlccSpec({
        latDeg: 22 + i * 0.01,
        headingDeg: 10 * i,
        commands: [{ atS: 0, deg: i % 2 ? 20 : -10 }],
      }),
      name: `S${i}`,
      ...(i === 0 || i === 3 ? {} : { role: 'traffic' as const }),
      ...(i === 5 ? { ghostOf: 0 } : {}),
    });
  w.steps(400);
  return w;
}

describe('frame record', () => {
  it('each ship’s object holds what the World says (its accessors, converted here)', () => {
    const w = fleet(6);
    w.setEngineOrder(3, 'half_ahead');
    const f = new FrameRecord(w.columns());
    expect([f.count, f.tS, f.stepCount]).toEqual([6, w.tS, w.stepCount]);
    const v = new Float64Array(2);
    for (let i = 0; i < 6; i++) {
      const s = f.ship(i)!;
      const y = w.state(i);
      const spec = w.spec(i);
      w.velocityOverGroundMps(i, v);
      expect(s).toMatchObject({
        index: i,
        name: spec.name,
        modelType: spec.model.type,
        role: spec.role ?? 'own',
        tS: w.tS,
        latDeg: radToDeg(w.latRad(i)),
        lngDeg: radToDeg(w.lngRad(i)),
        northM: y[IDX_NORTH],
        eastM: y[IDX_EAST],
        headingDeg: wrapDeg360(radToDeg(y[IDX_PSI])),
        rotDegPerS: radToDeg(y[IDX_R]),
        rudderDeg: radToDeg(w.rudderRad(i)),
        rudderCommandDeg: radToDeg(w.rudderCommandRad(i)),
        speedKn: mpsToKn(w.speedThroughWaterMps(i)),
        lengthM: spec.lengthM,
        breadthM: spec.breadthM,
        engineOrder: w.engineOrder(i),
        currentKn: 1.5,
      });
      expect(s.ghostOf).toBe(spec.ghostOf);
      expect(s.sogKn).toBeCloseTo(mpsToKn(Math.hypot(v[0], v[1])), 9);
      expect(s.cogDeg).toBeCloseTo(wrapDeg360(radToDeg(Math.atan2(v[1], v[0]))), 9);
      expect(s.currentToDeg).toBeCloseTo(200, 9);
      // SI beside display: the World's own numbers, not converted back.
      expect([f.columns.latRad[i], f.columns.headingRad[i], f.columns.vNorthMps[i]]).toEqual([
        w.latRad(i),
        y[IDX_PSI],
        v[0],
      ]);
    }
    // The world's other readers get the same objects: shipSnapshot and snapshot() are rows of the same columns.
    expect(f.ships).toEqual(w.snapshot().ships);
    expect(f.ship(4)).toEqual(w.shipSnapshot(4));
  });

  it('builds an object once, on first ask; none for a ship that is not there', () => {
    const w = fleet(8);
    const f = new FrameRecord(w.columns());
    expect(ownShipIndices(f)).toEqual([0, 3]);
    expect(isOwnShip(f, 3)).toBe(true);
    expect(isOwnShip(f, 4)).toBe(false);
    const a = f.ship(5);
    expect(f.ship(5)).toBe(a);
    expect(f.ships[5]).toBe(a); // the object already built is reused
    expect(f.ship(8)).toBeUndefined();
    expect(f.ship(-1)).toBeUndefined();
  });

  it('the idle preview (ships at their starts, from objects) has the same shape and gives its objects back', () => {
    const w = fleet(4);
    const ships = w.snapshot().ships;
    const preview = frameOfShips(ships, w.tS, w.stepCount);
    const live = w.columns();
    for (const name of WORLD_COLUMN_NAMES)
      expect([name, preview.columns[name].length >= 4]).toEqual([name, true]);
    expect(Object.keys(preview.columns).sort()).toEqual(Object.keys(live).sort());
    expect(preview.ships).toEqual(ships);
    for (let i = 0; i < 4; i++) {
      expect(preview.columns.latRad[i]).toBeCloseTo(live.latRad[i], 15);
      expect(preview.columns.vEastMps[i]).toBeCloseTo(live.vEastMps[i], 9);
    }
    // A preview of some ships only (the map's, without the own ship): found by their world index.
    const some = frameOfShips(ships.slice(1), 0, 0);
    expect(some.count).toBe(3);
    expect(some.ship(0)).toBeUndefined();
    expect(some.ship(2)).toEqual({ ...ships[2], tS: 0 });
    expect(ownShipIndices(some)).toEqual([3]);
  });
});
