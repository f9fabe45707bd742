/**
 * The object-per-point Trail as it was before its points moved into a Float64Array (git 921a594,
 * src/map/trail.ts), kept only as the oracle of trailStorage.test.ts: the typed storage must give
 * the same changes and the same points, bit for bit.
 */
import type { Geodesy, LatLngDeg } from '../../../src/geo/geodesy';
import { sphericalGeodesy } from '../../../src/geo/spherical';
import { angleDiffDeg, unwrapLngDeg, type TrailChange, type TrailOptions } from '../../../src/map/trail';

/** A trail point: its own (the tail is moved in place). */
interface MutablePoint {
  lat: number;
  lng: number;
}

export class ReferenceTrail {
  private readonly angleTolDeg: number;
  private readonly maxSegmentM: number;
  private readonly minSegmentM: number;
  private readonly maxVertices: number;
  private readonly nearLngDeg: number | undefined;
  private pts: MutablePoint[] = [];
  /** True when the last point is the moving tail (not a committed vertex). */
  private tail = false;
  private last: MutablePoint | null = null;
  private lastCourseDeg = 0;
  private readonly scratch: MutablePoint = { lat: 0, lng: 0 };

  constructor(
    opts: TrailOptions = {},
    private readonly geodesy: Geodesy = sphericalGeodesy,
  ) {
    this.angleTolDeg = opts.angleTolDeg ?? 1.5;
    this.maxSegmentM = opts.maxSegmentM ?? 2000;
    this.minSegmentM = opts.minSegmentM ?? 0.5;
    this.maxVertices = Math.max(8, opts.maxVertices ?? 2000);
    this.nearLngDeg = opts.nearLngDeg;
  }

  /**
   * The path to draw: committed vertices, then the tail. Do not mutate; the tail's object is
   * updated in place by later pushes (copy it to keep its position).
   */
  get points(): readonly LatLngDeg[] {
    return this.pts;
  }

  get length(): number {
    return this.pts.length;
  }

  /**
   * Moves the whole trail by the multiple of 360° that puts its latest point within 180° of
   * `refLngDeg` (the view's centre after the view jumped, e.g. a fit to ships across the
   * antimeridian): a trail drawn before the jump would otherwise sit 360° away from the ships,
   * land and markers drawn near the view. The shape is unchanged (still continuous). Returns true
   * when it moved: the caller redraws the trail whole (and the outline at its tail).
   */
  moveNear(refLngDeg: number): boolean {
    const tail = this.pts.at(-1);
    if (!tail) return false;
    const shift = unwrapLngDeg(tail.lng, refLngDeg) - tail.lng;
    // unwrapLngDeg gives a multiple of 360 up to rounding: snap it to a whole number of turns
    const k = Math.round(shift / 360);
    if (k === 0) return false;
    for (const p of this.pts) p.lng += k * 360;
    return true;
  }

  clear(): void {
    this.pts = [];
    this.tail = false;
    this.last = null;
  }

  /**
   * Adds the ship's current position. `courseDeg` is its course over ground; when omitted it is
   * taken from the bearing of the move since the previous push.
   */
  push(latDeg: number, lngDeg: number, courseDeg?: number): TrailChange {
    const prev = this.pts.length > 0 ? this.pts[this.pts.length - 1] : null;
    const ref = prev ? prev.lng : this.nearLngDeg;
    // The candidate point lives in a scratch object: a frame allocates only when a point is appended
    // (the moving tail is updated in place), not once per ship per frame.
    const p = this.scratch;
    p.lat = latDeg;
    p.lng = ref === undefined ? lngDeg : unwrapLngDeg(lngDeg, ref);
    if (!prev || !this.last) {
      const first = { lat: p.lat, lng: p.lng };
      this.pts.push(first);
      this.last = first;
      this.lastCourseDeg = courseDeg ?? 0;
      this.tail = false;
      return 'append';
    }
    const d = this.geodesy.computeDistanceBetween(this.last, p);
    if (d < this.minSegmentM) {
      if (!this.tail) return 'none';
      prev.lat = p.lat;
      prev.lng = p.lng;
      return 'tail';
    }
    let course = courseDeg;
    if (course === undefined) {
      const from = this.geodesy.computeDistanceBetween(prev, p) > 0 ? prev : this.last;
      course = this.geodesy.computeHeading(from, p);
    }
    const commit =
      Math.abs(angleDiffDeg(course, this.lastCourseDeg)) > this.angleTolDeg || d >= this.maxSegmentM;
    let change: TrailChange;
    let point: MutablePoint;
    if (this.tail) {
      // The tail is never the last committed vertex (`last`): moving it in place is safe.
      prev.lat = p.lat;
      prev.lng = p.lng;
      point = prev;
      change = 'tail';
    } else {
      point = { lat: p.lat, lng: p.lng };
      this.pts.push(point);
      change = 'append';
    }
    if (commit) {
      this.last = point;
      this.lastCourseDeg = course;
      this.tail = false;
      if (this.pts.length > this.maxVertices) {
        this.thinOlderHalf();
        change = 'rebuild';
      }
    } else {
      this.tail = true;
    }
    return change;
  }

  /** Drops every second vertex of the older half (keeps the first point). */
  private thinOlderHalf(): void {
    const half = Math.floor(this.pts.length / 2);
    const out: MutablePoint[] = [];
    for (let i = 0; i < half; i++) if (i % 2 === 0) out.push(this.pts[i]);
    for (let i = half; i < this.pts.length; i++) out.push(this.pts[i]);
    this.pts = out;
  }
}
