import { describe, expect, it } from 'vitest';
import { CommandSchedule } from '../../../../src/sim/world/commandSchedule';
import { STEP_ORDER, inStepOrder, type StepSystem, type StepSystems } from '../../../../src/sim/world/system';

interface Cmd {
  readonly atS: number;
  readonly v: number;
}

/** A schedule whose commands set `inForce` and are recorded doubled (as the rudder's are clamped). */
function channel(scheduled: readonly Cmd[]) {
  const seen: string[] = [];
  const ch = {
    inForce: NaN,
    seen,
    schedule: new CommandSchedule<Cmd>(scheduled, (c, atS) => {
      ch.inForce = c.v;
      seen.push(`${c.v}@${atS}`);
      return { atS, v: 2 * c.v };
    }),
  };
  return ch;
}

describe('CommandSchedule', () => {
  const list: Cmd[] = [
    { atS: 0, v: 1 },
    { atS: 1.02, v: 2 },
    { atS: 1.04, v: 3 },
    { atS: 5, v: 4 },
  ];

  it('applies every scheduled command due by a boundary, there, in order, and says when the next is', () => {
    const ch = channel(list);
    expect(ch.schedule.nextAtS).toBe(0);
    expect(ch.schedule.applyDue(0.5, 0.5)).toBe(1.02);
    expect(ch.schedule.applyDue(1.05, 1.05)).toBe(5);
    expect(ch.seen).toEqual(['1@0.5', '2@1.05', '3@1.05']);
    expect(ch.inForce).toBe(3);
    // A command exactly at the boundary is due there.
    expect(ch.schedule.applyDue(5, 5)).toBe(Infinity);
    expect(ch.schedule.history).toEqual([
      { atS: 0.5, v: 2 },
      { atS: 1.05, v: 4 },
      { atS: 1.05, v: 6 },
      { atS: 5, v: 8 },
    ]);
  });

  it('records live commands; a second one at the same time replaces the first', () => {
    const ch = channel([]);
    ch.schedule.give({ atS: 2, v: 1 }, 2);
    ch.schedule.give({ atS: 2, v: 5 }, 2);
    ch.schedule.give({ atS: 3, v: 7 }, 3);
    expect(ch.inForce).toBe(7);
    expect(ch.schedule.history).toEqual([
      { atS: 2, v: 10 },
      { atS: 3, v: 14 },
    ]);
  });

  it('resumes at a time without applying anything: from a history (copied) or from its schedule', () => {
    const ch = channel(list);
    const history = [{ atS: 0.2, v: 9 }];
    expect(ch.schedule.resume(1.03, history, (c) => ({ atS: c.atS, v: -c.v }))).toBe(1.04);
    expect(ch.seen).toEqual([]);
    expect(ch.schedule.history).toEqual(history);
    expect(ch.schedule.history).not.toBe(history);
    expect(ch.schedule.resume(1.03, undefined, (c) => ({ atS: c.atS, v: -c.v }))).toBe(1.04);
    expect(ch.schedule.history).toEqual([
      { atS: 0, v: -1 },
      { atS: 1.02, v: -2 },
    ]);
    expect(ch.schedule.applyDue(1.04, 1.04)).toBe(5);
    expect(ch.seen).toEqual(['3@1.04']);
  });
});

describe('the step order', () => {
  it('runs the systems in STEP_ORDER, the avoidance slot after the pilots and before the models', () => {
    const ran: string[] = [];
    const sys = (name: string): StepSystem => ({ run: () => void ran.push(name) });
    const all = Object.fromEntries(STEP_ORDER.map((n) => [n, sys(n)])) as unknown as StepSystems;
    for (const s of inStepOrder(all)) s.run(0, 0.05, 0.05);
    expect(ran).toEqual([...STEP_ORDER]);
    expect(ran.indexOf('avoidance')).toBe(ran.indexOf('pilots') + 1);
    expect(ran.indexOf('avoidance')).toBeLessThan(ran.indexOf('nomotoKernel'));
    ran.length = 0;
    for (const s of inStepOrder({ ...all, avoidance: null })) s.run(0, 0.05, 0.05);
    expect(ran).toEqual(STEP_ORDER.filter((n) => n !== 'avoidance'));
  });
});
