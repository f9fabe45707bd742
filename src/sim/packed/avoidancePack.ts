/**
 * Collision avoidance in a checkpoint: per ship her settings, her base speed and engine order
 * (AvoidanceShips.packRow) and the decider's state (AvoidanceState's columns), as two number
 * lists. Left out of a world where no ship keeps a lookout and none is in a manoeuvre, so such a
 * checkpoint is what it was before avoidance existed; one without it restores to none.
 */
import { AvoidanceState, MODE_MANOEUVRING } from '../avoidance/avoidanceState';
import { AVOIDANCE_SHIP_NUMBERS, AvoidanceShips, NO_ORDER } from '../world/systems/avoidanceShips';
import { ENGINE_ORDERS } from '../models/engine';
import type { World } from '../world/world';
import { CheckpointError } from './checkpointError';

export interface PackedAvoidance {
  /** n rows of AVOIDANCE_SHIP_NUMBERS. */
  readonly ships: Float64Array;
  /** AvoidanceState's columns one after the other, n numbers each. */
  readonly state: Float64Array;
}

const STATE_COLUMNS = new AvoidanceState().columns().length;

/** The world's avoidance, or undefined when there is none to keep. */
export function packAvoidance(world: World): PackedAvoidance | undefined {
  const { ships, state } = world.avoidanceParts();
  const n = world.shipCount;
  let any = ships.enabledCount > 0;
  for (let i = 0; i < n && !any; i++) any = state.mode[i] !== 0 || ships.baseOrder[i] !== NO_ORDER;
  if (!any) return undefined;
  const rows = new Float64Array(n * AVOIDANCE_SHIP_NUMBERS);
  for (let i = 0; i < n; i++) ships.packRow(i, rows, i * AVOIDANCE_SHIP_NUMBERS);
  const cols = new Float64Array(n * STATE_COLUMNS);
  state.columns().forEach((c, k) => {
    for (let i = 0; i < n; i++) cols[k * n + i] = c[i];
  });
  return { ships: rows, state: cols };
}

/** `raw` checked as the avoidance of an n-ship checkpoint; throws CheckpointError naming the field. */
export function checkAvoidance(raw: unknown, n: number): PackedAvoidance {
  const fail = (field: string, why: string): never => {
    throw new CheckpointError(`checkpoint avoidance.${field}: ${why}`);
  };
  if (raw === null || typeof raw !== 'object') return fail('', 'must be an object');
  const r = raw as Record<string, unknown>;
  const ships = r.ships;
  const state = r.state;
  if (!(ships instanceof Float64Array) || ships.length !== n * AVOIDANCE_SHIP_NUMBERS)
    return fail('ships', `must hold ${n * AVOIDANCE_SHIP_NUMBERS} numbers`);
  if (!(state instanceof Float64Array) || state.length !== n * STATE_COLUMNS)
    return fail('state', `must hold ${n * STATE_COLUMNS} numbers`);
  for (let i = 0; i < n; i++) {
    const at = i * AVOIDANCE_SHIP_NUMBERS;
    const on = ships[at];
    if (on !== 0 && on !== 1) fail('ships', 'has an enabled flag that is not 0 or 1');
    const s = AvoidanceShips.settingsOf(ships, at);
    if (s && !(s.safeCpaM > 0 && s.horizonS > 0 && s.standOnActS > 0 && s.standOnActS <= s.horizonS))
      fail('ships', 'has settings that cannot work');
    const o = ships[at + 5];
    if (!(Number.isInteger(o) && o >= NO_ORDER && o < ENGINE_ORDERS.length))
      fail('ships', 'has an unknown engine order');
    const mode = state[i];
    if (!(mode === 0 || mode === 1 || mode === MODE_MANOEUVRING)) fail('state', 'has an unknown mode');
    const forShip = state[2 * n + i];
    if (!(Number.isInteger(forShip) && forShip >= -1 && forShip < n))
      fail('state', 'names a ship that is not there');
  }
  return { ships, state };
}

/** Puts the world's avoidance into `p` (undefined: none, every ship back on her orders). */
export function restoreAvoidance(world: World, p: PackedAvoidance | undefined): void {
  const n = world.shipCount;
  const { ships, state } = world.avoidanceParts();
  for (let i = 0; i < n; i++) {
    const at = i * AVOIDANCE_SHIP_NUMBERS;
    ships.set(i, p ? AvoidanceShips.settingsOf(p.ships, at) : null);
    ships.baseSpeedMps[i] = p ? p.ships[at + 4] : 0;
    ships.baseOrder[i] = p ? p.ships[at + 5] : NO_ORDER;
  }
  const cols = state.columns();
  cols.forEach((c, k) => {
    for (let i = 0; i < n; i++) c[i] = p ? p.state[k * n + i] : 0;
  });
  if (!p) for (let i = 0; i < n; i++) state.clear(i);
}
