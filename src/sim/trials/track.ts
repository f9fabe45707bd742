/**
 * A sampled track, columnar, as trials record it and as their metrics read it: time, position in
 * the local tangent plane, heading and speed. Metrics need nothing else, so they can be computed
 * from any recorded run (a simulation, a CSV, an analytic curve). SI units and radians.
 */
export interface Track {
  /** Time, s (increasing). */
  readonly tS: ArrayLike<number>;
  /** North displacement from the start, m. */
  readonly northM: ArrayLike<number>;
  /** East displacement from the start, m. */
  readonly eastM: ArrayLike<number>;
  /** Heading, rad (wrapped or not: metrics unwrap it). */
  readonly headingRad: ArrayLike<number>;
  /** Speed through the water, m/s. */
  readonly speedMps: ArrayLike<number>;
  /** Optional: rudder angle, rad (for identification and plots). */
  readonly rudderRad?: ArrayLike<number>;
  /** Optional: rate of turn, rad/s. */
  readonly rotRadPerS?: ArrayLike<number>;
  /** Optional: drift angle β, rad. */
  readonly driftRad?: ArrayLike<number>;
}

/** A growable track for a recorder (plain arrays). */
export interface MutableTrack extends Track {
  readonly tS: number[];
  readonly northM: number[];
  readonly eastM: number[];
  readonly headingRad: number[];
  readonly speedMps: number[];
  readonly rudderRad: number[];
  readonly rotRadPerS: number[];
  readonly driftRad: number[];
}

/**
 * Headway: the speed through the water along the heading, u = U·cos β, m/s (negative going
 * astern). The one definition, for a recorded sample and for a running ship alike.
 */
export function headwayMps(speedThroughWaterMps: number, driftRad: number): number {
  return speedThroughWaterMps * Math.cos(driftRad);
}

export function emptyTrack(): MutableTrack {
  return {
    tS: [],
    northM: [],
    eastM: [],
    headingRad: [],
    speedMps: [],
    rudderRad: [],
    rotRadPerS: [],
    driftRad: [],
  };
}

/** Headings made continuous (steps between samples taken as the shortest turn). */
export function unwrapHeadings(h: ArrayLike<number>): Float64Array {
  const out = new Float64Array(h.length);
  if (h.length === 0) return out;
  out[0] = h[0];
  for (let i = 1; i < h.length; i++) {
    let d = h[i] - h[i - 1];
    d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
    out[i] = out[i - 1] + d;
  }
  return out;
}

/** Checks a track's columns have one length ≥ 2 and increasing, finite times. */
export function checkTrack(track: Track): number {
  const n = track.tS.length;
  if (n < 2) throw new RangeError('track: needs at least 2 samples');
  for (const [name, col] of [
    ['northM', track.northM],
    ['eastM', track.eastM],
    ['headingRad', track.headingRad],
    ['speedMps', track.speedMps],
  ] as const)
    if (col.length !== n) throw new RangeError(`track.${name}: ${col.length} samples, tS has ${n}`);
  for (let i = 1; i < n; i++)
    if (!(track.tS[i] > track.tS[i - 1])) throw new RangeError(`track.tS: not increasing at sample ${i}`);
  return n;
}

/** Linear interpolation of column `col` at fractional index i + f. */
export function lerpAt(col: ArrayLike<number>, i: number, f: number): number {
  return f === 0 ? col[i] : col[i] + f * (col[i + 1] - col[i]);
}

/**
 * First crossing of `level` by `x` (rising) at or after index `from`: returns i + f with
 * x(i + f) = level by linear interpolation, or null.
 */
export function firstRisingCrossing(x: ArrayLike<number>, level: number, from = 0): number | null {
  if (from < x.length && x[from] >= level) return from;
  for (let i = Math.max(from, 0); i + 1 < x.length; i++) {
    if (x[i] < level && x[i + 1] >= level) return i + (level - x[i]) / (x[i + 1] - x[i]);
  }
  return null;
}

/** First crossing of `level` by `x` falling, at or after index `from`. */
export function firstFallingCrossing(x: ArrayLike<number>, level: number, from = 0): number | null {
  if (from < x.length && x[from] <= level) return from;
  for (let i = Math.max(from, 0); i + 1 < x.length; i++) {
    if (x[i] > level && x[i + 1] <= level) return i + (x[i] - level) / (x[i] - x[i + 1]);
  }
  return null;
}

/** Value of a column at a fractional index. */
export function atIndex(col: ArrayLike<number>, idx: number): number {
  const i = Math.min(Math.floor(idx), col.length - 2);
  return lerpAt(col, i, idx - i);
}
