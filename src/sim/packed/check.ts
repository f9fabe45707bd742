/**
 * Checking data that may come from storage is a packed checkpoint of this build: every array's kind
 * and length, the offsets, the engine orders and the pilots' shape indices.
 */
import { ENGINE_ORDERS } from '../models/engine';
import { SHIP_COLUMN_NAMES } from '../shipColumns';
import { CheckpointError } from './checkpointError';
import { PACKED_CHECKPOINT_VERSION, type PackedCheckpoint } from './layout';
import { isPlain } from './plainData';
import { checkAvoidance } from './avoidancePack';

/** `raw` as a PackedCheckpoint once checked; throws CheckpointError naming the field. */
export function checkPacked(raw: unknown): PackedCheckpoint {
  const fail = (field: string, why: string): never => {
    throw new CheckpointError(`checkpoint ${field}: ${why}`);
  };
  if (!isPlain(raw)) return fail('', 'must be an object');
  const r = raw as Record<string, unknown>;
  if (r.version !== PACKED_CHECKPOINT_VERSION) fail('version', `must be ${PACKED_CHECKPOINT_VERSION}`);
  for (const k of ['dtS', 'stepCount', 'shipCount'] as const)
    if (typeof r[k] !== 'number' || !Number.isFinite(r[k])) fail(k, 'must be a number');
  const n = r.shipCount as number;
  if (!Number.isInteger(n) || n < 0) fail('shipCount', 'must be a whole number ≥ 0');
  const names = r.columnNames;
  if (
    !Array.isArray(names) ||
    names.length !== SHIP_COLUMN_NAMES.length ||
    !SHIP_COLUMN_NAMES.every((c, k) => names[k] === c)
  )
    fail('columnNames', 'must be this build’s ship columns');
  const f64 = (v: unknown, field: string, len?: number): Float64Array => {
    if (!(v instanceof Float64Array) || (len !== undefined && v.length !== len))
      return fail(field, len === undefined ? 'must be a list of numbers' : `must hold ${len} numbers`);
    return v;
  };
  const offsets = (v: unknown, field: string, count: number, total: number, per = 1): Int32Array => {
    if (!(v instanceof Int32Array) || v.length !== count + 1)
      return fail(field, `must hold ${count + 1} offsets`);
    if (v[0] !== 0 || v[count] * per !== total) fail(field, 'must start at 0 and end at the data’s length');
    for (let i = 0; i < count; i++) if (!(v[i + 1] >= v[i])) fail(field, 'must not decrease');
    return v;
  };
  const orders = (v: unknown, field: string, len: number): Uint8Array => {
    if (!(v instanceof Uint8Array) || v.length !== len) return fail(field, `must hold ${len} engine orders`);
    for (let i = 0; i < len; i++)
      if (v[i] >= ENGINE_ORDERS.length) fail(field, 'holds an unknown engine order');
    return v;
  };
  f64(r.columns, 'columns', n * SHIP_COLUMN_NAMES.length);
  const states = f64(r.states, 'states');
  offsets(r.stateOffsets, 'stateOffsets', n, states.length);
  orders(r.engineOrders, 'engineOrders', n);
  f64(r.modelRevPerS, 'modelRevPerS', n);
  if (r.history !== undefined) {
    const h = r.history;
    if (!isPlain(h)) return fail('history', 'must be an object');
    const hr = h as Record<string, unknown>;
    const rudder = f64(hr.rudder, 'history.rudder');
    offsets(hr.rudderOffsets, 'history.rudderOffsets', n, rudder.length, 2);
    const at = f64(hr.engineAtS, 'history.engineAtS');
    offsets(hr.engineOffsets, 'history.engineOffsets', n, at.length);
    orders(hr.engineOrders, 'history.engineOrders', at.length);
  }
  const pl = r.pilots;
  if (!isPlain(pl)) return fail('pilots', 'must be an object');
  const pr = pl as Record<string, unknown>;
  if (!Array.isArray(pr.shapes) || !pr.shapes.every((s) => Array.isArray(s)))
    fail('pilots.shapes', 'must be a list of token lists');
  if (!(pr.shapeOf instanceof Int32Array) || pr.shapeOf.length !== n)
    fail('pilots.shapeOf', `must hold ${n} entries`);
  const shapeCount = (pr.shapes as unknown[]).length;
  for (const s of pr.shapeOf as Int32Array)
    if (s < -1 || s >= shapeCount) fail('pilots.shapeOf', 'names a shape that is not there');
  const values = f64(pr.values, 'pilots.values');
  offsets(pr.offsets, 'pilots.offsets', n, values.length);
  if (r.avoidance !== undefined) checkAvoidance(r.avoidance, n);
  return raw as unknown as PackedCheckpoint;
}
