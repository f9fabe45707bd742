/** Packing a world's state now into a PackedCheckpoint (the layout is in layout.ts). */
import { ENGINE_ORDERS, type EngineOrder } from '../models/engine';
import { SHIP_COLUMN_NAMES } from '../shipColumns';
import type { World } from '../world/world';
import { CheckpointError } from './checkpointError';
import { PACKED_CHECKPOINT_VERSION, type PackedCheckpoint, type PackedHistory } from './layout';
import { packPilots } from './pilotPack';
import { packAvoidance } from './avoidancePack';

const orderIndex = new Map<string, number>(ENGINE_ORDERS.map((o, i) => [o, i]));

function orderCode(o: EngineOrder): number {
  const k = orderIndex.get(o);
  if (k === undefined) throw new CheckpointError(`engine order ${String(o)} is not one checkpoints know`);
  return k;
}

/** The world's state now, packed (with the command histories unless told not to). */
export function packCheckpoint(world: World, options: { readonly history?: boolean } = {}): PackedCheckpoint {
  const s = world.exportState(false);
  const n = s.shipCount;
  const columns = new Float64Array(n * SHIP_COLUMN_NAMES.length);
  SHIP_COLUMN_NAMES.forEach((name, k) => columns.set(s.columns[name], k * n));
  const stateOffsets = new Int32Array(n + 1);
  let len = 0;
  for (let i = 0; i < n; i++) {
    stateOffsets[i] = len;
    len += s.states[i].length;
  }
  stateOffsets[n] = len;
  const states = new Float64Array(len);
  for (let i = 0; i < n; i++) states.set(s.states[i], stateOffsets[i]);
  const engineOrders = new Uint8Array(n);
  for (let i = 0; i < n; i++) engineOrders[i] = orderCode(s.engineOrders[i]);
  const avoidance = packAvoidance(world);
  return {
    version: PACKED_CHECKPOINT_VERSION,
    dtS: s.dtS,
    stepCount: s.stepCount,
    shipCount: n,
    columnNames: SHIP_COLUMN_NAMES,
    columns,
    stateOffsets,
    states,
    engineOrders,
    modelRevPerS: s.modelRevPerS,
    ...((options.history ?? true) ? { history: packHistory(world) } : {}),
    pilots: packPilots(world),
    ...(avoidance ? { avoidance } : {}),
  };
}

function packHistory(world: World): PackedHistory {
  const n = world.shipCount;
  const rudderOffsets = new Int32Array(n + 1);
  const engineOffsets = new Int32Array(n + 1);
  let r = 0;
  let e = 0;
  for (let i = 0; i < n; i++) {
    rudderOffsets[i] = r;
    engineOffsets[i] = e;
    r += world.commandHistory(i).length;
    e += world.engineHistory(i).length;
  }
  rudderOffsets[n] = r;
  engineOffsets[n] = e;
  const rudder = new Float64Array(2 * r);
  const engineAtS = new Float64Array(e);
  const engineOrders = new Uint8Array(e);
  for (let i = 0; i < n; i++) {
    let k = 2 * rudderOffsets[i];
    for (const c of world.commandHistory(i)) {
      rudder[k++] = c.atS;
      rudder[k++] = c.rad;
    }
    k = engineOffsets[i];
    for (const c of world.engineHistory(i)) {
      engineAtS[k] = c.atS;
      engineOrders[k++] = orderCode(c.order);
    }
  }
  return { rudderOffsets, rudder, engineOffsets, engineAtS, engineOrders };
}
