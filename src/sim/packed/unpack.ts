/** A packed checkpoint back to the world state and pilots it holds (what restore.ts puts into a world). */
import { ENGINE_ORDERS, type EngineCommand, type EngineOrder } from '../models/engine';
import type { RudderCommand } from '../ship';
import { SHIP_COLUMN_NAMES, type ShipColumnName } from '../shipColumns';
import type { WorldState } from '../world/world';
import { checkPacked } from './check';
import type { PilotCheckpoint } from './pilotConfig';
import { unpackPilot } from './pilotUnpack';
import type { PackedAvoidance } from './avoidancePack';

/** A checkpoint unpacked: the world's state, and per ship its pilot or null. */
export interface UnpackedCheckpoint {
  readonly world: WorldState;
  readonly pilots: readonly (PilotCheckpoint | null)[];
  /** Collision avoidance; undefined: none. */
  readonly avoidance?: PackedAvoidance;
}

/**
 * The world state and pilots a packed checkpoint holds, as copies, after checking every array's
 * kind and length — it may come from storage; throws CheckpointError naming what is wrong.
 */
export function unpackCheckpoint(raw: unknown): UnpackedCheckpoint {
  const p = checkPacked(raw);
  const n = p.shipCount;
  const columns = {} as Record<ShipColumnName, Float64Array>;
  SHIP_COLUMN_NAMES.forEach((name, k) => (columns[name] = p.columns.slice(k * n, (k + 1) * n)));
  const states: Float64Array[] = [];
  for (let i = 0; i < n; i++) states.push(p.states.slice(p.stateOffsets[i], p.stateOffsets[i + 1]));
  const engineOrders: EngineOrder[] = [];
  for (let i = 0; i < n; i++) engineOrders.push(ENGINE_ORDERS[p.engineOrders[i]]);
  let history: WorldState['history'];
  if (p.history) {
    const h = p.history;
    const rudder: RudderCommand[][] = [];
    const engine: EngineCommand[][] = [];
    for (let i = 0; i < n; i++) {
      const r: RudderCommand[] = [];
      for (let k = h.rudderOffsets[i]; k < h.rudderOffsets[i + 1]; k++)
        r.push({ atS: h.rudder[2 * k], rad: h.rudder[2 * k + 1] });
      rudder.push(r);
      const e: EngineCommand[] = [];
      for (let k = h.engineOffsets[i]; k < h.engineOffsets[i + 1]; k++)
        e.push({ atS: h.engineAtS[k], order: ENGINE_ORDERS[h.engineOrders[k]] });
      engine.push(e);
    }
    history = { rudder, engine };
  }
  const pilots: (PilotCheckpoint | null)[] = [];
  for (let i = 0; i < n; i++) pilots.push(unpackPilot(p.pilots, i));
  const world: WorldState = {
    dtS: p.dtS,
    stepCount: p.stepCount,
    shipCount: n,
    columns,
    states,
    engineOrders,
    modelRevPerS: p.modelRevPerS.slice(),
    ...(history ? { history } : {}),
  };
  const avoidance = p.avoidance && { ships: p.avoidance.ships.slice(), state: p.avoidance.state.slice() };
  return { world, pilots, ...(avoidance ? { avoidance } : {}) };
}
