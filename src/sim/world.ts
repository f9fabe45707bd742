/**
 * Many ships advanced together at one fixed step. The world never reads a clock: time comes in
 * only as whole steps of `dtS`, and simulated time is `stepCount·dtS`, so the same scenario gives
 * the identical trajectory whatever the frame pattern or time acceleration of the caller.
 *
 * Per step and ship: the model's state (north/east in the local tangent plane, heading, rate of
 * turn, model extras) is advanced by RK4 with the exact rudder ramp inside the step (split where
 * the ramp ends); then the step's north/east displacement is applied to the geographic position
 * with the spherical offset formula (any quadrant, the antimeridian). After the step, scheduled
 * rudder commands due by the new time take effect.
 *
 * Storage is columnar (sim/shipColumns.ts): positions, rudder angle and command, limits, distance
 * run are typed-array columns indexed by ship; each ship's state vector is its own Float64Array
 * (what `state(i)` returns, live). Nomoto ships are stepped by a batch kernel
 * (sim/nomotoKernel.ts) that gives the same bits as the generic path below, which serves every
 * other model (RK4 over `model.derivatives`). Any command source — keyboard, schedule, a future
 * per-step autopilot — writes the command column; the kernels read it at the start of each step.
 * On the default geodesy path nothing is allocated per step. (An injected Geodesy — Google's —
 * takes and returns LatLng objects, a few small allocations per step.)
 */
import type { Geodesy } from '../geo/geodesy';

import { Rk4, type Derivatives } from './rk4';
import { clampCommand, rudderAfter } from './rudder';
import {
  IDX_EAST,
  IDX_NORTH,
  IDX_PSI,
  IDX_R,
  type RudderCommand,
  type ShipModel,
  type ShipSnapshot,
  type ShipSpec,
  type WorldSnapshot,
} from './ship';
import { NomotoModel } from './nomoto';
import type { CurrentField } from './current';
import type { WindField } from './wind';
import {
  DEFAULT_SPEED_T_PRIME,
  ENGINE_ORDER_FRACTION,
  ENGINE_RAMP_S,
  engineOrderError,
  supportsAstern,
  type EngineCommand,
  type EngineOrder,
} from './engine';
import { stepNomotoShips } from './nomotoKernel';
import { SHIP_COLUMN_NAMES, ShipColumns, type ShipColumnName } from './shipColumns';
import { createWorldColumns, ensureWorldColumns, type WorldColumns } from './worldColumns';
import { FrameRecord, shipFromColumns } from './frame/frameRecord';
import { degToRad, mpsToKn, radToDeg, wrapDeg360 } from '../units/units';
import { offsetAllRad, wrapLngRad as wrapLngRadSafe } from '../geo/spherical';
import { requirePositive, requireFinite, ParameterError } from './validation';

export type { WorldColumns } from './worldColumns';

export const DEFAULT_DT_S = 0.05;

export interface WorldOptions {
  /** Fixed step, s (default 0.05). */
  readonly dtS?: number;
  /**
   * Geodesy for the position update. Omit for our own spherical formulas (the fast path);
   * when Google Maps is the provider the app passes google.maps.geometry.spherical behind it.
   */
  readonly geodesy?: Geodesy;
  /** Sea current and wind (omit for still water and still air: results are then unchanged). */
  readonly environment?: WorldEnvironment;
}

export interface WorldEnvironment {
  readonly current?: CurrentField;
  /** Acts on ships whose model takes it (MMG with a windage); Nomoto ships feel no wind. */
  readonly wind?: WindField;
}

/**
 * Something that steers a ship — an autopilot (src/sim/autopilot/): asked at the start of every
 * step, before any ship moves, and commands through setRudderCommand like any other source.
 */
export interface StepPilot {
  beforeStep(world: World, index: number): void;
}

/**
 * What a world carries from one step to the next, as copies (World.exportState; kept and encoded
 * by sim/worldCheckpoint.ts, which adds the pilots). Specs, models and schedules are not in it:
 * they come from the scenario the world is built from again.
 */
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
  /** The commands received so far (omitted: rebuilt from the schedules, see importState). */
  readonly history?: {
    readonly rudder: readonly (readonly RudderCommand[])[];
    readonly engine: readonly (readonly EngineCommand[])[];
  };
}

/** A growable list of ship indices (a kernel's lane). */
class Lane {
  ships = new Int32Array(16);
  count = 0;
  push(i: number): void {
    if (this.count === this.ships.length) {
      const more = new Int32Array(this.ships.length * 2);
      more.set(this.ships);
      this.ships = more;
    }
    this.ships[this.count++] = i;
  }
}

export class World {
  readonly dtS: number;
  stepCount = 0;
  private readonly cols = new ShipColumns();
  private readonly specs: ShipSpec[] = [];
  private readonly models: ShipModel[] = [];
  private readonly states: Float64Array[] = [];
  private readonly schedules: (readonly RudderCommand[])[] = [];
  private readonly nextCommand: number[] = [];
  private readonly recorded: RudderCommand[][] = [];
  private readonly engineSchedules: (readonly EngineCommand[])[] = [];
  private readonly nextEngine: number[] = [];
  private readonly engineRecorded: EngineCommand[][] = [];
  private readonly engineOrders: EngineOrder[] = [];
  private readonly isNomoto: boolean[] = [];
  private readonly current: CurrentField | null;
  private readonly wind: WindField | null;
  private readonly vec = new Float64Array(2);
  /** Nomoto ships (batch kernel) and all others (generic RK4 over the model). */
  private readonly nomotoLane = new Lane();
  private readonly genericLane = new Lane();
  private readonly pilots: (StepPilot | null)[] = [];
  private pilotCount = 0;
  private readonly solvers = new Map<number, Rk4>();
  private readonly geodesy: Geodesy | undefined;
  private readonly ownColumns = createWorldColumns();
  /** shipSnapshot's row buffer (one ship's row filled, the others stale). */
  private readonly oneShip = createWorldColumns();
  // The ship the generic RK4 right-hand side is evaluating, and its rudder ramp.
  private curModel: ShipModel | null = null;
  private curRudderRad = 0;
  private curCommandRad = 0;
  private curRateRadPerS = 0;
  /** The RK4 right-hand side of the current ship: its model with the rudder angle at τ. */
  private readonly deriv: Derivatives = (tauS, y, dydt) => {
    (this.curModel as ShipModel).derivatives(
      y,
      rudderAfter(this.curRudderRad, this.curCommandRad, this.curRateRadPerS, tauS),
      dydt,
    );
  };

  constructor(options: WorldOptions = {}) {
    const dtS = options.dtS ?? DEFAULT_DT_S;
    requirePositive('dtS', dtS);
    this.dtS = dtS;
    this.geodesy = options.geodesy;
    this.current = options.environment?.current ?? null;
    this.wind = options.environment?.wind ?? null;
  }

  /** Simulated time, s. */
  get tS(): number {
    return this.stepCount * this.dtS;
  }

  get shipCount(): number {
    return this.cols.count;
  }

  /** Adds a ship at its start; returns its index. Throws ParameterError on a bad spec. */
  addShip(spec: ShipSpec): number {
    requirePositive('lengthM', spec.lengthM);
    requirePositive('breadthM', spec.breadthM);
    // Infinity is allowed: an instantaneous rudder (closed-form checks).
    if (!(spec.rudder.rateRadPerS > 0))
      throw new ParameterError('rudder.rateRadPerS', 'must be > 0', spec.rudder.rateRadPerS);
    requirePositive('rudder.maxRad', spec.rudder.maxRad);
    if (spec.rudder.maxRad >= Math.PI / 2)
      throw new ParameterError('rudder.maxRad', 'must be < π/2', spec.rudder.maxRad);
    requireFinite('start.latRad', spec.start.latRad);
    requireFinite('start.lngRad', spec.start.lngRad);
    requireFinite('start.headingRad', spec.start.headingRad);
    if (Math.abs(spec.start.latRad) > Math.PI / 2)
      throw new ParameterError('start.latRad', 'must be within ±π/2', spec.start.latRad);
    const schedule = [...(spec.rudderCommands ?? [])].sort((a, b) => a.atS - b.atS);
    for (const c of schedule) {
      requireFinite('rudderCommands.atS', c.atS);
      requireFinite('rudderCommands.rad', c.rad);
    }
    const engineSchedule = [...(spec.engineCommands ?? [])].sort((a, b) => a.atS - b.atS);
    for (const c of engineSchedule) {
      requireFinite('engineCommands.atS', c.atS);
      const why = engineOrderError(c.order, supportsAstern(spec.model));
      if (why) throw new ParameterError('engineCommands.order', why, c.order);
    }
    const model = spec.model;
    const state = new Float64Array(model.stateSize);
    model.initState(state, spec.start.headingRad);
    const c = this.cols;
    const i = c.add();
    this.specs.push(spec);
    this.models.push(model);
    this.states.push(state);
    this.schedules.push(schedule);
    this.nextCommand.push(0);
    this.recorded.push([]);
    this.engineSchedules.push(engineSchedule);
    this.nextEngine.push(0);
    this.engineRecorded.push([]);
    this.engineOrders.push('full_ahead');
    c.nextEngineAtS[i] = engineSchedule.length ? engineSchedule[0].atS : Infinity;
    c.latRad[i] = spec.start.latRad;
    c.lngRad[i] = wrapLngRadSafe(spec.start.lngRad);
    c.rudderRad[i] = 0;
    c.commandRad[i] = 0;
    c.rateRadPerS[i] = spec.rudder.rateRadPerS;
    c.maxRad[i] = spec.rudder.maxRad;
    c.distanceRunM[i] = 0;
    c.nextCommandAtS[i] = schedule.length ? schedule[0].atS : Infinity;
    const nomoto = model instanceof NomotoModel && model.stateSize === 4;
    this.isNomoto.push(nomoto);
    if (nomoto) {
      c.kPerS[i] = model.kPerS;
      c.tS[i] = model.tS;
      c.speedMps[i] = model.speed;
      c.speedCommandMps[i] = model.speed;
      c.kPrime[i] = model.params.kPrime;
      c.tPrime[i] = model.params.tPrime;
      c.lengthM[i] = model.lengthM;
      c.speedTauS[i] = (DEFAULT_SPEED_T_PRIME * model.lengthM) / model.speed;
      c.fullAhead[i] = model.speed;
      this.nomotoLane.push(i);
    } else {
      if (!this.solvers.has(model.stateSize)) this.solvers.set(model.stateSize, new Rk4(model.stateSize));
      this.genericLane.push(i);
      const full = model.fullRevPerS ?? 0;
      c.fullAhead[i] = full;
      c.propRevPerS[i] = full;
      c.propRevCommand[i] = full;
      c.propRevRate[i] = full / ENGINE_RAMP_S;
    }
    c.currentNorthMps[i] = 0;
    c.currentEastMps[i] = 0;
    if (this.current) {
      this.current.velocityAt(c.latRad[i], c.lngRad[i], this.vec);
      c.currentNorthMps[i] = this.vec[0];
      c.currentEastMps[i] = this.vec[1];
    }
    this.applyDueCommands(i);
    this.applyDueEngine(i);
    return i;
  }

  private check(index: number): void {
    if (!(index >= 0 && index < this.cols.count && Number.isInteger(index)))
      throw new RangeError(`no ship ${index}`);
  }

  /** A live rudder command (e.g. from the keyboard), effective from the next step and recorded. */
  setRudderCommand(index: number, commandRad: number): void {
    requireFinite('commandRad', commandRad);
    this.check(index);
    const clamped = clampCommand(commandRad, this.cols.maxRad[index]);
    this.cols.commandRad[index] = clamped;
    const rec = this.recorded[index];
    const last = rec[rec.length - 1];
    const atS = this.tS;
    if (last && last.atS === atS) rec[rec.length - 1] = { atS, rad: clamped };
    else rec.push({ atS, rad: clamped });
  }

  /** The rudder commands this ship actually received (schedule and live), in scenario form. */
  commandHistory(index: number): readonly RudderCommand[] {
    return this.recorded[index];
  }

  /** A live engine order (the telegraph), effective from the next step and recorded. */
  setEngineOrder(index: number, order: EngineOrder): void {
    this.check(index);
    const why = engineOrderError(order, supportsAstern(this.models[index]));
    if (why) throw new ParameterError('order', why, order);
    this.setOrder(index, order);
    const rec = this.engineRecorded[index];
    const last = rec[rec.length - 1];
    const atS = this.tS;
    if (last && last.atS === atS) rec[rec.length - 1] = { atS, order };
    else rec.push({ atS, order });
  }

  /** The engine orders this ship actually received (schedule and live), in scenario form. */
  engineHistory(index: number): readonly EngineCommand[] {
    return this.engineRecorded[index];
  }

  /** Propeller revolutions in use (models with a propeller), 1/s; 0 for others. */
  propRevPerS(index: number): number {
    this.check(index);
    return this.cols.propRevPerS[index];
  }

  engineOrder(index: number): EngineOrder {
    this.check(index);
    return this.engineOrders[index];
  }

  private setOrder(i: number, order: EngineOrder): void {
    const c = this.cols;
    this.engineOrders[i] = order;
    const f = ENGINE_ORDER_FRACTION[order];
    if (this.isNomoto[i]) c.speedCommandMps[i] = f * c.fullAhead[i];
    else c.propRevCommand[i] = f * c.fullAhead[i];
  }

  /** Puts ship `index` under `pilot` (null: no pilot; its schedule and live commands steer it). */
  setAutopilot(index: number, pilot: StepPilot | null): void {
    if (!this.specs[index]) throw new RangeError(`no ship ${index}`);
    while (this.pilots.length <= index) this.pilots.push(null);
    this.pilotCount += (pilot ? 1 : 0) - (this.pilots[index] ? 1 : 0);
    this.pilots[index] = pilot;
  }

  autopilot(index: number): StepPilot | null {
    return this.pilots[index] ?? null;
  }

  /** This world's state as copies (see WorldState); with the command histories unless told not to. */
  exportState(withHistory = true): WorldState {
    const n = this.cols.count;
    const columns = {} as Record<ShipColumnName, Float64Array>;
    for (const name of SHIP_COLUMN_NAMES) columns[name] = this.cols[name].slice(0, n);
    return {
      dtS: this.dtS,
      stepCount: this.stepCount,
      shipCount: n,
      columns,
      states: this.states.map((y) => y.slice()),
      engineOrders: [...this.engineOrders],
      modelRevPerS: Float64Array.from(this.models, (m) => (m as { propRevPerS?: number }).propRevPerS ?? NaN),
      ...(withHistory
        ? {
            history: {
              rudder: this.recorded.map((r) => r.map((c) => ({ ...c }))),
              engine: this.engineRecorded.map((r) => r.map((c) => ({ ...c }))),
            },
          }
        : {}),
    };
  }

  /**
   * Puts this world — built from the same ships (any schedules) — into state `s`: stepping on
   * gives the bits the world `s` came from would have given. Each schedule resumes at its first
   * command after `s`'s time (the cursor step() would have reached). Without `s.history`, each
   * ship's command history becomes its schedule up to that time (right for a world built from a
   * recorded scenario, whose schedule is the history). Pilots: sim/worldCheckpoint.ts.
   */
  importState(s: WorldState): void {
    const n = this.cols.count;
    if (s.shipCount !== n) throw new RangeError(`the checkpoint has ${s.shipCount} ships, the world ${n}`);
    if (s.dtS !== this.dtS)
      throw new RangeError(`the checkpoint's dtS is ${s.dtS} s, the world's ${this.dtS} s`);
    for (let i = 0; i < n; i++)
      if (s.states[i]?.length !== this.states[i].length)
        throw new RangeError(`ship ${i}: the checkpoint's state is not this model's`);
    this.stepCount = s.stepCount;
    for (const name of SHIP_COLUMN_NAMES) this.cols[name].set(s.columns[name].subarray(0, n));
    const due = this.tS + this.dtS * 1e-6;
    for (let i = 0; i < n; i++) {
      this.states[i].set(s.states[i]);
      this.engineOrders[i] = s.engineOrders[i];
      const revs = s.modelRevPerS[i];
      if (!Number.isNaN(revs)) this.models[i].setPropRevs?.(revs);
      const rudder = this.schedules[i];
      let next = 0;
      while (next < rudder.length && rudder[next].atS <= due) next++;
      this.nextCommand[i] = next;
      this.cols.nextCommandAtS[i] = next < rudder.length ? rudder[next].atS : Infinity;
      const engine = this.engineSchedules[i];
      let nextEngine = 0;
      while (nextEngine < engine.length && engine[nextEngine].atS <= due) nextEngine++;
      this.nextEngine[i] = nextEngine;
      this.cols.nextEngineAtS[i] = nextEngine < engine.length ? engine[nextEngine].atS : Infinity;
      const max = this.cols.maxRad[i];
      this.recorded[i] = s.history
        ? s.history.rudder[i].map((c) => ({ ...c }))
        : rudder.slice(0, next).map((c) => ({ atS: c.atS, rad: clampCommand(c.rad, max) }));
      this.engineRecorded[i] = s.history
        ? s.history.engine[i].map((c) => ({ ...c }))
        : engine.slice(0, nextEngine).map((c) => ({ ...c }));
    }
  }

  /** Advances every ship by one fixed step. */
  step(): void {
    const dt = this.dtS;
    if (this.pilotCount > 0) for (let i = 0; i < this.pilots.length; i++) this.pilots[i]?.beforeStep(this, i);
    const c = this.cols;
    const n = c.count;
    if (this.current) {
      // The current where each ship is at the start of the step (steady over the step).
      const v = this.vec;
      for (let i = 0; i < n; i++) {
        this.current.velocityAt(c.latRad[i], c.lngRad[i], v);
        c.currentNorthMps[i] = v[0];
        c.currentEastMps[i] = v[1];
      }
    }
    let windN = 0;
    let windE = 0;
    if (this.wind) {
      this.wind.velocityAt(this.tS, this.vec);
      windN = this.vec[0];
      windE = this.vec[1];
    }
    stepNomotoShips(c, this.states, this.nomotoLane.ships, this.nomotoLane.count, dt);
    const generic = this.genericLane;
    const ambient = this.wind !== null || this.current !== null;
    for (let k = 0; k < generic.count; k++) {
      const i = generic.ships[k];
      const m = this.models[i];
      if (m.setPropRevs) m.setPropRevs(c.propRevPerS[i]);
      if (ambient && m.setAmbient) m.setAmbient(windN, windE, c.currentNorthMps[i], c.currentEastMps[i]);
      this.stepGeneric(i, dt);
      // The revolutions follow the order at their rate limit (steady within a step).
      const nNow = c.propRevPerS[i];
      const nCmd = c.propRevCommand[i];
      if (nNow !== nCmd) c.propRevPerS[i] = rudderAfter(nNow, nCmd, c.propRevRate[i], dt);
    }
    if (this.current) {
      // Over the ground: the motion through the water plus the current.
      for (let i = 0; i < n; i++) {
        const dN = c.currentNorthMps[i] * dt;
        const dE = c.currentEastMps[i] * dt;
        const y = this.states[i];
        y[IDX_NORTH] += dN;
        y[IDX_EAST] += dE;
        c.stepNorthM[i] += dN;
        c.stepEastM[i] += dE;
      }
    }
    // Then every ship moves on the sphere by its step's north/east displacement.
    if (this.geodesy) this.moveByGeodesy(this.geodesy);
    else offsetAllRad(c.count, c.latRad, c.lngRad, c.stepNorthM, c.stepEastM, c.distanceRunM);
    this.stepCount++;
    // Commands take effect at the first step boundary at or after their time (tolerant of dt rounding).
    const due = this.tS + this.dtS * 1e-6;
    const next = c.nextCommandAtS;
    const nextEngine = c.nextEngineAtS;
    for (let i = 0; i < n; i++) {
      if (next[i] <= due) this.applyDueCommands(i);
      if (nextEngine[i] <= due) this.applyDueEngine(i);
    }
  }

  private applyDueEngine(i: number): void {
    const due = this.tS + this.dtS * 1e-6;
    const schedule = this.engineSchedules[i];
    let next = this.nextEngine[i];
    while (next < schedule.length && schedule[next].atS <= due) {
      const order = schedule[next++].order;
      this.setOrder(i, order);
      this.engineRecorded[i].push({ atS: this.tS, order });
    }
    this.nextEngine[i] = next;
    this.cols.nextEngineAtS[i] = next < schedule.length ? schedule[next].atS : Infinity;
  }

  /** Advances `n` whole steps. */
  steps(n: number): void {
    for (let k = 0; k < n; k++) this.step();
  }

  private applyDueCommands(i: number): void {
    const due = this.tS + this.dtS * 1e-6;
    const c = this.cols;
    const schedule = this.schedules[i];
    let next = this.nextCommand[i];
    while (next < schedule.length && schedule[next].atS <= due) {
      const cmd = clampCommand(schedule[next++].rad, c.maxRad[i]);
      c.commandRad[i] = cmd;
      this.recorded[i].push({ atS: this.tS, rad: cmd });
    }
    this.nextCommand[i] = next;
    c.nextCommandAtS[i] = next < schedule.length ? schedule[next].atS : Infinity;
  }

  /** One step of one ship by RK4 over its model's derivatives (any model). */
  private stepGeneric(i: number, dt: number): void {
    const c = this.cols;
    const y = this.states[i];
    const n0 = y[IDX_NORTH];
    const e0 = y[IDX_EAST];
    const command = c.commandRad[i];
    const rate = c.rateRadPerS[i];
    this.curModel = this.models[i];
    this.curRudderRad = c.rudderRad[i];
    this.curCommandRad = command;
    this.curRateRadPerS = rate;
    const rk = this.solvers.get(y.length) as Rk4;
    // If the rudder reaches its command inside this step, the ramp has a kink there: split the
    // step at the kink so each RK4 step sees a smooth rudder (keeps 4th order; a very fast rudder
    // then reproduces the instantaneous-rudder closed form).
    const gap = Math.abs(command - c.rudderRad[i]);
    const kinkS = rate === Infinity ? 0 : gap / rate;
    if (gap > 0 && kinkS > 0 && kinkS < dt) {
      rk.step(this.deriv, y, kinkS);
      this.curRudderRad = command;
      rk.step(this.deriv, y, dt - kinkS);
      c.rudderRad[i] = command;
    } else {
      rk.step(this.deriv, y, dt);
      c.rudderRad[i] = rudderAfter(c.rudderRad[i], command, rate, dt);
    }
    c.stepNorthM[i] = y[IDX_NORTH] - n0;
    c.stepEastM[i] = y[IDX_EAST] - e0;
  }

  /** The position pass through an injected geodesy (Google's): LatLng objects in and out. */
  private moveByGeodesy(geodesy: Geodesy): void {
    const c = this.cols;
    for (let i = 0; i < c.count; i++) {
      const dN = c.stepNorthM[i];
      const dE = c.stepEastM[i];
      const d = Math.sqrt(dN * dN + dE * dE);
      if (!(d > 0)) continue;
      const to = geodesy.computeOffset(
        { lat: radToDeg(c.latRad[i]), lng: radToDeg(c.lngRad[i]) },
        d,
        radToDeg(Math.atan2(dE, dN)),
      );
      c.latRad[i] = degToRad(to.lat);
      c.lngRad[i] = wrapLngRadSafe(degToRad(to.lng));
      c.distanceRunM[i] += d;
    }
  }

  /** Read-only view of a ship's state vector (layout in ship.ts); live, not a copy. */
  state(index: number): Readonly<Float64Array> {
    this.check(index);
    return this.states[index];
  }

  /** Latitude and longitude of ship `index`, rad (no object: for loops over every ship). */
  latRad(index: number): number {
    this.check(index);
    return this.cols.latRad[index];
  }

  lngRad(index: number): number {
    this.check(index);
    return this.cols.lngRad[index];
  }

  positionRad(index: number): { latRad: number; lngRad: number } {
    this.check(index);
    return { latRad: this.cols.latRad[index], lngRad: this.cols.lngRad[index] };
  }

  /**
   * The sea current at ship `index`'s position now (north, east, m/s) into `out`, and true; false
   * (out zeroed) in still water. For pilots that compensate set and drift (sim/autopilot).
   */
  currentAt(index: number, out: Float64Array): boolean {
    this.check(index);
    out[0] = 0;
    out[1] = 0;
    if (!this.current) return false;
    this.current.velocityAt(this.cols.latRad[index], this.cols.lngRad[index], out);
    return out[0] !== 0 || out[1] !== 0;
  }

  /**
   * Ship `index`'s speed through the water now, m/s: for a Nomoto ship the engine-ordered speed it
   * is making (its model's speed is only the approach speed), for the others their model's U.
   */
  speedThroughWaterMps(index: number): number {
    this.check(index);
    return this.isNomoto[index] ? this.cols.speedMps[index] : this.models[index].speedMps(this.states[index]);
  }

  rudderRad(index: number): number {
    this.check(index);
    return this.cols.rudderRad[index];
  }

  /** The rudder command in force (clamped to the limit), rad. */
  rudderCommandRad(index: number): number {
    this.check(index);
    return this.cols.commandRad[index];
  }

  spec(index: number): ShipSpec {
    this.check(index);
    return this.specs[index];
  }

  /** Ship `index` now, as an object: its row of the columns (one conversion, in fillRow), built into one. */
  shipSnapshot(index: number): ShipSnapshot {
    this.check(index);
    const one = this.oneShip;
    ensureWorldColumns(one, this.cols.count);
    this.fillHeader(one, this.cols.count);
    this.fillRow(one, index);
    return shipFromColumns(one, index);
  }

  /** Wind (from) and current (to) at ship i in display units, into its row of `out`. */
  private fillAmbient(out: WorldColumns, i: number): void {
    const cN = this.cols.currentNorthMps[i];
    const cE = this.cols.currentEastMps[i];
    const w = this.wind;
    // The wind's direction is steady; its gusts change the speed only (sim/wind.ts).
    out.windKn[i] = w ? mpsToKn(w.speedAt(this.tS)) : 0;
    out.windFromDeg[i] = w ? wrapDeg360(radToDeg(w.fromRad)) : 0;
    out.currentKn[i] = mpsToKn(Math.sqrt(cN * cN + cE * cE));
    out.currentToDeg[i] = wrapDeg360(radToDeg(Math.atan2(cE, cN)));
  }

  /**
   * Where there is a current at ship i: its speed (kn) and course (°, [0, 360)) over ground into
   * vec[0], vec[1], and true. False where the current is nil: over ground is through the water.
   */
  private overGround(i: number, speedMps: number, courseRad: number): boolean {
    const cN = this.cols.currentNorthMps[i];
    const cE = this.cols.currentEastMps[i];
    if (cN === 0 && cE === 0) return false;
    const vN = speedMps * Math.cos(courseRad) + cN;
    const vE = speedMps * Math.sin(courseRad) + cE;
    this.vec[0] = mpsToKn(Math.sqrt(vN * vN + vE * vE));
    this.vec[1] = wrapDeg360(radToDeg(Math.atan2(vE, vN)));
    return true;
  }

  /**
   * Ship i's velocity over ground now (north, east, m/s) into `out`, allocating nothing: its
   * speed through the water (the engine-ordered speed of a Nomoto ship) along its course through
   * the water (heading − drift), plus the current where it is. What CPA/TCPA and SOG/COG use.
   */
  velocityOverGroundMps(i: number, out: Float64Array): Float64Array {
    this.check(i);
    const y = this.states[i];
    const speed = this.speedThroughWaterMps(i);
    const chi = y[IDX_PSI] - this.models[i].driftRad(y);
    const cN = this.cols.currentNorthMps[i];
    const cE = this.cols.currentEastMps[i];
    out[0] = speed * Math.cos(chi);
    out[1] = speed * Math.sin(chi);
    // Only where there is a current, so still-water figures stay bit for bit what they were.
    if (cN !== 0 || cE !== 0) {
      out[0] += cN;
      out[1] += cE;
    }
    return out;
  }

  /** Every ship now, in a frame record of its own (new columns: it stays as it is when the world steps). */
  snapshot(): WorldSnapshot {
    return new FrameRecord(this.columns(createWorldColumns()));
  }

  /**
   * Every ship's snapshot values as columns (sim/worldColumns.ts), filled in place: into `out`
   * when given (e.g. to double-buffer), else into one buffer the world owns and reuses. Field by
   * field the same numbers as `shipSnapshot(i)` (both are filled by fillRow: the one place the
   * world converts to display units); nothing is allocated per ship (only when the ship count
   * outgrows the buffer).
   */
  columns(out: WorldColumns = this.ownColumns): WorldColumns {
    const n = this.cols.count;
    ensureWorldColumns(out, n);
    this.fillHeader(out, n);
    for (let i = 0; i < n; i++) this.fillRow(out, i);
    out.names.length = n;
    out.modelTypes.length = n;
    out.engineOrders.length = n;
    return out;
  }

  private fillHeader(out: WorldColumns, n: number): void {
    out.count = n;
    out.tS = this.tS;
    out.stepCount = this.stepCount;
    out.ambient = this.current !== null || this.wind !== null;
  }

  /** Ship i's row of `out`: SI values copied, display values converted (here only). */
  private fillRow(out: WorldColumns, i: number): void {
    const c = this.cols;
    const y = this.states[i];
    const m = this.models[i];
    const spec = this.specs[i];
    const psi = y[IDX_PSI];
    const drift = m.driftRad(y);
    const speed = this.isNomoto[i] ? c.speedMps[i] : m.speedMps(y);
    const drifting = this.overGround(i, speed, psi - drift);
    out.latDeg[i] = radToDeg(c.latRad[i]);
    out.lngDeg[i] = radToDeg(c.lngRad[i]);
    out.northM[i] = y[IDX_NORTH];
    out.eastM[i] = y[IDX_EAST];
    out.headingDeg[i] = wrapDeg360(radToDeg(psi));
    out.courseDeg[i] = wrapDeg360(radToDeg(psi - drift));
    out.rotDegPerS[i] = radToDeg(y[IDX_R]);
    out.rudderDeg[i] = radToDeg(c.rudderRad[i]);
    out.rudderCommandDeg[i] = radToDeg(c.commandRad[i]);
    out.speedKn[i] = mpsToKn(speed);
    out.sogKn[i] = drifting ? this.vec[0] : out.speedKn[i];
    out.cogDeg[i] = drifting ? this.vec[1] : out.courseDeg[i];
    out.driftDeg[i] = radToDeg(drift);
    out.latRad[i] = c.latRad[i];
    out.lngRad[i] = c.lngRad[i];
    out.headingRad[i] = psi;
    // As velocityOverGroundMps: through the water along ψ − β, plus the current only where there is one.
    let vN = speed * Math.cos(psi - drift);
    let vE = speed * Math.sin(psi - drift);
    const cN = c.currentNorthMps[i];
    const cE = c.currentEastMps[i];
    if (cN !== 0 || cE !== 0) {
      vN += cN;
      vE += cE;
    }
    out.vNorthMps[i] = vN;
    out.vEastMps[i] = vE;
    out.distanceRunM[i] = c.distanceRunM[i];
    out.lengthM[i] = spec.lengthM;
    out.breadthM[i] = spec.breadthM;
    out.index[i] = i;
    out.ghostOf[i] = spec.ghostOf ?? -1;
    if (out.ambient) this.fillAmbient(out, i);
    out.own[i] = spec.role === 'traffic' ? 0 : 1;
    out.names[i] = spec.name;
    out.modelTypes[i] = m.type;
    out.engineOrders[i] = this.engineOrders[i];
  }
}
