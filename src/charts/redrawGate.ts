/**
 * When to redraw the live charts (pure: the clock comes in as `nowMs`). Several charts take
 * turns — at most one redraw per animation frame — and each is redrawn at most once per
 * `minIntervalMs` (≤ 10 Hz at 100 ms) and only while out of date; the one drawn longest ago goes
 * first, so none starves.
 */
/** Wait before asking again when `mayDraw` refused, ms (about a frame). */
export const NEXT_FRAME_MS = 16;

export class RedrawGate {
  private readonly lastMs: number[];
  private frameTaken = false;

  constructor(
    private readonly charts: number,
    readonly minIntervalMs: number,
  ) {
    this.lastMs = new Array<number>(charts).fill(Number.NEGATIVE_INFINITY);
  }

  /**
   * The chart to redraw now (and marks it drawn at `nowMs`), or −1 with `waitMs` until one may be.
   * `dirty` has bit k set while chart k is out of date; `mayDraw` is asked last, only when a
   * chart is due (it may take a shared slot: see frame/frameSlot.ts).
   */
  next(nowMs: number, dirty: number, mayDraw: () => boolean = () => true): { chart: number; waitMs: number } {
    let chart = -1;
    for (let k = 0; k < this.charts; k++)
      if (dirty & (1 << k) && (chart < 0 || this.lastMs[k] < this.lastMs[chart])) chart = k;
    if (chart < 0) return { chart: -1, waitMs: Infinity };
    const waitMs = this.lastMs[chart] + this.minIntervalMs - nowMs;
    if (this.frameTaken || waitMs > 0) return { chart: -1, waitMs: Math.max(waitMs, 0) };
    // Due, but the frame is someone else's (frame/frameSlot.ts): the next frame.
    if (!mayDraw()) return { chart: -1, waitMs: NEXT_FRAME_MS };
    this.lastMs[chart] = nowMs;
    this.frameTaken = true;
    return { chart, waitMs: 0 };
  }

  /** A new animation frame began: it may take one redraw again. */
  newFrame(): void {
    this.frameTaken = false;
  }
}
