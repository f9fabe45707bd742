/**
 * Checks the schema cannot express field by field, run on a schema-valid scenario: a ship's
 * breadth against its length, each rudder command against the ship's rudder limit, and the
 * Nomoto time constant against the step (a step far above T makes RK4 blow up to NaN); and the
 * run as a whole — the encounter check's cadence, a duration of at least one step; a route whose
 * only waypoint is the start (no leg to follow) — so the page
 * and the CLI take or refuse the same files.
 * Each problem is `path: reason` with the file's own field names.
 */
import { ASTERN_REFUSED, isAsternOrder, isEngineOrder } from '../sim/models/engine';
import { EARTH_RADIUS_M, distanceRad } from '../geo/spherical';
import { degToRad, knToMps } from '../units/units';
import { EncounterMonitor } from '../sim/traffic/encounters';
import { ParameterError } from '../sim/validation';
import { MAX_BREADTH_TO_LENGTH } from './scenarioLimits';
import type { Scenario } from './scenarioSchema';

/** Shortest Nomoto time constant per step: RK4 is stable up to T ≈ dt / 2.8; at T = dt it is still accurate to ~2 % per step. */
const MIN_T_PER_DT = 1;

const g = (x: number) => Number(x.toPrecision(3));

/** A waypoint closer than this to the ship's start is at the start (no leg to it). */
const AT_START_M = 1;

/** The run's rules: the encounter check's cadence, the duration. */
function runIssues(s: Scenario): string[] {
  const out: string[] = [];
  if (s.encounters?.checkEveryS !== undefined)
    try {
      new EncounterMonitor(s.encounters).stepsPerCheck(s.dtS);
    } catch (e) {
      if (!(e instanceof ParameterError)) throw e;
      out.push(`encounters.checkEveryS: ${e.reason} (dtS) (got ${s.encounters.checkEveryS})`);
    }
  if (s.durationS !== undefined && s.durationS < s.dtS)
    out.push(
      `durationS: must be at least one step, dtS = ${s.dtS} s (shorter, the run is only its t = 0 row) (got ${s.durationS})`,
    );
  return out;
}

export function crossFieldIssues(s: Scenario): string[] {
  const out: string[] = runIssues(s);
  s.ships.forEach((ship, i) => {
    const at = `ships[${i}]`;
    const maxB = MAX_BREADTH_TO_LENGTH * ship.lengthM;
    if (ship.breadthM > maxB)
      out.push(
        `${at}.breadthM: must be ≤ ${MAX_BREADTH_TO_LENGTH} × lengthM = ${g(maxB)} m for a ship ${ship.lengthM} m long (got ${ship.breadthM})`,
      );
    ship.rudderCommands.forEach((c, j) => {
      if (Math.abs(c.deg) > ship.rudder.maxDeg)
        out.push(
          `${at}.rudderCommands[${j}].deg: must be within ±${ship.rudder.maxDeg}° (this ship's rudder.maxDeg) (got ${c.deg})`,
        );
    });
    if (ship.model.type === 'nomoto')
      (ship.engineCommands ?? []).forEach((c, j) => {
        if (isEngineOrder(c.order) && isAsternOrder(c.order))
          out.push(`${at}.engineCommands[${j}].order: ${ASTERN_REFUSED} (got ${c.order})`);
      });
    const pilot = ship.autopilot;
    if (pilot?.mode === 'route' && pilot.waypoints.length === 1) {
      // A leg from the start to itself has no course: the ship would be steered to an arbitrary one.
      const [w] = pilot.waypoints;
      const st = ship.start;
      const d =
        EARTH_RADIUS_M *
        distanceRad(degToRad(st.latDeg), degToRad(st.lngDeg), degToRad(w.latDeg), degToRad(w.lngDeg));
      if (d < AT_START_M)
        out.push(
          `${at}.autopilot.waypoints[0]: is the ship's start, so the route has no leg to follow: give a waypoint away from the start, or { "mode": "heading", "headingDeg": … } to hold a course (got ${w.latDeg}, ${w.lngDeg})`,
        );
    }
    if (ship.model.type === 'nomoto') {
      const T = (ship.model.tPrime * ship.lengthM) / knToMps(ship.speedKn);
      if (T < MIN_T_PER_DT * s.dtS) {
        const minTPrime = (MIN_T_PER_DT * s.dtS * knToMps(ship.speedKn)) / ship.lengthM;
        out.push(
          `${at}.model.tPrime: gives a time constant T = T′·L/U = ${g(T)} s, shorter than the step dtS = ${s.dtS} s, so the run would be unstable: need tPrime ≥ ${g(minTPrime)} for L = ${ship.lengthM} m and U = ${ship.speedKn} kn, or a smaller dtS (got ${ship.model.tPrime})`,
        );
      }
    }
  });
  return out;
}
