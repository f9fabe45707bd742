/**
 * The coastline's late answer for a file loaded before its index was ready (main.ts wires it;
 * lateLandCheck.ts keeps the order of the loads). Page = CLI: a file with a start on land was
 * never loaded, so
 *
 * - a run going now with a ship on land (the file's, started before the answer) is stopped, and
 *   the page goes back to before the load;
 * - a run kept for Undo with a ship on land (Start, then Reset before the answer) is no longer on
 *   offer: the run the load had replaced is offered again, or the Undo bar is hidden;
 * - a run going whose ships are all on water is not the file's as loaded (edited, or brought back
 *   from before it): it goes on, and the form is put back under it only when it is known to come
 *   from before the load;
 * - a file whose traffic the CLI refuses once the coastline is there (no start on water in its
 *   area) is refused the same way, and a run or kept run with that traffic is the file's;
 * - a run restored by a reload before the answer (its file never checked) is checked the same way.
 *
 * The decisions take their inputs from `LateLandDeps`, so they are tested without the DOM.
 */
import type { Scenario, ScenarioShip } from '../../io/scenario';
import { undoTarget, type KeptRun, type UncheckedLoad } from './lateLandCheck';

export type { KeptRun };

export interface LateLandDeps<Before> {
  /** Is `s` the file the page shows now (no other load came after it)? */
  isLoaded(s: Scenario): boolean;
  /** The ships of the run going now, or null when idle. */
  runShips(): readonly ScenarioShip[] | null;
  /** Did the run going now come back by Undo of `kept` (so from before the load that ended it)? */
  runCameBackFrom(kept: KeptRun): boolean;
  /** The kept run on offer in the Undo bar now, or null. */
  keptRun(): KeptRun | null;
  hideUndo(): void;
  /** The CLI's message per ship starting on land ([]: none; null: the coastline is not available). */
  startsOnLand(ships: readonly ScenarioShip[]): Promise<string[] | null>;
  /**
   * Are some of `ships` the traffic of `s` as the page generated it without the coastline, when
   * the CLI refuses that traffic (no start on water)? Such a run is the file's, wherever its ships are.
   */
  refusedTrafficIn(s: Scenario, ships: readonly ScenarioShip[] | null | undefined): boolean;
  /** Ends the run going now (and forgets the saved one). */
  stopRun(): void;
  /** Puts the form, file, template, queue and environment back as they were before a load. */
  undoLoad(before: Before): void;
  /** The file was found on water: its traffic (generated without the coastline) again with it. */
  onWater(s: Scenario): void;
  notify(message: string, kind?: 'info' | 'error'): void;
}

/** Said when a start could not be checked against the coastline (it did not load, or its worker died). */
export const LAND_UNCHECKED = 'Starts on land were not checked: the coastline is not available.';

/** Has any of `ships` its start on land? (false when none, or when the coastline is not available) */
async function anyOnLand<B>(deps: LateLandDeps<B>, ships: readonly ScenarioShip[] | null | undefined) {
  return !!ships?.length && ((await deps.startsOnLand(ships)) ?? []).length > 0;
}

/**
 * The answer `issues` for file `s` (named `fileName`; `loaded` is what its load said), loaded as
 * `pending`. Resolves once the page shows the CLI's verdict.
 */
export async function lateLandAnswer<Before>(
  deps: LateLandDeps<Before>,
  s: Scenario,
  fileName: string,
  loaded: string,
  pending: UncheckedLoad<Before>,
  issues: string[] | null,
): Promise<void> {
  pending.answered = true;
  if (issues === null) return deps.notify(`${loaded} ${LAND_UNCHECKED}`);
  if (!issues.length) return deps.onWater(s);
  pending.onLand = true;
  const why = issues.join('; ');
  const refused = `${fileName} was refused — ${why}. Found once the coastline was ready`;
  const kept = deps.keptRun();
  const [runShipsOnLand, keptShipsOnLand] = await Promise.all([
    anyOnLand(deps, deps.runShips()),
    anyOnLand(deps, kept?.ships),
  ]);
  const runOnLand = runShipsOnLand || deps.refusedTrafficIn(s, deps.runShips());
  const keptOnLand = keptShipsOnLand || deps.refusedTrafficIn(s, kept?.ships);
  const target = undoTarget(pending);
  // A run of a refused file is never offered back, whatever the page shows now.
  const dropKept = () => {
    if (target.earlierRun) target.earlierRun.offer();
    else deps.hideUndo();
  };
  if (keptOnLand && deps.keptRun() === kept) dropKept();
  if (runOnLand) deps.stopRun();
  if (!deps.isLoaded(s)) {
    // another file came in meanwhile: that one is what the page shows
    const stopped = runOnLand ? ': the run started from it is stopped' : '';
    return deps.notify(`${refused}${stopped}.`, 'error');
  }
  const running = deps.runShips() !== null;
  const fromBefore = [pending.earlierRun, target.earlierRun].some((k) => k && deps.runCameBackFrom(k));
  if (running && !fromBefore) {
    // Its ships are all on water (edited since the load): the run goes on, the form is left under it.
    return deps.notify(
      `${refused}: your run goes on (none of its ships is on land); the form still shows the file — load another or correct it before the next Start.`,
      'error',
    );
  }
  deps.undoLoad(target.before);
  if (runOnLand && !keptOnLand) target.earlierRun?.offer();
  const again = runOnLand && target.earlierRun ? ' (Undo brings back the run it replaced)' : '';
  const what = runOnLand
    ? `the run started from it is stopped; the page is back to before the load${again}`
    : running
      ? 'your run goes on; the page is back to before the load'
      : 'the page is back to before the load';
  deps.notify(`${refused}: ${what}.`, 'error');
}

/**
 * A run restored by a reload may come from a file loaded before the coastline was ready and never
 * checked (the page saved it meanwhile): once the index is there, a ship of it on land stops it.
 */
export async function checkRestoredRun<B>(
  deps: Pick<LateLandDeps<B>, 'runShips' | 'startsOnLand' | 'stopRun' | 'notify'>,
): Promise<void> {
  const ships = deps.runShips();
  if (!ships?.length) return;
  const issues = (await deps.startsOnLand(ships)) ?? [];
  // a different run by now (Reset, Start, a load): not the restored one
  if (!issues.length || deps.runShips() !== ships) return;
  deps.stopRun();
  deps.notify(
    `Your restored run was refused — ${issues.join('; ')}. Found once the coastline was ready: the run is stopped.`,
    'error',
  );
}
