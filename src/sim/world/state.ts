/**
 * What a world carries from one step to the next, as copies (World.exportState; packed with the
 * pilots by sim/packed/). Specs, models and schedules are not in it: they come from the scenario
 * the world is built from again; a schedule's cursor follows from the time.
 */
import type { EngineCommand, EngineOrder } from '../models/engine';
import { clampCommand } from '../models/rudder';
import type { RudderCommand } from '../ship';
import { SHIP_COLUMN_NAMES, type ShipColumnName } from '../shipColumns';
import type { ShipStore } from './store';
import { DUE_TOLERANCE } from './systems/schedules';

export interface WorldState {
  readonly dtS: number;
  readonly stepCount: number;
  readonly shipCount: number;
  /** Every ShipColumns column, `shipCount` long. */
  readonly columns: Readonly<Record<ShipColumnName, Float64Array>>;
  /** Each ship's state vector. */
  readonly states: readonly Float64Array[];
  readonly engineOrders: readonly EngineOrder[];
  /**
   * Propeller revolutions each model was last set to (NaN: no propeller) — one step behind the
   * column; not read by the next step, but by an autopilot's steering profile when it engages.
   */
  readonly modelRevPerS: Float64Array;
  /** The commands received so far (omitted: rebuilt from the schedules, see importWorldState). */
  readonly history?: {
    readonly rudder: readonly (readonly RudderCommand[])[];
    readonly engine: readonly (readonly EngineCommand[])[];
  };
}

/** The store's state at `stepCount` as copies; with the command histories unless told not to. */
export function exportWorldState(
  store: ShipStore,
  dtS: number,
  stepCount: number,
  withHistory: boolean,
): WorldState {
  const n = store.count;
  const columns = {} as Record<ShipColumnName, Float64Array>;
  for (const name of SHIP_COLUMN_NAMES) columns[name] = store.cols[name].slice(0, n);
  return {
    dtS,
    stepCount,
    shipCount: n,
    columns,
    states: store.states.map((y) => y.slice()),
    engineOrders: [...store.engineOrders],
    modelRevPerS: Float64Array.from(store.models, (m) => (m as { propRevPerS?: number }).propRevPerS ?? NaN),
    ...(withHistory
      ? {
          history: {
            rudder: store.rudder.map((r) => r.history.map((c) => ({ ...c }))),
            engine: store.engine.map((r) => r.history.map((c) => ({ ...c }))),
          },
        }
      : {}),
  };
}

/**
 * Puts the store — built from the same ships (any schedules), at `dtS` — into state `s` (the
 * caller sets its step count): stepping on gives the bits the world `s` came from would have
 * given. Each schedule resumes at its first command after `s`'s time. Without `s.history`, each
 * ship's command history becomes its schedule up to that time (right for a world built from a
 * recorded scenario, whose schedule is the history).
 */
export function importWorldState(store: ShipStore, dtS: number, s: WorldState): void {
  const n = store.count;
  if (s.shipCount !== n) throw new RangeError(`the checkpoint has ${s.shipCount} ships, the world ${n}`);
  if (s.dtS !== dtS) throw new RangeError(`the checkpoint's dtS is ${s.dtS} s, the world's ${dtS} s`);
  for (let i = 0; i < n; i++)
    if (s.states[i]?.length !== store.states[i].length)
      throw new RangeError(`ship ${i}: the checkpoint's state is not this model's`);
  const c = store.cols;
  for (const name of SHIP_COLUMN_NAMES) c[name].set(s.columns[name].subarray(0, n));
  const due = s.stepCount * dtS + dtS * DUE_TOLERANCE;
  for (let i = 0; i < n; i++) {
    store.states[i].set(s.states[i]);
    store.engineOrders[i] = s.engineOrders[i];
    const revs = s.modelRevPerS[i];
    if (!Number.isNaN(revs)) store.models[i].setPropRevs?.(revs);
    const max = c.maxRad[i];
    c.nextCommandAtS[i] = store.rudder[i].resume(due, s.history?.rudder[i], (cmd) => ({
      atS: cmd.atS,
      rad: clampCommand(cmd.rad, max),
    }));
    c.nextEngineAtS[i] = store.engine[i].resume(due, s.history?.engine[i], (cmd) => ({ ...cmd }));
  }
}
