import { describe, expect, it } from 'vitest';
import { World } from '../../../src/sim/world/world';
import { createWorldColumns, DISPLAY_COLUMN_NAMES } from '../../../src/sim/worldColumns';
import { createMmgModel } from '../../../src/sim/presets/index';
import { degToRad, knToMps } from '../../../src/units/units';
import { vlccSpec } from '../helpers';

function mixedWorld(n: number): World {
  const w = new World();
  for (let i = 0; i < n; i++) addMixed(w, i);
  return w;
}

function addMixed(w: World, i: number): void {
  const base = vlccSpec({
    latDeg: -50 + i * 3,
    lngDeg: 179.9 - i,
    headingDeg: i * 40,
    commands: [{ atS: i, deg: 35 - 7 * i }],
  });
  if (i % 3 === 2)
    w.addShip({
      ...base,
      model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5), lengthM: 320, breadthM: 58 }),
    });
  else w.addShip(base);
}

function expectSameAsSnapshots(w: World, cols: ReturnType<World['columns']>): void {
  expect(cols.count).toBe(w.shipCount);
  expect(cols.tS).toBe(w.tS);
  expect(cols.stepCount).toBe(w.stepCount);
  for (let i = 0; i < w.shipCount; i++) {
    const s = w.shipSnapshot(i);
    for (const name of DISPLAY_COLUMN_NAMES) expect([name, i, cols[name][i]]).toEqual([name, i, s[name]]);
  }
}

describe('columnar world snapshot', () => {
  it('holds, column by column, exactly the numbers of shipSnapshot (Nomoto and MMG ships)', () => {
    const w = mixedWorld(7);
    w.steps(700);
    w.setRudderCommand(1, degToRad(-12));
    w.steps(3);
    expectSameAsSnapshots(w, w.columns());
  });

  it('fills the same arrays frame after frame, and grows when ships are added', () => {
    const w = mixedWorld(3);
    const a = w.columns();
    const lat = a.latDeg;
    w.steps(10);
    const b = w.columns();
    expect(b).toBe(a);
    expect(b.latDeg).toBe(lat); // filled in place: no new arrays per frame
    for (let i = 3; i < 40; i++) addMixed(w, i % 9);
    w.steps(5);
    const c = w.columns();
    expect(c.latDeg.length).toBeGreaterThanOrEqual(40);
    expectSameAsSnapshots(w, c);
  });

  it('fills a caller-owned buffer when given one (double buffering), leaving the other as it was', () => {
    const w = mixedWorld(4);
    const front = createWorldColumns(4);
    const back = createWorldColumns(1);
    w.columns(front);
    const before = Float64Array.from(front.headingDeg);
    w.steps(100);
    w.columns(back);
    expect(Array.from(front.headingDeg)).toEqual(Array.from(before));
    expectSameAsSnapshots(w, back);
  });
});
