/**
 * The layout of a packed checkpoint (index.ts has the why).
 *
 * Layout, n ships:
 *   - columns: every ShipColumns column, n numbers each, in SHIP_COLUMN_NAMES order;
 *   - states: each ship's state vector one after the other (stateOffsets: n + 1 starts);
 *   - engineOrders: index into ENGINE_ORDERS; modelRevPerS as in WorldState;
 *   - history (optional): the rudder commands received as (atS, rad) pairs and the engine orders
 *     as atS + order index, each list by ship (offsets: n + 1 starts);
 *   - pilots: each pilot as its config and every own data field, walked generically (a field
 *     added to a pilot later is kept too): the numbers go to `values` (booleans as 0/1), the
 *     structure — keys, kinds, strings — is a token list shared by every pilot of the same shape (`shapes`; ships of one kind share one), `shapeOf` says which
 *     (−1: no pilot);
 *   - avoidance (optional, avoidancePack.ts): each ship's settings and the decider's state.
 */

import type { PackedAvoidance } from './avoidancePack';

export const PACKED_CHECKPOINT_VERSION = 2;

/** One token of a pilot's shape: a key, a kind tag, a string's value or a Float64Array's length. */
export type ShapeToken = string | number;

export interface PackedPilots {
  readonly shapes: readonly (readonly ShapeToken[])[];
  /** Per ship: its shape, or −1 (no pilot). */
  readonly shapeOf: Int32Array;
  /** n + 1 starts into `values`. */
  readonly offsets: Int32Array;
  readonly values: Float64Array;
}

export interface PackedHistory {
  readonly rudderOffsets: Int32Array;
  /** atS, rad, atS, rad, … */
  readonly rudder: Float64Array;
  readonly engineOffsets: Int32Array;
  readonly engineAtS: Float64Array;
  readonly engineOrders: Uint8Array;
}

export interface PackedCheckpoint {
  readonly version: typeof PACKED_CHECKPOINT_VERSION;
  readonly dtS: number;
  readonly stepCount: number;
  readonly shipCount: number;
  /** SHIP_COLUMN_NAMES when taken (a build with other columns refuses it). */
  readonly columnNames: readonly string[];
  readonly columns: Float64Array;
  readonly stateOffsets: Int32Array;
  readonly states: Float64Array;
  readonly engineOrders: Uint8Array;
  readonly modelRevPerS: Float64Array;
  readonly history?: PackedHistory;
  readonly pilots: PackedPilots;
  /** Collision avoidance (avoidancePack.ts); absent where no ship keeps a lookout. */
  readonly avoidance?: PackedAvoidance;
}

/** Its size in bytes (the typed arrays'; what storage holds, give or take the shapes). */
export function packedByteLength(p: PackedCheckpoint): number {
  const h = p.history;
  let b =
    p.columns.byteLength +
    p.stateOffsets.byteLength +
    p.states.byteLength +
    p.engineOrders.byteLength +
    p.modelRevPerS.byteLength +
    p.pilots.shapeOf.byteLength +
    p.pilots.offsets.byteLength +
    p.pilots.values.byteLength;
  if (p.avoidance) b += p.avoidance.ships.byteLength + p.avoidance.state.byteLength;
  if (h)
    b +=
      h.rudderOffsets.byteLength +
      h.rudder.byteLength +
      h.engineOffsets.byteLength +
      h.engineAtS.byteLength +
      h.engineOrders.byteLength;
  return b;
}
