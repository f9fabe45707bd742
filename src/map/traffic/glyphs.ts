/**
 * Drawing maths of one traffic ship on the canvas, in screen pixels (pure; no canvas here):
 *   - zoomed out, an AIS-style target symbol — an isosceles triangle pointing along the heading —
 *     with a heading line from its apex and a speed vector along the course over ground, as long as
 *     the distance the ship makes good in VECTOR_MINUTES (like an ARPA's true vector);
 *   - zoomed in (hull longer than MIN_HULL_PX on screen), the L × B hull to scale, the same outline
 *     as hull.ts (pointed bow), placed in the ship's local tangent plane at the Mercator scale of its
 *     latitude.
 * Screen frame: x right (east), y down (south). A point (forward f, starboard s) in metres at
 * heading ψ is east = f·sinψ + s·cosψ, north = f·cosψ − s·sinψ.
 */
import { degToRad, METRES_PER_NAUTICAL_MILE, minToH } from '../../units/units';
import { BOW_FRACTION, shouldDrawHull } from '../hull';

/** Minutes of run the speed vector shows (a common ARPA default). */
export const VECTOR_MINUTES = 6;
/** Target symbol: length along the heading and breadth, CSS px. */
export const SYMBOL_LENGTH_PX = 14;
export const SYMBOL_BREADTH_PX = 9;
/** Heading line beyond the symbol's apex, CSS px. */
export const HEADING_LINE_PX = 10;
/** Screen radius inside which a click picks a ship drawn as a symbol, CSS px. */
export const HIT_RADIUS_PX = 9;

export type GlyphKind = 'hull' | 'symbol';

/** Hull to scale when it is long enough on screen (same rule as the own ship's outline). */
export function glyphKind(lengthM: number, metresPerPixel: number): GlyphKind {
  return shouldDrawHull(lengthM, metresPerPixel) ? 'hull' : 'symbol';
}

/** Writes the 5 hull corners (stern port, port shoulder, stem, starboard shoulder, stern starboard) as x0,y0,…,x4,y4. */
export function hullPx(
  out: Float64Array,
  cx: number,
  cy: number,
  headingDeg: number,
  lengthM: number,
  breadthM: number,
  metresPerPixel: number,
): Float64Array {
  const h = lengthM / 2 / metresPerPixel;
  const b = breadthM / 2 / metresPerPixel;
  const shoulder = h - (BOW_FRACTION * lengthM) / metresPerPixel;
  writeBody(out, cx, cy, headingDeg, [-h, -b, shoulder, -b, h, 0, shoulder, b, -h, b]);
  return out;
}

/** Writes the 3 corners of the target symbol (apex, starboard quarter, port quarter) as x0,y0,…,x2,y2. */
export function symbolPx(out: Float64Array, cx: number, cy: number, headingDeg: number): Float64Array {
  const f = SYMBOL_LENGTH_PX / 2;
  const b = SYMBOL_BREADTH_PX / 2;
  writeBody(out, cx, cy, headingDeg, [f, 0, -f, b, -f, -b]);
  return out;
}

/** Length of the speed vector on screen, CSS px: distance run in VECTOR_MINUTES at `sogKn`. */
export function vectorLengthPx(sogKn: number, metresPerPixel: number, minutes = VECTOR_MINUTES): number {
  return (sogKn * METRES_PER_NAUTICAL_MILE * minToH(minutes)) / metresPerPixel;
}

/** Screen direction of a bearing (clockwise from north): [dx, dy] for a unit length. */
export function bearingToScreen(out: Float64Array, bearingDeg: number): Float64Array {
  out[0] = Math.sin(degToRad(bearingDeg));
  out[1] = -Math.cos(degToRad(bearingDeg));
  return out;
}

function writeBody(
  out: Float64Array,
  cx: number,
  cy: number,
  headingDeg: number,
  body: readonly number[],
): void {
  const sin = Math.sin(degToRad(headingDeg));
  const cos = Math.cos(degToRad(headingDeg));
  for (let k = 0; k < body.length; k += 2) {
    const f = body[k];
    const s = body[k + 1];
    out[k] = cx + f * sin + s * cos;
    out[k + 1] = cy - (f * cos - s * sin);
  }
}

/**
 * The ship nearest (x, y) that the click is on: within HIT_RADIUS_PX of its centre, or within half
 * its on-screen hull length when that is larger. Returns the row, or −1 for none. `xs`/`ys` are the
 * screen positions of rows 0…n−1 (from the last draw), `halfLengthPx` their half hull lengths.
 */
export function hitTest(
  xs: Float64Array,
  ys: Float64Array,
  halfLengthPx: Float64Array,
  n: number,
  x: number,
  y: number,
  radiusPx = HIT_RADIUS_PX,
): number {
  let best = -1;
  let bestD2 = Infinity;
  for (let i = 0; i < n; i++) {
    const dx = xs[i] - x;
    const dy = ys[i] - y;
    const d2 = dx * dx + dy * dy;
    const r = Math.max(radiusPx, halfLengthPx[i]);
    if (d2 <= r * r && d2 < bestD2) {
      best = i;
      bestD2 = d2;
    }
  }
  return best;
}
