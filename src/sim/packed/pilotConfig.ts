/**
 * A pilot in a checkpoint: what builds it again (its kind, its construction arguments, the
 * steering profile it was built on; the ship gives the rest) and its data fields.
 */
import {
  HeadingPilot,
  RoutePilot,
  type RouteOptions,
  type SteeringProfile,
  type Waypoint,
} from '../autopilot/index';
import type { StepPilot, World } from '../world/world';
import { CheckpointError } from './checkpointError';
import { isPlain, type PlainRecord } from './plainData';

/** What a pilot was built from (its kind and construction arguments; the ship gives the rest). */
export type PilotConfig =
  | { readonly kind: 'heading'; readonly headingRad: number; readonly profile: SteeringProfile }
  | {
      readonly kind: 'route';
      readonly waypoints: readonly Waypoint[];
      readonly options: RouteOptions;
      readonly profile: SteeringProfile;
    };

/** A pilot as a checkpoint holds it: its config and its data fields. */
export type PilotCheckpoint = PilotConfig & { readonly fields: PlainRecord };

/** Ship `i`'s pilot `p` as the config it was built from; throws for a kind checkpoints do not know. */
export function pilotConfig(p: StepPilot, i: number): PilotConfig {
  if (p instanceof HeadingPilot) return { kind: 'heading', headingRad: p.headingRad, profile: p.profile };
  if (p instanceof RoutePilot)
    return {
      kind: 'route',
      waypoints: p.guidance.waypoints,
      options: p.guidance.options,
      profile: p.profile,
    };
  throw new CheckpointError(`ship ${i}: its pilot is of a kind checkpoints do not know`);
}

/**
 * A pilot as first built, on the profile it had (not identified again: the ship may be at other
 * revolutions now, and identification costs a trial run).
 */
export function buildPilot(world: World, i: number, c: PilotConfig): HeadingPilot | RoutePilot {
  if (!isPlain(c.profile)) throw new CheckpointError(`pilots[${i}]: no steering profile`);
  const spec = world.spec(i);
  return c.kind === 'heading'
    ? new HeadingPilot(c.headingRad, c.profile, spec.rudder, world.dtS)
    : new RoutePilot(c.waypoints, c.profile, spec.lengthM, spec.rudder, world.dtS, c.options);
}
