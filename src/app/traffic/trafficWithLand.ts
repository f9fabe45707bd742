/**
 * Traffic generated before the coastline index was ready (a loaded file's "traffic", or Generate
 * traffic) is generated again with it — the CLI's ships, none on land — by this one rule for both
 * paths: only while the queue is still what that load put there (the list is a new array after
 * every edit, so Remove or Add ship since keeps the user's queue), and only when idle; a run
 * going with that traffic keeps its ships and is said to be unchecked.
 */
import type { ScenarioShip } from '../../io/scenario';
import type { ShipQueue } from '../run/shipQueue';

export type TrafficAgain =
  /** Generated again: the scenario's ships, own first (the queue has the others now). */
  | { readonly kind: 'replaced'; readonly ships: ScenarioShip[] }
  /** A run going has that traffic: not checked for land (Reset and Generate again). */
  | { readonly kind: 'running' }
  /** Left alone: the queue was changed since, or the traffic is not there any more. */
  | { readonly kind: 'kept' };

/** Said when a run going has traffic that was generated without the coastline. */
export const RUN_TRAFFIC_UNCHECKED =
  "The run's traffic was generated before the coastline was ready and was not checked for land: Reset and Generate again (or load the file again) for the CLI's ships.";

/** `withLand`: the scenario's ships as the CLI builds them with the coastline (called only when used). */
export function trafficWithLand(
  queue: ShipQueue,
  put: readonly ScenarioShip[],
  withLand: () => ScenarioShip[],
  runShips: readonly ScenarioShip[] | null,
): TrafficAgain {
  if (runShips) return hasAnyOf(runShips, put) ? { kind: 'running' } : { kind: 'kept' };
  if (queue.list !== put) return { kind: 'kept' };
  const ships = withLand();
  queue.replace(ships.slice(1));
  return { kind: 'replaced', ships };
}

/** Has `run` (a run's or a kept run's ships) any of `ships`? */
export function hasAnyOf(run: readonly ScenarioShip[], ships: readonly ScenarioShip[]): boolean {
  return ships.some((x) => run.some((r) => sameStart(r, x)));
}

/** The run has that ship (a Start copies the queue's ships: same name, same start). */
function sameStart(a: ScenarioShip, b: ScenarioShip): boolean {
  return a.name === b.name && a.start.latDeg === b.start.latDeg && a.start.lngDeg === b.start.lngDeg;
}
