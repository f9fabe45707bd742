/**
 * Wind and current arrows on the map, provider-neutral (no Leaflet, no google.maps): drawn at the
 * steered ship (ship 0 of the snapshot) from the wind and current it feels (the snapshot's
 * windKn/windFromDeg, currentKn/currentToDeg — present only in a run with an environment).
 *   - current: from the ship toward the set, longer for a stronger drift;
 *   - wind: pointing downwind, its head a little upwind of the ship (the wind comes from the
 *     tail's side), longer for a stronger wind.
 * Their lengths are in screen pixels (so they read the same at any zoom), turned into metres with
 * the Web-Mercator scale at the ship's latitude, and drawn as geographic polylines (shaft, then the
 * two barbs of the head) by the provider's ArrowDrawer. Redrawn per snapshot and on zoom.
 */
import { sphericalGeodesy } from '../geo/spherical';
import type { Geodesy, LatLngDeg } from '../geo/geodesy';
import type { ShipSnapshot, WorldSnapshot } from '../sim/ship';
import { metresPerPixel } from './hull';

export type ArrowKind = 'wind' | 'current';

export const ARROW_COLORS: Readonly<Record<ArrowKind, string>> = {
  wind: '#6a1b9a', // purple
  current: '#00838f', // teal
};

/** What a provider draws: one polyline per arrow kind (null hides it), and its zoom. */
export interface ArrowDrawer {
  setArrow(kind: ArrowKind, path: readonly LatLngDeg[] | null): void;
  zoom(): number;
}

const HEAD_PX = 10;
const HEAD_HALF_ANGLE_DEG = 28;
/** The wind arrow's head stops this far upwind of the ship. */
const WIND_GAP_PX = 22;

/** Arrow length for a current of `kn`, px (a visible minimum; 4 kn and more at full length). */
export function currentLengthPx(kn: number): number {
  return 28 + 24 * Math.min(kn, 4);
}

/** Arrow length for a wind of `kn`, px (50 kn and more at full length). */
export function windLengthPx(kn: number): number {
  return 28 + 2 * Math.min(kn, 50);
}

/** Shaft from `tail` to `tip`, then the head's two barbs: [tail, tip, barb, tip, barb]. */
function arrowPath(
  tail: LatLngDeg,
  towardDeg: number,
  lengthM: number,
  headM: number,
  g: Geodesy,
): LatLngDeg[] {
  const tip = g.computeOffset(tail, lengthM, towardDeg);
  const back = towardDeg + 180;
  return [
    tail,
    tip,
    g.computeOffset(tip, headM, back - HEAD_HALF_ANGLE_DEG),
    tip,
    g.computeOffset(tip, headM, back + HEAD_HALF_ANGLE_DEG),
  ];
}

/** The two arrows' paths at ship `s` for the map at `zoom` (null: nothing to show). */
export function environmentArrowPaths(
  s: ShipSnapshot,
  zoom: number,
  g: Geodesy = sphericalGeodesy,
): Record<ArrowKind, LatLngDeg[] | null> {
  const mpp = metresPerPixel(s.latDeg, zoom);
  const at = { lat: s.latDeg, lng: s.lngDeg };
  const head = HEAD_PX * mpp;
  const current =
    s.currentKn !== undefined && s.currentKn > 0.005 && s.currentToDeg !== undefined
      ? arrowPath(at, s.currentToDeg, currentLengthPx(s.currentKn) * mpp, head, g)
      : null;
  let wind: LatLngDeg[] | null = null;
  if (s.windKn !== undefined && s.windKn > 0.05 && s.windFromDeg !== undefined) {
    const len = windLengthPx(s.windKn) * mpp;
    const tail = g.computeOffset(at, WIND_GAP_PX * mpp + len, s.windFromDeg);
    wind = arrowPath(tail, s.windFromDeg + 180, len, head, g);
  }
  return { wind, current };
}

/** Keeps the provider's two arrows in step with the snapshots and the zoom. */
export class EnvironmentArrows {
  private last: ShipSnapshot | null = null;

  constructor(
    private readonly drawer: ArrowDrawer,
    private readonly geodesy: Geodesy = sphericalGeodesy,
  ) {}

  update(snapshot: WorldSnapshot): void {
    this.last = snapshot.ship(0) ?? null;
    this.redraw();
  }

  /** Redraws at the map's zoom now (call on zoom). */
  redraw(): void {
    const s = this.last;
    const paths = s
      ? environmentArrowPaths(s, this.drawer.zoom(), this.geodesy)
      : { wind: null, current: null };
    this.drawer.setArrow('wind', paths.wind);
    this.drawer.setArrow('current', paths.current);
  }

  clear(): void {
    this.last = null;
    this.redraw();
  }
}
