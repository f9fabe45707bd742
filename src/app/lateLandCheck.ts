/**
 * A file loaded while the coastline index is still being built applies at once and is checked
 * when the index arrives (main.ts, startOnLand.ts). These are the two decisions taken then, kept
 * out of the DOM so they can be tested:
 *
 * - which state an undo goes back to: loads answered in order, so when a later unchecked load is
 *   undone over earlier ones that were also found on land, it goes back to before the first of
 *   them (never to a state that was itself refused);
 * - whether the run going now came from the refused file: it has one of the file's ships at the
 *   refused start (a Start, a trial or a replay of the file all do; a run brought back by Undo
 *   from before the load does not). Such a run is stopped: the CLI would never have run it.
 */
import type { ScenarioShip } from '../io/scenario';

/** One load applied before the coastline index was ready, waiting for its answer. */
export interface UncheckedLoad<Before> {
  /** What the page was before this load (form, file, queue…). */
  readonly before: Before;
  /** Re-offers the run this load ended (kept one Undo away), or null when none was going. */
  readonly earlierRun: (() => void) | null;
  /** The unchecked load this one was applied over (still unanswered then), or null. */
  readonly over: UncheckedLoad<Before> | null;
  /** Set when the answer came: some start is on land. */
  onLand: boolean;
  answered: boolean;
}

export function uncheckedLoad<Before>(
  before: Before,
  earlierRun: (() => void) | null,
  previous: UncheckedLoad<Before> | null,
): UncheckedLoad<Before> {
  return {
    before,
    earlierRun,
    over: previous && !previous.answered ? previous : null,
    onLand: false,
    answered: false,
  };
}

/** The load whose `before` an undo of `load` goes back to: past every earlier one found on land. */
export function undoTarget<Before>(load: UncheckedLoad<Before>): UncheckedLoad<Before> {
  let t = load;
  while (t.over?.onLand) t = t.over;
  return t;
}

/** The run's ships that are one of the file's (same name and start): these are checked for land. */
export function fileShipsInRun(
  fileShips: readonly ScenarioShip[],
  runShips: readonly ScenarioShip[],
): ScenarioShip[] {
  const key = (s: ScenarioShip) =>
    `${s.name}\u0000${s.start.latDeg}\u0000${s.start.lngDeg}\u0000${s.start.headingDeg}`;
  const inFile = new Set(fileShips.map(key));
  return runShips.filter((s) => inFile.has(key(s)));
}
