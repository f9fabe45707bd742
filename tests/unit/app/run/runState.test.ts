import { describe, expect, it } from 'vitest';
import {
  RunStateMachine,
  nextRunState,
  type RunEvent,
  type RunState,
} from '../../../../src/app/run/runState';

describe('run state machine', () => {
  it('follows idle → running ⇄ paused → idle, and ignores events that do not apply', () => {
    const table: [RunState, RunEvent, RunState][] = [
      ['idle', 'start', 'running'],
      ['idle', 'startPaused', 'paused'],
      ['idle', 'togglePause', 'idle'],
      ['idle', 'hold', 'idle'],
      ['idle', 'reset', 'idle'],
      ['running', 'togglePause', 'paused'],
      ['running', 'hold', 'paused'],
      ['running', 'start', 'running'],
      ['running', 'startPaused', 'running'],
      ['running', 'reset', 'idle'],
      ['paused', 'togglePause', 'running'],
      ['paused', 'hold', 'paused'],
      ['paused', 'start', 'paused'],
      ['paused', 'reset', 'idle'],
    ];
    for (const [from, event, to] of table)
      expect([from, event, nextRunState(from, event)]).toEqual([from, event, to]);
  });

  it('notifies only real changes, in order', () => {
    const seen: RunState[] = [];
    const m = new RunStateMachine((s) => seen.push(s));
    expect(m.state).toBe('idle');
    expect(m.dispatch('togglePause')).toBe(false);
    expect(m.dispatch('start')).toBe(true);
    expect(m.dispatch('start')).toBe(false);
    m.dispatch('togglePause');
    m.dispatch('togglePause');
    m.dispatch('hold');
    m.dispatch('hold');
    m.dispatch('reset');
    m.dispatch('reset');
    m.dispatch('startPaused');
    expect(seen).toEqual(['running', 'paused', 'running', 'paused', 'idle', 'paused']);
    expect(m.state).toBe('paused');
  });
});
