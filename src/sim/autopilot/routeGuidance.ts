/**
 * Route guidance: which leg to follow, and the heading to steer for it — line-of-sight (LOS) on the
 * sphere, so the same code works in every quadrant and across the antimeridian (legs are great
 * circles; src/geo/spherical.ts formulas).
 *
 * Legs: from the ship's position when the pilot first runs to waypoint 0, then waypoint to
 * waypoint. For the active leg A→B and the ship at P (δ = |AP|/R, Δθ = θAP − θAB):
 *   cross-track  e = R·asin(sin δ · sin Δθ)            (+ = ship to starboard of the leg)
 *   along-track  s = R·atan2(sin δ · cos Δθ, cos δ)    (Napier: tan s = tan δ·cos Δθ)
 * LOS: the aim point is on the leg's great circle a look-ahead Δ beyond the ship's projection
 * (offset from A along θAB by s + Δ); the heading to steer is the bearing from P to it — on a flat
 * leg χ = χleg − atan(e/Δ). Δ = LOOKAHEAD_RADII × the ship's design-turn radius, at least 2 L: a
 * sluggish ship (large radius) looks further ahead and converges gently.
 *
 * Turns: each course change Δχ at a waypoint is planned with the heading reference model the
 * controller uses (headingController.ts: design-turn rate, acceleration and braking limits) at
 * the approach speed (speed loss in the turn is left to LOS: at the pilot's moderate rudder it is
 * small, and modelling it with the design turn's loss made MMG turns end worse). That
 * planned turn, started at the wheel-over point, ends on the next leg: wheel-over distance before
 * the waypoint = x − y·cot Δχ with (x, y) the turn's advance and transfer — R·tan(Δχ/2) plus the
 * reach for a turn of radius R, but exact for the turn the pilot will steer. From wheel-over the
 * pilot steers the next leg's course (the turn) until the heading is within TURN_END of it, then
 * LOS again.
 *
 * Option trackTurns: the turn is steered along its planned track rather than open loop. From the
 * wheel-over the reference heading is the planned course at the ship's nearest planned point, less
 * a pull back onto the track over TURN_PULL_LENGTHS ship lengths, turning at the planned rate
 * (scaled to the speed she makes): a hull whose course over ground lags its heading in the turn
 * (an MMG ship's drift angle) or that slows in it still comes out on the new leg, where the
 * reference turn steered open loop leaves the KVLCC2 0.11 L off 2.5 km into the next leg of a 90°
 * turn. LOS takes over within TURN_END of the planned turn's end, the heading controller's integral
 * (which held the turn's yaw) dropped. Still water only; off by default (the stored runs replay as
 * they were).
 *
 * A waypoint counts as passed (the next leg becomes active) at the first of:
 *  - the wheel-over point (distance to go along the leg ≤ wheel-over distance);
 *  - inside the acceptance circle: radius = how close the planned turn passes the waypoint + L
 *    (L alone at the last waypoint); option `acceptanceRadiusM` sets one radius for all;
 *  - past the bisector of the two legs at the waypoint (for the last waypoint: the line through
 *    it square to the leg) — a ship that missed the circle still moves on.
 * After the last waypoint: hold the last leg's course (its great-circle course at the waypoint).
 * In a current (the pilot calls setCurrent), the courses above are courses over ground, the pilot
 * crabs the heading into the current (currentCompensation.ts), and turns are planned with the
 * current's drift (planTurnInCurrent). Still water takes none of those paths: results unchanged.
 * Radians and metres.
 */
import { EARTH_RADIUS_M, distanceRad, headingRad, offsetRad } from '../../geo/spherical';
import { wrapRadPi } from '../../units/units';
import { advanceReference, type HeadingGains } from './headingController';
import type { SteeringProfile } from './steeringProfile';
import { crabAngleRad } from './currentCompensation';

export interface Waypoint {
  readonly latRad: number;
  readonly lngRad: number;
}

export interface RouteOptions {
  /** Look-ahead distance, m (default from the ship's turning radius). */
  readonly lookAheadM?: number;
  /** One acceptance-circle radius for every waypoint, m (default per waypoint, see above). */
  readonly acceptanceRadiusM?: number;
  /**
   * false: no wheel-over — switch only at the acceptance circle or the bisector, as a plain track
   * pilot does (for comparison; a sluggish ship then overshoots the next leg). Default true.
   */
  readonly wheelOver?: boolean;
  /**
   * false: steer the LOS course as a heading even in a current (no set-and-drift compensation,
   * currentCompensation.ts; the ship then settles off the leg). Default true.
   */
  readonly currentCompensation?: boolean;
  /**
   * true: from the wheel-over the turn is steered along its planned track — the reference heading
   * is the planned course where the ship is on the track, less a pull back onto it over
   * TURN_PULL_LENGTHS ship lengths (closed loop on position, so a hull that drifts out of the
   * turn or loses speed in it still ends on the new leg) — instead of the reference turn steered
   * open loop. Still water only (in a current the turn is steered as before). Default false.
   */
  readonly trackTurns?: boolean;
}

export const LOOKAHEAD_RADII = 1.5;
/** The turn ends (LOS resumes) when the heading is this close to the new leg's course, rad. */
export const TURN_END_RAD = (3 * Math.PI) / 180;
/**
 * A turn steered along its planned track pulls the ship back onto it over this many ship lengths
 * (a shorter pull than LOS's look-ahead: the turn is short, and a sluggish ship must be on its
 * track when LOS takes over).
 */
export const TURN_PULL_LENGTHS = 2;
/** Legs shorter than this are skipped (a waypoint on top of the previous one). */
const MIN_LEG_M = 1;

interface WaypointPlan {
  /** Course of the leg arriving at this waypoint, at the waypoint, rad. */
  inRad: number;
  /** Course of the next leg at this waypoint, rad (NaN for the last). */
  outRad: number;
  wheelOverM: number;
  acceptanceM: number;
  /** The planned turn's track (TurnPlan.track), when it is steered along it (trackTurns). */
  track?: TurnPlan['track'];
}

/** A turn being steered along its planned track. */
interface TrackedTurn {
  readonly plan: WaypointPlan;
  /** +1 for a turn to starboard, −1 to port. */
  readonly side: number;
  /** The planned wheel-over point (the track's origin). */
  readonly latRad: number;
  readonly lngRad: number;
  /** Index of the planned point nearest the ship (it only moves on). */
  k: number;
  /** The planned rate of turn there, rad/s (+ to starboard). */
  rateRadPerS: number;
}

/** The planned turn through `turnRad` (≥ 0) from the wheel-over point. */
export interface TurnPlan {
  /** Distance before the waypoint to start the turn, m. */
  readonly wheelOverM: number;
  /** Closest distance of the planned track to the waypoint, m. */
  readonly cutM: number;
  /** Duration of the turn, s. */
  readonly durationS: number;
  /**
   * The planned track, one point per pilot period from the wheel-over point: x along the arriving
   * leg, y to the turn side (m), and the course there (rad, towards the turn side). Still water only.
   */
  readonly track?: { readonly x: number[]; readonly y: number[]; readonly course: number[] };
}

/**
 * Plans a turn of `turnRad` (magnitude; turns are symmetric here) with the reference model: in the
 * frame of the arriving leg (x along it, y to the turn side, wheel-over at the origin, waypoint at
 * (d, 0)), integrates the reference heading at constant speed.
 */
export function planTurn(
  turnRad: number,
  gains: HeadingGains,
  periodS: number,
  speedMps: number,
  current?: FrameCurrent,
): TurnPlan {
  if (!(turnRad > 1e-6)) return { wheelOverM: 0, cutM: 0, durationS: 0 };
  if (current) return planTurnInCurrent(turnRad, gains, periodS, speedMps, current);
  const s = { psiRef: 0, rRef: 0 };
  let x = 0;
  let y = 0;
  const xs: number[] = [0];
  const ys: number[] = [0];
  const courses: number[] = [0];
  let t = 0;
  const maxT = 20 * (turnRad / gains.rMax + 1 / gains.omegaRef);
  while (t < maxT && !(Math.abs(turnRad - s.psiRef) < 1e-4 && Math.abs(s.rRef) < 1e-6)) {
    const psi0 = s.psiRef;
    advanceReference(s, gains, turnRad, periodS);
    const psiMid = 0.5 * (psi0 + s.psiRef);
    x += speedMps * Math.cos(psiMid) * periodS;
    y += speedMps * Math.sin(psiMid) * periodS;
    xs.push(x);
    ys.push(y);
    courses.push(s.psiRef);
    t += periodS;
  }
  const c = Math.cos(turnRad);
  const sn = Math.sin(turnRad);
  // The end (x, y) lies on the new leg through (d, 0) along (cos Δχ, sin Δχ).
  const d = sn > 1e-9 ? x - (y * c) / sn : x;
  let cut = Infinity;
  for (let i = 0; i < xs.length; i++) cut = Math.min(cut, Math.hypot(xs[i] - d, ys[i]));
  // If the turn ends short of the waypoint along the new leg, the ship then sails through it.
  if ((x - d) * c + y * sn < 0) cut = 0;
  return { wheelOverM: Math.max(0, d), cutM: cut, durationS: t, track: { x: xs, y: ys, course: courses } };
}

/**
 * The current in the frame of a turn's arriving leg, m/s: `along` it, and `cross` it towards the
 * side the ship turns to.
 */
export interface FrameCurrent {
  readonly along: number;
  readonly cross: number;
}

/**
 * planTurn in a current: the ship heads into it by the crab angle on both legs
 * (currentCompensation.ts), so the heading turns from −crab_in to Δχ − crab_out (in the frame,
 * towards the turn side), and the track over ground is the water track plus the current's drift.
 * The turn still ends on the new leg through the waypoint, so the same wheel-over formula holds.
 */
function planTurnInCurrent(
  turnRad: number,
  gains: HeadingGains,
  periodS: number,
  speedMps: number,
  c: FrameCurrent,
): TurnPlan {
  // Crabbed as the pilot steers (within ±MAX_CRAB_RAD), so the plan and the steering agree.
  const crab = (x: number) => crabAngleRad(x, speedMps);
  const cosT = Math.cos(turnRad);
  const sinT = Math.sin(turnRad);
  const thetaIn = -crab(c.cross);
  // The current's component across the new leg (towards the same side as the frame's y).
  const thetaOut = turnRad - crab(-c.along * sinT + c.cross * cosT);
  const s = { psiRef: thetaIn, rRef: 0 };
  let x = 0;
  let y = 0;
  const xs: number[] = [0];
  const ys: number[] = [0];
  let t = 0;
  const span = Math.abs(thetaOut - thetaIn);
  const maxT = 20 * (span / gains.rMax + 1 / gains.omegaRef);
  while (t < maxT && !(Math.abs(thetaOut - s.psiRef) < 1e-4 && Math.abs(s.rRef) < 1e-6)) {
    const psi0 = s.psiRef;
    advanceReference(s, gains, thetaOut, periodS);
    const psiMid = 0.5 * (psi0 + s.psiRef);
    x += (speedMps * Math.cos(psiMid) + c.along) * periodS;
    y += (speedMps * Math.sin(psiMid) + c.cross) * periodS;
    xs.push(x);
    ys.push(y);
    t += periodS;
  }
  const d = sinT > 1e-9 ? x - (y * cosT) / sinT : x;
  let cut = Infinity;
  for (let i = 0; i < xs.length; i++) cut = Math.min(cut, Math.hypot(xs[i] - d, ys[i]));
  if ((x - d) * cosT + y * sinT < 0) cut = 0;
  return { wheelOverM: Math.max(0, d), cutM: cut, durationS: t };
}

export class RouteGuidance {
  readonly lookAheadM: number;
  /** Index of the waypoint steered to. */
  active = 0;
  /** True once the last waypoint is passed (the last leg's course is held). */
  done = false;
  /** True from a wheel-over until the heading is within TURN_END of the new leg's course. */
  turning = false;
  /** Cross-track error to the active leg, m (+ = starboard of it). */
  crossTrackM = 0;

  /** Distance to go along the active leg, m. */
  toGoM = NaN;
  /** Waypoint indices in the order they were passed. */
  readonly passed: number[] = [];
  private fromLat = NaN;
  private fromLng = NaN;
  private legRad = 0;
  private legM = 0;
  private holdRad = 0;
  private readonly plans: WaypointPlan[] = [];
  private readonly out = new Float64Array(2);
  private readonly out2 = new Float64Array(2);
  /** The current at the ship (north, east, m/s) as the pilot last gave it: turns are planned in it. */
  private currentN = 0;
  private currentE = 0;
  /**
   * The turn being steered along its planned track (trackTurns), absent otherwise — absent, not
   * empty, so a checkpoint of a pilot without the option holds what it always held.
   */
  private tracked: TrackedTurn | undefined = undefined;

  constructor(
    readonly waypoints: readonly Waypoint[],
    readonly profile: SteeringProfile,
    readonly gains: HeadingGains,
    readonly periodS: number,
    readonly lengthM: number,
    readonly options: RouteOptions = {},
  ) {
    if (waypoints.length === 0) throw new RangeError('a route needs at least one waypoint');
    this.lookAheadM = options.lookAheadM ?? Math.max(2 * lengthM, LOOKAHEAD_RADII * profile.turnRadiusM);
  }

  /**
   * In a turn steered along its planned track (trackTurns): the planned rate of turn where the
   * ship is, rad/s at the approach speed (+ to starboard); NaN otherwise. The course update()
   * returns is then the reference heading itself, not a target to plan a turn to.
   */
  get turnRateRadPerS(): number {
    return this.tracked?.rateRadPerS ?? NaN;
  }

  /** The current at the ship, m/s (north, east): the next turns are planned with it. Default none. */
  setCurrent(northMps: number, eastMps: number): void {
    this.currentN = northMps;
    this.currentE = eastMps;
  }

  /** The plan of waypoint `i` (known once its leg is active). */
  planOf(i: number): Readonly<WaypointPlan> | undefined {
    return this.plans[i];
  }

  /** Heading to steer, rad, for the ship at (lat, lng) on heading `psiRad`. */
  update(latRad: number, lngRad: number, psiRad: number): number {
    if (Number.isNaN(this.fromLat)) this.startLeg(latRad, lngRad, 0);
    for (let guard = 0; !this.done && guard <= this.waypoints.length; guard++) {
      this.measure(latRad, lngRad);
      if (!this.passedActive(latRad, lngRad)) break;
      this.passed.push(this.active);
      const wp = this.waypoints[this.active];
      const plan = this.plans[this.active];
      if (this.active + 1 >= this.waypoints.length) {
        this.done = true;
        this.holdRad = plan.inRad;
      } else {
        this.startLeg(wp.latRad, wp.lngRad, this.active + 1);
        this.turning = true;
        this.startTurnTrack(plan, wp);
      }
    }
    if (this.done) {
      this.tracked = undefined;
      return this.holdRad;
    }
    if (this.tracked) {
      const course = this.trackedCourse(this.tracked, latRad, lngRad);
      if (!Number.isNaN(course)) return course;
      this.tracked = undefined;
      this.turning = false;
    }
    const s = this.legM - this.toGoM;
    const cosL = Math.cos(this.legRad);
    const sinL = Math.sin(this.legRad);
    offsetRad(this.fromLat, this.fromLng, s + this.lookAheadM, cosL, sinL, this.out);
    if (this.turning) {
      // The leg's own course at the ship's projection (no cross-track correction in the turn).
      offsetRad(this.fromLat, this.fromLng, s, cosL, sinL, this.out2);
      const course = headingRad(this.out2[0], this.out2[1], this.out[0], this.out[1]);
      if (Math.abs(wrapRadPi(course - psiRad)) > TURN_END_RAD) return course;
      this.turning = false;
    }
    return headingRad(latRad, lngRad, this.out[0], this.out[1]);
  }

  /** A turn with a planned track: steered from the planned wheel-over point, wheelOverM before the waypoint. */
  private startTurnTrack(plan: WaypointPlan, wp: Waypoint): void {
    this.tracked = undefined;
    if (!plan.track) return;
    const back = plan.inRad + Math.PI;
    offsetRad(wp.latRad, wp.lngRad, plan.wheelOverM, Math.cos(back), Math.sin(back), this.out2);
    const side = wrapRadPi(plan.outRad - plan.inRad) >= 0 ? 1 : -1;
    this.tracked = { plan, side, latRad: this.out2[0], lngRad: this.out2[1], k: 0, rateRadPerS: NaN };
  }

  /**
   * The reference heading in a turn along its planned track: the planned course at the ship's
   * nearest planned point, less a pull back onto the track; NaN once the planned turn is within
   * TURN_END of its end (LOS on the new leg takes over, as after the reference turn).
   */
  private trackedCourse(t: TrackedTurn, latRad: number, lngRad: number): number {
    const track = t.plan.track!;
    // The ship in the turn's frame: x along the arriving leg from the wheel-over point, y to the turn side.
    const d = distanceRad(t.latRad, t.lngRad, latRad, lngRad);
    const b = headingRad(t.latRad, t.lngRad, latRad, lngRad) - t.plan.inRad;
    const x = d * Math.cos(b);
    const y = t.side * d * Math.sin(b);
    const n = track.x.length;
    const dist2 = (i: number) => (track.x[i] - x) ** 2 + (track.y[i] - y) ** 2;
    let k = t.k;
    while (k + 1 < n && dist2(k + 1) <= dist2(k)) k++;
    t.k = k;
    if (k + 1 >= n || track.course[n - 1] - track.course[k] < TURN_END_RAD) return NaN;
    const c = track.course[k];
    // Inside the planned track (towards the turn side) is positive: steer less into the turn.
    const inside = -(x - track.x[k]) * Math.sin(c) + (y - track.y[k]) * Math.cos(c);
    t.rateRadPerS = (t.side * (track.course[k + 1] - c)) / this.periodS;
    return t.plan.inRad + t.side * (c - Math.atan2(inside, TURN_PULL_LENGTHS * this.lengthM));
  }

  private startLeg(latRad: number, lngRad: number, active: number): void {
    this.fromLat = latRad;
    this.fromLng = lngRad;
    this.active = active;
    const wp = this.waypoints[active];
    this.legRad = headingRad(latRad, lngRad, wp.latRad, wp.lngRad);
    this.legM = distanceRad(latRad, lngRad, wp.latRad, wp.lngRad);
    this.plans[active] = this.plan(active);
  }

  private plan(i: number): WaypointPlan {
    const L = this.lengthM;
    const wp = this.waypoints[i];
    const next = this.waypoints[i + 1];
    // The arriving leg's course at its end.
    const inRad = wrapRadPi(headingRad(wp.latRad, wp.lngRad, this.fromLat, this.fromLng) + Math.PI);
    if (!next) return { inRad, outRad: NaN, wheelOverM: 0, acceptanceM: this.options.acceptanceRadiusM ?? L };
    const outRad = headingRad(wp.latRad, wp.lngRad, next.latRad, next.lngRad);
    const turn = Math.abs(wrapRadPi(outRad - inRad));
    const p = this.profile;
    let frame: FrameCurrent | undefined;
    if (this.currentN !== 0 || this.currentE !== 0) {
      const side = wrapRadPi(outRad - inRad) >= 0 ? 1 : -1;
      frame = {
        along: this.currentN * Math.cos(inRad) + this.currentE * Math.sin(inRad),
        cross: side * (-this.currentN * Math.sin(inRad) + this.currentE * Math.cos(inRad)),
      };
    }
    const t = planTurn(turn, this.gains, this.periodS, p.speedMps, frame);
    return {
      inRad,
      outRad,
      wheelOverM: this.options.wheelOver === false ? 0 : t.wheelOverM,
      acceptanceM: this.options.acceptanceRadiusM ?? t.cutM + L,
      track:
        this.options.trackTurns === true && this.options.wheelOver !== false && !frame ? t.track : undefined,
    };
  }

  private measure(latRad: number, lngRad: number): void {
    const d = distanceRad(this.fromLat, this.fromLng, latRad, lngRad) / EARTH_RADIUS_M;
    const dTheta = headingRad(this.fromLat, this.fromLng, latRad, lngRad) - this.legRad;
    const sinD = Math.sin(d);
    this.crossTrackM = EARTH_RADIUS_M * Math.asin(sinD * Math.sin(dTheta));
    const along = EARTH_RADIUS_M * Math.atan2(sinD * Math.cos(dTheta), Math.cos(d));
    this.toGoM = this.legM - along;
  }

  private passedActive(latRad: number, lngRad: number): boolean {
    if (this.legM < MIN_LEG_M) return true;
    const plan = this.plans[this.active];
    if (plan.wheelOverM > 0 && this.toGoM <= plan.wheelOverM) return true;
    const wp = this.waypoints[this.active];
    const dist = distanceRad(wp.latRad, wp.lngRad, latRad, lngRad);
    if (dist <= plan.acceptanceM) return true;
    // Past the bisector: the ship's offset from the waypoint has a positive component along the
    // mean of the arriving and leaving courses (just the arriving course at the last waypoint).
    let nN = Math.cos(plan.inRad);
    let nE = Math.sin(plan.inRad);
    if (!Number.isNaN(plan.outRad)) {
      const sN = nN + Math.cos(plan.outRad);
      const sE = nE + Math.sin(plan.outRad);
      if (sN * sN + sE * sE > 1e-12) {
        nN = sN;
        nE = sE;
      }
    }
    const b = headingRad(wp.latRad, wp.lngRad, latRad, lngRad);
    return Math.cos(b) * nN + Math.sin(b) * nE > 0;
  }
}
