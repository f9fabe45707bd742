/**
 * How the offline map draws a trailed ship (ShipLayers' ShipDrawer for Leaflet): its trail but the
 * last segment on the trail canvas (trailCanvasLayer.ts, straight from the Trail's typed storage),
 * the last segment — from the newest committed vertex to the ship — as a two-point Leaflet line,
 * and the outline (hull to scale or heading symbol) as a Leaflet polygon, both on the ships'
 * canvas renderer, the outline in front. Per frame nothing is allocated: the tail's two LatLngs
 * and the outline's corners are moved in place, and a move too small to see is not drawn
 * (redrawRule.ts).
 */
import L from 'leaflet';

import { shipColor } from '../../style/palette';
import { redrawMinPx, screenMovePx } from '../redrawRule';
import type { ShipDrawer } from '../shipLayers';
import type { TrailPath } from '../trail';
import { TRAIL_OPACITY, TRAIL_WIDTH_PX, type DrawnTrail, type TrailCanvasLayer } from './trailCanvasLayer';

/** One ship's drawn objects. */
export interface OfflineShipDrawing {
  readonly trail: DrawnTrail;
  /** The trail's last segment: [second-to-last point, latest point] (fewer while the trail is). */
  readonly tailLatLngs: L.LatLng[];
  readonly tailLine: L.Polyline;
  readonly outlineLatLngs: L.LatLng[];
  readonly outline: L.Polygon;
  /** performance.now() when the outline or the trail's tail was last moved on the map. */
  movedAtMs: number;
}

export interface OfflineShipDrawerParts {
  readonly map: L.Map;
  /** The ships' canvas renderer (tail lines and outlines). */
  readonly renderer: L.Canvas;
  readonly trails: TrailCanvasLayer;
  /** A ship was added: keep the outlines (and the start marker) in front. */
  readonly added: () => void;
}

export function offlineShipDrawer(parts: OfflineShipDrawerParts): ShipDrawer<OfflineShipDrawing> {
  const { map, renderer, trails } = parts;
  const latest = { lat: 0, lng: 0 };
  return {
    create: (index: number, path: TrailPath) => {
      const color = shipColor(index);
      const tailLine = L.polyline([], {
        renderer,
        color,
        weight: TRAIL_WIDTH_PX,
        opacity: TRAIL_OPACITY,
        interactive: false,
      }).addTo(map);
      tailLine.bringToBack();
      const outline = L.polygon([], {
        renderer,
        color: '#111111',
        weight: 1,
        fillColor: color,
        fillOpacity: 0.9,
        interactive: false,
      }).addTo(map);
      return {
        trail: trails.add(path, color),
        tailLatLngs: [],
        tailLine,
        outlineLatLngs: [],
        outline,
        movedAtMs: -Infinity,
      };
    },
    added: () => parts.added(),
    appendTrail: (d) => {
      trails.extend(d.trail);
      setTail(d);
    },
    moveTrailTail: (d) => {
      const ll = d.tailLatLngs;
      const path = d.trail.path;
      if (ll.length !== Math.min(2, path.length)) return setTail(d);
      const tail = ll[ll.length - 1];
      latest.lat = path.latDegAt(path.length - 1);
      latest.lng = path.lngDegAt(path.length - 1);
      const now = performance.now();
      // Not moved enough to see (redrawRule.ts): the tail stays as drawn until it has.
      if (screenMovePx(tail, latest, map.getZoom()) < redrawMinPx(now - d.movedAtMs)) return;
      tail.lat = latest.lat;
      tail.lng = latest.lng;
      d.tailLine.setLatLngs(ll);
      d.movedAtMs = now;
    },
    rebuildTrail: (d) => {
      trails.rebuild(d.trail);
      setTail(d);
    },
    setOutline: (d, points) => {
      const ll = d.outlineLatLngs;
      const now = performance.now();
      if (ll.length !== points.length) {
        ll.length = 0;
        for (const p of points) ll.push(L.latLng(p.lat, p.lng));
      } else {
        // Not moved enough to see (redrawRule.ts): the outline stays as drawn until it has — a
        // tenth of a pixel would redraw the ship canvas and re-composite the map for nothing.
        const zoom = map.getZoom();
        const minPx = redrawMinPx(now - d.movedAtMs);
        let i = 0;
        while (i < points.length && screenMovePx(ll[i], points[i], zoom) < minPx) i++;
        if (i === points.length) return;
        for (let i = 0; i < points.length; i++) {
          ll[i].lat = points[i].lat;
          ll[i].lng = points[i].lng;
        }
      }
      d.outline.setLatLngs(ll);
      d.movedAtMs = now;
    },
    // The symbol gets a light halo so it reads on land and sea alike.
    setOutlineKind: (d, kind) =>
      d.outline.setStyle(kind === 'hull' ? { weight: 1, color: '#111111' } : { weight: 1, color: '#ffffff' }),
    remove: (d) => {
      trails.remove(d.trail);
      d.tailLine.remove();
      d.outline.remove();
    },
    zoom: () => map.getZoom(),
    // Pans only when the ship is more than a pixel off centre.
    keepCentred: (tail) => {
      const pt = map.latLngToContainerPoint([tail.lat, tail.lng]);
      const c = map.getSize().divideBy(2);
      if (Math.abs(pt.x - c.x) > 1 || Math.abs(pt.y - c.y) > 1)
        map.panTo([tail.lat, tail.lng], { animate: false });
    },
  };
}

/** Sets the tail line to the trail's last two points (its two LatLngs reused once made). */
function setTail(d: OfflineShipDrawing): void {
  const path = d.trail.path;
  const ll = d.tailLatLngs;
  const n = Math.min(2, path.length);
  if (ll.length !== n) {
    ll.length = 0;
    for (let i = path.length - n; i < path.length; i++) ll.push(L.latLng(path.latDegAt(i), path.lngDegAt(i)));
  } else {
    for (let k = 0; k < n; k++) {
      const i = path.length - n + k;
      ll[k].lat = path.latDegAt(i);
      ll[k].lng = path.lngDegAt(i);
    }
  }
  d.tailLine.setLatLngs(ll);
  d.movedAtMs = performance.now();
}
