/**
 * Everything the run records, once per step: the track CSV rows of every ship (what "Export
 * track CSV" gives, as `npm run simulate` would) and the own ship's record at every step (for the
 * K′/T′ fit and the trial's metrics — a trial reads this same record, it keeps no copy while running).
 *
 * The own record is kept compact (ownSamples.ts, ~15 bytes a sample instead of 64) until a trial
 * asks for it live (`ownTrack`): from then until the next start it is plain arrays the trial
 * reads as they grow, as before. A fit reads a copy (`ownTrackCopy`).
 */
import { appendSample, type MutableTrack } from '../../sim/trials/index';
import type { World } from '../../sim/world/world';
import { OwnSampleStore } from './ownSamples';
import { TrackRecorder } from './trackRecorder';

/**
 * Own-ship samples kept: 1 h at the default 0.05 s step, both ends — the longest trial fits (a
 * 720° turning circle or a 20/20 zig-zag of a VLCC takes under 30 min), and a long run's record
 * stops growing after its first hour (compact: ~1 MB; as plain arrays, while a trial reads it,
 * 8 doubles per sample: ~4.6 MB).
 */
export const MAX_RECORD_SAMPLES = 72_001;

export class RunRecording {
  private readonly rows = new TrackRecorder(1);
  private compact = new OwnSampleStore();
  /** The record as plain arrays, once a trial reads it live (null: compact). */
  private live: MutableTrack | null = null;
  private truncated = false;

  /** A new run: its t = 0 rows and sample (`ground`: its scenario has an environment). */
  start(world: World, ground = false): void {
    this.rows.start(world, ground);
    this.compact = new OwnSampleStore();
    this.live = null;
    this.truncated = false;
    this.compact.push(world);
  }

  /** Call after every step. */
  afterStep(world: World): void {
    this.rows.afterStep(world);
    if (this.samples >= MAX_RECORD_SAMPLES) this.truncated = true;
    else if (this.live) appendSample(this.live, world, 0);
    else this.compact.push(world);
  }

  private get samples(): number {
    return this.live ? this.live.tS.length : this.compact.count;
  }

  /**
   * Ship 0's record so far (SI, radians), live: it grows with the run (a trial reads it so). Taking
   * it turns the record into plain arrays until the next start.
   */
  get ownTrack(): MutableTrack {
    if (!this.live) {
      this.live = this.compact.toTrack();
      this.compact = new OwnSampleStore();
    }
    return this.live;
  }

  /** Ship 0's record so far as a copy (a fit), leaving the record compact. */
  ownTrackCopy(): MutableTrack {
    return this.live ?? this.compact.toTrack();
  }

  /** Track CSV rows held (all ships), for the long-run benchmark. */
  get trackRowCount(): number {
    return this.rows.rowCount;
  }

  /** True once the own record stopped growing at MAX_RECORD_SAMPLES. */
  get ownTruncated(): boolean {
    return this.truncated;
  }

  /** What the track CSV's memory bound dropped, in words (null: nothing). */
  trackCsvNote(): string | null {
    return this.rows.note();
  }

  trackCsv(): string {
    return this.rows.csv();
  }
}
