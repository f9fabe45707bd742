/**
 * Sizes a map canvas to cover `widthPx` × `heightPx` CSS px at the device pixel ratio (its backing
 * store in device px, its CSS size in CSS px), the one rule of the traffic and trail canvases of
 * both providers. The CSS size is set whenever it differs, not only when the backing store changes:
 * a browser zoom changes both the CSS size and the ratio, often leaving the product the same.
 * A backing-store resize clears the canvas and resets its context's state (`resized` says so).
 */
export function fitCanvas(
  canvas: HTMLCanvasElement,
  widthPx: number,
  heightPx: number,
): { w: number; h: number; dpr: number; resized: boolean } {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(widthPx * dpr));
  const h = Math.max(1, Math.round(heightPx * dpr));
  const resized = canvas.width !== w || canvas.height !== h;
  if (resized) {
    canvas.width = w;
    canvas.height = h;
  }
  const cssW = `${widthPx}px`;
  const cssH = `${heightPx}px`;
  if (canvas.style.width !== cssW) canvas.style.width = cssW;
  if (canvas.style.height !== cssH) canvas.style.height = cssH;
  return { w, h, dpr, resized };
}
