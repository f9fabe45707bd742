/**
 * One heavy view job per animation frame. The page's periodic jobs — a traffic canvas redraw
 * (milliseconds of canvas raster at 1 000 ships), a chart redraw (Chart.js layout and draw), the
 * Traffic table refresh, an insertion into the Alarms list — each fit in a frame, but two in the
 * same frame make it late: they run at different rates, so without a gate they meet often and
 * every meeting is a missed vsync. Each job asks `take(job)` before its work; a refused job tries
 * again in the next frame (they are all deferrable by a frame or two), and one refused for
 * MAX_WAIT_MS goes anyway, so none starves.
 *
 * A "frame" here is a time slot (GAP_MS): jobs in the same rAF turn, or a timer just after it,
 * are within it; the next frame's are 16.7 ms later. The clock comes in, so tests drive it.
 */

/** Two heavy jobs closer than this share a frame (less than a 60 Hz frame, more than a turn). */
export const GAP_MS = 12;
/** A job refused for this long runs at its next ask, slot or not. */
export const MAX_WAIT_MS = 50;

export class FrameSlot {
  private lastMs = Number.NEGATIVE_INFINITY;
  private readonly refusedSince = new Map<string, number>();
  /** Jobs refused so far (for the bench and tests). */
  refused = 0;

  constructor(private readonly now: () => number = () => performance.now()) {}

  /** Whether `job` may do its heavy work now (and the slot is then taken). */
  take(job: string): boolean {
    const t = this.now();
    const since = this.refusedSince.get(job);
    if (t - this.lastMs >= GAP_MS || (since !== undefined && t - since >= MAX_WAIT_MS)) {
      this.lastMs = t;
      this.refusedSince.delete(job);
      return true;
    }
    if (since === undefined) this.refusedSince.set(job, t);
    this.refused++;
    return false;
  }
}

/** The page's one slot, shared by its views. */
export const frameSlot = new FrameSlot();
