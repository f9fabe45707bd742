/**
 * A file loaded while the coastline index is still being built applies at once and is checked
 * when the index arrives (main.ts, lateLandAnswer.ts). This keeps the order of such loads: which
 * state an undo goes back to: loads answered in order, so when a later unchecked load is
 * undone over earlier ones that were also found on land, it goes back to before the first of
 * them (never to a state that was itself refused).
 * What the answer then does is lateLandAnswer.ts.
 */
import type { ScenarioShip } from '../../io/scenario';

/** A run ended by Reset or a load but kept one Undo away: its ships, and what offers it again. */
export interface KeptRun {
  readonly ships: readonly ScenarioShip[];
  offer(): void;
}

/** One load applied before the coastline index was ready, waiting for its answer. */
export interface UncheckedLoad<Before> {
  /** What the page was before this load (form, file, queue…). */
  readonly before: Before;
  /** Re-offers the run this load ended (kept one Undo away), or null when none was going. */
  readonly earlierRun: KeptRun | null;
  /** The unchecked load this one was applied over (still unanswered then), or null. */
  readonly over: UncheckedLoad<Before> | null;
  /** Set when the answer came: some start is on land. */
  onLand: boolean;
  answered: boolean;
}

export function uncheckedLoad<Before>(
  before: Before,
  earlierRun: KeptRun | null,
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
