/**
 * One Imazu scenario file (examples/imazu/, scripts/imazu-examples.ts) run through the world, as
 * the CLI runs it: the least separation of any two ships, collisions (the encounter monitor's
 * hull check), the own ship's first avoidance decision and the course she chose for it, and how
 * far each avoiding ship is off her route at the end.
 */
import { readFileSync } from 'node:fs';
import { buildWorld, loadScenario } from '../../../../src/io/scenario';
import { RoutePilot } from '../../../../src/sim/autopilot/index';
import { EncounterMonitor } from '../../../../src/sim/traffic/encounters';
import { distanceRad } from '../../../../src/geo/spherical';
import { radToDeg, wrapDeg180 } from '../../../../src/units/units';

export interface ImazuRun {
  /** Least separation of any two ships, m, and of the own ship from any target. */
  minSepM: number;
  /** The pair (i, j) of minSepM. */
  minPair: [number, number];
  ownSepM: number;
  collisions: number;
  /** Collisions of the own ship. */
  ownCollisions: number;
  /** The own ship's first decision: its event, the ship she acts for, the course change (°, + starboard) and speed (fraction of hers). */
  first: {
    kind: string;
    other: number;
    alterDeg: number;
    speedFraction: number;
    tS: number;
    tcpaS: number;
  } | null;
  /** Per ship with a lookout: |cross-track| from her route at the end, m. */
  offRouteM: number[];
  /** Every decision, "t kind ship→other". */
  log: string[];
}

export function runImazu(file: string): ImazuRun {
  const scenario = loadScenario(readFileSync(file, 'utf8'));
  const w = buildWorld(scenario);
  const monitor = new EncounterMonitor(scenario.encounters);
  const n = w.shipCount;
  let minSepM = Infinity;
  let ownSepM = Infinity;
  let minPair: [number, number] = [0, 0];
  let first: ImazuRun['first'] = null;
  const u0 = w.speedThroughWaterMps(0);
  const steps = Math.round((scenario.durationS ?? 0) / w.dtS);
  for (let k = 0; k < steps; k++) {
    const had = w.avoidanceLog().length;
    w.step();
    monitor.afterStep(w);
    if (!first && w.avoidanceLog().length > had) {
      const e = w.avoidanceLog().find((x) => x.ship === 0);
      if (e) {
        const st = w.avoidanceState();
        first = {
          kind: e.kind,
          other: e.other ?? -1,
          alterDeg: wrapDeg180(radToDeg(st.courseRad[0])), // her route runs north (000°)
          speedFraction: st.speedMps[0] / u0,
          tS: e.tS,
          tcpaS: e.tcpaS ?? NaN,
        };
      }
    }
    for (let i = 0; i < n; i++)
      for (let j = i + 1; j < n; j++) {
        const d = distanceRad(w.latRad(i), w.lngRad(i), w.latRad(j), w.lngRad(j));
        if (d < minSepM) {
          minSepM = d;
          minPair = [i, j];
        }
        if (i === 0 && d < ownSepM) ownSepM = d;
      }
  }
  const offRouteM: number[] = [];
  for (let i = 0; i < n; i++) {
    const p = w.autopilot(i);
    if (w.avoidance(i) && p instanceof RoutePilot) offRouteM.push(Math.abs(p.status().crossTrackM));
  }
  return {
    minSepM,
    minPair,
    ownSepM,
    collisions: monitor.log.filter((e) => e.kind === 'collision').length,
    ownCollisions: monitor.log.filter((e) => e.kind === 'collision' && (e.ship === 0 || e.other === 0))
      .length,
    first,
    offRouteM,
    log: w.avoidanceLog().map((e) => `${e.tS} ${e.kind} ${e.ship}→${e.other}`),
  };
}
