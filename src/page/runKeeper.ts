/**
 * "Your run is kept one Undo away": ending the run (Reset, a file or an import loaded over it,
 * a replay opened) keeps what it recorded and its checkpoint, and the Undo bar brings it back
 * exactly where it was, paused.
 */
import type { KeptRun } from '../app/land/lateLandCheck';
import { clearSavedRun } from '../app/persist/session';
import type { UndoBar } from '../ui/undoBar';
import type { PageParts } from './pageParts';

export type RunKeeperDeps = Pick<PageParts, 'controller' | 'lateLand' | 'showRestoredRoute' | 'notify'> & {
  readonly storage: Storage;
  /** This tab's session key (app/persist/tabSessions.ts). */
  readonly sessionKey: string;
  readonly undo: UndoBar;
};

/**
 * Returns `keep(what)`: ends the run but keeps it one Undo away, and returns the kept run (its
 * ships, and what offers it again: a load undone later puts it back), or null when none.
 */
export function runKeeper(d: RunKeeperDeps): (what: string) => KeptRun | null {
  const { controller } = d;
  return (what) => {
    const rec = controller.recorded();
    const checkpoint = controller.checkpoint() ?? undefined;
    controller.reset();
    clearSavedRun(d.storage, d.sessionKey);
    if (!rec) return null;
    const tS = (rec.stepCount * rec.scenario.dtS).toFixed(1);
    const kept: KeptRun = {
      ships: rec.scenario.ships,
      offer: () => {
        d.lateLand().offered(kept);
        d.undo.show(`${what}: your run at t = ${tS} s is kept.`, () => {
          controller.startScenario(rec.scenario, rec.stepCount, true, checkpoint);
          d.lateLand().broughtBack(kept);
          d.showRestoredRoute();
          d.notify(`Your run is back at t = ${tS} s, paused. Press Resume to go on.`);
        });
      },
    };
    kept.offer();
    return kept;
  };
}
