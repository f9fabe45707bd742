/**
 * Heading controller: a reference model that plans a feasible turn, plus a PID that makes the ship
 * follow it, tuned from the ship's own steering profile (K, T, design turn; steeringProfile.ts).
 *
 * Reference model (why: a bare PID on a 90° error saturates the rudder and overshoots a sluggish
 * ship whatever its gains). Each update, the reference heading ψr and rate rr move towards the
 * target: the rate demanded is sign(e)·min(rd, √(2·a_b·|e|), ω_r·|e|) with e the wrapped error of
 * ψr to the target (the short way round), rd the ship's design-turn rate; rr follows it with an
 * angular acceleration ≤ a. So rr never exceeds what the ship can turn at half rudder, it brakes in
 * time (a_b = a/2: margin), and it ends exponentially (rate ω_r) without overshoot.
 *
 * PID on the tracking error ẽ = ψr − ψ with feedforward (Fossen, Handbook of Marine Craft
 * Hydrodynamics and Motion Control, 2011, §12.2: pole placement on the Nomoto model):
 *     δ = (T·ṙr + rr)/K  +  Kp·ẽ + Kd·(rr − r) + Ki·∫ẽ
 *     Kp = T·ωn²/K,  Kd = (2ζ·ωn·T − 1)/K (≥ 0),  Ki = Kp·ωn/10,  ζ = 1 (critically damped)
 * with ωn = min(3/T, rudder rate/(½·δmax), 0.2/h): fast for a quick ship, no faster than the
 * steering gear can move the rudder, and well inside the pilot's update rate 1/h. The rate term
 * uses the measured rate of turn (no differentiated heading). The feedforward divides the rate by
 * the design turn's effective gain rd/δd (≤ K for a ship whose turning saturates, e.g. MMG).
 *
 * Anti-windup: conditional integration — the integral does not grow while the command is beyond
 * the rudder limit in the direction the error pushes it — and the integral's share of the rudder is
 * clamped to a quarter of the limit.
 * Radians, seconds. Headings unwrapped (the state's ψ); errors wrapped to (−π, π].
 */
import { wrapRadPi } from '../../units/units';
import type { SteeringProfile } from './steeringProfile';

export interface HeadingGains {
  readonly kp: number;
  /** s */
  readonly kd: number;
  /** 1/s */
  readonly ki: number;
  /** Rudder per rate of turn of the reference, s (feedforward). */
  readonly ffRate: number;
  /** Rudder per angular acceleration of the reference, s² (feedforward, T/K). */
  readonly ffAccel: number;
  /** Reference rate limit, rad/s. */
  readonly rMax: number;
  /** Reference angular acceleration limit, rad/s². */
  readonly aMax: number;
  /** Reference end-approach rate, 1/s. */
  readonly omegaRef: number;
  /** Rudder limit, rad. */
  readonly maxRudderRad: number;
  /** Closed-loop natural frequency, rad/s (for reports). */
  readonly omegaN: number;
}

/** Rudder available for angular acceleration of the reference, as a fraction of the limit. */
const ACCEL_RUDDER_FRACTION = 0.35;
const INTEGRAL_SHARE = 0.25;

export function headingGains(
  p: SteeringProfile,
  rudder: { readonly rateRadPerS: number; readonly maxRad: number },
  periodS: number,
): HeadingGains {
  const K = p.kPerS;
  const T = p.tS;
  const rudderBandwidth = rudder.rateRadPerS / (0.5 * rudder.maxRad);
  const omegaN = Math.max(Math.min(3 / T, rudderBandwidth, 0.2 / periodS), 1 / T);
  const zeta = 1;
  const kp = (T * omegaN * omegaN) / K;
  const kd = Math.max(0, (2 * zeta * omegaN * T - 1) / K);
  const ki = (kp * omegaN) / 10;
  const rMax = p.turnRateRadPerS;
  const ffRate = p.designRudderRad / rMax;
  const aMax = (K * ACCEL_RUDDER_FRACTION * rudder.maxRad) / T;
  return {
    kp,
    kd,
    ki,
    ffRate,
    ffAccel: T / K,
    rMax,
    aMax,
    omegaRef: omegaN,
    maxRudderRad: rudder.maxRad,
    omegaN,
  };
}

/** Reference model state: heading ψr (rad, unwrapped) and rate rr (rad/s). */
export interface ReferenceState {
  psiRef: number;
  rRef: number;
}

/**
 * Advances the reference model by `h` towards `targetRad` (see the header); returns the
 * reference's angular acceleration over the update, rad/s². Shared by the controller and the
 * route planner (which plans each turn with the very motion the controller will ask for).
 */
export function advanceReference(s: ReferenceState, g: HeadingGains, targetRad: number, h: number): number {
  const e = wrapRadPi(targetRad - s.psiRef);
  const ae = Math.abs(e);
  const want = Math.sign(e) * Math.min(g.rMax, Math.sqrt(g.aMax * ae), g.omegaRef * ae);
  const dv = Math.max(-g.aMax * h, Math.min(g.aMax * h, want - s.rRef));
  const r0 = s.rRef;
  s.rRef = r0 + dv;
  s.psiRef += 0.5 * (r0 + s.rRef) * h;
  return dv / h;
}

export class HeadingController implements ReferenceState {
  /** Reference heading, rad (unwrapped, in the ship's ψ frame). */
  psiRef = 0;
  /** Reference rate of turn, rad/s. */
  rRef = 0;
  /** ∫ẽ dt, rad·s. */
  integral = 0;
  private started = false;

  constructor(readonly gains: HeadingGains) {}

  /** Starts from the ship's present heading and rate (bumpless: no jump in the reference). */
  reset(psiRad: number, rRadPerS: number): void {
    this.psiRef = psiRad;
    this.rRef = Math.max(-this.gains.rMax, Math.min(this.gains.rMax, rRadPerS));
    this.integral = 0;
    this.started = true;
  }

  /**
   * One update `h` seconds after the previous: steer to `targetRad` (any wrap) from heading
   * `psiRad` (unwrapped) turning at `rRadPerS`. Returns the rudder command, rad, within the limit.
   */
  update(h: number, targetRad: number, psiRad: number, rRadPerS: number): number {
    const g = this.gains;
    if (!this.started) this.reset(psiRad, rRadPerS);
    const accel = advanceReference(this, g, targetRad, h);
    return this.steer(h, accel, psiRad, rRadPerS);
  }

  /**
   * One update that takes the reference as given (heading `psiRefRad` near the ship's unwrapped
   * heading, rate `rRefRadPerS`) instead of planning it: a turn steered along a planned track sets
   * it from where the ship is on the track. The reference then goes on from there (bumpless).
   */
  follow(h: number, psiRefRad: number, rRefRadPerS: number, psiRad: number, rRadPerS: number): number {
    if (!this.started) this.reset(psiRad, rRadPerS);
    const accel = (rRefRadPerS - this.rRef) / h;
    this.psiRef = psiRad + wrapRadPi(psiRefRad - psiRad);
    this.rRef = rRefRadPerS;
    return this.steer(h, accel, psiRad, rRadPerS);
  }

  /** The PID with feedforward on the reference as it now stands. */
  private steer(h: number, accel: number, psiRad: number, rRadPerS: number): number {
    const g = this.gains;
    // PID with feedforward.
    const err = wrapRadPi(this.psiRef - psiRad);
    const ff = g.ffAccel * accel + g.ffRate * this.rRef;
    const pd = ff + g.kp * err + g.kd * (this.rRef - rRadPerS);
    const unsat = pd + g.ki * this.integral;
    const max = g.maxRudderRad;
    const pushesOut = (unsat > max && err > 0) || (unsat < -max && err < 0);
    if (!pushesOut) {
      this.integral += err * h;
      const lim = (INTEGRAL_SHARE * max) / g.ki;
      if (this.integral > lim) this.integral = lim;
      else if (this.integral < -lim) this.integral = -lim;
    }
    const cmd = pd + g.ki * this.integral;
    return cmd > max ? max : cmd < -max ? -max : cmd;
  }
}
