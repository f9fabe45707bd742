/** Encounters on a flat sea for the avoidance tests: ships as plane points (m, north/east) moving at constant velocity. */
import {
  ACTION_STEER,
  AvoidanceDecider,
  AvoidanceDecision,
  AvoidanceState,
  EVENT_NONE,
  LookoutPicture,
  type AvoidanceSettings,
  type Coastline,
} from '../../../../src/sim/avoidance';
import { cpaTcpa } from '../../../../src/sim/traffic/cpa';
import { wrapRadPi } from '../../../../src/units/units';

export interface PlaneShip {
  n: number;
  e: number;
  courseRad: number;
  speedMps: number;
}

/** The picture ship `own` sees (own ship at lat/lng 0, headings = courses). */
export function pictureOf(
  ships: readonly PlaneShip[],
  own: number,
  pic = new LookoutPicture(),
): LookoutPicture {
  const o = ships[own];
  pic.setOwn(0, 0, o.speedMps * Math.cos(o.courseRad), o.speedMps * Math.sin(o.courseRad), o.courseRad);
  ships.forEach((t, j) => {
    if (j === own) return;
    pic.addTarget(
      j,
      t.n - o.n,
      t.e - o.e,
      t.speedMps * Math.cos(t.courseRad),
      t.speedMps * Math.sin(t.courseRad),
      t.courseRad,
    );
  });
  return pic;
}

const ct = new Float64Array(2);

/** CPA (m) and TCPA (s) of ship b seen from ship a, both at the given velocities. */
export function cpaOf(a: PlaneShip, b: PlaneShip): { cpaM: number; tcpaS: number } {
  cpaTcpa(
    b.n - a.n,
    b.e - a.e,
    b.speedMps * Math.cos(b.courseRad) - a.speedMps * Math.cos(a.courseRad),
    b.speedMps * Math.sin(b.courseRad) - a.speedMps * Math.sin(a.courseRad),
    ct,
  );
  return { cpaM: ct[0], tcpaS: ct[1] };
}

/** The CPA a decision's velocity gives against `target`, counted as the decider counts it: Infinity when past or beyond the horizon. */
export function cpaWithin(own: PlaneShip, target: PlaneShip, horizonS: number): number {
  const r = cpaOf(own, target);
  return r.tcpaS > 0 && r.tcpaS <= horizonS ? r.cpaM : Infinity;
}

/** How close `target` comes within the horizon (the decider's measure for candidates): her CPA, her range at the horizon when the CPA lies beyond it, Infinity when opening. */
export function closestWithin(own: PlaneShip, target: PlaneShip, horizonS: number): number {
  const r = cpaOf(own, target);
  if (!(r.tcpaS > 0)) return Infinity;
  if (r.tcpaS <= horizonS) return r.cpaM;
  const t = horizonS;
  const dN =
    target.n +
    target.speedMps * Math.cos(target.courseRad) * t -
    (own.n + own.speedMps * Math.cos(own.courseRad) * t);
  const dE =
    target.e +
    target.speedMps * Math.sin(target.courseRad) * t -
    (own.e + own.speedMps * Math.sin(own.courseRad) * t);
  return Math.hypot(dN, dE);
}

/** Ship `own` flown at the decision's course and speed (or as she was when it keeps). */
export function after(ship: PlaneShip, d: AvoidanceDecision): PlaneShip {
  return d.action === ACTION_STEER ? { ...ship, courseRad: d.courseRad, speedMps: d.speedMps } : ship;
}

/** The alteration a decision makes, rad (positive to starboard). */
export const alteration = (d: AvoidanceDecision, baseCourseRad: number): number =>
  wrapRadPi(d.courseRad - baseCourseRad);

/** One decision of ship `own` in a fresh or given state. */
export function decideOnce(
  ships: readonly PlaneShip[],
  own: number,
  s: AvoidanceSettings,
  opts: {
    state?: AvoidanceState;
    tS?: number;
    coast?: Coastline | null;
    decider?: AvoidanceDecider;
    /** Her route/ordered course and speed; default: the course and speed she has. */
    baseCourseRad?: number;
    baseSpeedMps?: number;
  } = {},
): AvoidanceDecision {
  const state = opts.state ?? new AvoidanceState();
  if (state.count < ships.length) state.resize(ships.length);
  const out = new AvoidanceDecision();
  const o = ships[own];
  (opts.decider ?? new AvoidanceDecider()).decide(
    own,
    pictureOf(ships, own),
    opts.baseCourseRad ?? o.courseRad,
    opts.baseSpeedMps ?? o.speedMps,
    opts.tS ?? 0,
    s,
    state,
    opts.coast ?? null,
    out,
  );
  return out;
}

export interface RunEvent {
  tS: number;
  ship: number;
  event: number;
  other: number;
  cpaM: number;
  tcpaS: number;
  courseRad: number;
  speedMps: number;
}

/**
 * A run on a flat sea: ships with `avoids[i]` decide every `checkS`, the others hold course and
 * speed; a ship takes her ordered velocity at once (no turning dynamics: this tests the decisions).
 */
export function run(
  start: readonly PlaneShip[],
  avoids: readonly boolean[],
  s: AvoidanceSettings,
  durationS: number,
  checkS = 10,
): { events: RunEvent[]; minSeparationM: number[][]; ships: PlaneShip[] } {
  const base = start.map((p) => ({ ...p }));
  const ships = start.map((p) => ({ ...p }));
  const state = new AvoidanceState();
  state.resize(ships.length);
  const decider = new AvoidanceDecider();
  const pic = new LookoutPicture();
  const out = new AvoidanceDecision();
  const events: RunEvent[] = [];
  const n = ships.length;
  const minSep = ships.map(() => ships.map(() => Infinity));
  for (let t = 0; t <= durationS; t += checkS) {
    for (let a = 0; a < n; a++)
      for (let b = 0; b < n; b++) {
        const d = Math.hypot(ships[a].n - ships[b].n, ships[a].e - ships[b].e);
        if (a !== b && d < minSep[a][b]) minSep[a][b] = d;
      }
    const orders = ships.map((p, i) => {
      if (!avoids[i]) return { courseRad: p.courseRad, speedMps: p.speedMps };
      decider.decide(
        i,
        pictureOf(ships, i, pic),
        base[i].courseRad,
        base[i].speedMps,
        t,
        s,
        state,
        null,
        out,
      );
      if (out.event !== EVENT_NONE) {
        events.push({
          tS: t,
          ship: i,
          event: out.event,
          other: out.other,
          cpaM: out.cpaM,
          tcpaS: out.tcpaS,
          courseRad: out.courseRad,
          speedMps: out.speedMps,
        });
      }
      return { courseRad: out.courseRad, speedMps: out.speedMps };
    });
    ships.forEach((p, i) => {
      p.courseRad = orders[i].courseRad;
      p.speedMps = orders[i].speedMps;
      p.n += p.speedMps * Math.cos(p.courseRad) * checkS;
      p.e += p.speedMps * Math.sin(p.courseRad) * checkS;
    });
  }
  return { events, minSeparationM: minSep, ships };
}
