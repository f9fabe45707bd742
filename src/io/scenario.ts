/**
 * Scenario files: parse and validate (errors name the field path, e.g.
 * `ships[0].speedKn: must be > 0 (got 0)`), convert to the sim's SI ship specs, build a World,
 * and write a scenario back (with the rudder commands a run actually received, for replay).
 */
import { World, type WorldEnvironment, type WorldOptions } from '../sim/world/world';
import { NomotoModel } from '../sim/models/nomoto';
import { RecordedTrackModel } from '../sim/models/recordedTrack';
import { createMmgModel } from '../sim/presets/index';
import type { ShipModel, ShipSpec } from '../sim/ship';
import { ParameterError } from '../sim/validation';
import { degToRad, knToMps, mpsToKn, radToDeg } from '../units/units';
import { PointCurrent, UniformCurrent, type CurrentField } from '../sim/environment/current';
import { WindField } from '../sim/environment/wind';
import type { EngineOrder } from '../sim/models/engine';
import { attachAutopilot, type AutopilotConfig } from '../sim/autopilot/index';
import type { LandIndex } from '../sim/traffic/landIndex';
import { DEFAULT_ENCOUNTERS } from '../sim/traffic/encounters';
import { landIndexCoastline } from '../sim/avoidance/coastline';
import { toAvoidanceSettings } from './avoidanceSchema';
import { environmentSchema, scenarioSchema, type Scenario, type ScenarioShip } from './scenarioSchema';
import { TrafficError, generatedShips, scenarioShips, shipsOnLand } from './trafficScenario';
import { jsonPrecheckIssue } from './jsonPrecheck';
import { duplicateKeyIssue } from './jsonDuplicateKeys';
import { crossFieldIssues } from './scenarioRules';
import { MAX_ISSUES_SHOWN } from './scenarioLimits';

export type { Scenario, ScenarioShip, ModelSpec } from './scenarioSchema';

/**
 * A scenario that failed validation; `issues` lists the problems, one line each (at most
 * MAX_ISSUES_SHOWN, then one line counting the rest).
 */
export class ScenarioError extends Error {
  readonly issues: readonly string[];
  constructor(issues: readonly string[]) {
    const shown =
      issues.length > MAX_ISSUES_SHOWN
        ? [
            ...issues.slice(0, MAX_ISSUES_SHOWN),
            `… and more problems (only the first ${MAX_ISSUES_SHOWN} are listed)`,
          ]
        : issues;
    super(shown.join('\n'));
    this.issues = shown;
    this.name = 'ScenarioError';
  }
}

function formatPath(path: readonly PropertyKey[]): string {
  let s = '';
  for (const p of path) s += typeof p === 'number' ? `[${p}]` : s ? `.${String(p)}` : String(p);
  return s || '(top level)';
}

function formatValue(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (typeof v === 'number') return String(v);
  const json = JSON.stringify(v);
  return json.length > 60 ? json.slice(0, 57) + '…' : json;
}

/** A file schema's issues (parsed with `reportInput`) as `path: reason (got value)` lines. */
export function schemaIssueLines(
  issues: readonly { code: string; path: readonly PropertyKey[]; message: string }[],
): string[] {
  return issues.map((i) => {
    const input = (i as { input?: unknown }).input;
    const keys = (i as { keys?: string[] }).keys;
    const got =
      i.code === 'unrecognized_keys' && keys ? `unknown field ${keys.map((k) => `"${k}"`).join(', ')}` : null;
    return got
      ? `${formatPath(i.path)}: ${got}`
      : `${formatPath(i.path)}: ${i.message} (got ${formatValue(input)})`;
  });
}

/** Validates an already-parsed JSON value. Throws ScenarioError. */
export function validateScenario(data: unknown): Scenario {
  const tooBig = jsonPrecheckIssue(data);
  if (tooBig) throw new ScenarioError([tooBig]);
  const r = scenarioSchema.safeParse(data, { reportInput: true });
  if (!r.success) throw new ScenarioError(schemaIssueLines(r.error.issues));
  const scenario = r.data;
  const n = scenario.ships.length;
  const badGhost = scenario.ships.flatMap((s, i) =>
    s.ghostOf !== undefined && (s.ghostOf >= n || s.ghostOf === i)
      ? [`ships[${i}].ghostOf: must be the index of another ship, 0 to ${n - 1} (got ${s.ghostOf})`]
      : [],
  );
  if (badGhost.length) throw new ScenarioError(badGhost);
  const crossField = crossFieldIssues(scenario);
  if (crossField.length > 0) throw new ScenarioError(crossField);
  // Build every ship once so model-level checks (e.g. a preset's fixed dimensions) surface here too.
  scenario.ships.forEach((s, i) => createShipModel(s, `ships[${i}]`));
  // Generated traffic is checked here too (without land: that needs the coastline, see buildWorld).
  try {
    generatedShips(scenario).forEach((s) => createShipModel(s, 'traffic'));
  } catch (e) {
    if (e instanceof TrafficError) throw new ScenarioError(e.issues);
    throw e;
  }
  return scenario;
}

/** Parses scenario JSON text, refusing a key given twice in one object. Throws ScenarioError. */
export function parseScenarioJson(jsonText: string): unknown {
  let data: unknown;
  try {
    data = JSON.parse(jsonText);
  } catch (e) {
    throw new ScenarioError([`not valid JSON: ${(e as Error).message}`]);
  }
  const twice = duplicateKeyIssue(jsonText);
  if (twice) throw new ScenarioError([twice]);
  return data;
}

/**
 * Parses and validates scenario JSON text. Throws ScenarioError. Files from users go through
 * scenarioBytes.ts (bytes → text → this), on the page and in the CLI alike.
 */
export function loadScenario(jsonText: string): Scenario {
  return validateScenario(parseScenarioJson(jsonText));
}

/**
 * The sim's parameter names (SI, relative to a ship or its model) as the file names them, so no
 * message says `rudder.rateRadPerS` to someone who wrote `rudder.rateDegPerS`.
 */
const FILE_FIELD: Record<string, { field: string; toFile?: (x: number) => number }> = {
  kPrime: { field: 'model.kPrime' },
  tPrime: { field: 'model.tPrime' },
  preset: { field: 'model.preset' },
  speedMps: { field: 'speedKn', toFile: mpsToKn },
  kt0: { field: 'speedKn' },
  r0Prime: { field: 'speedKn' },
  'rudder.rateRadPerS': { field: 'rudder.rateDegPerS', toFile: radToDeg },
  'rudder.maxRad': { field: 'rudder.maxDeg', toFile: radToDeg },
  'start.latRad': { field: 'start.latDeg', toFile: radToDeg },
  'start.lngRad': { field: 'start.lngDeg', toFile: radToDeg },
  'start.headingRad': { field: 'start.headingDeg', toFile: radToDeg },
  'rudderCommands.atS': { field: 'rudderCommands[].atS' },
  'rudderCommands.rad': { field: 'rudderCommands[].deg', toFile: radToDeg },
};

/** A ParameterError from sim/ as a file message: `ships[2].rudder.rateDegPerS: must be > 0 (got 0)`. */
function fileMessage(e: ParameterError, path: string): string {
  const f = e.field.startsWith('params.') ? { field: `model.${e.field}` } : FILE_FIELD[e.field];
  if (!f) return `${path}.${e.message}`;
  const v = typeof e.value === 'number' && f.toFile ? f.toFile(e.value) : e.value;
  return `${path}.${f.field}: ${e.reason} (got ${formatValue(v)})`;
}

/** The ship's motion model, built from its scenario entry. Throws ScenarioError naming the field. */
export function createShipModel(ship: ScenarioShip, path = 'ship'): ShipModel {
  const m = ship.model;
  try {
    switch (m.type) {
      case 'nomoto':
        return new NomotoModel({
          kPrime: m.kPrime,
          tPrime: m.tPrime,
          lengthM: ship.lengthM,
          speedMps: knToMps(ship.speedKn),
        });
      case 'recorded': {
        // --- recorded ships: the track from the ship's start on ---
        const first = m.track[0];
        if (
          Math.abs(first.latDeg - ship.start.latDeg) > 1e-9 ||
          Math.abs(first.lngDeg - ship.start.lngDeg) > 1e-9
        )
          throw new ScenarioError([
            `${path}.start: must be the first point of model.track for a recorded ship`,
          ]);
        return new RecordedTrackModel(
          m.track.map((p) => ({
            tS: p.atS,
            latRad: degToRad(p.latDeg),
            lngRad: degToRad(p.lngDeg),
            headingRad: p.headingDeg === undefined ? Number.NaN : degToRad(p.headingDeg),
          })),
          ship.lengthM,
        );
      }
      case 'mmg':
        // --- MMG branch (owned by the MMG model work; see src/sim/models/mmg.ts) ---
        // A preset's length/breadth must match the scenario's (its coefficients belong to its hull);
        // ParameterError fields are relative to the ship (lengthM) or its model (preset, params.x).
        try {
          return createMmgModel({
            preset: m.preset,
            params: m.params,
            speedMps: knToMps(ship.speedKn),
            lengthM: ship.lengthM,
            breadthM: ship.breadthM,
          });
        } catch (e) {
          if (
            e instanceof ParameterError &&
            (e.field === 'preset' || e.field === 'kt0' || e.field === 'r0Prime')
          )
            throw new ScenarioError([fileMessage(e, path)]);
          if (
            e instanceof ParameterError &&
            e.field !== 'lengthM' &&
            e.field !== 'breadthM' &&
            e.field !== 'speedMps'
          )
            throw new ScenarioError([`${path}.model.${e.message}`]);
          throw e;
        }
    }
  } catch (e) {
    if (e instanceof ParameterError) throw new ScenarioError([fileMessage(e, path)]);
    throw e;
  }
}

/** The sim's SI ship spec for one scenario ship. */
export function toShipSpec(ship: ScenarioShip, path = 'ship'): ShipSpec {
  return {
    name: ship.name,
    role: ship.role,
    ...(ship.ghostOf !== undefined ? { ghostOf: ship.ghostOf } : {}),
    model: createShipModel(ship, path),
    lengthM: ship.lengthM,
    breadthM: ship.breadthM,
    start: {
      latRad: degToRad(ship.start.latDeg),
      lngRad: degToRad(ship.start.lngDeg),
      headingRad: degToRad(ship.start.headingDeg),
    },
    rudder: { rateRadPerS: degToRad(ship.rudder.rateDegPerS), maxRad: degToRad(ship.rudder.maxDeg) },
    rudderCommands: ship.rudderCommands.map((c) => ({ atS: c.atS, rad: degToRad(c.deg) })),
    engineCommands: (ship.engineCommands ?? []).map((c) => ({ atS: c.atS, order: c.order as EngineOrder })),
  };
}

/** The sim's current and wind for the scenario's `environment` (undefined parts: still water/air). */
export function toWorldEnvironment(scenario: Scenario): WorldEnvironment | undefined {
  const env = scenario.environment;
  if (!env) return undefined;
  let current: CurrentField | undefined;
  const c = env.current;
  if (c?.points)
    current = new PointCurrent(
      c.points.map((p) => ({
        latRad: degToRad(p.latDeg),
        lngRad: degToRad(p.lngDeg),
        setRad: degToRad(p.setDeg),
        driftMps: knToMps(p.driftKn),
      })),
    );
  else if (c && c.setDeg !== undefined && c.driftKn !== undefined)
    current = new UniformCurrent(degToRad(c.setDeg), knToMps(c.driftKn));
  const w = env.wind;
  const wind = w
    ? new WindField(degToRad(w.fromDeg), knToMps(w.speedKn), knToMps(w.gustKn), w.seed)
    : undefined;
  return { current, wind };
}

export interface BuildOptions extends Omit<WorldOptions, 'dtS'> {
  /**
   * Land (the bundled coastline): when given, a ship whose hull at the start meets land is refused
   * (ScenarioError naming it) and generated traffic is drawn on water only.
   */
  readonly land?: LandIndex | null;
}

/**
 * A world with every ship of the scenario at its start (and under its autopilot, if it has one):
 * the file's ships, then generated traffic.
 */
export function buildWorld(scenario: Scenario, options: BuildOptions = {}): World {
  const { land = null, ...worldOptions } = options;
  let ships: ScenarioShip[];
  try {
    ships = scenarioShips(scenario, land);
  } catch (e) {
    if (e instanceof TrafficError) throw new ScenarioError(e.issues);
    throw e;
  }
  if (land) {
    const issues = shipsOnLand(ships, land, scenario.ships.length);
    if (issues.length > 0) throw new ScenarioError(issues);
  }
  const world = new World({ ...worldOptions, dtS: scenario.dtS, environment: toWorldEnvironment(scenario) });
  ships.forEach((s, i) => {
    const path = i < scenario.ships.length ? `ships[${i}]` : 'traffic';
    try {
      world.addShip(toShipSpec(s, path));
    } catch (e) {
      if (e instanceof ParameterError) throw new ScenarioError([fileMessage(e, path)]);
      throw e;
    }
  });
  ships.forEach((s, i) => {
    const path = i < scenario.ships.length ? `ships[${i}].autopilot` : `traffic (ship ${i})`;
    const lookout = toAvoidanceSettings(s.avoidance, 'none') !== null;
    if (s.autopilot) attachScenarioAutopilot(world, i, s.autopilot, path, lookout);
  });
  // Collision avoidance: at the encounter monitor's interval, clear of the grounding check's coastline.
  world.setAvoidanceCheckEveryS(scenario.encounters?.checkEveryS ?? DEFAULT_ENCOUNTERS.checkEveryS);
  if (land) world.setAvoidanceCoastline(landIndexCoastline(land));
  ships.forEach((s, i) => {
    const a = toAvoidanceSettings(s.avoidance, 'none');
    if (a) world.setAvoidance(i, a);
  });
  return world;
}

/** The sim's autopilot configuration (SI) for a scenario ship's `autopilot` field. */
export function toAutopilotConfig(a: NonNullable<ScenarioShip['autopilot']>): AutopilotConfig {
  return a.mode === 'heading'
    ? { mode: 'heading', headingRad: degToRad(a.headingDeg) }
    : {
        mode: 'route',
        waypoints: a.waypoints.map((w) => ({ latRad: degToRad(w.latDeg), lngRad: degToRad(w.lngDeg) })),
      };
}

function attachScenarioAutopilot(
  world: World,
  index: number,
  a: NonNullable<ScenarioShip['autopilot']>,
  path: string,
  lookout: boolean,
): void {
  const config = toAutopilotConfig(a);
  try {
    // A ship that keeps a lookout steers her turns along their planned track: every manoeuvre ends
    // in a re-join, and she must be back on her line within 0.05 L a leg's length after a turn.
    // (Off for every other ship, so the files written before replay as they did.)
    attachAutopilot(
      world,
      index,
      lookout && config.mode === 'route'
        ? { ...config, options: { ...config.options, trackTurns: true } }
        : config,
    );
  } catch (e) {
    if (e instanceof RangeError || e instanceof ParameterError)
      throw new ScenarioError([`${path}: ${e.message}`]);
    throw e;
  }
}

/**
 * The scenario with each ship's rudder commands replaced by what the world actually received
 * (its schedule and live commands), so a driven run can be replayed exactly; `durationS` becomes
 * the time run so far (when it ran at all), so `npm run simulate` replays it as it is.
 */
export function recordedScenario(scenario: Scenario, world: World): Scenario {
  return {
    ...scenario,
    ...(world.stepCount > 0 ? { durationS: tidy(world.tS) } : {}),
    ships: scenario.ships.map((s, i) => ({
      ...s,
      // 12 significant digits: no 35.00000000000001 in users' files; replays agree to ~1e-10°.
      rudderCommands: world.commandHistory(i).map(recordedRudderCommand),
      ...(world.engineHistory(i).length
        ? {
            engineCommands: world
              .engineHistory(i)
              .map((c) => ({ atS: recordedTimeS(c.atS), order: c.order })),
          }
        : {}),
    })),
  };
}

const tidy = (x: number): number => Number(x.toPrecision(12));

/** A rudder command the world received, in the recorded scenario's (file's) form. */
export function recordedRudderCommand(c: { readonly atS: number; readonly rad: number }): {
  atS: number;
  deg: number;
} {
  return { atS: tidy(c.atS), deg: tidy(radToDeg(c.rad)) };
}

/** An engine order's time in the recorded scenario's form. */
export const recordedTimeS = (atS: number): number => tidy(atS);

export function scenarioToJson(scenario: Scenario): string {
  return JSON.stringify(scenario, null, 2) + '\n';
}

/**
 * Validates a scenario's `environment` alone (the page's Environment panel), by the file schema's
 * own rules and with its messages, paths from `environment`. Throws ScenarioError.
 */
export function validateEnvironment(data: unknown): NonNullable<Scenario['environment']> {
  const r = environmentSchema.safeParse(data, { reportInput: true });
  if (r.success) return r.data;
  throw new ScenarioError(
    r.error.issues.map(
      (i) =>
        `${formatPath(['environment', ...i.path])}: ${i.message} (got ${formatValue((i as { input?: unknown }).input)})`,
    ),
  );
}
