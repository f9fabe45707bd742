/**
 * The page's side of the late coastline check (lateLandAnswer.ts decides): what a load before
 * the index remembers (the page before it, the queue it put there), which kept run the Undo bar
 * offers and which run Undo brought back, and how a load is undone. main.ts only wires it.
 */
import type { Controller, LoadedState } from '../run/controller';
import { DEFAULT_DT_S } from '../../sim/world/world';
import { clearSavedRun } from '../persist/session';
import { uncheckedLoad, type KeptRun, type UncheckedLoad } from './lateLandCheck';
import { checkRestoredRun, lateLandAnswer, type LateLandDeps } from './lateLandAnswer';
import { RUN_TRAFFIC_UNCHECKED, hasAnyOf, trafficWithLand } from '../traffic/trafficWithLand';
import type { Scenario, ScenarioShip } from '../../io/scenario';
import { cliScenarioShips, generatedShips, scenarioShips } from '../../io/trafficScenario';

/** What the page was before a load, to put back if the load is undone. */
export interface BeforeLoad {
  readonly texts: Record<string, string>;
  readonly scenario: Scenario | null;
  readonly state: LoadedState;
}

/** The input form as an undo of a load needs it (ui/form/inputPanel.ts). */
export interface LateLandForm {
  texts(): Record<string, string>;
  restoreTexts(texts: Record<string, string>): void;
  setStepS(dtS: number): void;
  value(id: 'rudderCommandDeg'): number | null;
}

export interface LateLandPage {
  readonly controller: Controller;
  readonly form: LateLandForm;
  readonly storage: Storage;
  /** This tab's session key (persist/tabSessions.ts). */
  readonly sessionKey: string;
  /** The file the page shows (null: none), and setting it back. */
  loaded(): Scenario | null;
  setLoaded(s: Scenario | null): void;
  startsOnLand(ships: readonly ScenarioShip[]): Promise<string[] | null>;
  hideUndoBar(): void;
  /** The form was put back: the views that follow it (toolbar, environment panel, start marker). */
  formRestored(): void;
  notify(message: string, kind?: 'info' | 'error'): void;
}

export class LateLand {
  private onOffer: KeptRun | null = null;
  private cameBack: { kept: KeptRun; runId: number } | null = null;
  private lastUnchecked: UncheckedLoad<BeforeLoad> | null = null;
  private loadedQueue: readonly ScenarioShip[] | null = null;
  /** A file's ships as the CLI builds them once the coastline is there (its late answer's). */
  private withLand: { s: Scenario; ships: ScenarioShip[] } | null = null;
  /** Files whose traffic the CLI refuses with the coastline (found by their late answer). */
  private readonly trafficRefused = new WeakSet<Scenario>();
  private readonly deps: LateLandDeps<BeforeLoad>;

  constructor(private readonly page: LateLandPage) {
    const c = page.controller;
    this.deps = {
      isLoaded: (s) => page.loaded() === s,
      runShips: () => c.runShips,
      runCameBackFrom: (kept) => this.cameBack?.kept === kept && this.cameBack.runId === c.runId,
      keptRun: () => this.onOffer,
      hideUndo: () => this.hideUndo(),
      startsOnLand: (ships) => page.startsOnLand(ships),
      refusedTrafficIn: (s, ships) =>
        this.trafficRefused.has(s) && !!ships?.length && hasAnyOf(ships, generatedShips(s)),
      stopRun: () => {
        c.reset();
        clearSavedRun(page.storage, page.sessionKey);
      },
      undoLoad: (before) => this.undoLoad(before),
      onWater: (s) => {
        // Its traffic, generated before the coastline came, again on water (trafficWithLand.ts).
        if (page.loaded() !== s || !s.traffic || !c.land || !this.loadedQueue) return;
        const land = c.land;
        const withLand = () => (this.withLand?.s === s ? this.withLand.ships : scenarioShips(s, land));
        const again = trafficWithLand(c.queue, this.loadedQueue, withLand, c.runShips);
        if (again.kind === 'running') page.notify(RUN_TRAFFIC_UNCHECKED, 'error');
      },
      notify: (m, kind) => page.notify(m, kind),
    };
  }

  /** The page now, before a load changes it. */
  beforeLoad(): BeforeLoad {
    return {
      texts: this.page.form.texts(),
      scenario: this.page.loaded(),
      state: this.page.controller.beforeLoad(),
    };
  }

  /** A load was applied (its queue is what it put there); checked later when `landLater`. */
  loadApplied(
    s: Scenario,
    fileName: string,
    loaded: string,
    before: BeforeLoad,
    earlierRun: KeptRun | null,
    landLater: boolean,
  ): void {
    this.loadedQueue = this.page.controller.queue.list;
    if (!landLater) return;
    const pending = uncheckedLoad(before, earlierRun, this.lastUnchecked);
    this.lastUnchecked = pending;
    void this.cliIssues(s)
      .then((issues) => lateLandAnswer(this.deps, s, fileName, loaded, pending, issues))
      .catch((e: Error) =>
        this.page.notify(`${fileName}: the late coastline check failed (${e.message}).`, 'error'),
      );
  }

  /**
   * The CLI's verdict on file `s` once the coastline is there: its ships starting on land, then
   * its traffic's refusal (no start on water); null when the coastline is not available.
   */
  private async cliIssues(s: Scenario): Promise<string[] | null> {
    const onLand = await this.page.startsOnLand(s.ships);
    const land = this.page.controller.land;
    if (onLand === null || !s.traffic || !land) return onLand;
    const cli = cliScenarioShips(s, land);
    if ('ships' in cli) {
      this.withLand = { s, ships: cli.ships };
      return onLand;
    }
    this.trafficRefused.add(s);
    return [...onLand, ...cli.issues];
  }

  /** The Undo bar offers `kept` now. */
  offered(kept: KeptRun): void {
    this.onOffer = kept;
  }

  /** Undo brought `kept` back: the run going now is from before whatever load ended it. */
  broughtBack(kept: KeptRun): void {
    this.onOffer = null;
    this.cameBack = { kept, runId: this.page.controller.runId };
  }

  hideUndo(): void {
    this.onOffer = null;
    this.page.hideUndoBar();
  }

  /** A run restored by a reload: checked once the coastline index is there. */
  checkRestored(): void {
    if (!this.page.controller.runShips) return;
    void checkRestoredRun(this.deps).catch((e: Error) =>
      this.page.notify(`The restored run's coastline check failed (${e.message}).`, 'error'),
    );
  }

  private undoLoad(before: BeforeLoad): void {
    const { form, controller } = this.page;
    form.setStepS(before.scenario?.dtS ?? DEFAULT_DT_S);
    form.restoreTexts(before.texts);
    controller.restoreLoaded(before.state);
    this.page.setLoaded(before.scenario);
    controller.setRudderCommandDeg(form.value('rudderCommandDeg') ?? 0, 'form');
    this.page.formRestored();
  }
}
