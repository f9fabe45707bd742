/**
 * A job run once in the next animation frame however often it is asked for before then: the
 * coalescing every canvas layer needs (many snapshots, marker lists or rebuilds in one frame, one
 * redraw). `cancel()` drops a waiting request (e.g. the job was just done another way).
 */
export class NextFrame {
  private id = 0;

  constructor(private readonly job: () => void) {}

  /** True while a request waits for its frame. */
  get pending(): boolean {
    return this.id !== 0;
  }

  request(): void {
    if (this.id) return;
    this.id = requestAnimationFrame(() => {
      this.id = 0;
      this.job();
    });
  }

  cancel(): void {
    if (this.id) cancelAnimationFrame(this.id);
    this.id = 0;
  }
}
