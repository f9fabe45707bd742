/** Encounters in a World for the avoidance system's tests: Nomoto ships under heading or route pilots. */
import { attachAutopilot } from '../../../../src/sim/autopilot/index';
import { DEFAULT_AVOIDANCE, type AvoidanceSettings } from '../../../../src/sim/avoidance/settings';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import { World } from '../../../../src/sim/world/world';
import { EARTH_RADIUS_M, distanceRad, offsetRad } from '../../../../src/geo/spherical';
import { degToRad, knToMps, radToDeg, wrapDeg180 } from '../../../../src/units/units';

export interface TestShip {
  /** Start, m north and east of the meeting point. */
  n: number;
  e: number;
  headingDeg: number;
  speedKn?: number;
  /** 'none': no lookout; 'hand': no pilot (steered by hand). */
  avoid?: AvoidanceSettings | 'none' | 'hand';
  route?: boolean;
}

/** A world with the ships around (latDeg, lngDeg), the whole picture turned by `turnDeg`. */
export function encounterWorld(ships: readonly TestShip[], latDeg = 6, lngDeg = 109, turnDeg = 0): World {
  const w = new World({ dtS: 0.1 });
  const o = new Float64Array(2);
  const t = degToRad(turnDeg);
  ships.forEach((s, i) => {
    const n = s.n * Math.cos(t) - s.e * Math.sin(t);
    const e = s.n * Math.sin(t) + s.e * Math.cos(t);
    const d = Math.hypot(n, e);
    offsetRad(degToRad(latDeg), degToRad(lngDeg), d, d > 0 ? n / d : 1, d > 0 ? e / d : 0, o);
    const heading = degToRad(s.headingDeg + turnDeg);
    const u = knToMps(s.speedKn ?? 12);
    w.addShip({
      name: `S${i}`,
      role: i === 0 ? 'own' : 'traffic',
      model: new NomotoModel({ kPrime: 2, tPrime: 2, lengthM: 200, speedMps: u }),
      lengthM: 200,
      breadthM: 32,
      start: { latRad: o[0], lngRad: o[1], headingRad: heading },
      rudder: { rateRadPerS: degToRad(2.5), maxRad: degToRad(35) },
      rudderCommands: [],
      engineCommands: [],
    });
    if (s.avoid === 'hand') return;
    if (s.route) {
      const far = new Float64Array(2);
      offsetRad(o[0], o[1], 200_000, Math.cos(heading), Math.sin(heading), far);
      attachAutopilot(w, i, { mode: 'route', waypoints: [{ latRad: far[0], lngRad: far[1] }] });
    } else attachAutopilot(w, i, { mode: 'heading', headingRad: heading });
    if (s.avoid !== 'none') w.setAvoidance(i, s.avoid ?? DEFAULT_AVOIDANCE);
  });
  return w;
}

export interface Trace {
  /** Least distance between any two ships, m. */
  minSepM: number;
  /** Per ship, heading minus her start heading, degrees (−180, 180], one sample per second. */
  alteration: number[][];
  /** Per ship, the distance from her start line (the great circle along her start heading), m, at the end. */
  offLineM: number[];
}

export function run(w: World, seconds: number): Trace {
  const n = w.shipCount;
  const h0 = Array.from({ length: n }, (_, i) => w.state(i)[2]);
  const start = Array.from({ length: n }, (_, i) => w.positionRad(i));
  const alteration: number[][] = Array.from({ length: n }, () => []);
  let minSepM = Infinity;
  const every = Math.round(1 / w.dtS);
  for (let k = 0; k < seconds * every; k++) {
    w.step();
    for (let i = 0; i < n; i++)
      for (let j = i + 1; j < n; j++)
        minSepM = Math.min(minSepM, distanceRad(w.latRad(i), w.lngRad(i), w.latRad(j), w.lngRad(j)));
    if ((k + 1) % every === 0)
      for (let i = 0; i < n; i++) alteration[i].push(wrapDeg180(radToDeg(w.state(i)[2] - h0[i])));
  }
  const offLineM = start.map((p, i) => {
    const d = distanceRad(p.latRad, p.lngRad, w.latRad(i), w.lngRad(i)) / EARTH_RADIUS_M;
    const b = Math.atan2(
      Math.sin(w.lngRad(i) - p.lngRad) * Math.cos(w.latRad(i)),
      Math.cos(p.latRad) * Math.sin(w.latRad(i)) -
        Math.sin(p.latRad) * Math.cos(w.latRad(i)) * Math.cos(w.lngRad(i) - p.lngRad),
    );
    return Math.abs(EARTH_RADIUS_M * Math.asin(Math.sin(d) * Math.sin(b - h0[i])));
  });
  return { minSepM, alteration, offLineM };
}

/** The first alteration beyond 1° (signed degrees, + = starboard) and the second it shows, or null. */
export function firstAlteration(a: readonly number[]): { deg: number; atS: number } | null {
  const k = a.findIndex((x) => Math.abs(x) > 1);
  return k < 0 ? null : { deg: a[Math.min(a.length - 1, k + 60)], atS: k + 1 };
}
