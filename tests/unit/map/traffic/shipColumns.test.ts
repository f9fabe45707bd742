import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { FrameRecord, frameOfShips } from '../../../../src/sim/frame/frameRecord';
import { ShipColumns, readShipColumns } from '../../../../src/map/traffic/shipColumns';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

describe('ship columns for the traffic canvas and table', () => {
  it('read from the world’s frame record the same values as from a record of its ship objects; SOG/COG over ground', () => {
    const w = new World({ environment: { current: new UniformCurrent(degToRad(90), knToMps(3)) } });
    for (let i = 0; i < 5; i++)
      w.addShip({
        ...vlccSpec({ latDeg: 22 + i * 0.02, headingDeg: 72 * i, commands: [] }),
        name: `S${i}`,
        ...(i ? { role: 'traffic' as const } : {}),
      });
    w.steps(200);
    const fromObjects = readShipColumns(frameOfShips(w.snapshot().ships), new ShipColumns());
    const fromColumns = readShipColumns(new FrameRecord(w.columns()), new ShipColumns());
    expect(fromColumns.count).toBe(5);
    const n = 5;
    for (const k of ['index', 'latDeg', 'lngDeg', 'headingDeg', 'cogDeg', 'sogKn', 'lengthM', 'own'] as const)
      expect([k, Array.from(fromColumns[k].subarray(0, n))]).toEqual([
        k,
        Array.from(fromObjects[k].subarray(0, n)),
      ]);
    expect(fromColumns.names).toEqual(fromObjects.names);
    expect(fromColumns.tS).toBe(fromObjects.tS);
    // Heading 000 at 15.5 kn in a 3 kn current setting east: over ground ≈ 15.79 kn, ≈ 011°.
    expect(fromColumns.sogKn[0]).toBeCloseTo(Math.hypot(15.5, 3), 6);
    expect(fromColumns.cogDeg[0]).toBeCloseTo((Math.atan2(3, 15.5) * 180) / Math.PI, 6);
  });
});
