/**
 * A finished trial on the map (pure: no DOM, unit-tested in Node): the labelled markers (advance,
 * transfer, tactical diameter; zig-zag rudder reversals and overshoots) and a view that shows the
 * whole track. The app hands them to the MapView; the Trials panel never touches the map.
 */
import { sphericalGeodesy } from '../../geo/spherical';
import type { Geodesy } from '../../geo/geodesy';
import type { LiveTrialResult } from './liveTrial';
import type { MapAnnotation, MapView } from '../../map/mapView';
import {
  atIndex,
  firstRisingCrossing,
  unwrapHeadings,
  type StoppingMetrics,
  type Track,
  type TurningMetrics,
  type ZigzagMetrics,
} from '../../sim/trials/index';
import { degToRad, radToDeg } from '../../units/units';

/** Position of a sample (fractional index) from the start, via the tangent-plane displacement. */
function positionAt(
  track: Track,
  idx: number,
  start: { latDeg: number; lngDeg: number },
  geodesy: Geodesy,
): { latDeg: number; lngDeg: number } {
  return offsetFrom(start, atIndex(track.northM, idx), atIndex(track.eastM, idx), geodesy);
}

function offsetFrom(
  start: { latDeg: number; lngDeg: number },
  northM: number,
  eastM: number,
  geodesy: Geodesy,
): { latDeg: number; lngDeg: number } {
  const d = Math.hypot(northM, eastM);
  if (d === 0) return { latDeg: start.latDeg, lngDeg: start.lngDeg };
  const p = geodesy.computeOffset(
    { lat: start.latDeg, lng: start.lngDeg },
    d,
    radToDeg(Math.atan2(eastM, northM)),
  );
  return { latDeg: p.lat, lngDeg: p.lng };
}

/** Heading change towards `side` from the first sample, rad. */
function headingChange(track: Track, side: 1 | -1): Float64Array {
  const psi = unwrapHeadings(track.headingRad);
  return psi.map((p) => side * (p - psi[0]));
}

export function turningAnnotations(
  r: LiveTrialResult,
  m: TurningMetrics,
  geodesy: Geodesy = sphericalGeodesy,
): MapAnnotation[] {
  const side: 1 | -1 = m.side === 'starboard' ? 1 : -1;
  const d = headingChange(r.track, side);
  const out: MapAnnotation[] = [{ ...r.start, label: 'Rudder execute' }];
  const i90 = firstRisingCrossing(d, Math.PI / 2);
  if (i90 !== null && m.advanceM !== null && m.transferM !== null) {
    // The advance measured along the approach course, and the ship at 90° (advance, transfer).
    const h = degToRad(r.start.headingDeg);
    const foot = offsetFrom(r.start, m.advanceM * Math.cos(h), m.advanceM * Math.sin(h), geodesy);
    out.push({ ...foot, label: `Advance ${m.advanceM.toFixed(0)} m` });
    out.push({
      ...positionAt(r.track, i90, r.start, geodesy),
      label: `Transfer ${m.transferM.toFixed(0)} m`,
    });
  }
  const i180 = firstRisingCrossing(d, Math.PI);
  if (i180 !== null && m.tacticalDiameterM !== null)
    out.push({
      ...positionAt(r.track, i180, r.start, geodesy),
      label: `Tactical diameter ${m.tacticalDiameterM.toFixed(0)} m`,
    });
  return out;
}

export function zigzagAnnotations(
  r: LiveTrialResult,
  m: ZigzagMetrics,
  geodesy: Geodesy = sphericalGeodesy,
): MapAnnotation[] {
  const t = r.track.tS;
  const out: MapAnnotation[] = [{ ...r.start, label: 'Rudder execute' }];
  const indexAt = (tS: number): number => {
    let i = 0;
    while (i + 1 < t.length && t[i + 1] <= tS) i++;
    return i + 1 < t.length ? i + (tS - t[i]) / (t[i + 1] - t[i]) : i;
  };
  m.switchTimesS.slice(0, 4).forEach((ts, k) => {
    out.push({
      ...positionAt(r.track, indexAt(t[0] + ts), r.start, geodesy),
      label: `${k + 2}${k === 0 ? 'nd' : k === 1 ? 'rd' : 'th'} execute, ${ts.toFixed(0)} s`,
    });
  });
  if (m.firstOvershootDeg !== null && m.timeToCheckYawS !== null && m.switchTimesS.length > 0)
    out.push({
      ...positionAt(r.track, indexAt(t[0] + m.switchTimesS[0] + m.timeToCheckYawS), r.start, geodesy),
      label: `1st overshoot ${m.firstOvershootDeg.toFixed(1)}°`,
    });
  return out;
}

/** The stopping trial: the Full Astern execute and where the ship lay dead in water. */
export function stoppingAnnotations(
  r: LiveTrialResult,
  m: StoppingMetrics,
  geodesy: Geodesy = sphericalGeodesy,
): MapAnnotation[] {
  const out: MapAnnotation[] = [{ ...r.start, label: 'Full Astern' }];
  const n = r.track.tS.length;
  if (m.trackReachM !== null && n > 0)
    out.push({
      ...positionAt(r.track, n - 1, r.start, geodesy),
      label: `Dead in water: track reach ${m.trackReachM.toFixed(0)} m`,
    });
  return out;
}

export function trialAnnotations(r: LiveTrialResult, geodesy: Geodesy = sphericalGeodesy): MapAnnotation[] {
  const m = r.metrics;
  if (m.trial === 'turning') return turningAnnotations(r, m, geodesy);
  if (m.trial === 'stopping') return stoppingAnnotations(r, m, geodesy);
  return zigzagAnnotations(r, m, geodesy);
}

/**
 * A map view (centre and Web-Mercator zoom, 256-px tiles as Leaflet and Google use) that shows the
 * whole trial track in a `widthPx` × `heightPx` map with a margin, so the markers stand apart.
 */
export function viewForTrack(
  track: Track,
  start: { latDeg: number; lngDeg: number },
  widthPx: number,
  heightPx: number,
  geodesy: Geodesy = sphericalGeodesy,
): { center: { lat: number; lng: number }; zoom: number } {
  let n0 = Infinity;
  let n1 = -Infinity;
  let e0 = Infinity;
  let e1 = -Infinity;
  for (let i = 0; i < track.northM.length; i++) {
    n0 = Math.min(n0, track.northM[i]);
    n1 = Math.max(n1, track.northM[i]);
    e0 = Math.min(e0, track.eastM[i]);
    e1 = Math.max(e1, track.eastM[i]);
  }
  if (!Number.isFinite(n0)) n0 = n1 = e0 = e1 = 0;
  const c = offsetFrom(start, (n0 + n1) / 2, (e0 + e1) / 2, geodesy);
  const margin = 1.6;
  const mPerPx = Math.max(
    ((n1 - n0) * margin) / Math.max(heightPx, 50),
    ((e1 - e0) * margin) / Math.max(widthPx, 50),
    1e-3,
  );
  const zoom = Math.floor(Math.log2((156543.03392 * Math.cos(degToRad(c.latDeg))) / mPerPx));
  return { center: { lat: c.latDeg, lng: c.lngDeg }, zoom: Math.max(2, Math.min(17, zoom)) };
}

/**
 * Puts a finished trial on `map`: its markers and, given the map's size (null when the view
 * follows the ship), a view of the whole track.
 */
export function showTrialOnMap(
  map: MapView,
  result: LiveTrialResult,
  size: { widthPx: number; heightPx: number } | null,
): void {
  const geodesy = map.geodesy ?? sphericalGeodesy;
  map.setAnnotations(trialAnnotations(result, geodesy));
  if (!size) return;
  const v = viewForTrack(result.track, result.start, size.widthPx, size.heightPx, geodesy);
  map.setView(v.center, v.zoom);
}
