/**
 * When a move on the map is worth drawing (pure; the clock comes in as `msSinceDraw`): one rule
 * for the traffic canvas (TrafficPainter.changedSinceDraw) and the trailed ships' outlines on the
 * offline map. A move of REDRAW_NOW_PX or more is drawn at once; one of REDRAW_MIN_PX or more
 * once SUBPIXEL_REDRAW_MS have passed since the last draw (a sub-pixel step shown a tenth of a
 * second late looks the same, and every redraw costs canvas raster and compositing); less never.
 */

/** Below this screen move (CSS px) the picture is the same to the eye. */
export const REDRAW_MIN_PX = 0.25;
/** A move of this many CSS px or more is drawn at once. */
export const REDRAW_NOW_PX = 1;
/** A sub-pixel move waits this long after the last draw, ms. */
export const SUBPIXEL_REDRAW_MS = 100;

/** The smallest move (CSS px) to draw now, `msSinceDraw` after the last draw (Infinity: never drawn). */
export function redrawMinPx(msSinceDraw: number): number {
  return msSinceDraw >= SUBPIXEL_REDRAW_MS ? REDRAW_MIN_PX : REDRAW_NOW_PX;
}

/**
 * Screen distance from a to b at `zoom` (the larger of x and y), CSS px: Web Mercator about a,
 * exact enough for the sub-pixel tests above (not for placing anything).
 */
export function screenMovePx(
  a: { readonly lat: number; readonly lng: number },
  b: { readonly lat: number; readonly lng: number },
  zoom: number,
): number {
  const k = (256 * 2 ** zoom) / 360;
  const dx = (b.lng - a.lng) * k;
  const dy = ((b.lat - a.lat) * k) / Math.cos((a.lat * Math.PI) / 180);
  return Math.max(Math.abs(dx), Math.abs(dy));
}
