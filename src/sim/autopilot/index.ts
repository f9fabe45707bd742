/**
 * Autopilots (heading hold, route following) for any ship model. A scenario's
 * `"autopilot": { "mode": "heading", "headingDeg" } | { "mode": "route", "waypoints": […] }`
 * becomes an AutopilotConfig (SI) at the IO boundary and a pilot here, attached to the world with
 * World.setAutopilot — from then on it steers through the world's ordinary command path.
 */
import type { World } from '../world/world';
import { HeadingPilot, RoutePilot, headingPilotFor, routePilotFor } from './pilot';
import type { RouteOptions, Waypoint } from './routeGuidance';

export { HeadingController, headingGains, type HeadingGains } from './headingController';
export {
  COMMAND_QUANTUM_RAD,
  HeadingPilot,
  PILOT_PERIOD_S,
  RoutePilot,
  headingPilotFor,
  routePilotFor,
  type PilotStatus,
  type ShipPilot,
} from './pilot';
export { RouteGuidance, planTurn, type RouteOptions, type Waypoint } from './routeGuidance';
export { steeringProfile, type SteeringProfile } from './steeringProfile';

export type AutopilotConfig =
  | { readonly mode: 'heading'; readonly headingRad: number }
  | { readonly mode: 'route'; readonly waypoints: readonly Waypoint[]; readonly options?: RouteOptions };

/** Builds the pilot for ship `index` from `config` and puts the ship under it. */
export function attachAutopilot(
  world: World,
  index: number,
  config: AutopilotConfig,
): HeadingPilot | RoutePilot {
  const pilot =
    config.mode === 'heading'
      ? headingPilotFor(world, index, config.headingRad)
      : routePilotFor(world, index, config.waypoints, config.options);
  world.setAutopilot(index, pilot);
  return pilot;
}
