/**
 * The offline map's traffic layer: one <canvas> in a pane of its own (below the own ship's trail
 * and outline), the size of the map, on which TrafficPainter draws every ship and event marker.
 * The canvas sits at the container's top-left in layer coordinates, so it moves with the map
 * while dragging and is redrawn on every move; Leaflet hides it during the zoom animation
 * (leaflet-zoom-hide) and it is redrawn at the new zoom.
 *
 * Cost (the page's largest at 1 000 ships: canvas raster runs on the main thread in Chromium's
 * software mode, during the frame's commit): a new snapshot is drawn only when it changes the
 * picture, sub-pixel moves at most every SUBPIXEL_REDRAW_MS (TrafficPainter.changedSinceDraw);
 * the event markers, which do not move, are drawn on an offscreen canvas only when they or the
 * view change and copied in with one drawImage; marker changes are drawn once in the next
 * animation frame, however many came in this one; and a snapshot's redraw waits a frame when
 * another heavy job (a chart redraw, the table) has taken this one (frame/frameSlot.ts).
 */
import L from 'leaflet';

import { frameSlot } from '../../frame/frameSlot';
import { NextFrame } from '../../frame/nextFrame';
import { fitCanvas } from '../fitCanvas';
import type { TrafficPainter } from '../traffic/trafficPainter';
import type { MapViewport } from '../traffic/webMercator';

export const TRAFFIC_PANE = 'mtsTraffic';

export class TrafficCanvasLayer {
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D | null;
  /** The event markers, drawn when they or the view change (same size as the canvas). */
  private readonly eventsCanvas: HTMLCanvasElement = document.createElement('canvas');
  private readonly eventsCtx: CanvasRenderingContext2D | null;
  private readonly onMove = () => this.redraw();
  private lastDrawMs = -Infinity;
  private readonly nextFrame = new NextFrame(() => this.redrawIfChanged());
  /** Draws so far (for tests and the bench). */
  draws = 0;

  constructor(
    private readonly map: L.Map,
    private readonly painter: TrafficPainter,
  ) {
    const pane = map.createPane(TRAFFIC_PANE);
    pane.style.zIndex = '440';
    pane.style.pointerEvents = 'none';
    this.canvas = L.DomUtil.create('canvas', 'mts-traffic-canvas leaflet-zoom-hide', pane);
    this.canvas.setAttribute('aria-hidden', 'true');
    this.ctx = this.canvas.getContext('2d');
    this.eventsCtx = this.eventsCanvas.getContext('2d');
    map.on('move zoom resize viewreset zoomend', this.onMove);
    this.redraw();
  }

  /** The view the painter draws for: the map's centre, zoom and size (CSS px). */
  viewport(): MapViewport {
    const c = this.map.getCenter();
    const size = this.map.getSize();
    return {
      centerLatDeg: c.lat,
      centerLngDeg: c.lng,
      zoom: this.map.getZoom(),
      widthPx: size.x,
      heightPx: size.y,
    };
  }

  /**
   * Redraws for a new snapshot only when the picture changes (TrafficPainter.changedSinceDraw),
   * and in a frame no other heavy view job has taken (frame/frameSlot.ts; else in the next one).
   */
  redrawIfChanged(): void {
    if (!this.painter.changedSinceDraw(this.viewport(), performance.now() - this.lastDrawMs)) return;
    if (frameSlot.take('traffic')) this.redraw();
    else this.requestRedraw();
  }

  /** Redraws in the next animation frame (once, however often asked; sooner if a redraw comes first). */
  requestRedraw(): void {
    this.nextFrame.request();
  }

  redraw(): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const v = this.viewport();
    const { w, h, dpr } = fitCanvas(this.canvas, v.widthPx, v.heightPx);
    L.DomUtil.setPosition(this.canvas, this.map.containerPointToLayerPoint([0, 0]));
    const events = this.drawEventLayer(v, w, h, dpr);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.painter.draw(ctx, v, !events);
    if (events && this.painter.last.events > 0) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(this.eventsCanvas, 0, 0);
    }
    this.lastDrawMs = performance.now();
    this.draws++;
  }

  /** Brings the event markers' canvas up to date; false when there is none (draw them inline). */
  private drawEventLayer(v: MapViewport, w: number, h: number, dpr: number): boolean {
    const ctx = this.eventsCtx;
    if (!ctx) return false;
    const resized = this.eventsCanvas.width !== w || this.eventsCanvas.height !== h;
    if (!resized && !this.painter.eventsChangedSince(v)) return true;
    if (resized) {
      this.eventsCanvas.width = w;
      this.eventsCanvas.height = h;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.painter.drawEvents(ctx, v);
    return true;
  }

  destroy(): void {
    this.map.off('move zoom resize viewreset zoomend', this.onMove);
    this.nextFrame.cancel();
    this.canvas.remove();
  }
}
