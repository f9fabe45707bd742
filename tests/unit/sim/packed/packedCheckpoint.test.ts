import { describe, expect, it } from 'vitest';
import { buildWorld, validateScenario, type Scenario } from '../../../../src/io/scenario';
import {
  decodePackedCheckpoint,
  encodePackedCheckpoint,
  packCheckpoint,
  packedByteLength,
  restoreCheckpoint,
  unpackCheckpoint,
  type PackedCheckpoint,
} from '../../../../src/sim/packed/index';
import type { World } from '../../../../src/sim/world/world';
import { trafficFleetFile } from '../../../scenarioFiles';

/** An own ship (a rudder and an engine command) and `count` generated traffic ships, each on a route pilot. */
const traffic = (count: number): Scenario =>
  validateScenario(
    trafficFleetFile(count, {
      rudderCommands: [{ atS: 2, deg: 10 }],
      engineCommands: [{ atS: 3, order: 'half_ahead' }],
    }),
  );

const bits = (w: World) => encodePackedCheckpoint(packCheckpoint(w));

describe('packed checkpoints', () => {
  it('a traffic fleet on route pilots: a few typed arrays and one shared shape, restored exactly', () => {
    const s = traffic(200);
    const a = buildWorld(s);
    a.steps(400);
    const p = packCheckpoint(a);
    // Every traffic pilot has one shape: no token list, object or string per ship.
    expect(p.pilots.shapes.length).toBeLessThanOrEqual(2);
    expect(p.pilots.shapeOf.filter((k) => k >= 0).length).toBe(200);
    for (const v of [p.columns, p.states, p.modelRevPerS, p.pilots.values])
      expect(v).toBeInstanceOf(Float64Array);
    expect(p.history!.rudder.length).toBe(2); // the own ship's one command: atS, rad
    expect(Array.from(p.history!.engineAtS)).toEqual([3]);
    expect(packedByteLength(p)).toBeGreaterThan(p.pilots.values.byteLength);
    const b = buildWorld(s);
    restoreCheckpoint(b, structuredClone(p));
    expect(bits(b)).toBe(bits(a));
    a.steps(400);
    b.steps(400);
    expect(bits(b)).toBe(bits(a));
  });

  it('the shape table does not grow with the fleet', () => {
    const small = packCheckpoint(buildWorld(traffic(10)));
    const big = packCheckpoint(buildWorld(traffic(300)));
    expect(JSON.stringify(big.pilots.shapes).length).toBe(JSON.stringify(small.pilots.shapes).length);
  });

  it('refuses stored data that is not a packed checkpoint of this build, naming the field', () => {
    const w = buildWorld(traffic(3));
    w.steps(40);
    const p = packCheckpoint(w);
    const refused = (q: unknown, why: RegExp) => expect(() => unpackCheckpoint(q)).toThrow(why);
    refused(null, /checkpoint : must be an object/);
    refused({ ...p, version: 1 }, /checkpoint version: must be 2/);
    refused(
      { ...p, columnNames: [...p.columnNames].reverse() },
      /columnNames: must be this build’s ship columns/,
    );
    refused({ ...p, columns: p.columns.slice(1) }, /checkpoint columns: must hold \d+ numbers/);
    const offsets = p.stateOffsets.slice();
    offsets[2] = offsets[1] - 1;
    refused({ ...p, stateOffsets: offsets }, /stateOffsets: must not decrease/);
    refused(
      { ...p, engineOrders: new Uint8Array(4).fill(200) },
      /engineOrders: holds an unknown engine order/,
    );
    refused({ ...p, pilots: { ...p.pilots, values: p.pilots.values.slice(1) } }, /pilots.offsets/);
    const shifted = p.pilots.offsets.slice();
    shifted[1] += 1;
    expect(() => unpackCheckpoint({ ...p, pilots: { ...p.pilots, offsets: shifted } })).toThrow(
      /checkpoint pilots.*(shape and numbers do not agree|fewer numbers|bad number list)/,
    );
    refused({ ...p, pilots: { ...p.pilots, shapes: [['{', 'kind', 'q']] } }, /unknown shape token q/);
  });

  it('through JSON (localStorage) the very bits, typed arrays of every kind included', () => {
    const w = buildWorld(traffic(5));
    w.steps(100);
    const p = packCheckpoint(w);
    const back: PackedCheckpoint = decodePackedCheckpoint(encodePackedCheckpoint(p));
    expect(back.stateOffsets).toBeInstanceOf(Int32Array);
    expect(back.engineOrders).toBeInstanceOf(Uint8Array);
    expect(back).toEqual(p);
  });
});
