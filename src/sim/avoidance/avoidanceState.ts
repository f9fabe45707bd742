/**
 * Per-ship avoidance state as columns of plain numbers (no objects, no closures), so a checkpoint
 * can walk them and replay/restore stay bit-identical. Row i belongs to ship i of the world.
 */

/** Following her route or orders; no lookout obligation in force. */
export const MODE_NONE = 0;
/** Standing on (Rule 17): keeping course and speed while watching the give-way ship `forShip`. */
export const MODE_STAND_ON = 1;
/** Steering the chosen course and speed for `forShip`. */
export const MODE_MANOEUVRING = 2;

export class AvoidanceState {
  count = 0;
  /** MODE_* */
  mode = new Uint8Array(0);
  /** SIT_* (situation.ts) of `forShip` when the mode was entered. */
  situation = new Uint8Array(0);
  /** The ship index she stands on or manoeuvres for; −1 for none. */
  forShip = new Int32Array(0);
  /** The chosen course over ground (rad) and speed (m/s) while manoeuvring. */
  courseRad = new Float64Array(0);
  speedMps = new Float64Array(0);
  /** Simulation time the mode was entered, s. */
  sinceS = new Float64Array(0);
  /** While standing on: the give-way ship's velocity over ground (m/s) when we began, to tell whether she acts. */
  otherVNorth = new Float64Array(0);
  otherVEast = new Float64Array(0);

  /** Makes room for `n` ships; rows kept, new rows cleared. */
  resize(n: number): void {
    const had = this.mode.length;
    if (n > had) {
      const cap = Math.max(n, 2 * had);
      this.mode = grow(this.mode, new Uint8Array(cap));
      this.situation = grow(this.situation, new Uint8Array(cap));
      this.forShip = grow(this.forShip, new Int32Array(cap));
      this.courseRad = grow(this.courseRad, new Float64Array(cap));
      this.speedMps = grow(this.speedMps, new Float64Array(cap));
      this.sinceS = grow(this.sinceS, new Float64Array(cap));
      this.otherVNorth = grow(this.otherVNorth, new Float64Array(cap));
      this.otherVEast = grow(this.otherVEast, new Float64Array(cap));
      for (let i = had; i < cap; i++) this.clear(i);
    }
    for (let i = n; i < this.count; i++) this.clear(i);
    this.count = n;
  }

  /** Row i back to MODE_NONE. */
  clear(i: number): void {
    this.mode[i] = MODE_NONE;
    this.situation[i] = 0;
    this.forShip[i] = -1;
    this.courseRad[i] = 0;
    this.speedMps[i] = 0;
    this.sinceS[i] = 0;
    this.otherVNorth[i] = 0;
    this.otherVEast[i] = 0;
  }

  /** Every column, in a fixed order (what a checkpoint writes and reads back). */
  columns(): (Uint8Array | Int32Array | Float64Array)[] {
    return [
      this.mode,
      this.situation,
      this.forShip,
      this.courseRad,
      this.speedMps,
      this.sinceS,
      this.otherVNorth,
      this.otherVEast,
    ];
  }

  /** Makes this an exact copy of `other` (restore). */
  copyFrom(other: AvoidanceState): void {
    this.resize(other.count);
    const to = this.columns();
    other.columns().forEach((a, c) => to[c].set(a.subarray(0, other.count)));
  }
}

function grow<T extends Uint8Array | Int32Array | Float64Array>(from: T, to: T): T {
  to.set(from);
  return to;
}
