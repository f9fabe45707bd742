/**
 * Zig-zag (Kempf) δ/ψs metrics from a sampled track (IMO MSC/Circ.1053 definitions). The rudder
 * goes to δ towards `firstSide` at the execute (1st execute); when the heading has changed by ψs
 * it is reversed (2nd execute), when it has changed by ψs the other way reversed again (3rd),
 * and so on. From the heading record alone:
 *   time to first heading switch (initial turning time) — execute → heading change ψs (2nd execute);
 *   distance run by then (IMO initial turning ability, for 10°/10°);
 *   first overshoot — heading excursion beyond ψs after the 2nd execute;
 *   second overshoot — excursion beyond −ψs after the 3rd execute;
 *   time to check yaw — 2nd execute → the first heading extreme;
 *   period — 2nd execute → 4th execute (one full cycle).
 * Extremes are refined by a parabola through the three samples around the discrete extreme.
 */
import { zigzagChecks, type ImoCheck } from './imo';
import {
  atIndex,
  checkTrack,
  firstFallingCrossing,
  firstRisingCrossing,
  unwrapHeadings,
  type Track,
} from './track';
import { indexAtTime } from './turning';
import { degToRad, radToDeg } from '../../units/units';

export interface ZigzagMetricsOptions {
  readonly lengthM: number;
  /** Rudder angle δ, degrees (> 0). */
  readonly rudderDeg: number;
  /** Heading change that triggers each rudder reversal ψs, degrees (> 0). */
  readonly switchDeg: number;
  /** Side of the first rudder: +1 starboard (default), −1 port. */
  readonly firstSide?: 1 | -1;
  /** Time of the first rudder execute, s (default: the first sample). */
  readonly executeAtS?: number;
  /** Approach speed V for L/V, m/s (default: the speed at the execute). */
  readonly approachSpeedMps?: number;
}

export interface ZigzagMetrics {
  readonly trial: 'zigzag';
  readonly rudderDeg: number;
  readonly switchDeg: number;
  readonly firstSide: 'starboard' | 'port';
  readonly lengthM: number;
  readonly approachSpeedMps: number;
  readonly lOverVS: number;
  readonly timeToFirstSwitchS: number | null;
  readonly distanceAtFirstSwitchM: number | null;
  readonly timeToCheckYawS: number | null;
  readonly firstOvershootDeg: number | null;
  readonly secondOvershootDeg: number | null;
  readonly periodS: number | null;
  /** Times of the 2nd, 3rd, 4th… rudder executes found in the record, s from the 1st execute. */
  readonly switchTimesS: readonly number[];
  readonly imo: readonly ImoCheck[];
}

/** Extreme of x over samples [a, b] (inclusive), refined by a parabola in time. */
function extreme(
  t: ArrayLike<number>,
  x: ArrayLike<number>,
  a: number,
  b: number,
  sign: 1 | -1,
): { value: number; tS: number } {
  let k = a;
  for (let i = a; i <= b; i++) if (sign * x[i] > sign * x[k]) k = i;
  if (k <= 0 || k >= x.length - 1) return { value: x[k], tS: t[k] };
  const t0 = t[k - 1],
    t1 = t[k],
    t2 = t[k + 1];
  const y0 = x[k - 1],
    y1 = x[k],
    y2 = x[k + 1];
  // Newton divided differences: p(t) = y0 + d1 (t − t0) + d2 (t − t0)(t − t1).
  const d1 = (y1 - y0) / (t1 - t0);
  const d2 = ((y2 - y1) / (t2 - t1) - d1) / (t2 - t0);
  if (sign * d2 >= 0) return { value: y1, tS: t1 };
  const tv = (t0 + t1) / 2 - d1 / (2 * d2);
  if (!(tv >= t0 && tv <= t2)) return { value: y1, tS: t1 };
  return { value: y0 + d1 * (tv - t0) + d2 * (tv - t0) * (tv - t1), tS: tv };
}

export function zigzagMetrics(track: Track, opts: ZigzagMetricsOptions): ZigzagMetrics {
  const n = checkTrack(track);
  const L = opts.lengthM;
  const side = opts.firstSide ?? 1;
  const psi = unwrapHeadings(track.headingRad);
  const i0 = indexAtTime(track.tS, opts.executeAtS ?? track.tS[0]);
  const t0 = atIndex(track.tS, i0);
  const psi0 = atIndex(psi, i0);
  const V = opts.approachSpeedMps ?? atIndex(track.speedMps, i0);
  const sw = degToRad(opts.switchDeg);
  const d = new Float64Array(n);
  for (let i = 0; i < n; i++) d[i] = side * (psi[i] - psi0);

  // Rudder executes: alternate rising crossings of +ψs and falling crossings of −ψs.
  const switches: number[] = [];
  let from = Math.ceil(i0);
  for (let k = 0; k < 16; k++) {
    const idx = k % 2 === 0 ? firstRisingCrossing(d, sw, from) : firstFallingCrossing(d, -sw, from);
    if (idx === null || idx >= n - 1) break;
    switches.push(idx);
    from = Math.ceil(idx);
  }
  const tAt = (idx: number) => atIndex(track.tS, idx);
  let distance: number | null = null;
  if (switches.length > 0) {
    // Path length from the execute to the first switch.
    const end = switches[0];
    let acc = 0;
    let pn = atIndex(track.northM, i0);
    let pe = atIndex(track.eastM, i0);
    for (let i = Math.ceil(i0); i <= Math.floor(end); i++) {
      acc += Math.hypot(track.northM[i] - pn, track.eastM[i] - pe);
      pn = track.northM[i];
      pe = track.eastM[i];
    }
    acc += Math.hypot(atIndex(track.northM, end) - pn, atIndex(track.eastM, end) - pe);
    distance = acc;
  }
  let firstOvershootDeg: number | null = null;
  let timeToCheckYawS: number | null = null;
  if (switches.length >= 2) {
    const ex = extreme(track.tS, d, Math.ceil(switches[0]), Math.floor(switches[1]), 1);
    firstOvershootDeg = radToDeg(ex.value - sw);
    timeToCheckYawS = ex.tS - tAt(switches[0]);
  }
  let secondOvershootDeg: number | null = null;
  if (switches.length >= 3) {
    const ex = extreme(track.tS, d, Math.ceil(switches[1]), Math.floor(switches[2]), -1);
    secondOvershootDeg = radToDeg(-ex.value - sw);
  }
  const periodS = switches.length >= 3 ? tAt(switches[2]) - tAt(switches[0]) : null;
  return {
    trial: 'zigzag',
    rudderDeg: opts.rudderDeg,
    switchDeg: opts.switchDeg,
    firstSide: side > 0 ? 'starboard' : 'port',
    lengthM: L,
    approachSpeedMps: V,
    lOverVS: L / V,
    timeToFirstSwitchS: switches.length > 0 ? tAt(switches[0]) - t0 : null,
    distanceAtFirstSwitchM: distance,
    timeToCheckYawS,
    firstOvershootDeg,
    secondOvershootDeg,
    periodS,
    switchTimesS: switches.map((s) => tAt(s) - t0),
    imo: zigzagChecks(opts.rudderDeg, opts.switchDeg, L, V, firstOvershootDeg, secondOvershootDeg, distance),
  };
}
