/**
 * A ship's steering profile: what an autopilot needs to know about how the ship answers its helm,
 * derived from the ship's own model so one tuning rule fits a VLCC and a ferry.
 *
 *  - K [1/s], T [s]: Nomoto's first-order indices (T·ṙ + r = K·δ) for the controller gains.
 *    Nomoto ship: its own K = K′U/L, T = T′L/U, exactly. Any other model (MMG): identified from
 *    the model itself — a 10°/10° zig-zag (10° rudder, or half the rudder limit if smaller)
 *    simulated at the approach speed, fitted with sim/models/identify.ts (least squares on heading and
 *    rate of turn). The zig-zag exercises the rudder range an autopilot uses on a course.
 *  - The design turn: rudder δd = half the rudder limit, held from a straight course. Its steady
 *    rate of turn rd, speed and radius Rd = U/rd (closed form for Nomoto: rd = Kδd; simulated for
 *    other models, taken after a full circle so speed loss has settled), and its reach: the
 *    advance to 90° minus Rd — how far the ship runs on before the turn bites (rudder travel and
 *    the ship's lag). Route following takes look-ahead and wheel-over from these.
 * Pure and deterministic; profiles are cached per model parameters and rudder (many identical
 * generated ships cost one identification).
 */
import { identifyKT } from '../models/identify';
import { MmgModel } from '../models/mmg';
import { NomotoModel } from '../models/nomoto';
import { IDX_NORTH, IDX_PSI, IDX_R, type ShipModel, type ShipSpec } from '../ship';
import { ZigzagHelmsman } from '../trials/helmsman';
import { World } from '../world/world';
import { degToRad, radToDeg } from '../../units/units';

export interface SteeringProfile {
  /** Nomoto gain K, 1/s (> 0). */
  readonly kPerS: number;
  /** Nomoto time constant T, s (> 0). */
  readonly tS: number;
  /** Approach speed, m/s. */
  readonly speedMps: number;
  /** Rudder of the design turn, rad (half the rudder limit). */
  readonly designRudderRad: number;
  /** Steady rate of turn at the design rudder, rad/s (> 0). */
  readonly turnRateRadPerS: number;
  /** Steady speed in the design turn, m/s. */
  readonly turnSpeedMps: number;
  /** Steady turning radius at the design rudder, m. */
  readonly turnRadiusM: number;
  /** Advance to 90° minus the turning radius, m (≥ 0): the run-on before the turn bites. */
  readonly reachM: number;
  /** Where K and T come from. */
  readonly source: 'nomoto' | 'identified';
}

/** Design-turn rudder as a fraction of the rudder limit (the rest is the controller's margin). */
export const DESIGN_RUDDER_FRACTION = 0.5;
const PROFILE_DT_S = 0.25;
const ZIGZAG_DEG = 10;

/** MMG (and other) profiles by parameter set; Nomoto profiles by their numbers (bounded). */
const byParams = new WeakMap<object, Map<string, SteeringProfile>>();
const nomotoProfiles = new Map<string, SteeringProfile>();
const NOMOTO_CACHE_MAX = 10_000;

/** The steering profile of a ship (cached by model parameters, speed and rudder). */
export function steeringProfile(spec: ShipSpec): SteeringProfile {
  const m = spec.model;
  const rudderKey = `${spec.rudder.rateRadPerS}|${spec.rudder.maxRad}`;
  if (m instanceof NomotoModel) {
    const key = `${m.kPerS}|${m.tS}|${m.speed}|${rudderKey}`;
    let p = nomotoProfiles.get(key);
    if (!p) {
      if (nomotoProfiles.size >= NOMOTO_CACHE_MAX) nomotoProfiles.clear();
      nomotoProfiles.set(key, (p = computeProfile(spec)));
    }
    return p;
  }
  const owner: object = m instanceof MmgModel ? m.params : m;
  const key = m instanceof MmgModel ? `${m.approachSpeedMps}|${m.propRevPerS}|${rudderKey}` : rudderKey;
  let cache = byParams.get(owner);
  if (!cache) byParams.set(owner, (cache = new Map()));
  let p = cache.get(key);
  if (!p) cache.set(key, (p = computeProfile(spec)));
  return p;
}

function computeProfile(spec: ShipSpec): SteeringProfile {
  const m = spec.model;
  const designRudderRad = DESIGN_RUDDER_FRACTION * spec.rudder.maxRad;
  if (m instanceof NomotoModel) {
    const rate = m.kPerS * designRudderRad;
    const radius = m.speed / rate;
    const advance = designTurn(spec, designRudderRad, false).advanceM;
    return {
      kPerS: m.kPerS,
      tS: m.tS,
      speedMps: m.speed,
      designRudderRad,
      turnRateRadPerS: rate,
      turnSpeedMps: m.speed,
      turnRadiusM: radius,
      reachM: Math.max(0, advance - radius),
      source: 'nomoto',
    };
  }
  return identifiedProfile(spec);
}

/**
 * The profile by identification, for any model (what an MMG ship gets; exported so a test can
 * check the method on a Nomoto ship, whose K and T are known).
 */
export function identifiedProfile(spec: ShipSpec): SteeringProfile {
  const designRudderRad = DESIGN_RUDDER_FRACTION * spec.rudder.maxRad;
  const speedMps = initialSpeed(spec.model);
  const kt = identifyFromZigzag(spec, speedMps);
  const turn = designTurn(spec, designRudderRad, true);
  return {
    kPerS: kt.kPerS,
    tS: kt.tS,
    speedMps,
    designRudderRad,
    turnRateRadPerS: turn.rateRadPerS,
    turnSpeedMps: turn.speedMps,
    turnRadiusM: turn.speedMps / turn.rateRadPerS,
    reachM: Math.max(0, turn.advanceM - turn.speedMps / turn.rateRadPerS),
    source: 'identified',
  };
}

function initialSpeed(m: ShipModel): number {
  const y = new Float64Array(m.stateSize);
  m.initState(y, 0);
  return m.speedMps(y);
}

/** The ship alone at the origin heading north, no schedule (the profile's own trial). */
function trialWorld(spec: ShipSpec): World {
  const w = new World({ dtS: PROFILE_DT_S });
  // At the approach speed: neither the ship's rudder nor its engine schedule (an early Stop in the
  // file would identify a ship losing way — or refuse it — and the profile is cached per model).
  w.addShip({
    ...spec,
    name: spec.name,
    start: { latRad: 0, lngRad: 0, headingRad: 0 },
    rudderCommands: [],
    engineCommands: [],
  });
  return w;
}

/** Turn at `rudderRad` from a straight course: advance to 90°, and (if asked) the steady rate and speed. */
function designTurn(
  spec: ShipSpec,
  rudderRad: number,
  steady: boolean,
): { advanceM: number; rateRadPerS: number; speedMps: number } {
  const w = trialWorld(spec);
  w.setRudderCommand(0, rudderRad);
  const y = w.state(0) as Float64Array;
  const model = spec.model;
  let advanceM = NaN;
  let prevPsi = 0;
  let prevN = 0;
  const maxSteps = Math.round(7200 / PROFILE_DT_S);
  for (let k = 0; k < maxSteps; k++) {
    w.step();
    const psi = y[IDX_PSI];
    if (Number.isNaN(advanceM) && psi >= Math.PI / 2) {
      const f = (Math.PI / 2 - prevPsi) / (psi - prevPsi);
      advanceM = prevN + f * (y[IDX_NORTH] - prevN);
      if (!steady) break;
    }
    if (steady && psi >= 2 * Math.PI) break;
    prevPsi = psi;
    prevN = y[IDX_NORTH];
  }
  const rate = y[IDX_R];
  if (!(rate > 0) || Number.isNaN(advanceM))
    throw new RangeError(`${spec.name}: the ship does not turn at ${radToDeg(rudderRad).toFixed(1)}° rudder`);
  return { advanceM, rateRadPerS: rate, speedMps: model.speedMps(y) };
}

/** K and T fitted to a zig-zag of the model at its approach speed. */
function identifyFromZigzag(spec: ShipSpec, speedMps: number): { kPerS: number; tS: number } {
  const w = trialWorld(spec);
  const rudder = Math.min(degToRad(ZIGZAG_DEG), DESIGN_RUDDER_FRACTION * spec.rudder.maxRad);
  const helmsman = new ZigzagHelmsman(rudder, rudder);
  const y = w.state(0) as Float64Array;
  const tS: number[] = [];
  const psi: number[] = [];
  const rot: number[] = [];
  const delta: number[] = [];
  const perSample = Math.round(1 / PROFILE_DT_S);
  const maxSteps = Math.round(7200 / PROFILE_DT_S);
  for (let k = 0; k < maxSteps && helmsman.executes < 7; k++) {
    const c = helmsman.update(w.tS, y[IDX_PSI]);
    if (c !== null) w.setRudderCommand(0, c);
    if (k % perSample === 0) {
      tS.push(w.tS);
      psi.push(y[IDX_PSI]);
      rot.push(y[IDX_R]);
      delta.push(w.rudderRad(0));
    }
    w.step();
  }
  const fit = identifyKT({
    tS,
    headingRad: psi,
    rotRadPerS: rot,
    rudderRad: delta,
    lengthM: spec.lengthM,
    speedMps,
    fitBias: false,
  });
  if (!(fit.kPerS > 0) || !(fit.tS > 0))
    throw new RangeError(`${spec.name}: no usable K and T from a zig-zag (K ${fit.kPerS}, T ${fit.tS})`);
  return { kPerS: fit.kPerS, tS: fit.tS };
}
