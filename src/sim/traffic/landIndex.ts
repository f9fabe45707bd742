/**
 * Land as a spatial index for grounding checks (pure: no fetch, no DOM). It takes decoded land
 * polygons — rings of [lngDeg, latDeg] as GeoJSON has them, already cut at the antimeridian (what
 * geo/coastline/landTopology.ts `landPolygons` makes from world-atlas land-10m: the page can build
 * this in its land worker, Node from node_modules) — and answers, fast:
 *   - is this point on land?          (`containsPoint`)
 *   - does this hull outline meet land? (`polygonMeetsLand`: an edge crossing, the hull inside
 *     land, or an island inside the hull)
 *
 * Structure: a regular lng/lat grid (cellRad, default 0.25°). Each cell lists the coast edges whose
 * bounding box touches it (CSR arrays), and knows whether its centre is on land (even-odd rule,
 * found once per grid row by sorting the row's centre-line crossings). A point's answer is its
 * cell centre's, flipped once per coast edge crossed on the way from the centre to the point
 * (a horizontal then a vertical leg, both inside the cell, so only the cell's edges matter).
 * Cells with no edges are all land or all water: one lookup.
 * Units: radians inside (x = longitude, y = latitude); degrees only in the input polygons.
 */
import { degToRad } from '../../units/units';

const TWO_PI = 2 * Math.PI;
const HALF_PI = Math.PI / 2;

/** A decoded land polygon: rings (exterior, then holes) of [lngDeg, latDeg] positions. */
export type LandPolygonDeg = readonly (readonly (readonly number[])[])[];

export const DEFAULT_LAND_CELL_DEG = 0.25;

/** A built LandIndex as typed arrays (LandIndex.toParts / fromParts). */
export interface LandIndexParts {
  readonly cellRad: number;
  readonly edges: Float64Array;
  readonly cellStart: Int32Array;
  readonly cellEdges: Int32Array;
  readonly centreLand: Uint8Array;
}

export class LandIndex {
  readonly cellRad: number;
  readonly cols: number;
  readonly rows: number;
  /** Coast edges: x1, y1, x2, y2 (radians) per edge. */
  private readonly edges: Float64Array;
  /** CSR: the edges of cell k are cellEdges[cellStart[k] … cellStart[k+1]). */
  private readonly cellStart: Int32Array;
  private readonly cellEdges: Int32Array;
  /** 1 where the cell's centre is on land. */
  private readonly centreLand: Uint8Array;

  constructor(polygons: readonly LandPolygonDeg[], cellDeg: number = DEFAULT_LAND_CELL_DEG) {
    if (!(cellDeg > 0 && cellDeg <= 10)) throw new RangeError(`cellDeg must be in (0, 10] (got ${cellDeg})`);
    this.cellRad = degToRad(cellDeg);
    this.cols = Math.ceil(TWO_PI / this.cellRad);
    this.rows = Math.ceil(Math.PI / this.cellRad);
    this.edges = flattenEdges(polygons);
    const nEdges = this.edges.length / 4;
    const nCells = this.cols * this.rows;
    // 1. count, 2. prefix sums, 3. fill — each edge goes into every cell its bounding box touches
    this.cellStart = new Int32Array(nCells + 1);
    for (let e = 0; e < nEdges; e++) this.forEdgeCells(e, (k) => this.cellStart[k + 1]++);
    for (let k = 0; k < nCells; k++) this.cellStart[k + 1] += this.cellStart[k];
    this.cellEdges = new Int32Array(this.cellStart[nCells]);
    const fill = this.cellStart.slice(0, nCells);
    for (let e = 0; e < nEdges; e++) this.forEdgeCells(e, (k) => (this.cellEdges[fill[k]++] = e));
    this.centreLand = this.centreStatus();
  }

  /** The built index as plain typed arrays (to hand it to another thread without rebuilding). */
  toParts(): LandIndexParts {
    return {
      cellRad: this.cellRad,
      edges: this.edges,
      cellStart: this.cellStart,
      cellEdges: this.cellEdges,
      centreLand: this.centreLand,
    };
  }

  /** The index from `toParts()` (no rebuild: the arrays are taken as they are). */
  static fromParts(p: LandIndexParts): LandIndex {
    const index = Object.create(LandIndex.prototype) as LandIndex;
    Object.assign(index, {
      ...p,
      cols: Math.ceil(TWO_PI / p.cellRad),
      rows: Math.ceil(Math.PI / p.cellRad),
    });
    return index;
  }

  get edgeCount(): number {
    return this.edges.length / 4;
  }

  /** True when the point (radians) is on land. Longitude any value (wrapped here). */
  containsPoint(latRad: number, lngRad: number): boolean {
    const x = wrapLng(lngRad);
    const k = this.cellOf(x, latRad);
    const start = this.cellStart[k];
    const end = this.cellStart[k + 1];
    let inside = this.centreLand[k] === 1;
    if (start === end) return inside;
    const col = k % this.cols;
    const row = (k - col) / this.cols;
    const xc = this.centreX(col);
    const yc = this.centreY(row);
    const ed = this.edges;
    for (let m = start; m < end; m++) {
      const e = 4 * this.cellEdges[m];
      const x1 = ed[e];
      const y1 = ed[e + 1];
      const x2 = ed[e + 2];
      const y2 = ed[e + 3];
      // horizontal leg (xc, yc) → (x, yc): the same half-open rule as the row's centre status
      if (y1 > yc !== y2 > yc) {
        const xi = x1 + ((yc - y1) * (x2 - x1)) / (y2 - y1);
        if (x >= xc ? xi >= xc && xi <= x : xi > x && xi < xc) inside = !inside;
      }
      // vertical leg (x, yc) → (x, y)
      if (x1 > x !== x2 > x) {
        const yi = y1 + ((x - x1) * (y2 - y1)) / (x2 - x1);
        if (latRad >= yc ? yi > yc && yi <= latRad : yi >= latRad && yi <= yc) inside = !inside;
      }
    }
    return inside;
  }

  /**
   * True when a simple polygon (n corners, flat x0, y0, x1, y1 … = lngRad, latRad; longitudes
   * continuous, e.g. unwrapped around the ship) meets land: an edge crosses the coast, the polygon
   * lies on land, or a piece of land (an islet) lies inside it. Handles the antimeridian.
   */
  polygonMeetsLand(corners: Float64Array, n: number): boolean {
    let minX = Infinity;
    let maxX = -Infinity;
    for (let k = 0; k < n; k++) {
      const x = corners[2 * k];
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
    }
    // a polygon reaching past ±180° is also tested shifted by ∓360° (land is cut at the meridian)
    if (this.meets(corners, n, 0)) return true;
    if (maxX > Math.PI && this.meets(corners, n, -TWO_PI)) return true;
    if (minX < -Math.PI && this.meets(corners, n, TWO_PI)) return true;
    return false;
  }

  private meets(c: Float64Array, n: number, dx: number): boolean {
    let minX = Infinity;
    let maxX = -Infinity;
    let minY = Infinity;
    let maxY = -Infinity;
    for (let k = 0; k < n; k++) {
      const x = c[2 * k] + dx;
      const y = c[2 * k + 1];
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
    if (maxX < -Math.PI || minX > Math.PI) return false;
    const c0 = this.colOf(Math.max(minX, -Math.PI));
    const c1 = this.colOf(Math.min(maxX, Math.PI));
    const r0 = this.rowOf(minY);
    const r1 = this.rowOf(maxY);
    const ed = this.edges;
    let anyEdges = false;
    for (let row = r0; row <= r1; row++) {
      for (let col = c0; col <= c1; col++) {
        const k = row * this.cols + col;
        const end = this.cellStart[k + 1];
        for (let m = this.cellStart[k]; m < end; m++) {
          anyEdges = true;
          const e = 4 * this.cellEdges[m];
          const x1 = ed[e];
          const y1 = ed[e + 1];
          const x2 = ed[e + 2];
          const y2 = ed[e + 3];
          if (x2 < minX && x1 < minX) continue;
          if (x2 > maxX && x1 > maxX) continue;
          if (y2 < minY && y1 < minY) continue;
          if (y2 > maxY && y1 > maxY) continue;
          for (let k2 = 0; k2 < n; k2++) {
            const k3 = (k2 + 1) % n;
            if (segmentsMeet(c[2 * k2] + dx, c[2 * k2 + 1], c[2 * k3] + dx, c[2 * k3 + 1], x1, y1, x2, y2))
              return true;
          }
          if (pointInPolygon(x1, y1, c, n, dx)) return true; // an islet inside the hull
        }
      }
    }
    // No crossing: the polygon is wholly on land or wholly on water — test one corner.
    if (!anyEdges) return this.centreLand[r0 * this.cols + c0] === 1;
    return this.containsPoint(c[1], c[0] + dx);
  }

  private colOf(x: number): number {
    const c = Math.floor((x + Math.PI) / this.cellRad);
    return c < 0 ? 0 : c >= this.cols ? this.cols - 1 : c;
  }

  private rowOf(y: number): number {
    const r = Math.floor((y + HALF_PI) / this.cellRad);
    return r < 0 ? 0 : r >= this.rows ? this.rows - 1 : r;
  }

  private cellOf(x: number, y: number): number {
    return this.rowOf(y) * this.cols + this.colOf(x);
  }

  private centreX(col: number): number {
    return -Math.PI + (col + 0.5) * this.cellRad;
  }

  private centreY(row: number): number {
    return -HALF_PI + (row + 0.5) * this.cellRad;
  }

  private forEdgeCells(e: number, f: (k: number) => void): void {
    const ed = this.edges;
    const x1 = ed[4 * e];
    const y1 = ed[4 * e + 1];
    const x2 = ed[4 * e + 2];
    const y2 = ed[4 * e + 3];
    const c0 = this.colOf(Math.min(x1, x2));
    const c1 = this.colOf(Math.max(x1, x2));
    const r0 = this.rowOf(Math.min(y1, y2));
    const r1 = this.rowOf(Math.max(y1, y2));
    for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) f(r * this.cols + c);
  }

  /** Land/water of every cell centre: per row, the parity of the centre line's crossings to the west. */
  private centreStatus(): Uint8Array {
    const out = new Uint8Array(this.cols * this.rows);
    const nEdges = this.edges.length / 4;
    const seen = new Int32Array(nEdges).fill(-1);
    const xs: number[] = [];
    const ed = this.edges;
    for (let row = 0; row < this.rows; row++) {
      const yc = this.centreY(row);
      xs.length = 0;
      for (let col = 0; col < this.cols; col++) {
        const k = row * this.cols + col;
        for (let m = this.cellStart[k]; m < this.cellStart[k + 1]; m++) {
          const e = this.cellEdges[m];
          if (seen[e] === row) continue;
          seen[e] = row;
          const y1 = ed[4 * e + 1];
          const y2 = ed[4 * e + 3];
          if (y1 > yc !== y2 > yc) {
            const x1 = ed[4 * e];
            xs.push(x1 + ((yc - y1) * (ed[4 * e + 2] - x1)) / (y2 - y1));
          }
        }
      }
      if (xs.length === 0) continue;
      xs.sort((a, b) => a - b);
      let m = 0;
      let inside = false;
      for (let col = 0; col < this.cols; col++) {
        const xc = this.centreX(col);
        while (m < xs.length && xs[m] < xc) {
          inside = !inside;
          m++;
        }
        if (inside) out[row * this.cols + col] = 1;
      }
    }
    return out;
  }
}

function wrapLng(x: number): number {
  if (x > Math.PI || x <= -Math.PI) x -= TWO_PI * Math.floor((x + Math.PI) / TWO_PI);
  return x;
}

/** Every ring edge as x1, y1, x2, y2 in radians (zero-length edges dropped). */
function flattenEdges(polygons: readonly LandPolygonDeg[]): Float64Array {
  let count = 0;
  for (const p of polygons) for (const r of p) count += r.length;
  const out = new Float64Array(4 * count);
  let n = 0;
  for (const p of polygons)
    for (const ring of p) {
      const len = ring.length;
      if (len < 2) continue;
      // GeoJSON rings repeat the first position at the end; close the ring if a source does not
      const closed = ring[0][0] === ring[len - 1][0] && ring[0][1] === ring[len - 1][1];
      const last = closed ? len - 1 : len;
      for (let i = 0; i < last; i++) {
        const a = ring[i];
        const b = ring[(i + 1) % len];
        if (a[0] === b[0] && a[1] === b[1]) continue;
        out[n++] = degToRad(a[0]);
        out[n++] = degToRad(a[1]);
        out[n++] = degToRad(b[0]);
        out[n++] = degToRad(b[1]);
      }
    }
  return out.slice(0, n);
}

function orient(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

function onSegment(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  return Math.min(ax, bx) <= px && px <= Math.max(ax, bx) && Math.min(ay, by) <= py && py <= Math.max(ay, by);
}

/** True when segments AB and CD intersect or touch. */
export function segmentsMeet(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  cx: number,
  cy: number,
  dx: number,
  dy: number,
): boolean {
  const d1 = orient(cx, cy, dx, dy, ax, ay);
  const d2 = orient(cx, cy, dx, dy, bx, by);
  const d3 = orient(ax, ay, bx, by, cx, cy);
  const d4 = orient(ax, ay, bx, by, dx, dy);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 === 0 && onSegment(cx, cy, dx, dy, ax, ay)) return true;
  if (d2 === 0 && onSegment(cx, cy, dx, dy, bx, by)) return true;
  if (d3 === 0 && onSegment(ax, ay, bx, by, cx, cy)) return true;
  if (d4 === 0 && onSegment(ax, ay, bx, by, dx, dy)) return true;
  return false;
}

/** Even-odd point in a polygon of n corners (flat x/y, x shifted by dx). */
function pointInPolygon(px: number, py: number, c: Float64Array, n: number, dx: number): boolean {
  let inside = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = c[2 * i] + dx;
    const yi = c[2 * i + 1];
    const xj = c[2 * j] + dx;
    const yj = c[2 * j + 1];
    if (yi > py !== yj > py && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
