/**
 * Stopping trial (crash stop) metrics, IMO MSC.137(76) Annex §5.3.4 and MSC/Circ.1053 §3.4:
 * from steady Full Ahead at the test speed, Full Astern is ordered (the execute) with the rudder
 * midships; the ship is "dead in water" when its headway — the speed through the water along its
 * heading, u = U·cos β — falls to zero.
 *   track reach — distance sailed along the track from the execute to dead in water (the IMO
 *     criterion: ≤ 15 L; the Administration may accept up to 20 L for ships of large displacement);
 *   head reach  — distance along the original course from the execute to dead in water;
 *   lateral deviation — distance perpendicular to the original course at that moment (positive
 *     to starboard), and the largest such distance on the way;
 *   time to dead in water, from the execute; heading change by then.
 * Positions are over the ground (with a current the reaches are the drifted ones). The crossing is
 * interpolated linearly between samples. SI units; names carry them.
 */
import type { ImoCheck } from './imo';
import { atIndex, checkTrack, firstFallingCrossing, headwayMps, unwrapHeadings, type Track } from './track';
import { indexAtTime } from './turning';
import { radToDeg } from '../../units/units';

export interface StoppingMetricsOptions {
  /** Ship length L, m. */
  readonly lengthM: number;
  /** Time of the Full Astern execute, s (default: the first sample). */
  readonly executeAtS?: number;
}

export interface StoppingMetrics {
  readonly trial: 'stopping';
  readonly lengthM: number;
  readonly approachSpeedMps: number;
  readonly trackReachM: number | null;
  readonly headReachM: number | null;
  readonly lateralDeviationM: number | null;
  readonly maxLateralDeviationM: number | null;
  readonly trackReachOverL: number | null;
  readonly headReachOverL: number | null;
  readonly timeToDeadInWaterS: number | null;
  readonly headingChangeDeg: number | null;
  readonly imo: readonly ImoCheck[];
}

/** MSC.137(76) 5.3.4: track reach in the full astern stopping test, in ship lengths. */
export const STOPPING_TRACK_REACH_LIMIT_L = 15;

export function stoppingChecks(lengthM: number, trackReachM: number | null): ImoCheck[] {
  const limit = STOPPING_TRACK_REACH_LIMIT_L * lengthM;
  return [
    {
      criterion:
        'MSC.137(76) 5.3.4 track reach (full astern) ≤ 15 L (up to 20 L if the Administration accepts it for a large ship)',
      limit,
      value: trackReachM,
      unit: 'm',
      pass: trackReachM !== null && Number.isFinite(trackReachM) && trackReachM <= limit,
    },
  ];
}

/** Headway u = U·cos β of every sample, m/s (U if the track has no drift angle). */
function headwayColumn(track: Track): Float64Array {
  const n = track.tS.length;
  const out = new Float64Array(n);
  const drift = track.driftRad && track.driftRad.length === n ? track.driftRad : null;
  for (let i = 0; i < n; i++) out[i] = headwayMps(track.speedMps[i], drift ? drift[i] : 0);
  return out;
}

export function stoppingMetrics(track: Track, opts: StoppingMetricsOptions): StoppingMetrics {
  const n = checkTrack(track);
  const L = opts.lengthM;
  const psi = unwrapHeadings(track.headingRad);
  const i0 = indexAtTime(track.tS, opts.executeAtS ?? track.tS[0]);
  const t0 = atIndex(track.tS, i0);
  const n0 = atIndex(track.northM, i0);
  const e0 = atIndex(track.eastM, i0);
  const psi0 = atIndex(psi, i0);
  const c = Math.cos(psi0);
  const s = Math.sin(psi0);
  const along = new Float64Array(n);
  const across = new Float64Array(n);
  const path = new Float64Array(n); // distance along the track from sample 0
  for (let i = 0; i < n; i++) {
    const dn = track.northM[i] - n0;
    const de = track.eastM[i] - e0;
    along[i] = dn * c + de * s;
    across[i] = -dn * s + de * c;
    if (i > 0)
      path[i] =
        path[i - 1] + Math.hypot(track.northM[i] - track.northM[i - 1], track.eastM[i] - track.eastM[i - 1]);
  }
  const from = Math.ceil(i0);
  const iStop = firstFallingCrossing(headwayColumn(track), 0, from);
  const at = (col: ArrayLike<number>) => (iStop === null ? null : atIndex(col, iStop));
  const trackReachM = iStop === null ? null : atIndex(path, iStop) - atIndex(path, i0);
  const headReachM = at(along);
  let maxLateral: number | null = null;
  if (iStop !== null) {
    let m = 0;
    for (let i = from; i <= Math.floor(iStop); i++) if (Math.abs(across[i]) > Math.abs(m)) m = across[i];
    maxLateral = m;
  }
  const psiStop = at(psi);
  return {
    trial: 'stopping',
    lengthM: L,
    approachSpeedMps: atIndex(track.speedMps, i0),
    trackReachM,
    headReachM,
    lateralDeviationM: at(across),
    maxLateralDeviationM: maxLateral,
    trackReachOverL: trackReachM === null ? null : trackReachM / L,
    headReachOverL: headReachM === null ? null : headReachM / L,
    timeToDeadInWaterS: iStop === null ? null : atIndex(track.tS, iStop) - t0,
    headingChangeDeg: psiStop === null ? null : radToDeg(psiStop - psi0),
    imo: stoppingChecks(L, trackReachM),
  };
}
