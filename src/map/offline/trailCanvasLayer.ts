/**
 * The offline map's trails: one <canvas> in a pane of its own (above the traffic canvas, below the
 * ships' outlines), the size of the map, on which every trailed ship's path is stroked straight
 * from its Trail's typed storage — no Leaflet LatLng or projected Point per vertex. Over a 6-hour
 * run those objects (three per vertex, each of boxed doubles) were most of the page's JS heap
 * growth; here a trail costs the heap nothing per vertex (issue 10, item 6).
 *
 * What is on the canvas is each path but its last segment (the moving tail, which the ship drawer
 * draws as a two-point Leaflet line so the per-frame move redraws only its own small box). When a
 * point is appended the segment it commits is stroked onto the canvas as it is (no clear): the
 * per-frame cost does not grow with the trail's length. The whole canvas is redrawn on a view
 * change (move, zoom, resize) and, once in the next animation frame however many asked, after a
 * trail was thinned, moved by 360° or removed.
 *
 * Like the traffic canvas it sits at the container's top-left in layer coordinates, moves with
 * the map while dragging and is redrawn on every move; Leaflet hides it during the zoom animation
 * (leaflet-zoom-hide). Longitudes are drawn as they are stored (continuous, not wrapped to the
 * copy of the world nearest the view), as Leaflet draws a polyline: a trail across the
 * antimeridian is one line.
 */
import L from 'leaflet';

import { fitCanvas } from '../fitCanvas';
import type { TrailPath } from '../trail';
import { mercatorY, worldSizePx } from '../traffic/webMercator';

export const TRAIL_PANE = 'mtsTrails';
/** Stroke width, CSS px (as the Leaflet trail lines were). */
export const TRAIL_WIDTH_PX = 2;
/** The whole layer's opacity: strokes are opaque so segments stroked one by one do not darken where they meet. */
export const TRAIL_OPACITY = 0.9;

/** One trail on the canvas. */
export interface DrawnTrail {
  readonly path: TrailPath;
  readonly color: string;
  /** Index of the last point stroked onto the canvas (−1: none). */
  drawnTo: number;
}

export class TrailCanvasLayer {
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D | null;
  private readonly trails = new Set<DrawnTrail>();
  private readonly onMove = () => this.redraw();
  private redrawFrame = 0;
  // The view of the last full redraw (the one the canvas shows): the world's size in px and where
  // its origin falls in container px.
  private scale = 1;
  private offX = 0;
  private offY = 0;
  /** Full redraws so far (tests and the bench). */
  redraws = 0;

  constructor(private readonly map: L.Map) {
    const pane = map.createPane(TRAIL_PANE);
    pane.style.zIndex = '445';
    pane.style.pointerEvents = 'none';
    this.canvas = L.DomUtil.create('canvas', 'mts-trail-canvas leaflet-zoom-hide', pane);
    this.canvas.setAttribute('aria-hidden', 'true');
    this.canvas.style.opacity = String(TRAIL_OPACITY);
    this.ctx = this.canvas.getContext('2d');
    map.on('move zoom resize viewreset zoomend', this.onMove);
    this.redraw();
  }

  /** Starts drawing `path` (whatever it holds now is drawn at once). */
  add(path: TrailPath, color: string): DrawnTrail {
    const t: DrawnTrail = { path, color, drawnTo: -1 };
    this.trails.add(t);
    this.extend(t);
    return t;
  }

  remove(t: DrawnTrail): void {
    if (this.trails.delete(t)) this.requestRedraw();
  }

  /** Points were appended to `t`'s path: strokes the segments not on the canvas yet (all but the tail). */
  extend(t: DrawnTrail): void {
    const to = t.path.length - 2;
    // A full redraw is coming (it draws everything), or the path shrank (thinned: rebuilt then).
    if (this.redrawFrame || to <= t.drawnTo) return;
    this.stroke(t, Math.max(0, t.drawnTo), to);
    t.drawnTo = to;
  }

  /** `t`'s path changed other than at its end (thinned, moved by 360°): redraw in the next frame. */
  rebuild(t: DrawnTrail): void {
    if (this.trails.has(t)) this.requestRedraw();
  }

  /** Redraws in the next animation frame (once, however often asked; sooner if a redraw comes first). */
  requestRedraw(): void {
    if (this.redrawFrame) return;
    this.redrawFrame = requestAnimationFrame(() => {
      this.redrawFrame = 0;
      this.redraw();
    });
  }

  redraw(): void {
    if (this.redrawFrame) {
      cancelAnimationFrame(this.redrawFrame);
      this.redrawFrame = 0;
    }
    const ctx = this.ctx;
    if (!ctx) return;
    const size = this.map.getSize();
    const { w, h, dpr } = fitCanvas(this.canvas, size.x, size.y);
    const topLeft = this.map.containerPointToLayerPoint([0, 0]);
    L.DomUtil.setPosition(this.canvas, topLeft);
    const origin = this.map.getPixelOrigin();
    this.scale = worldSizePx(this.map.getZoom());
    this.offX = -origin.x - topLeft.x;
    this.offY = -origin.y - topLeft.y;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    // Setting the canvas size resets the context: the stroke style is set on every full redraw.
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.lineWidth = TRAIL_WIDTH_PX;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const t of this.trails) {
      t.drawnTo = t.path.length - 2;
      this.stroke(t, 0, t.drawnTo);
    }
    this.redraws++;
  }

  /**
   * Container x (CSS px) of a longitude as stored (not wrapped). Rounded to the world pixel as
   * Leaflet rounds a polyline's points (latLngToLayerPoint), so the tail's Leaflet line meets the
   * canvas's path exactly.
   */
  x(lngDeg: number): number {
    return Math.round(this.scale * (0.5 + lngDeg / 360)) + this.offX;
  }

  /** Container y (CSS px) of a latitude. */
  y(latDeg: number): number {
    return Math.round(this.scale * mercatorY(latDeg)) + this.offY;
  }

  /** Strokes points `from`…`to` of `t`'s path as one line (nothing when that is under two points). */
  private stroke(t: DrawnTrail, from: number, to: number): void {
    const ctx = this.ctx;
    if (!ctx || to <= from) return;
    const p = t.path;
    ctx.beginPath();
    ctx.moveTo(this.x(p.lngDegAt(from)), this.y(p.latDegAt(from)));
    for (let i = from + 1; i <= to; i++) ctx.lineTo(this.x(p.lngDegAt(i)), this.y(p.latDegAt(i)));
    ctx.strokeStyle = t.color;
    ctx.stroke();
  }

  destroy(): void {
    this.map.off('move zoom resize viewreset zoomend', this.onMove);
    if (this.redrawFrame) cancelAnimationFrame(this.redrawFrame);
    this.canvas.remove();
  }
}
