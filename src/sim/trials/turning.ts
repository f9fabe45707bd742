/**
 * Turning-circle metrics from a sampled track (IMO MSC.137(76) / MSC/Circ.1053 definitions):
 *   advance  — distance along the original course from the rudder execute to 90° heading change;
 *   transfer — distance perpendicular to the original course (towards the turn) at 90°;
 *   tactical diameter — that perpendicular distance at 180° heading change;
 *   steady turning diameter — least-squares circle through the track once the turn is steady
 *     (heading change ≥ `steadyFromDeg`, default 360°);
 *   speed loss — 1 − (mean speed on the steady circle)/(speed at execute);
 *   time to 90° and 180° heading change, from the execute.
 * Crossings are interpolated linearly between samples. SI units; names carry them.
 */
import { fitCircle } from './circleFit';
import { turningChecks, type ImoCheck } from './imo';
import { atIndex, checkTrack, firstRisingCrossing, unwrapHeadings, type Track } from './track';
import { degToRad, radToDeg } from '../../units/units';

export interface TurningMetricsOptions {
  /** Ship length L, m (for the L-relative values and the IMO limits). */
  readonly lengthM: number;
  /** Time of the rudder execute, s (default: the first sample). */
  readonly executeAtS?: number;
  /** +1 starboard, −1 port (default: the sign of the heading change at the end). */
  readonly side?: 1 | -1;
  /** Heading change from which the turn counts as steady, degrees (default 360). */
  readonly steadyFromDeg?: number;
  /** Rudder angle of the trial, degrees (only reported). */
  readonly rudderDeg?: number;
}

export interface TurningMetrics {
  readonly trial: 'turning';
  readonly side: 'starboard' | 'port';
  readonly rudderDeg: number | null;
  readonly lengthM: number;
  readonly approachSpeedMps: number;
  readonly advanceM: number | null;
  readonly transferM: number | null;
  readonly tacticalDiameterM: number | null;
  readonly steadyTurningDiameterM: number | null;
  readonly advanceOverL: number | null;
  readonly transferOverL: number | null;
  readonly tacticalDiameterOverL: number | null;
  readonly steadyTurningDiameterOverL: number | null;
  readonly timeTo90DegS: number | null;
  readonly timeTo180DegS: number | null;
  readonly steadySpeedMps: number | null;
  readonly speedLossPct: number | null;
  /** Mean rate of turn on the steady circle, °/s (positive either side). */
  readonly steadyRotDegPerS: number | null;
  /** Mean drift angle on the steady circle, ° (positive towards the turn), if the track has it. */
  readonly steadyDriftDeg: number | null;
  /** Heading change reached by the end of the track, °. */
  readonly headingChangeDeg: number;
  readonly imo: readonly ImoCheck[];
}

/** Fractional sample index at time `tS` (clamped to the track). */
export function indexAtTime(t: ArrayLike<number>, tS: number): number {
  if (tS <= t[0]) return 0;
  const n = t.length;
  if (tS >= t[n - 1]) return n - 1;
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= tS) lo = mid;
    else hi = mid;
  }
  return lo + (tS - t[lo]) / (t[hi] - t[lo]);
}

export function turningMetrics(track: Track, opts: TurningMetricsOptions): TurningMetrics {
  const n = checkTrack(track);
  const L = opts.lengthM;
  const psi = unwrapHeadings(track.headingRad);
  const i0 = indexAtTime(track.tS, opts.executeAtS ?? track.tS[0]);
  const t0 = atIndex(track.tS, i0);
  const n0 = atIndex(track.northM, i0);
  const e0 = atIndex(track.eastM, i0);
  const psi0 = atIndex(psi, i0);
  const u0 = atIndex(track.speedMps, i0);
  const side: 1 | -1 = opts.side ?? (psi[n - 1] - psi0 >= 0 ? 1 : -1);
  const c = Math.cos(psi0);
  const s = Math.sin(psi0);
  // Heading change towards the turn, along-course and towards-the-turn coordinates.
  const dpsi = new Float64Array(n);
  const along = new Float64Array(n);
  const across = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    dpsi[i] = side * (psi[i] - psi0);
    const dn = track.northM[i] - n0;
    const de = track.eastM[i] - e0;
    along[i] = dn * c + de * s;
    across[i] = side * (-dn * s + de * c);
  }
  const from = Math.ceil(i0);
  const i90 = firstRisingCrossing(dpsi, Math.PI / 2, from);
  const i180 = firstRisingCrossing(dpsi, Math.PI, from);
  const advanceM = i90 === null ? null : atIndex(along, i90);
  const transferM = i90 === null ? null : atIndex(across, i90);
  const tacticalDiameterM = i180 === null ? null : atIndex(across, i180);

  // Steady circle.
  const steadyFrom = degToRad(opts.steadyFromDeg ?? 360);
  const iS = firstRisingCrossing(dpsi, steadyFrom, from);
  let steadyTurningDiameterM: number | null = null;
  let steadySpeedMps: number | null = null;
  let steadyRotDegPerS: number | null = null;
  let steadyDriftDeg: number | null = null;
  if (iS !== null) {
    const a = Math.ceil(iS);
    const arc = dpsi[n - 1] - dpsi[a];
    if (n - a >= 3 && arc >= Math.PI / 2) {
      const fit = fitCircle(track.northM, track.eastM, a, n);
      if (fit) steadyTurningDiameterM = 2 * fit.radius;
      let sum = 0;
      let drift = 0;
      for (let i = a; i < n; i++) {
        sum += track.speedMps[i];
        if (track.driftRad) drift += track.driftRad[i];
      }
      steadySpeedMps = sum / (n - a);
      steadyRotDegPerS = radToDeg(arc) / (track.tS[n - 1] - track.tS[a]);
      if (track.driftRad && track.driftRad.length === n) steadyDriftDeg = radToDeg((side * drift) / (n - a));
    }
  }
  const time = (idx: number | null) => (idx === null ? null : atIndex(track.tS, idx) - t0);
  const overL = (v: number | null) => (v === null ? null : v / L);
  return {
    trial: 'turning',
    side: side > 0 ? 'starboard' : 'port',
    rudderDeg: opts.rudderDeg ?? null,
    lengthM: L,
    approachSpeedMps: u0,
    advanceM,
    transferM,
    tacticalDiameterM,
    steadyTurningDiameterM,
    advanceOverL: overL(advanceM),
    transferOverL: overL(transferM),
    tacticalDiameterOverL: overL(tacticalDiameterM),
    steadyTurningDiameterOverL: overL(steadyTurningDiameterM),
    timeTo90DegS: time(i90),
    timeTo180DegS: time(i180),
    steadySpeedMps,
    speedLossPct: steadySpeedMps === null ? null : 100 * (1 - steadySpeedMps / u0),
    steadyRotDegPerS,
    steadyDriftDeg,
    headingChangeDeg: radToDeg(dpsi[n - 1]),
    imo: turningChecks(L, advanceM, tacticalDiameterM),
  };
}
