/**
 * The Google provider's traffic layer: a google.maps.OverlayView holding one <canvas> the size of
 * the map in its overlayLayer pane, on which TrafficPainter draws every ship and event marker.
 * Google calls `draw()` whenever the view changes; the app calls `redraw()` for a new snapshot,
 * drawn by the offline traffic canvas's rules: only when it changes the picture (sub-pixel moves
 * at most every SUBPIXEL_REDRAW_MS, redrawRule.ts), and in a frame no other heavy view job has
 * taken (frame/frameSlot.ts; else in the next one).
 * The canvas is placed at the map container's top-left in the pane's div-pixel coordinates
 * (fromContainerPixelToLatLng → fromLatLngToDivPixel), so it lines up however the panes moved.
 *
 * The class is built at run time (`extends maps.OverlayView`): the base class exists only once
 * the Maps library has loaded.
 */
import { frameSlot } from '../../frame/frameSlot';
import { NextFrame } from '../../frame/nextFrame';
import { fitCanvas } from '../fitCanvas';
import type { TrafficPainter } from '../traffic/trafficPainter';
import type { MapViewport } from '../traffic/webMercator';
import type { GoogleLibraries } from './googleLoader';

export interface GoogleTrafficOverlay {
  viewport(): MapViewport;
  /** A new snapshot: drawn if it changes the picture, in a frame free for it (else the next). */
  redraw(): void;
  /** Draws now whatever changed (the traffic was cleared or restyled). */
  drawNow(): void;
  destroy(): void;
}

export function createGoogleTrafficOverlay(
  libs: GoogleLibraries,
  map: google.maps.Map,
  painter: TrafficPainter,
): GoogleTrafficOverlay {
  const viewport = (): MapViewport => {
    const c = map.getCenter();
    const div = map.getDiv();
    return {
      centerLatDeg: c ? c.lat() : 0,
      centerLngDeg: c ? c.lng() : 0,
      zoom: map.getZoom() ?? 5,
      widthPx: div.clientWidth,
      heightPx: div.clientHeight,
    };
  };

  let lastDrawMs = -Infinity;

  class TrafficOverlay extends libs.maps.OverlayView {
    private canvas: HTMLCanvasElement | null = null;

    override onAdd(): void {
      const canvas = document.createElement('canvas');
      canvas.className = 'mts-traffic-canvas';
      canvas.setAttribute('aria-hidden', 'true');
      canvas.style.position = 'absolute';
      canvas.style.pointerEvents = 'none';
      this.getPanes()?.overlayLayer.appendChild(canvas);
      this.canvas = canvas;
    }

    override draw(): void {
      const canvas = this.canvas;
      const proj = this.getProjection();
      const ctx = canvas?.getContext('2d');
      if (!canvas || !proj || !ctx) return;
      const v = viewport();
      const topLeft = proj.fromContainerPixelToLatLng(new libs.core.Point(0, 0));
      const at = topLeft ? proj.fromLatLngToDivPixel(topLeft) : null;
      canvas.style.left = `${at?.x ?? 0}px`;
      canvas.style.top = `${at?.y ?? 0}px`;
      const { w, h, dpr } = fitCanvas(canvas, v.widthPx, v.heightPx);
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, w, h);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      painter.draw(ctx, v);
      lastDrawMs = performance.now();
    }

    override onRemove(): void {
      this.canvas?.remove();
      this.canvas = null;
    }
  }

  const overlay = new TrafficOverlay();
  overlay.setMap(map);
  const nextFrame = new NextFrame(() => redraw());
  // A new snapshot is drawn only when it changes the picture; Google calls draw() on view changes.
  const redraw = (): void => {
    if (!painter.changedSinceDraw(viewport(), performance.now() - lastDrawMs)) return;
    if (frameSlot.take('traffic')) overlay.draw();
    else nextFrame.request();
  };
  return {
    viewport,
    redraw,
    drawNow: () => {
      nextFrame.cancel();
      overlay.draw();
    },
    destroy: () => {
      nextFrame.cancel();
      overlay.setMap(null);
    },
  };
}
