import { describe, expect, it, vi } from 'vitest';
import { World } from '../../../src/sim/world/world';
import { UniformCurrent } from '../../../src/sim/environment/current';
import { ColumnarSnapshot } from '../../../src/sim/columnarSnapshot';
import { isOwnShip, ownShipIndices, shipCountOf, shipOf } from '../../../src/sim/snapshotAccess';
import { degToRad, knToMps } from '../../../src/units/units';
import { vlccSpec } from '../helpers';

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
    });
  w.steps(400);
  return w;
}

describe('columnar snapshot', () => {
  it('builds no ship object until asked, then only the one asked for (once)', () => {
    const w = fleet(8);
    const spy = vi.spyOn(w, 'shipSnapshot');
    const s = new ColumnarSnapshot(w);
    expect(spy).not.toHaveBeenCalled();
    expect(shipCountOf(s)).toBe(8);
    expect(ownShipIndices(s)).toEqual([0, 3]);
    expect(isOwnShip(s, 3)).toBe(true);
    expect(isOwnShip(s, 4)).toBe(false);
    expect(spy).not.toHaveBeenCalled();
    const a = shipOf(s, 5);
    expect(shipOf(s, 5)).toBe(a);
    expect(spy).toHaveBeenCalledTimes(1);
    expect(shipOf(s, 8)).toBeUndefined();
    expect(shipOf(s, -1)).toBeUndefined();
    expect(spy).toHaveBeenCalledTimes(1);
  });

  it('holds exactly what World.snapshot() holds, objects and columns alike', () => {
    const w = fleet(6);
    const plain = w.snapshot();
    const s = new ColumnarSnapshot(w);
    expect(shipOf(s, 2)).toEqual(plain.ships[2]);
    expect(s.ships).toEqual(plain.ships);
    expect(s.ships[2]).toBe(shipOf(s, 2)); // the object already built is reused
    expect([s.tS, s.stepCount]).toEqual([plain.tS, plain.stepCount]);
    for (let i = 0; i < 6; i++) {
      expect(s.columns.sogKn[i]).toBe(plain.ships[i].sogKn);
      expect(s.columns.cogDeg[i]).toBe(plain.ships[i].cogDeg);
      expect(s.columns.names[i]).toBe(plain.ships[i].name);
      expect(s.columns.own[i]).toBe(plain.ships[i].role === 'own' ? 1 : 0);
    }
    // The access helpers give the same answers for the plain snapshot.
    expect(ownShipIndices(plain)).toEqual(ownShipIndices(s));
    expect(shipOf(plain, 4)).toEqual(shipOf(s, 4));
    expect(shipCountOf(plain)).toBe(6);
  });
});
