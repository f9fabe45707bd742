/**
 * Autopilots as command sources: at the start of a world step a pilot reads its ship (heading,
 * rate of turn, position) and, at its own fixed rate, gives a rudder command through the world's
 * ordinary command path (World.setRudderCommand — recorded like a keypress, so a run replays from
 * its commands alone). Deterministic: the pilot counts world steps, never reads a clock.
 *
 * Pilot rate: every PILOT_PERIOD_S = 0.5 s of simulated time, rounded to whole steps (every step
 * if dt ≥ 0.5 s); the first update is at the first step the pilot sees. Commands are given in
 * 0.1° resolution and only when they differ from the command in force (a steady course records
 * no command stream; a command from another source is overridden at the next update).
 */
import { IDX_PSI, IDX_R } from '../ship';
import type { StepPilot, World } from '../world/world';
import { HeadingController, headingGains } from './headingController';
import { RouteGuidance, type RouteOptions, type Waypoint } from './routeGuidance';
import { steeringProfile, type SteeringProfile } from './steeringProfile';
import { courseOverGround, headingForCourse } from './currentCompensation';
import { wrapRadPi } from '../../units/units';

export const PILOT_PERIOD_S = 0.5;
/** Rudder command resolution, rad (0.1°). */
export const COMMAND_QUANTUM_RAD = (0.1 * Math.PI) / 180;

/** Something that steers one ship of a world, asked once at the start of every step. */
export type ShipPilot = StepPilot;

export interface PilotStatus {
  readonly mode: 'heading' | 'route';
  /** Heading the pilot is steering for now, rad (unwrapped as the controller sees it). */
  readonly targetRad: number;
  /** Index of the waypoint being steered to (route), or −1 once past the last. */
  readonly activeWaypoint: number;
  /** Cross-track error to the active leg, m (+ = starboard of the leg), NaN in heading mode. */
  readonly crossTrackM: number;
}

abstract class PilotBase implements ShipPilot {
  readonly controller: HeadingController;
  private stepsPerUpdate = 0;
  private countdown = 0;
  protected readonly periodS: number;

  constructor(
    readonly profile: SteeringProfile,
    rudder: { rateRadPerS: number; maxRad: number },
    dtS: number,
  ) {
    this.stepsPerUpdate = Math.max(1, Math.round(PILOT_PERIOD_S / dtS));
    this.periodS = this.stepsPerUpdate * dtS;
    this.controller = new HeadingController(headingGains(profile, rudder, this.periodS));
  }

  /** Heading to steer for, rad, given the ship's position and heading. */
  protected abstract target(world: World, index: number, psiRad: number): number;

  /**
   * NaN: the target is a heading to turn to (the controller plans the turn). Otherwise the target
   * is the reference heading itself, turning at this rate, rad/s (a turn along a planned track).
   */
  protected referenceRate(_world: World, _index: number): number {
    return NaN;
  }

  beforeStep(world: World, index: number): void {
    if (this.countdown > 0) {
      this.countdown--;
      return;
    }
    this.countdown = this.stepsPerUpdate - 1;
    const y = world.state(index);
    const psi = y[IDX_PSI];
    let target = this.target(world, index, psi);
    let rRef = this.referenceRate(world, index);
    // Collision avoidance (sim/world/systems/avoidance.ts) may give a course over ground to steer
    // instead (a turn the controller plans); the route's guidance above still runs, so her progress
    // along it is kept for the re-join.
    const avoid = world.avoidanceCourseRad(index);
    if (avoid === avoid) {
      target = psi + wrapRadPi(headingToMakeGood(world, index, avoid) - psi);
      rRef = NaN;
    }
    const cmd = Number.isNaN(rRef)
      ? this.controller.update(this.periodS, target, psi, y[IDX_R])
      : this.controller.follow(this.periodS, target, rRef, psi, y[IDX_R]);
    // Quantised, then clamped so the world stores exactly q (no re-issue every update at the limit).
    const max = this.controller.gains.maxRudderRad;
    const q = Math.max(-max, Math.min(max, Math.round(cmd / COMMAND_QUANTUM_RAD) * COMMAND_QUANTUM_RAD));
    // Compared with the command in force, so the pilot re-asserts itself after any other source.
    if (q !== world.rudderCommandRad(index)) world.setRudderCommand(index, q);
  }
}

/** Scratch for the current at a ship (module-level: a pilot's own fields go into checkpoints). */
const currentScratch = new Float64Array(2);

/** The heading that makes good `courseRad` over the ground: the course itself in still water. */
function headingToMakeGood(world: World, index: number, courseRad: number): number {
  if (!world.currentAt(index, currentScratch)) return courseRad;
  const u = world.speedThroughWaterMps(index);
  return headingForCourse(courseRad, u, currentScratch[0], currentScratch[1]);
}

/** Heading hold: steers to a fixed heading. */
export class HeadingPilot extends PilotBase {
  constructor(
    public headingRad: number,
    profile: SteeringProfile,
    rudder: { rateRadPerS: number; maxRad: number },
    dtS: number,
  ) {
    super(profile, rudder, dtS);
  }

  protected target(): number {
    return this.headingRad;
  }

  /** The ordered heading (what avoidance deviates from and returns to). */
  get orderedHeadingRad(): number {
    return this.headingRad;
  }

  status(): PilotStatus {
    return { mode: 'heading', targetRad: this.headingRad, activeWaypoint: -1, crossTrackM: NaN };
  }
}

/** Route following: line-of-sight guidance along the legs, then holds the last leg's course. */
export class RoutePilot extends PilotBase {
  readonly guidance: RouteGuidance;
  private lastTarget = NaN;
  /** True while the guidance steers a turn along its planned track (else absent). */
  private inTrackedTurn: true | undefined = undefined;
  private readonly current = new Float64Array(2);

  constructor(
    waypoints: readonly Waypoint[],
    profile: SteeringProfile,
    lengthM: number,
    rudder: { rateRadPerS: number; maxRad: number },
    dtS: number,
    options: RouteOptions = {},
  ) {
    super(profile, rudder, dtS);
    this.guidance = new RouteGuidance(
      waypoints,
      profile,
      this.controller.gains,
      this.periodS,
      lengthM,
      options,
    );
  }

  protected target(world: World, index: number, psiRad: number): number {
    const target = this.guidanceTarget(world, index, psiRad);
    const r = this.guidance.turnRateRadPerS;
    // Out of a turn steered along its track, LOS again: the integral held the turn's yaw (the
    // hull's resistance to turning, its drift), not a bias of the straight leg — carried on, it
    // would pull her off the new leg for minutes.
    if (Number.isNaN(r) && this.inTrackedTurn) this.controller.integral = 0;
    // Absent unless set (a checkpoint of a pilot without tracked turns holds what it always held).
    this.inTrackedTurn = Number.isNaN(r) ? undefined : true;
    return target;
  }

  private guidanceTarget(world: World, index: number, psiRad: number): number {
    const p = world.positionRad(index);
    const c = this.current;
    if (this.guidance.options.currentCompensation === false || !world.currentAt(index, c)) {
      // Still water: exactly the guidance's heading (no compensation is computed).
      this.lastTarget = this.guidance.update(p.latRad, p.lngRad, psiRad);
      return this.lastTarget;
    }
    // In a current the guidance works on the course over ground, and the heading is crabbed into it.
    // The speed the ship is making through the water (after an engine order, not its approach speed).
    const u = world.speedThroughWaterMps(index);
    const cog = courseOverGround(psiRad, u, c[0], c[1]);
    this.guidance.setCurrent(c[0], c[1]);
    const course = this.guidance.update(p.latRad, p.lngRad, psiRad + wrapRadPi(cog - psiRad));
    this.lastTarget = psiRad + wrapRadPi(headingForCourse(course, u, c[0], c[1]) - psiRad);
    return this.lastTarget;
  }

  /** The heading the route asks for at the last update (NaN before the first), whatever avoidance steers. */
  get orderedHeadingRad(): number {
    return this.lastTarget;
  }

  protected override referenceRate(world: World, index: number): number {
    const r = this.guidance.turnRateRadPerS;
    // The track is planned at the approach speed: at the speed she makes, the same track turns slower.
    return Number.isNaN(r) ? r : (r * world.speedThroughWaterMps(index)) / this.profile.speedMps;
  }

  status(): PilotStatus {
    return {
      mode: 'route',
      targetRad: this.lastTarget,
      activeWaypoint: this.guidance.done ? -1 : this.guidance.active,
      crossTrackM: this.guidance.crossTrackM,
    };
  }
}

/** The pilot for one ship of a world: its profile from the ship's own model and rudder. */
export function headingPilotFor(world: World, index: number, headingRad: number): HeadingPilot {
  const spec = world.spec(index);
  return new HeadingPilot(headingRad, steeringProfile(spec), spec.rudder, world.dtS);
}

export function routePilotFor(
  world: World,
  index: number,
  waypoints: readonly Waypoint[],
  options: RouteOptions = {},
): RoutePilot {
  const spec = world.spec(index);
  return new RoutePilot(waypoints, steeringProfile(spec), spec.lengthM, spec.rudder, world.dtS, options);
}
