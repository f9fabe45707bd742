/**
 * The schedules system: each ship's scheduled rudder and engine commands take effect at the first
 * step boundary at or after their time (tolerant of dt rounding) — the end of this step, where
 * they are recorded. The columns of next times keep the loop to one comparison per ship and channel.
 */
import type { ShipStore } from '../store';
import type { StepSystem } from '../system';

/** A command is due at a boundary `tS` when its time is at most tS + dtS·DUE_TOLERANCE. */
export const DUE_TOLERANCE = 1e-6;

export class SchedulesSystem implements StepSystem {
  constructor(private readonly store: ShipStore) {}

  run(_tS: number, dtS: number, endS: number): void {
    applyDueCommands(this.store, endS, dtS);
  }
}

/** Applies at `tS` every command due by then (a step boundary), each channel whose next is due. */
export function applyDueCommands(store: ShipStore, tS: number, dtS: number): void {
  const due = tS + dtS * DUE_TOLERANCE;
  const c = store.cols;
  const n = c.count;
  const next = c.nextCommandAtS;
  const nextEngine = c.nextEngineAtS;
  for (let i = 0; i < n; i++) {
    if (next[i] <= due) next[i] = store.rudder[i].applyDue(due, tS);
    if (nextEngine[i] <= due) nextEngine[i] = store.engine[i].applyDue(due, tS);
  }
}
