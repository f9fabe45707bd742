/**
 * "Your run is kept one Undo away": ending the run (Reset, a file or an import loaded over it,
 * a replay opened) keeps what it recorded and its checkpoint, and the Undo bar brings it back
 * exactly where it was, paused. The kept run is saved with the tab's session, so a reload offers
 * it again (page/pageSession.ts).
 */
import type { KeptRun } from '../app/land/lateLandCheck';
import type { RunCheckpoint } from '../app/persist/runRestore';
import { clearSavedRun } from '../app/persist/session';
import type { KeptForUndo } from '../app/persist/sessionSaver';
import type { Scenario } from '../io/scenario';
import type { UndoBar } from '../ui/undoBar';
import type { PageParts } from './pageParts';

export type RunKeeperDeps = Pick<PageParts, 'controller' | 'lateLand' | 'showRestoredRoute' | 'notify'> & {
  readonly storage: Storage;
  /** This tab's session key (app/persist/tabSessions.ts). */
  readonly sessionKey: string;
  readonly undo: UndoBar;
  /** The run on offer changed (null: none now): the session saves it (sessionSaver.ts setKept). */
  keptChanged(k: KeptForUndo | null): void;
};

export interface RunKeeper {
  /**
   * Ends the run but keeps it one Undo away, and returns the kept run (its ships, and what offers
   * it again: a load undone later puts it back), or null when none.
   */
  keep(what: string): KeptRun | null;
  /** Offers again a run kept before a reload (its recorded run and checkpoint read back). */
  offerRestored(k: KeptForUndo): KeptRun;
  /** The kept run is no longer on offer (a Start, a refused load): the Undo bar hidden. */
  hide(): void;
}

export function runKeeper(d: RunKeeperDeps): RunKeeper {
  const { controller } = d;
  const offerKept = (k: KeptForUndo): KeptRun => {
    const rec: { scenario: Scenario; stepCount: number } = k.recorded;
    const checkpoint: RunCheckpoint | undefined = k.checkpoint;
    const tS = (rec.stepCount * rec.scenario.dtS).toFixed(1);
    const kept: KeptRun = {
      ships: rec.scenario.ships,
      offer: () => {
        d.lateLand().offered(kept);
        d.keptChanged(k);
        d.undo.show(`${k.what}: your run at t = ${tS} s is kept.`, () => {
          d.keptChanged(null);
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
  return {
    keep: (what) => {
      const rec = controller.recorded();
      const checkpoint = controller.checkpoint() ?? undefined;
      controller.reset();
      clearSavedRun(d.storage, d.sessionKey);
      if (!rec) return null;
      return offerKept({ what, recorded: rec, ...(checkpoint ? { checkpoint } : {}) });
    },
    offerRestored: offerKept,
    hide: () => {
      d.undo.hide();
      d.keptChanged(null);
    },
  };
}
