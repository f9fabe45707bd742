/**
 * Seeded traffic generator (pure): N ships in a rectangular area or along a lane, each on a route
 * across it, with length, breadth, speed and K′/T′ (or the KVLCC2 MMG preset) drawn from ranges.
 * The same spec (seed included) gives the same ships bit for bit: one Prng (prng.ts) drawn in a
 * fixed order, no other source of randomness.
 *
 * Area: each ship gets an entry point on one side of the rectangle, an exit point on another side,
 * and a turning point inside; its route is entry → turn → exit, and it starts at a random fraction
 * of that route (so the area is populated at t = 0), with the rest of the route as its waypoints.
 * Lane: two end points and a width. Each ship runs from one end to the other (both ways, unless
 * `oneWay`), keeping to the starboard half of the lane like a traffic separation scheme (the whole
 * width when one way), at a random lateral offset and a random start along it; its waypoint is the
 * far end at the same offset.
 * Rejection: a candidate whose hull at the start meets land (with a land index), whose waypoints
 * are on land, or that starts closer to an earlier ship than their hulls plus half their lengths,
 * is drawn again from the same Prng (at most MAX_TRIES per ship, then an error naming the region),
 * so the result stays deterministic. (Route legs crossing land are not checked.)
 * Units: SI and radians (the scenario layer converts from degrees and knots).
 */
import { distanceRad, EARTH_RADIUS_M, headingRad as bearingRad, offsetRad } from '../../geo/spherical';
import { KVLCC2 } from '../presets/kvlcc2';
import { ParameterError } from '../validation';
import { hullMeetsLand } from './grounding';
import type { LandIndex } from './landIndex';
import { Prng } from './prng';
import { degToRad, knToMps, radToDeg } from '../../units/units';
import { DEFAULT_MAX_RUDDER_DEG } from '../models/rudder';

export interface Range {
  readonly min: number;
  readonly max: number;
}

export interface LatLngRad {
  readonly latRad: number;
  readonly lngRad: number;
}

export type TrafficRegion =
  | {
      readonly kind: 'area';
      readonly southRad: number;
      readonly westRad: number;
      readonly northRad: number;
      /** East edge; may be less than west when the area spans the antimeridian. */
      readonly eastRad: number;
    }
  | {
      readonly kind: 'lane';
      readonly from: LatLngRad;
      readonly to: LatLngRad;
      readonly widthM: number;
      /** All ships from `from` to `to`, over the whole width (default: both ways, TSS-style halves). */
      readonly oneWay?: boolean;
    };

export interface TrafficSpec {
  readonly seed: number;
  readonly count: number;
  readonly region: TrafficRegion;
  /** "nomoto" (default: K′/T′ from the ranges) or "mmg" (the KVLCC2 preset, its own L and B). */
  readonly model?: 'nomoto' | 'mmg';
  readonly lengthM?: Range;
  /** L/B ratio. */
  readonly lengthToBreadth?: Range;
  readonly speedMps?: Range;
  readonly kPrime?: Range;
  readonly tPrime?: Range;
  readonly rudderRateRadPerS?: number;
  readonly rudderMaxRad?: number;
  /** Names are prefix + number, e.g. "T001". */
  readonly namePrefix?: string;
}

/** Defaults for every optional field of TrafficSpec (the one place they live). */
export const TRAFFIC_DEFAULTS = {
  model: 'nomoto' as const,
  lengthM: { min: 80, max: 300 },
  lengthToBreadth: { min: 5.5, max: 7.5 },
  speedMps: { min: knToMps(8), max: knToMps(16) },
  // merchant ships, Nomoto first order: K′ ≈ 1.5–3, T′ ≈ 1.5–4 (e.g. Clarke 2003's regressions)
  kPrime: { min: 1.5, max: 2.5 },
  tPrime: { min: 1.5, max: 3.0 },
  // IMO: 35° to 30° the other side in ≤ 28 s → ≥ 2.32 °/s
  rudderRateRadPerS: degToRad(2.5),
  rudderMaxRad: degToRad(DEFAULT_MAX_RUDDER_DEG),
  namePrefix: 'T',
};

/** Draws per ship before giving up on finding water. */
export const MAX_TRIES = 100;

export interface GeneratedShip {
  readonly name: string;
  readonly model:
    | { readonly type: 'nomoto'; readonly kPrime: number; readonly tPrime: number }
    | { readonly type: 'mmg'; readonly preset: 'KVLCC2' };
  readonly lengthM: number;
  readonly breadthM: number;
  readonly speedMps: number;
  readonly rudder: { readonly rateRadPerS: number; readonly maxRad: number };
  readonly start: { readonly latRad: number; readonly lngRad: number; readonly headingRad: number };
  /** The route after the start (route-following autopilot waypoints). */
  readonly waypoints: readonly LatLngRad[];
}

/** Generates the spec's ships. Throws ParameterError naming the field on a bad spec or no water. */
export function generateTraffic(spec: TrafficSpec, land: LandIndex | null = null): GeneratedShip[] {
  validate(spec);
  const rng = new Prng(spec.seed);
  const d = TRAFFIC_DEFAULTS;
  const model = spec.model ?? d.model;
  const lengthM = spec.lengthM ?? d.lengthM;
  const lb = spec.lengthToBreadth ?? d.lengthToBreadth;
  const speed = spec.speedMps ?? d.speedMps;
  const kP = spec.kPrime ?? d.kPrime;
  const tP = spec.tPrime ?? d.tPrime;
  const prefix = spec.namePrefix ?? d.namePrefix;
  const digits = String(spec.count).length;
  const ships: GeneratedShip[] = [];
  const maxL = model === 'mmg' ? KVLCC2.lengthM : lengthM.max;
  const placed = new Placed(separationM(maxL, maxL / lb.min, maxL, maxL / lb.min));
  for (let k = 0; k < spec.count; k++) {
    let ship: GeneratedShip | null = null;
    for (let tries = 0; tries < MAX_TRIES && !ship; tries++) {
      // a fixed order of draws per try: the same seed gives the same ships
      const L = model === 'mmg' ? KVLCC2.lengthM : rng.uniform(lengthM.min, lengthM.max);
      const B = model === 'mmg' ? KVLCC2.breadthM : L / rng.uniform(lb.min, lb.max);
      const u = rng.uniform(speed.min, speed.max);
      const m: GeneratedShip['model'] =
        model === 'mmg'
          ? { type: 'mmg', preset: 'KVLCC2' }
          : { type: 'nomoto', kPrime: rng.uniform(kP.min, kP.max), tPrime: rng.uniform(tP.min, tP.max) };
      const route = spec.region.kind === 'area' ? areaRoute(spec.region, rng) : laneRoute(spec.region, rng);
      const candidate: GeneratedShip = {
        name: prefix + String(k + 1).padStart(digits, '0'),
        model: m,
        lengthM: L,
        breadthM: B,
        speedMps: u,
        rudder: {
          rateRadPerS: spec.rudderRateRadPerS ?? d.rudderRateRadPerS,
          maxRad: spec.rudderMaxRad ?? d.rudderMaxRad,
        },
        start: route.start,
        waypoints: route.waypoints,
      };
      if ((!land || isClear(candidate, land)) && placed.isClear(candidate)) ship = candidate;
    }
    if (!ship)
      throw new ParameterError(
        'region',
        `no start on water and clear of the other ships found for ship ${k + 1} after ${MAX_TRIES} tries (is the area mostly land, or too small for the count?)`,
        spec.region.kind,
      );
    ships.push(ship);
    placed.add(ship);
  }
  return ships;
}

/**
 * Centre distance two ships must keep at the start: their hulls' bounding circles apart by half
 * their lengths (so no two generated ships start overlapping or touching).
 */
function separationM(l1: number, b1: number, l2: number, b2: number): number {
  return Math.hypot(l1 / 2, b1 / 2) + Math.hypot(l2 / 2, b2 / 2) + 0.5 * (l1 + l2);
}

/** Ships placed so far, binned by latitude/longitude cells at least one maximal separation wide. */
class Placed {
  private readonly cells = new Map<string, GeneratedShip[]>();
  private readonly cellRad: number;

  constructor(maxSeparationM: number) {
    this.cellRad = maxSeparationM / EARTH_RADIUS_M;
  }

  private key(latRad: number, lngRad: number, dLat: number, dLng: number): string {
    const row = Math.floor(latRad / this.cellRad) + dLat;
    // longitude cells widen with 1/cos(lat) so each is at least cellRad of arc wide
    const width = this.cellRad / Math.max(Math.cos(Math.min(Math.abs(latRad) + this.cellRad, 1.56)), 1e-3);
    const cols = Math.max(1, Math.floor((2 * Math.PI) / width));
    const col = (((Math.floor(((lngRad + Math.PI) / (2 * Math.PI)) * cols) + dLng) % cols) + cols) % cols;
    return `${row},${col},${cols}`;
  }

  isClear(s: GeneratedShip): boolean {
    const { latRad, lngRad } = s.start;
    for (let dLat = -1; dLat <= 1; dLat++)
      for (let dLng = -1; dLng <= 1; dLng++)
        for (const o of this.cells.get(this.key(latRad, lngRad, dLat, dLng)) ?? []) {
          const d = distanceRad(latRad, lngRad, o.start.latRad, o.start.lngRad);
          if (d < separationM(s.lengthM, s.breadthM, o.lengthM, o.breadthM)) return false;
        }
    return true;
  }

  add(s: GeneratedShip): void {
    const k = this.key(s.start.latRad, s.start.lngRad, 0, 0);
    const list = this.cells.get(k);
    if (list) list.push(s);
    else this.cells.set(k, [s]);
  }
}

function isClear(s: GeneratedShip, land: LandIndex): boolean {
  if (hullMeetsLand(land, s.start.latRad, s.start.lngRad, s.start.headingRad, s.lengthM, s.breadthM))
    return false;
  return s.waypoints.every((w) => !land.containsPoint(w.latRad, w.lngRad));
}

interface Route {
  start: { latRad: number; lngRad: number; headingRad: number };
  waypoints: LatLngRad[];
}

const scratch = new Float64Array(2);

function offset(p: LatLngRad, distanceM: number, headingRad: number): LatLngRad {
  offsetRad(p.latRad, p.lngRad, distanceM, Math.cos(headingRad), Math.sin(headingRad), scratch);
  return { latRad: scratch[0], lngRad: scratch[1] };
}

function bearing(a: LatLngRad, b: LatLngRad): number {
  return bearingRad(a.latRad, a.lngRad, b.latRad, b.lngRad);
}

function areaRoute(a: Extract<TrafficRegion, { kind: 'area' }>, rng: Prng): Route {
  const span = lngSpan(a.westRad, a.eastRad);
  const at = (fLat: number, fLng: number): LatLngRad => ({
    latRad: a.southRad + fLat * (a.northRad - a.southRad),
    lngRad: wrapPi(a.westRad + fLng * span),
  });
  // sides 0 south, 1 east, 2 north, 3 west; the exit is on another side
  const onSide = (side: number, f: number): LatLngRad =>
    side === 0 ? at(0, f) : side === 1 ? at(f, 1) : side === 2 ? at(1, f) : at(f, 0);
  const entrySide = rng.int(4);
  const exitSide = (entrySide + 1 + rng.int(3)) % 4;
  const entry = onSide(entrySide, rng.next());
  const exit = onSide(exitSide, rng.next());
  const turn = at(rng.next(), rng.next());
  // start at a fraction of the route's length (flat lengths in the area's plane are enough here)
  const cosLat = Math.cos(0.5 * (a.southRad + a.northRad));
  const flat = (p: LatLngRad, q: LatLngRad) =>
    Math.hypot(q.latRad - p.latRad, wrapPi(q.lngRad - p.lngRad) * cosLat);
  const l1 = flat(entry, turn);
  const l2 = flat(turn, exit);
  const s = rng.next() * (l1 + l2);
  let start: LatLngRad;
  let waypoints: LatLngRad[];
  if (s < l1 || l2 === 0) {
    start = lerp(entry, turn, l1 > 0 ? s / l1 : 0);
    waypoints = [turn, exit];
  } else {
    start = lerp(turn, exit, (s - l1) / l2);
    waypoints = [exit];
  }
  return { start: { ...start, headingRad: bearing(start, waypoints[0]) }, waypoints };
}

function laneRoute(l: Extract<TrafficRegion, { kind: 'lane' }>, rng: Prng): Route {
  const reverse = l.oneWay ? false : rng.next() < 0.5;
  const origin = reverse ? l.to : l.from;
  const dest = reverse ? l.from : l.to;
  // lateral offset to starboard of the direction of travel: the starboard half when both ways
  const lateral = l.oneWay ? (rng.next() - 0.5) * l.widthM : rng.next() * 0.5 * l.widthM;
  const f = rng.next();
  const lengthM = distance(origin, dest);
  const onAxis = offset(origin, f * lengthM, bearing(origin, dest));
  const start = offset(onAxis, lateral, bearing(onAxis, dest) + Math.PI / 2);
  const end = offset(dest, lateral, bearing(dest, origin) - Math.PI / 2);
  return { start: { ...start, headingRad: bearing(start, end) }, waypoints: [end] };
}

function distance(a: LatLngRad, b: LatLngRad): number {
  return distanceRad(a.latRad, a.lngRad, b.latRad, b.lngRad);
}

function lerp(p: LatLngRad, q: LatLngRad, f: number): LatLngRad {
  return {
    latRad: p.latRad + f * (q.latRad - p.latRad),
    lngRad: wrapPi(p.lngRad + f * wrapPi(q.lngRad - p.lngRad)),
  };
}

function lngSpan(west: number, east: number): number {
  return east >= west ? east - west : east + 2 * Math.PI - west;
}

function wrapPi(x: number): number {
  if (x > Math.PI || x <= -Math.PI) x -= 2 * Math.PI * Math.floor((x + Math.PI) / (2 * Math.PI));
  return x;
}

function checkRange(field: string, r: Range | undefined, lo: number, hi: number): void {
  if (!r) return;
  for (const [k, v] of [
    ['min', r.min],
    ['max', r.max],
  ] as const) {
    if (!Number.isFinite(v) || v < lo || v > hi)
      throw new ParameterError(`${field}.${k}`, `must be within [${lo}, ${hi}]`, v);
  }
  if (r.min > r.max) throw new ParameterError(`${field}.min`, `must be ≤ max (${r.max})`, r.min);
}

function validate(s: TrafficSpec): void {
  if (!Number.isInteger(s.seed)) throw new ParameterError('seed', 'must be an integer', s.seed);
  if (!Number.isInteger(s.count) || s.count < 1)
    throw new ParameterError('count', 'must be a whole number ≥ 1', s.count);
  checkRange('lengthM', s.lengthM, 1, 600);
  checkRange('lengthToBreadth', s.lengthToBreadth, 2, 20);
  checkRange('speedMps', s.speedMps, 0.01, knToMps(60));
  checkRange('kPrime', s.kPrime, 0.01, 20);
  checkRange('tPrime', s.tPrime, 0.01, 100);
  const r = s.region;
  if (r.kind === 'area') {
    if (!(r.northRad > r.southRad))
      throw new ParameterError('area.north', 'must be north of south', radToDeg(r.northRad));
    if (r.eastRad === r.westRad)
      throw new ParameterError('area.east', 'must differ from west', radToDeg(r.eastRad));
  } else {
    if (!(r.widthM >= 0)) throw new ParameterError('lane.widthM', 'must be ≥ 0', r.widthM);
    if (distance(r.from, r.to) < 1) throw new ParameterError('lane.to', 'must differ from lane.from', null);
  }
}
