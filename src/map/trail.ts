/**
 * Trail decimation (pure): which of a ship's per-frame positions become polyline vertices.
 *
 * A vertex is committed only when the course has turned by more than `angleTolDeg` since the last
 * committed vertex, or the ship has sailed more than `maxSegmentM` from it. The latest position is
 * always kept as a moving tail (the last point of the path, replaced in place every frame), so the
 * drawn trail reaches the ship. When the path grows over `maxVertices`, the older half is thinned
 * (every second vertex dropped; the first point is kept), so the count stays bounded over hours.
 *
 * Chord error of a turn of radius R with tolerance θ: R·(1 − cos(θ/2)) ≈ 8.6e-5·R for θ = 1.5°.
 *
 * Storage is one Float64Array of interleaved lat/lng (grown by doubling up to the bound), not an
 * object per point: over hours a trail holds thousands of vertices per ship, and an object of two
 * boxed doubles per vertex is what made the page's JS heap grow with the run.
 *
 * Longitudes are stored continuous (unwrapped: each point within 180° of the previous one), so a
 * track across the antimeridian is one unbroken line; LatLng consumers that wrap (Google) do not care.
 *
 * A ship that passes over a pole comes back down on the far meridian, 180° of longitude away: a
 * straight segment between the two sides would be drawn across the map. So the trail goes up to
 * the pole on her meridian, and from the pole down the far one: two vertices on the pole (latitude
 * ±90°) between the sides, and the segment joining them — along the pole, which on a Mercator map is
 * the top or bottom edge — is a gap the drawers leave out (`poleGapAfter`). Thinning keeps them.
 *
 * Units: degrees for lat/lng/course, metres for distances.
 */
import type { Geodesy, LatLngDeg } from '../geo/geodesy';
import { sphericalGeodesy } from '../geo/spherical';

export interface TrailOptions {
  /** Course change since the last vertex that commits a new one, degrees (default 1.5). */
  readonly angleTolDeg?: number;
  /** Distance from the last vertex that commits a new one, metres (default 2000). */
  readonly maxSegmentM?: number;
  /** Moves shorter than this from the last vertex never commit one, metres (default 0.5). */
  readonly minSegmentM?: number;
  /** Bound on the number of points of the path (default 2000). */
  readonly maxVertices?: number;
  /** Longitude near which the first point is placed (±k·360°), e.g. the map's centre. */
  readonly nearLngDeg?: number;
}

/**
 * What changed in the path by one push, so a view can patch its polyline cheaply:
 * 'none' nothing; 'tail' the last point was replaced; 'append' one point was added at the end;
 * 'rebuild' the path was thinned — redraw it whole.
 */
export type TrailChange = 'none' | 'tail' | 'append' | 'rebuild';

/** A trail's path as its drawers read it: points by index (0 the oldest), no object per point. */
export interface TrailPath {
  /** Number of points: committed vertices, then the moving tail when there is one. */
  readonly length: number;
  latDegAt(i: number): number;
  lngDegAt(i: number): number;
}

/** Signed smallest difference a − b of two angles, degrees in (−180, 180]. */
export function angleDiffDeg(a: number, b: number): number {
  let d = (a - b) % 360;
  if (d > 180) d -= 360;
  else if (d <= -180) d += 360;
  return d;
}

/** `lngDeg` shifted by a multiple of 360° to lie within 180° of `refLngDeg`. */
export function unwrapLngDeg(lngDeg: number, refLngDeg: number): number {
  return refLngDeg + angleDiffDeg(lngDeg, refLngDeg);
}

/**
 * Whether the segment from point `i` to point `i + 1` of `path` runs along a pole (both points on
 * the same pole: a ship passing over it) — drawers leave it out.
 */
export function poleGapAfter(path: TrailPath, i: number): boolean {
  const lat = path.latDegAt(i);
  return (lat === 90 || lat === -90) && i + 1 < path.length && path.latDegAt(i + 1) === lat;
}

/**
 * Whether a move from (latA, lngA) to (latB, lngB), the latter unwrapped to within 180° of the
 * former, went round a pole rather than across the map: more than a quarter turn of longitude in
 * one move (a frame's move away from the poles changes the longitude by a tiny fraction of that),
 * with both ends on the same side of the equator.
 */
function passedPole(latA: number, lngA: number, latB: number, lngB: number): boolean {
  return Math.abs(lngB - lngA) > 90 && latA * latB > 0;
}

/** Points the storage starts with (it doubles as the trail grows, up to the bound). */
const INITIAL_CAPACITY = 64;

export class Trail implements TrailPath {
  private readonly angleTolDeg: number;
  private readonly maxVertices: number;
  private readonly maxSegmentM: number;
  private readonly minSegmentM: number;
  private readonly nearLngDeg: number | undefined;
  /** Interleaved lat, lng (degrees) of the path's points. */
  private xy: Float64Array;
  private n = 0;
  /** True when the last point is the moving tail (not a committed vertex). */
  private tail = false;
  /** Index of the last committed vertex, −1 before the first point. */
  private lastIdx = -1;
  private lastCourseDeg = 0;
  // Scratch points for the geodesy calls and for lastPoint(): a frame allocates nothing.
  private readonly cand = { lat: 0, lng: 0 };
  private readonly from = { lat: 0, lng: 0 };
  private readonly end = { lat: 0, lng: 0 };

  constructor(
    opts: TrailOptions = {},
    private readonly geodesy: Geodesy = sphericalGeodesy,
  ) {
    this.angleTolDeg = opts.angleTolDeg ?? 1.5;
    this.maxSegmentM = opts.maxSegmentM ?? 2000;
    this.minSegmentM = opts.minSegmentM ?? 0.5;
    this.maxVertices = Math.max(8, opts.maxVertices ?? 2000);
    this.nearLngDeg = opts.nearLngDeg;
    this.xy = new Float64Array(2 * Math.min(INITIAL_CAPACITY, this.maxVertices + 1));
  }

  get length(): number {
    return this.n;
  }

  /** Points the storage holds room for (it grows by doubling, never past the bound + 1). */
  get capacity(): number {
    return this.xy.length / 2;
  }

  latDegAt(i: number): number {
    return this.xy[2 * i];
  }

  lngDegAt(i: number): number {
    return this.xy[2 * i + 1];
  }

  /** Point `i` as a new object (tests, rare rebuilds; drawers on the hot path read by index). */
  pointAt(i: number): LatLngDeg {
    return { lat: this.xy[2 * i], lng: this.xy[2 * i + 1] };
  }

  /** Every point as new objects, oldest first. */
  toArray(): LatLngDeg[] {
    const out: LatLngDeg[] = [];
    for (let i = 0; i < this.n; i++) out.push(this.pointAt(i));
    return out;
  }

  /**
   * The latest point (the ship's drawn position), in an object of the trail's own that the next
   * call overwrites: read it at once, copy it to keep it. Null while empty.
   */
  lastPoint(): LatLngDeg | null {
    if (this.n === 0) return null;
    return this.read(this.n - 1, this.end);
  }

  /**
   * Moves the whole trail by the multiple of 360° that puts its latest point within 180° of
   * `refLngDeg` (the view's centre after the view jumped, e.g. a fit to ships across the
   * antimeridian): a trail drawn before the jump would otherwise sit 360° away from the ships,
   * land and markers drawn near the view. The shape is unchanged (still continuous). Returns true
   * when it moved: the caller redraws the trail whole (and the outline at its tail).
   */
  moveNear(refLngDeg: number): boolean {
    if (this.n === 0) return false;
    const tailLng = this.lngDegAt(this.n - 1);
    const shift = unwrapLngDeg(tailLng, refLngDeg) - tailLng;
    // unwrapLngDeg gives a multiple of 360 up to rounding: snap it to a whole number of turns
    const k = Math.round(shift / 360);
    if (k === 0) return false;
    for (let i = 0; i < this.n; i++) this.xy[2 * i + 1] += k * 360;
    return true;
  }

  clear(): void {
    this.n = 0;
    this.tail = false;
    this.lastIdx = -1;
  }

  /**
   * Adds the ship's current position. `courseDeg` is its course over ground; when omitted it is
   * taken from the bearing of the move since the previous push.
   */
  push(latDeg: number, lngDeg: number, courseDeg?: number): TrailChange {
    const ref = this.n > 0 ? this.lngDegAt(this.n - 1) : this.nearLngDeg;
    const p = this.cand;
    p.lat = latDeg;
    p.lng = ref === undefined ? lngDeg : unwrapLngDeg(lngDeg, ref);
    if (this.n === 0) {
      this.append(p);
      this.lastIdx = 0;
      this.lastCourseDeg = courseDeg ?? 0;
      this.tail = false;
      return 'append';
    }
    const prevLat = this.latDegAt(this.n - 1);
    const prevLng = this.lngDegAt(this.n - 1);
    if (passedPole(prevLat, prevLng, p.lat, p.lng)) return this.overPole(prevLat, prevLng, p, courseDeg);
    const last = this.read(this.lastIdx, this.from);
    const d = this.geodesy.computeDistanceBetween(last, p);
    if (d < this.minSegmentM) {
      if (!this.tail) return 'none';
      this.write(this.n - 1, p);
      return 'tail';
    }
    let course = courseDeg;
    if (course === undefined) {
      const prev = this.read(this.n - 1, this.end);
      const from = this.geodesy.computeDistanceBetween(prev, p) > 0 ? prev : last;
      course = this.geodesy.computeHeading(from, p);
    }
    const commit =
      Math.abs(angleDiffDeg(course, this.lastCourseDeg)) > this.angleTolDeg || d >= this.maxSegmentM;
    let change: TrailChange;
    if (this.tail) {
      // The tail is never the last committed vertex: moving it in place is safe.
      this.write(this.n - 1, p);
      change = 'tail';
    } else {
      this.append(p);
      change = 'append';
    }
    if (commit) {
      this.lastIdx = this.n - 1;
      this.lastCourseDeg = course;
      this.tail = false;
      if (this.n > this.maxVertices) {
        this.thinOlderHalf();
        change = 'rebuild';
      }
    } else {
      this.tail = true;
    }
    return change;
  }

  /**
   * The ship went over the pole since the last point: that point is kept (a vertex), the trail
   * goes up to the pole on its meridian, over the gap along the pole, down the far meridian to
   * `p`, which becomes the last vertex. The drawers draw it whole.
   */
  private overPole(prevLat: number, prevLng: number, p: LatLngDeg, courseDeg?: number): TrailChange {
    const poleLat = prevLat > 0 ? 90 : -90;
    const pLat = p.lat;
    const pLng = p.lng;
    this.cand.lat = poleLat;
    this.cand.lng = prevLng;
    this.append(this.cand);
    this.cand.lng = pLng;
    this.append(this.cand);
    this.cand.lat = pLat;
    this.append(this.cand);
    this.lastIdx = this.n - 1;
    // Past the pole the course is the great circle's going on (south from the north pole).
    this.lastCourseDeg = courseDeg ?? (poleLat > 0 ? 180 : 0);
    this.tail = false;
    if (this.n > this.maxVertices) this.thinOlderHalf();
    return 'rebuild';
  }

  private read(i: number, out: { lat: number; lng: number }): LatLngDeg {
    out.lat = this.xy[2 * i];
    out.lng = this.xy[2 * i + 1];
    return out;
  }

  private write(i: number, p: LatLngDeg): void {
    this.xy[2 * i] = p.lat;
    this.xy[2 * i + 1] = p.lng;
  }

  private append(p: LatLngDeg): void {
    if (2 * (this.n + 1) > this.xy.length) {
      // Never past the bound: the path holds at most maxVertices + 1 points (thinned on commit).
      const grown = new Float64Array(2 * Math.min(2 * (this.xy.length / 2), this.maxVertices + 1));
      grown.set(this.xy);
      this.xy = grown;
    }
    this.write(this.n++, p);
  }

  /** Drops every second vertex of the older half (keeps the first point), in place. */
  private thinOlderHalf(): void {
    const half = Math.floor(this.n / 2);
    let k = 0;
    for (let i = 0; i < this.n; i++) {
      // A vertex on a pole is one end of a pole crossing: both ends stay, or the gap would go.
      const onPole = Math.abs(this.xy[2 * i]) === 90;
      if (i < half && i % 2 !== 0 && !onPole) continue;
      this.xy[2 * k] = this.xy[2 * i];
      this.xy[2 * k + 1] = this.xy[2 * i + 1];
      k++;
    }
    this.n = k;
    // The last committed vertex is the last point (thinning follows a commit).
    this.lastIdx = k - 1;
  }
}
