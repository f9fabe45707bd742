/**
 * Spherical land polygons (Natural Earth via world-atlas, d3 winding) → planar lng/lat polygons
 * that Leaflet can draw: cut at the antimeridian and rewound, so nothing renders inverted or as a
 * band across the map. Pure (d3-geo only, no DOM), so it runs in Node tests and could run in a worker.
 *
 * 1. Rewind: a polygon whose spherical area exceeds 2π sr (half the sphere) is wound the wrong way
 *    (a few tiny land-10m islands); its rings are reversed, so d3 sees the small island, not the
 *    rest of the world.
 * 2. Cut: each polygon is streamed through an equirectangular projection of scale 180/π (so x = λ°,
 *    y = −φ°) with no resampling; d3-geo's antimeridian pre-clip splits rings that cross ±180° and
 *    closes them along the cut (and around a pole, e.g. Antarctica).
 * 3. Regroup: the clipped rings come out together; exteriors and holes are told apart by their
 *    planar winding (d3 keeps exteriors clockwise in lng/lat) and each hole is given to the
 *    exterior that contains it.
 * Units: degrees, [lng, lat] positions as in GeoJSON.
 */
import { geoArea, geoEquirectangular, geoStream, type GeoStream } from 'd3-geo';
import type { Polygon as GeoJsonPolygon, MultiPolygon } from 'geojson';
import { radToDeg } from '../../units/units';

export type Ring = [number, number][];
export type PlanarPolygon = Ring[];

/** Planar shoelace area of a lng/lat ring (positive = counter-clockwise with y up). */
export function ringArea(ring: readonly (readonly number[])[]): number {
  let a = 0;
  for (let i = 0, n = ring.length, j = n - 1; i < n; j = i++) {
    a += (ring[j][0] - ring[i][0]) * (ring[j][1] + ring[i][1]);
  }
  return a / 2;
}

/** Even-odd point-in-ring test in the plane. */
export function ringContains(ring: readonly (readonly number[])[], x: number, y: number): boolean {
  let inside = false;
  for (let i = 0, n = ring.length, j = n - 1; i < n; j = i++) {
    const xi = ring[i][0];
    const yi = ring[i][1];
    const xj = ring[j][0];
    const yj = ring[j][1];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Reverses every ring of a spherical polygon whose area is more than half the sphere. */
export function rewindSpherical(rings: number[][][]): number[][][] {
  const area = geoArea({ type: 'Polygon', coordinates: rings });
  return area > 2 * Math.PI ? rings.map((r) => r.slice().reverse()) : rings;
}

const projection = geoEquirectangular().scale(radToDeg(1)).translate([0, 0]).precision(0);

/** Cuts one spherical polygon (rings of [lng, lat]) at the antimeridian; returns planar polygons. */
export function cutPolygon(rings: number[][][]): PlanarPolygon[] {
  const out: Ring[] = [];
  let ring: Ring | null = null;
  const sink: GeoStream = {
    point(x: number, y: number) {
      ring?.push([x, y === 0 ? 0 : -y]);
    },
    lineStart() {
      ring = [];
    },
    lineEnd() {
      if (ring && ring.length >= 3) {
        const [fx, fy] = ring[0];
        const [lx, ly] = ring[ring.length - 1];
        if (fx !== lx || fy !== ly) ring.push([fx, fy]);
        if (ring.length >= 4) out.push(ring);
      }
      ring = null;
    },
    polygonStart() {},
    polygonEnd() {},
    sphere() {},
  };
  const stream = projection.stream(sink);
  const geom: GeoJsonPolygon = { type: 'Polygon', coordinates: rewindSpherical(rings) };
  geoStream(geom, stream);
  return regroup(out);
}

/** Exteriors are clockwise (negative area) in lng/lat after the cut; holes go to their container. */
function regroup(rings: Ring[]): PlanarPolygon[] {
  const exteriors: PlanarPolygon[] = [];
  const holes: Ring[] = [];
  for (const r of rings) {
    if (ringArea(r) < 0) exteriors.push([r]);
    else holes.push(r);
  }
  if (exteriors.length === 0) {
    // Degenerate winding (should not happen with d3 output): treat every ring as an exterior.
    return holes.map((h) => [h]);
  }
  for (const h of holes) {
    const [x, y] = h[0];
    const owner = exteriors.find((p) => ringContains(p[0], x, y)) ?? null;
    if (owner) owner.push(h);
    else exteriors.push([h]);
  }
  return exteriors;
}

/** Cuts every polygon of a (Multi)Polygon geometry. */
export function cutGeometry(geom: GeoJsonPolygon | MultiPolygon): PlanarPolygon[] {
  const polys = geom.type === 'Polygon' ? [geom.coordinates] : geom.coordinates;
  const out: PlanarPolygon[] = [];
  for (const p of polys) for (const q of cutPolygon(p)) out.push(q);
  return out;
}

/** Longitude extent [min, max] of a planar polygon's exterior, degrees. */
export function lngExtent(poly: PlanarPolygon): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (const [x] of poly[0]) {
    if (x < min) min = x;
    if (x > max) max = x;
  }
  return [min, max];
}

/** True for an edge the cut made: along the antimeridian (x = ±180°) or along a pole (|y| = 90°). */
function isCutEdge(a: readonly number[], b: readonly number[]): boolean {
  const onMeridian = (p: readonly number[]) => Math.abs(Math.abs(p[0]) - 180) < 1e-9;
  const onPole = (p: readonly number[]) => Math.abs(Math.abs(p[1]) - 90) < 1e-6;
  return (onMeridian(a) && onMeridian(b)) || (onPole(a) && onPole(b));
}

/** True when some edge of the polygon lies on the cut (so its outline must not be stroked whole). */
export function touchesCut(poly: PlanarPolygon): boolean {
  return poly.some((ring) => ring.some((p, i) => i > 0 && isCutEdge(ring[i - 1], p)));
}

/**
 * The real coastline of a polygon: its rings split into runs that leave out the edges the cut made,
 * so the cut is not drawn as a coast along 180° (or along the pole).
 */
export function coastlineRuns(poly: PlanarPolygon): Ring[] {
  const runs: Ring[] = [];
  for (const ring of poly) {
    let run: Ring = [];
    for (let i = 1; i < ring.length; i++) {
      if (isCutEdge(ring[i - 1], ring[i])) {
        if (run.length >= 2) runs.push(run);
        run = [];
        continue;
      }
      if (run.length === 0) run.push(ring[i - 1]);
      run.push(ring[i]);
    }
    if (run.length >= 2) runs.push(run);
  }
  return runs;
}

/**
 * Copies of the polygons near the antimeridian shifted by ±360°, so a view centred on 180° shows
 * land on both sides: polygons reaching west of −90° are repeated at +360°, those reaching east
 * of +90° at −360°.
 */
export function wrapCopies(polys: readonly PlanarPolygon[]): PlanarPolygon[] {
  const out: PlanarPolygon[] = [];
  const shift = (p: PlanarPolygon, dx: number): PlanarPolygon =>
    p.map((r) => r.map(([x, y]) => [x + dx, y] as [number, number]));
  for (const p of polys) {
    const [min, max] = lngExtent(p);
    if (min < -90) out.push(shift(p, 360));
    if (max > 90) out.push(shift(p, -360));
  }
  return out;
}
