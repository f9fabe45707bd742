/**
 * What a reload would otherwise lose: the form's texts and the time scale (localStorage), and the
 * run — its exact checkpoint in IndexedDB under this page's key (app/persist/sessionSaver.ts), or in
 * localStorage alone, said once, where IndexedDB cannot be used. Read back at page load: the
 * texts at once, the run once the map is shown (its checkpoint is read while the map is made).
 */
import { loadSession } from '../app/persist/session';
import { restoreRun, type RestoreInfo } from '../app/persist/runRestore';
import { runToRestore } from '../app/persist/runTail';
import { openRunStore } from '../app/persist/runStore';
import { SessionSaver, newSessionKey, type SaveStats } from '../app/persist/sessionSaver';
import type { PageParts } from './pageParts';

export type PageSessionDeps = Pick<
  PageParts,
  'controller' | 'form' | 'map' | 'showRestoredRoute' | 'notify'
> & {
  readonly storage: Storage;
};

export interface PageSession {
  /** Restores the saved run, if any, once the map is shown; resolves (never rejects) when done or refused. */
  restoreRun(mapShown: Promise<void>): Promise<void>;
  /** Saves every 2 s, and when the tab is hidden or left. */
  startSaving(): void;
  /** How the reload restored the run, or null. */
  restoreInfo(): RestoreInfo | null;
  /** What the last save did. */
  saveStats(): SaveStats;
}

/** Reads the saved session and puts the form's texts and the time scale back at once. */
export function openPageSession(d: PageSessionDeps): PageSession {
  const { controller, form, storage } = d;
  const saved = loadSession(storage);
  const runStore = openRunStore();
  runStore.catch(() => {}); // the saver says why, once, when there is a run to save
  const storedRead = saved?.stored
    ? runStore.then(async (store) => {
        const t0 = performance.now();
        const cp = await store.get(saved.stored!.key);
        return { cp, readMs: performance.now() - t0 };
      })
    : null;
  storedRead?.catch(() => {});
  let info: RestoreInfo | null = null;
  /** True until the saved run is restored (or found not restorable): no save overwrites it before. */
  let restoring = true;
  if (saved) {
    form.restoreTexts(saved.texts);
    if (saved.timeScale) controller.setTimeScale(saved.timeScale);
  }

  const saver = new SessionSaver({ storage, store: runStore, key: newSessionKey(), notify: d.notify });
  const run = {
    get world() {
      return controller.currentWorld;
    },
    checkpoint: () => controller.checkpoint(),
    recorded: () => controller.recorded(),
  };
  const persist = (leaving = false) => {
    if (restoring) return;
    saver.save(form.texts(), controller.timeScale, run, leaving);
  };

  const restore = async (mapShown: Promise<void>) => {
    try {
      await mapShown;
      let readMs: number | undefined;
      let toRestore = saved?.run;
      if (storedRead) {
        const got = await storedRead;
        readMs = got.readMs;
        toRestore = { ...runToRestore(got.cp, saved?.stored?.tail), checkpoint: got.cp };
      }
      if (toRestore && toRestore.stepCount > 0) {
        const s = toRestore.scenario;
        controller.queue.replace(s.ships.slice(1));
        // Before the first draw: the map trails every ship it is not told otherwise about (the
        // traffic view tells it at its next frame) — a 5 000-ship fleet's first draw would build
        // 5 000 outlines and trails. The own ships, as the traffic view trails them in a big fleet.
        const own = s.ships.flatMap((x, i) => ((x.role ?? 'own') === 'own' ? [i] : []));
        d.map().setShipStyle({ trailed: own.length ? own : [0], selected: [] });
        info = { ...restoreRun(controller, s, toRestore.stepCount, toRestore.checkpoint), readMs };
        d.showRestoredRoute();
        d.notify(
          `Restored your run at t = ${controller.currentSnapshot?.tS.toFixed(1)} s. Press Resume to go on.${info.note}`,
        );
      }
    } catch (e) {
      d.notify(
        `Your previous run could not be restored (${(e as Error).message}); your inputs are kept.`,
        'error',
      );
    } finally {
      restoring = false;
    }
  };

  return {
    restoreRun: restore,
    restoreInfo: () => info,
    saveStats: () => saver.stats(),
    startSaving: () => {
      window.setInterval(persist, 2000);
      // IndexedDB writes finish later: write on hidden (the last moment a write reliably completes,
      // then the tab may be discarded) and on pagehide; an unfinished one leaves the last periodic save.
      window.addEventListener('pagehide', () => persist(true));
      document.addEventListener('visibilitychange', () => {
        if (document.visibilityState === 'hidden') persist(true);
      });
    },
  };
}
