/**
 * One command channel of one ship (its rudder, its engine telegraph): the commands scheduled in
 * the scenario with the cursor on the next one due, live commands (keyboard, pilots, the
 * telegraph), and the history of what the ship actually received — in scenario form, so a driven
 * run can be replayed from it. What a command does (write the rudder command column, set the
 * engine order) is the channel's `apply`, given once; the schedule only says when.
 */

/** A command at a time, s (RudderCommand, EngineCommand). */
export interface TimedCommand {
  readonly atS: number;
}

export class CommandSchedule<T extends TimedCommand> {
  private cursor = 0;
  private recorded: T[] = [];

  /**
   * `scheduled`: in time order. `apply(command, atS)`: makes `command` the one in force from
   * `atS` on, and returns it as it is recorded (e.g. clamped to the rudder's limit) at `atS`.
   */
  constructor(
    private readonly scheduled: readonly T[],
    private readonly apply: (command: T, atS: number) => T,
  ) {}

  /** Time of the next scheduled command, s (Infinity when none is left). */
  get nextAtS(): number {
    return this.cursor < this.scheduled.length ? this.scheduled[this.cursor].atS : Infinity;
  }

  /** The commands received so far (scheduled and live). */
  get history(): readonly T[] {
    return this.recorded;
  }

  /** A live command at `atS`, in force from now; a second one at the same time replaces the first. */
  give(command: T, atS: number): void {
    const done = this.apply(command, atS);
    const rec = this.recorded;
    const last = rec[rec.length - 1];
    if (last && last.atS === atS) rec[rec.length - 1] = done;
    else rec.push(done);
  }

  /** Applies, at `atS`, every scheduled command due by `dueS`; returns the next one's time (nextAtS). */
  applyDue(dueS: number, atS: number): number {
    const schedule = this.scheduled;
    let next = this.cursor;
    while (next < schedule.length && schedule[next].atS <= dueS)
      this.recorded.push(this.apply(schedule[next++], atS));
    this.cursor = next;
    return this.nextAtS;
  }

  /**
   * Puts the cursor where stepping to `dueS` would have left it, without applying anything (a
   * checkpoint restores what is in force), and the history to `history` (copied) — or, without
   * one, to the schedule up to there, each as `asRecorded` gives it. Returns nextAtS.
   */
  resume(dueS: number, history: readonly T[] | undefined, asRecorded: (command: T) => T): number {
    const schedule = this.scheduled;
    let next = 0;
    while (next < schedule.length && schedule[next].atS <= dueS) next++;
    this.cursor = next;
    this.recorded = history ? history.map((c) => ({ ...c })) : schedule.slice(0, next).map(asRecorded);
    return this.nextAtS;
  }
}
