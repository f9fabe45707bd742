/**
 * Web-Mercator screen maths shared by both map providers (Leaflet's EPSG:3857 and Google Maps use
 * the same 256-px world at zoom 0, R = 6 378 137 m): where a lat/lng falls on a map view given by
 * its centre, (fractional) zoom and size in CSS pixels. Pure, no allocation on the hot path, so the
 * traffic canvas can place thousands of ships per frame without asking the provider per ship.
 *
 * Longitudes are taken on the copy of the world nearest the view's centre, so ships just across
 * the antimeridian are drawn beside the view, not 360° away.
 */
import { degToRad, radToDeg } from '../../units/units';
/** Web Mercator's latitude limit (the square world). */
export const MAX_MERCATOR_LAT_DEG = 85.05112878;

export interface MapViewport {
  readonly centerLatDeg: number;
  readonly centerLngDeg: number;
  readonly zoom: number;
  /** Size in CSS pixels. */
  readonly widthPx: number;
  readonly heightPx: number;
}

/** World size in pixels at `zoom` (256·2^zoom). */
export const worldSizePx = (zoom: number): number => 256 * Math.pow(2, zoom);

/** Mercator y of a latitude on a world of size 1 (0 at the top, 1 at the bottom). */
export function mercatorY(latDeg: number): number {
  const lat = Math.max(-MAX_MERCATOR_LAT_DEG, Math.min(MAX_MERCATOR_LAT_DEG, latDeg));
  const s = Math.sin(degToRad(lat));
  return 0.5 - Math.log((1 + s) / (1 - s)) / (4 * Math.PI);
}

/** Latitude of a Mercator y on a world of size 1 (the inverse of mercatorY). */
export function latFromMercatorY(y: number): number {
  return radToDeg(Math.atan(Math.sinh(Math.PI * (1 - 2 * y))));
}

/** Longitude difference lng − ref wrapped into [−180, 180). */
export function lngDeltaDeg(lngDeg: number, refLngDeg: number): number {
  const d = (((lngDeg - refLngDeg + 180) % 360) + 360) % 360;
  return d - 180;
}

/**
 * Precomputed per-view constants, so projecting a ship is two multiply-adds. `toScreen` writes
 * into `out` (x, y in CSS pixels from the view's top-left corner).
 */
export class ScreenProjection {
  private scale = 1;
  private cy = 0;
  private halfW = 0;
  private halfH = 0;
  private centerLng = 0;
  zoom = 0;

  constructor(v?: MapViewport) {
    if (v) this.set(v);
  }

  set(v: MapViewport): this {
    this.scale = worldSizePx(v.zoom);
    this.cy = mercatorY(v.centerLatDeg) * this.scale;
    this.halfW = v.widthPx / 2;
    this.halfH = v.heightPx / 2;
    this.centerLng = v.centerLngDeg;
    this.zoom = v.zoom;
    return this;
  }

  x(lngDeg: number): number {
    return this.halfW + (lngDeltaDeg(lngDeg, this.centerLng) / 360) * this.scale;
  }

  y(latDeg: number): number {
    return this.halfH + mercatorY(latDeg) * this.scale - this.cy;
  }

  /** The lat/lng under screen point (x, y) (longitude wrapped to [−180, 180)). */
  toLatLng(xPx: number, yPx: number): { lat: number; lng: number } {
    const lat = latFromMercatorY((yPx - this.halfH + this.cy) / this.scale);
    const lng = lngDeltaDeg(this.centerLng + ((xPx - this.halfW) / this.scale) * 360, 0);
    return { lat, lng };
  }
}
