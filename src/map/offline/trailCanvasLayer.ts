/**
 * The offline map's trails: one <canvas> in a pane of its own (above the traffic canvas, below the
 * ships' outlines), the size of the map, on which every trailed ship's path is stroked straight
 * from its Trail's typed storage — no Leaflet LatLng or projected Point per vertex. Over a 6-hour
 * run those objects (three per vertex, each of boxed doubles) were most of the page's JS heap
 * growth; here a trail costs the heap nothing per vertex.
 *
 * What is on the canvas is each path but its last segment (the moving tail, which the ship drawer
 * draws as a two-point Leaflet line so the per-frame move redraws only its own small box). When a
 * point is appended the segment it commits is stroked onto the canvas as it is (no clear): the
 * per-frame cost does not grow with the trail's length. The whole canvas is redrawn when the view
 * changes (move, zoom, resize: once, however many of Leaflet's events one change fires), and after
 * a trail was thinned, moved by 360° or removed — once, at the end of the map update that asked
 * (flush) or else in the next animation frame.
 *
 * Like the traffic canvas it sits at the container's top-left in layer coordinates, moves with
 * the map while dragging and is redrawn on every move. During a zoom animation the picture is
 * scaled with the map, as Leaflet's own renderers do (leaflet-zoom-animated), and redrawn at the
 * new zoom when it ends. Longitudes are drawn as they are stored (continuous, not wrapped to the
 * copy of the world nearest the view), as Leaflet draws a polyline: a trail across the
 * antimeridian is one line. Over a pole the segment between the trail's two pole vertices is left
 * out (trail.ts): the line goes up to the map's edge on one meridian and down from it on the other.
 *
 * Strokes are opaque and the layer as a whole is 90 % opaque, so segments stroked one by one do
 * not darken where they meet; crossing trails of two ships do not blend (the later stroke is on
 * top).
 */
import L from 'leaflet';

import { fitCanvas } from '../fitCanvas';
import { NextFrame } from '../../frame/nextFrame';
import { poleGapAfter, type TrailPath } from '../trail';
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
  private readonly onMove = () => this.redrawIfMoved();
  private readonly onZoomAnim = (e: L.ZoomAnimEvent) => this.animateZoom(e);
  private readonly nextFrame = new NextFrame(() => this.redraw());
  // The view of the last full redraw (the one the canvas shows): the world's size in px, where its
  // origin falls in container px, the canvas's CSS size, and the lat/lng of its top-left corner.
  private scale = 0;
  private offX = 0;
  private offY = 0;
  private widthPx = 0;
  private heightPx = 0;
  private zoom = 0;
  private topLeftLatLng: L.LatLng | null = null;
  /** A zoom animation scaled the canvas: the next redraw must happen (it puts it back). */
  private scaled = false;
  /** Full redraws so far (tests and the bench). */
  redraws = 0;

  constructor(private readonly map: L.Map) {
    const pane = map.createPane(TRAIL_PANE);
    pane.style.zIndex = '445';
    pane.style.pointerEvents = 'none';
    this.canvas = L.DomUtil.create('canvas', 'mts-trail-canvas leaflet-zoom-animated', pane);
    this.canvas.setAttribute('aria-hidden', 'true');
    this.canvas.style.opacity = String(TRAIL_OPACITY);
    this.ctx = this.canvas.getContext('2d');
    map.on('move zoom resize viewreset zoomend', this.onMove);
    map.on('zoomanim', this.onZoomAnim);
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
    if (this.nextFrame.pending || to <= t.drawnTo) return;
    this.stroke(t, Math.max(0, t.drawnTo), to);
    t.drawnTo = to;
  }

  /**
   * `t`'s path changed other than at its end (thinned, moved by 360°): redraw at the end of this map
   * update (flush), or else in the next frame.
   */
  rebuild(t: DrawnTrail): void {
    if (this.trails.has(t)) this.requestRedraw();
  }

  /** Does now the redraw asked for the next frame, if any (the end of a map update). */
  flush(): void {
    if (this.nextFrame.pending) this.redraw();
  }

  /** Redraws in the next animation frame (once, however often asked; sooner if a redraw comes first). */
  requestRedraw(): void {
    this.nextFrame.request();
  }

  redraw(): void {
    this.nextFrame.cancel();
    const ctx = this.ctx;
    if (!ctx) return;
    const size = this.map.getSize();
    const { w, h, dpr } = fitCanvas(this.canvas, size.x, size.y);
    const topLeft = this.map.containerPointToLayerPoint([0, 0]);
    // Also undoes a zoom animation's scale (setPosition sets the whole transform).
    L.DomUtil.setPosition(this.canvas, topLeft);
    this.scaled = false;
    const origin = this.map.getPixelOrigin();
    this.zoom = this.map.getZoom();
    this.scale = worldSizePx(this.zoom);
    this.offX = -origin.x - topLeft.x;
    this.offY = -origin.y - topLeft.y;
    this.widthPx = size.x;
    this.heightPx = size.y;
    this.topLeftLatLng = this.map.containerPointToLatLng([0, 0]);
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

  /** Redraws when the view differs from the one drawn (one change fires several of Leaflet's events). */
  private redrawIfMoved(): void {
    const size = this.map.getSize();
    const topLeft = this.map.containerPointToLayerPoint([0, 0]);
    const origin = this.map.getPixelOrigin();
    const same =
      !this.scaled &&
      !this.nextFrame.pending &&
      this.map.getZoom() === this.zoom &&
      -origin.x - topLeft.x === this.offX &&
      -origin.y - topLeft.y === this.offY &&
      size.x === this.widthPx &&
      size.y === this.heightPx;
    if (!same) this.redraw();
  }

  /**
   * A zoom animation starts: scale the picture about its top-left corner to where the new view
   * puts it, as Leaflet's renderers do (its CSS transition animates it); redrawn when it ends.
   */
  private animateZoom(e: L.ZoomAnimEvent): void {
    if (!this.topLeftLatLng) return;
    const map = this.map;
    const scale = map.getZoomScale(e.zoom, this.zoom);
    const panePos = L.DomUtil.getPosition(map.getPane('mapPane')!);
    // The layer origin the new view will have (Leaflet's _getNewPixelOrigin, from public calls).
    const newOrigin = map.project(e.center, e.zoom).subtract(map.getSize().divideBy(2)).add(panePos).round();
    const offset = map.project(this.topLeftLatLng, e.zoom).subtract(newOrigin);
    L.DomUtil.setTransform(this.canvas, offset, scale);
    this.scaled = true;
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
    for (let i = from + 1; i <= to; i++) {
      const x = this.x(p.lngDegAt(i));
      const y = this.y(p.latDegAt(i));
      // Over a pole the trail jumps from one side of the map to the other: no line along the edge.
      if (poleGapAfter(p, i - 1)) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.strokeStyle = t.color;
    ctx.stroke();
  }

  destroy(): void {
    this.map.off('move zoom resize viewreset zoomend', this.onMove);
    this.map.off('zoomanim', this.onZoomAnim);
    this.nextFrame.cancel();
    this.canvas.remove();
  }
}
