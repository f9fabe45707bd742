/**
 * The run's state machine, pure: idle → running ⇄ paused → (reset) idle. A restored run starts
 * paused; a finished trial holds the picture (running → paused). Events that do not apply in a
 * state leave it as it is (e.g. pause while idle), so the toolbar and keys can send them freely.
 */
export type RunState = 'idle' | 'running' | 'paused';

export type RunEvent =
  /** Start a run (from idle only). */
  | 'start'
  /** Start a restored run, paused (from idle only). */
  | 'startPaused'
  | 'togglePause'
  /** Stop stepping and keep the picture (a trial has just finished). */
  | 'hold'
  | 'reset';

export function nextRunState(state: RunState, event: RunEvent): RunState {
  switch (event) {
    case 'start':
      return state === 'idle' ? 'running' : state;
    case 'startPaused':
      return state === 'idle' ? 'paused' : state;
    case 'togglePause':
      return state === 'running' ? 'paused' : state === 'paused' ? 'running' : state;
    case 'hold':
      return state === 'running' ? 'paused' : state;
    case 'reset':
      return 'idle';
  }
}

/** The state and its change notifications (the loop pauses whenever the state is not "running"). */
export class RunStateMachine {
  private current: RunState = 'idle';

  constructor(private readonly changed: (s: RunState) => void) {}

  get state(): RunState {
    return this.current;
  }

  /** Applies `event`; returns true (and notifies) if the state changed. */
  dispatch(event: RunEvent): boolean {
    const next = nextRunState(this.current, event);
    if (next === this.current) return false;
    this.current = next;
    this.changed(next);
    return true;
  }
}
