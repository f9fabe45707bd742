/**
 * Generated traffic and the land check at load (DESIGN.md "Generated traffic"): the scenario's
 * `traffic` section expanded into scenario ship entries (role "traffic", a route autopilot), and
 * the refusal of any ship whose hull at the start meets land. Degrees/knots ↔ SI happen here.
 * The generated ships follow the file's own `ships` in the world (indices 0…k−1 stay the file's),
 * and are never written back: the same `traffic` section regenerates them bit for bit.
 */
import { generateTraffic, type GeneratedShip, type TrafficSpec, type Range } from '../sim/traffic/generator';
import { hullMeetsLand } from '../sim/traffic/grounding';
import type { LandIndex } from '../sim/traffic/landIndex';
import { ParameterError } from '../sim/validation';
import { degToRad, knToMps, mpsToKn, radToDeg } from '../units/units';
import type { Scenario, ScenarioShip } from './scenarioSchema';
import type { TrafficInput } from './trafficSchema';
import { TRAFFIC_AVOIDANCE_DEFAULT, type AvoidanceInput } from './avoidanceSchema';

/** A ScenarioShip plus the traffic fields (role, autopilot) the generator writes. */
export type GeneratedScenarioShip = ScenarioShip & {
  role: 'traffic';
  autopilot: { mode: 'route'; waypoints: { latDeg: number; lngDeg: number }[] };
};

/** Thrown with every problem, one line each (scenario.ts wraps it as a ScenarioError). */
export class TrafficError extends Error {
  constructor(readonly issues: readonly string[]) {
    super(issues.join('\n'));
    this.name = 'TrafficError';
  }
}

const kn = (r: Range | undefined): Range | undefined => r && { min: knToMps(r.min), max: knToMps(r.max) };

/** The generator's SI spec from the file's `traffic` section. */
export function trafficSpec(t: TrafficInput): TrafficSpec {
  const region: TrafficSpec['region'] = t.area
    ? {
        kind: 'area',
        southRad: degToRad(t.area.south),
        westRad: degToRad(t.area.west),
        northRad: degToRad(t.area.north),
        eastRad: degToRad(t.area.east),
      }
    : {
        kind: 'lane',
        from: { latRad: degToRad(t.lane!.from.latDeg), lngRad: degToRad(t.lane!.from.lngDeg) },
        to: { latRad: degToRad(t.lane!.to.latDeg), lngRad: degToRad(t.lane!.to.lngDeg) },
        widthM: t.lane!.widthM,
        oneWay: t.lane!.oneWay,
      };
  return {
    seed: t.seed,
    count: t.count,
    region,
    model: t.model,
    lengthM: t.lengthM,
    lengthToBreadth: t.lengthToBreadth,
    speedMps: kn(t.speedKn),
    kPrime: t.kPrime,
    tPrime: t.tPrime,
    rudderRateRadPerS: t.rudder?.rateDegPerS === undefined ? undefined : degToRad(t.rudder.rateDegPerS),
    rudderMaxRad: t.rudder?.maxDeg === undefined ? undefined : degToRad(t.rudder.maxDeg),
    namePrefix: t.namePrefix,
  };
}

function toScenarioShip(g: GeneratedShip, avoidance: AvoidanceInput): GeneratedScenarioShip {
  return {
    name: g.name,
    role: 'traffic',
    model: g.model.type === 'nomoto' ? { ...g.model } : { type: 'mmg', preset: g.model.preset },
    lengthM: g.lengthM,
    breadthM: g.breadthM,
    speedKn: mpsToKn(g.speedMps),
    rudder: { rateDegPerS: radToDeg(g.rudder.rateRadPerS), maxDeg: radToDeg(g.rudder.maxRad) },
    start: {
      latDeg: radToDeg(g.start.latRad),
      lngDeg: radToDeg(g.start.lngRad),
      headingDeg: radToDeg(g.start.headingRad),
    },
    rudderCommands: [],
    autopilot: {
      mode: 'route',
      waypoints: g.waypoints.map((w) => ({ latDeg: radToDeg(w.latRad), lngDeg: radToDeg(w.lngRad) })),
    },
    avoidance,
  };
}

/** The ships the `traffic` section generates ([] without one). With `land`, none starts on land. */
export function generatedShips(scenario: Scenario, land: LandIndex | null = null): GeneratedScenarioShip[] {
  const t = scenario.traffic;
  if (!t) return [];
  try {
    const avoidance = t.avoidance ?? TRAFFIC_AVOIDANCE_DEFAULT;
    return generateTraffic(trafficSpec(t), land).map((g) => toScenarioShip(g, avoidance));
  } catch (e) {
    if (e instanceof ParameterError) {
      // the generator names its own fields; the file's are the same but for the region
      const field = e.field === 'region' ? (t.area ? 'area' : 'lane') : e.field;
      throw new TrafficError([`traffic.${field}: ${e.reason}`]);
    }
    throw e;
  }
}

/** Every ship of the world: the file's, then the generated ones. */
export function scenarioShips(scenario: Scenario, land: LandIndex | null = null): ScenarioShip[] {
  return [...scenario.ships, ...generatedShips(scenario, land)];
}

/**
 * The CLI's ships for `scenario` with `land` (the file's, then the generated traffic), or the
 * CLI's refusal of its traffic (no start on water found, a bad range…): the page decides a load
 * by the same verdict the CLI exits on.
 */
export function cliScenarioShips(
  scenario: Scenario,
  land: LandIndex | null,
): { readonly ships: ScenarioShip[] } | { readonly issues: readonly string[] } {
  try {
    return { ships: scenarioShips(scenario, land) };
  } catch (e) {
    if (e instanceof TrafficError) return { issues: e.issues };
    throw e;
  }
}

/** One line per ship whose hull outline at its start meets land (the file's path and name). */
export function shipsOnLand(ships: readonly ScenarioShip[], land: LandIndex, fileShips: number): string[] {
  const issues: string[] = [];
  ships.forEach((s, i) => {
    const onLand = hullMeetsLand(
      land,
      degToRad(s.start.latDeg),
      degToRad(s.start.lngDeg),
      degToRad(s.start.headingDeg),
      s.lengthM,
      s.breadthM,
    );
    if (onLand) {
      const where = i < fileShips ? `ships[${i}]` : 'traffic';
      issues.push(
        `${where} ("${s.name}"): starts on land at ${s.start.latDeg.toFixed(5)}°, ${s.start.lngDeg.toFixed(5)}° (its hull outline meets the coastline)`,
      );
    }
  });
  return issues;
}
