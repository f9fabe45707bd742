/**
 * Trial runners: one ship alone in a World (same RK4, rudder actuator and fixed step as every run),
 * steered by an automatic helmsman, recorded every step into a Track, then measured. Pure: the
 * CLI prints the result, the page can draw the track and the metrics.
 */
import { DEFAULT_DT_S, World, type WorldEnvironment } from '../world/world';
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R, type ShipSpec } from '../ship';
import { TurningHelmsman, ZigzagHelmsman, type Helmsman } from './helmsman';
import { emptyTrack, headwayMps, type MutableTrack, type Track } from './track';
import { turningMetrics, type TurningMetrics } from './turning';
import { zigzagMetrics, type ZigzagMetrics } from './zigzag';
import { stoppingMetrics, type StoppingMetrics } from './stopping';
import { ASTERN_REFUSED, supportsAstern, type EngineOrder } from '../models/engine';
import { degToRad, radToDeg } from '../../units/units';

export interface TrialRunOptions {
  /** Fixed step, s (default 0.05). */
  readonly dtS?: number;
  /** Hard stop, s of simulated time (default 7200). */
  readonly maxDurationS?: number;
  /** Current and wind for a trial in an environment (e.g. a drifted turning circle; metrics over ground). */
  readonly environment?: WorldEnvironment;
}

export interface TurningTrialOptions extends TrialRunOptions {
  /** Rudder angle, degrees: positive starboard, negative port (clamped to the ship's maximum). */
  readonly rudderDeg: number;
  /** Stop once the heading has changed this much, degrees (default 720: two full circles). */
  readonly untilHeadingChangeDeg?: number;
  /** Heading change from which the turn counts as steady, degrees (default 360). */
  readonly steadyFromDeg?: number;
}

export interface ZigzagTrialOptions extends TrialRunOptions {
  /** Rudder angle δ, degrees (> 0). */
  readonly rudderDeg: number;
  /** Heading switch ψs, degrees (> 0). */
  readonly switchDeg: number;
  /** First rudder to starboard (+1, default) or port (−1). */
  readonly firstSide?: 1 | -1;
  /** Stop after this many rudder executes (default 6). */
  readonly executes?: number;
}

export type StoppingTrialOptions = TrialRunOptions;

export interface TrialResult<M> {
  readonly metrics: M;
  readonly track: MutableTrack;
  /** Rudder commands the helmsman gave, s and rad (a scenario schedule that replays the trial). */
  readonly commands: readonly { atS: number; rad: number }[];
}

/**
 * One trial as the pieces a runner needs: the helmsman, when to stop, and how to measure the
 * recorded track. The CLI's runner (below) and the page's live loop both drive a plan, so a trial
 * is steered, stopped and measured by the same code everywhere.
 */
export interface TrialPlan<M> {
  readonly helmsman: Helmsman;
  /** The engine order given at t = 0, before the first step (the stopping trial's Full Astern). */
  readonly engineOrder?: EngineOrder;
  /**
   * Asked after each sample is recorded: stop now? (`headingChangeRad` from the start; `headwayMps`
   * the speed through the water along the heading, U·cos β.)
   */
  stop(tS: number, headingChangeRad: number, headwayMps: number): boolean;
  /** The metrics of a finished record. */
  metrics(track: Track): M;
}

/** Appends ship `index`'s current sample (the Track columns) to `track`. */
export function appendSample(track: MutableTrack, world: World, index: number): void {
  const y = world.state(index);
  const model = world.spec(index).model;
  track.tS.push(world.tS);
  track.northM.push(y[IDX_NORTH]);
  track.eastM.push(y[IDX_EAST]);
  track.headingRad.push(y[IDX_PSI]);
  track.speedMps.push(world.speedThroughWaterMps(index));
  track.rudderRad.push(world.rudderRad(index));
  track.rotRadPerS.push(y[IDX_R]);
  track.driftRad.push(model.driftRad(y as Float64Array));
}

/**
 * Runs `spec` (its own rudder schedule ignored) under `helmsman` until `stop` says so;
 * `engineOrder`, if given, is ordered at t = 0 (and the ship's engine schedule is ignored too).
 */
export function runWithHelmsman(
  spec: ShipSpec,
  helmsman: Helmsman,
  stop: (tS: number, headingChangeRad: number, headwayMps: number) => boolean,
  opts: TrialRunOptions = {},
  engineOrder?: EngineOrder,
): { track: MutableTrack; commands: { atS: number; rad: number }[] } {
  const world = new World({ dtS: opts.dtS ?? DEFAULT_DT_S, environment: opts.environment });
  world.addShip({ ...spec, rudderCommands: [], ...(engineOrder ? { engineCommands: [] } : {}) });
  if (engineOrder) world.setEngineOrder(0, engineOrder);
  const maxT = opts.maxDurationS ?? 7200;
  const track = emptyTrack();
  const commands: { atS: number; rad: number }[] = [];
  const psiStart = world.state(0)[IDX_PSI];
  const maxSteps = Math.ceil(maxT / world.dtS - 1e-9);
  for (let k = 0; ; k++) {
    appendSample(track, world, 0);
    const t = world.tS;
    const psi = world.state(0)[IDX_PSI];
    // the headway of the sample just recorded (the ship now)
    if (k >= maxSteps || stop(t, psi - psiStart, headwayMps(track.speedMps[k], track.driftRad[k]))) break;
    const cmd = helmsman.update(t, psi);
    if (cmd !== null) {
      world.setRudderCommand(0, cmd);
      commands.push({ atS: t, rad: cmd });
    }
    world.step();
  }
  return { track, commands };
}

/** The turning-circle plan: rudder `o.rudderDeg` at t = 0, stop at the heading change `o.untilHeadingChangeDeg`. */
export function turningTrialPlan(spec: ShipSpec, o: TurningTrialOptions): TrialPlan<TurningMetrics> {
  if (!Number.isFinite(o.rudderDeg) || o.rudderDeg === 0)
    throw new RangeError('turning: rudder angle must be non-zero');
  const until = degToRad(o.untilHeadingChangeDeg ?? 720);
  const side: 1 | -1 = o.rudderDeg > 0 ? 1 : -1;
  const maxDeg = radToDeg(spec.rudder.maxRad);
  return {
    helmsman: new TurningHelmsman(degToRad(o.rudderDeg), 0),
    stop: (_t, dpsi) => side * dpsi >= until,
    metrics: (track) =>
      turningMetrics(track, {
        lengthM: spec.lengthM,
        executeAtS: 0,
        side,
        steadyFromDeg: o.steadyFromDeg ?? 360,
        rudderDeg: Math.sign(o.rudderDeg) * Math.min(Math.abs(o.rudderDeg), maxDeg),
      }),
  };
}

/** The zig-zag plan: δ/ψs from t = 0, stop after `o.executes` rudder executes (default 6). */
export function zigzagTrialPlan(spec: ShipSpec, o: ZigzagTrialOptions): TrialPlan<ZigzagMetrics> {
  const firstSide = o.firstSide ?? 1;
  const maxDeg = radToDeg(spec.rudder.maxRad);
  // The world clamps the rudder to ±max: refuse a zig-zag the ship cannot steer rather than judge it
  // against the wrong IMO criterion.
  if (!(Math.abs(o.rudderDeg) <= maxDeg + 1e-9))
    throw new RangeError(`zig-zag rudder angle ${o.rudderDeg}° exceeds the ship's maximum of ${maxDeg}°`);
  const helm = new ZigzagHelmsman(degToRad(o.rudderDeg), degToRad(o.switchDeg), firstSide, 0);
  const executes = o.executes ?? 6;
  return {
    helmsman: helm,
    stop: () => helm.executes >= executes,
    metrics: (track) =>
      zigzagMetrics(track, {
        lengthM: spec.lengthM,
        rudderDeg: o.rudderDeg,
        switchDeg: o.switchDeg,
        firstSide,
        executeAtS: 0,
        approachSpeedMps: track.speedMps[0],
      }),
  };
}

/**
 * The stopping (crash stop) plan: from steady Full Ahead, Full Astern and rudder midships at
 * t = 0; stop when the ship is dead in water (headway ≤ 0). Refused for models without astern.
 */
export function stoppingTrialPlan(spec: ShipSpec): TrialPlan<StoppingMetrics> {
  if (!supportsAstern(spec.model)) throw new RangeError(`stopping trial: ${ASTERN_REFUSED}`);
  return {
    helmsman: new TurningHelmsman(0, 0),
    engineOrder: 'full_astern',
    stop: (_t, _dpsi, headway) => headway <= 0,
    metrics: (track) => stoppingMetrics(track, { lengthM: spec.lengthM, executeAtS: 0 }),
  };
}

function runPlan<M>(spec: ShipSpec, plan: TrialPlan<M>, o: TrialRunOptions): TrialResult<M> {
  const { track, commands } = runWithHelmsman(
    spec,
    plan.helmsman,
    (t, d, h) => plan.stop(t, d, h),
    o,
    plan.engineOrder,
  );
  return { metrics: plan.metrics(track), track, commands };
}

export function runTurningTrial(spec: ShipSpec, o: TurningTrialOptions): TrialResult<TurningMetrics> {
  return runPlan(spec, turningTrialPlan(spec, o), o);
}

export function runZigzagTrial(spec: ShipSpec, o: ZigzagTrialOptions): TrialResult<ZigzagMetrics> {
  return runPlan(spec, zigzagTrialPlan(spec, o), o);
}

export function runStoppingTrial(spec: ShipSpec, o: StoppingTrialOptions = {}): TrialResult<StoppingMetrics> {
  return runPlan(spec, stoppingTrialPlan(spec), o);
}
