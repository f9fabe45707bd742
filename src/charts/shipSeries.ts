/**
 * One ship's chart samples (pure: no DOM): heading (unwrapped), rate of turn and rudder angle in
 * a SeriesStore, fed from the ship's snapshots. Heading arrives in [0, 360); it is unwrapped here
 * (each step taken as the short way round) so that a turn through north stays one smooth curve
 * and the history's min/max decimation never mixes 359° with 1°.
 */
import type { ShipSnapshot } from '../sim/ship';
import { wrapDeg180 } from '../units/units';
import { SeriesStore } from './ringBuffer';

/** Column of the unwrapped heading, degrees (continuous; may leave [0, 360)). */
export const COL_HEADING_DEG = 0;
/** Column of the rate of turn, °/s, positive to starboard. */
export const COL_ROT_DEG_PER_S = 1;
/** Column of the rudder angle, degrees, positive = starboard. */
export const COL_RUDDER_DEG = 2;
export const SHIP_SERIES_COLUMNS = 3;

export interface ShipSeriesOptions {
  readonly windowCapacity: number;
  readonly historyCapacity: number;
}

export class ShipSeries {
  readonly index: number;
  name: string;
  readonly store: SeriesStore;
  private unwrappedDeg = Number.NaN;
  private lastRawDeg = Number.NaN;
  private readonly row = new Float64Array(SHIP_SERIES_COLUMNS);

  constructor(index: number, name: string, options: ShipSeriesOptions) {
    this.index = index;
    this.name = name;
    this.store = new SeriesStore({ columns: SHIP_SERIES_COLUMNS, ...options });
  }

  /**
   * Adds the snapshot as a sample and returns true, or returns false if it adds nothing (same
   * time as the last sample, e.g. while paused, or a non-finite time). A time earlier than the
   * last sample means the run was restarted: the series is cleared and starts again from it.
   */
  record(ship: ShipSnapshot): boolean {
    const t = ship.tS;
    if (!Number.isFinite(t)) return false;
    const store = this.store;
    if (store.count > 0) {
      if (t === store.lastT) return false;
      if (t < store.lastT) this.clear();
    }
    this.name = ship.name;
    const raw = ship.headingDeg;
    if (Number.isFinite(this.unwrappedDeg) && Number.isFinite(raw)) {
      this.unwrappedDeg += wrapDeg180(raw - this.lastRawDeg);
    } else {
      this.unwrappedDeg = raw;
    }
    this.lastRawDeg = raw;
    const row = this.row;
    row[COL_HEADING_DEG] = this.unwrappedDeg;
    row[COL_ROT_DEG_PER_S] = ship.rotDegPerS;
    row[COL_RUDDER_DEG] = ship.rudderDeg;
    store.push(t, row);
    return true;
  }

  clear(): void {
    this.store.clear();
    this.unwrappedDeg = Number.NaN;
    this.lastRawDeg = Number.NaN;
  }
}
