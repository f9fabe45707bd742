/**
 * The page's run as an exact checkpoint (sim/packed/index.ts) — what a reload, a crash or an
 * Undo restores instead of re-simulating from t = 0: the scenario the run was built from (its
 * schedules, so later scheduled commands still come), the world's state with every command
 * received so far, and the page's own autopilot (on or off, and the command you had given before
 * it took the helm; its pilots — mode, heading or route, and their inner state — are in the world
 * checkpoint). A reload restores the last checkpoint and replays only the recorded commands after
 * it (none when the checkpoint was taken with the saved run, as on a small fleet).
 */
import {
  buildWorld,
  recordedRudderCommand,
  validateScenario,
  type BuildOptions,
  type Scenario,
} from '../../io/scenario';
import { scenarioShips } from '../../io/trafficScenario';
import type { LatLngDeg } from '../../geo/geodesy';
import { RoutePilot } from '../../sim/autopilot/index';
import { isEngineOrder } from '../../sim/models/engine';
import { degToRad, radToDeg } from '../../units/units';
import type { World } from '../../sim/world/world';
import {
  decodePackedCheckpoint,
  packCheckpoint,
  restoreCheckpoint,
  type PackedCheckpoint,
} from '../../sim/packed/index';

export interface RunCheckpoint {
  /** The scenario the run was built from (not its recorded form: the histories are in `data`). */
  readonly scenario: Scenario;
  readonly stepCount: number;
  /**
   * The world's state with the command histories, packed into typed arrays (sim/packed/index.ts):
   * cheap to take, handed to IndexedDB as it is (session.ts), encoded as JSON only for localStorage.
   */
  readonly data: PackedCheckpoint;
  readonly autopilotOn: boolean;
  readonly manualDegBeforePilot: number;
}

export function takeRunCheckpoint(
  world: World,
  scenario: Scenario,
  autopilotOn: boolean,
  manualDegBeforePilot: number,
): RunCheckpoint {
  return {
    scenario,
    stepCount: world.stepCount,
    data: packCheckpoint(world),
    autopilotOn,
    manualDegBeforePilot,
  };
}

/**
 * What a restored run steps on with: the recorded run (every command received up to
 * `stepCount`), plus the commands its own scenario still has scheduled after that (a loaded
 * file's later commands). Each schedule resumes after the checkpoint's time, so the commands
 * between the checkpoint and `stepCount` replay, and nothing before it.
 */
export function resumeScenario(recorded: Scenario, own: Scenario, stepCount: number): Scenario {
  const endS = stepCount * recorded.dtS + recorded.dtS * 1e-6;
  return {
    ...recorded,
    ships: recorded.ships.map((s, i) => {
      const o = own.ships[i];
      const rudder = (o?.rudderCommands ?? []).filter((c) => c.atS > endS);
      const engine = (o?.engineCommands ?? []).filter((c) => c.atS > endS);
      return {
        ...s,
        rudderCommands: [...s.rudderCommands, ...rudder],
        ...(engine.length || s.engineCommands
          ? { engineCommands: [...(s.engineCommands ?? []), ...engine] }
          : {}),
      };
    }),
  };
}

/**
 * The world of a checkpoint of a run recorded to `stepCount` (≥ the checkpoint's step): built for
 * resumeScenario and put into the checkpoint's state; stepping it on to `stepCount` (the caller
 * does) replays the recorded commands after the checkpoint. Throws if it cannot be restored.
 */
export function restoredWorld(
  cp: RunCheckpoint,
  recorded: Scenario,
  stepCount: number,
  options: BuildOptions = {},
): World {
  const built = withoutPilots(resumeScenario(recorded, cp.scenario, stepCount), options);
  const world = buildWorld(built, options);
  restoreCheckpoint(world, cp.data);
  giveAtCheckpoint(world, built);
  return world;
}

/**
 * Gives `world`, just restored, the commands `s` has at the checkpoint's own time that the
 * checkpoint has not. A live command comes between two frames, recorded at the time the world is
 * at; the session's save may have taken the checkpoint in that same gap, just before it. The
 * schedule resumes after the checkpoint's time (World.importState), so such a command is given
 * here, as the live run got it: at that step, before the next. The last one at that time per ship
 * counts (a later one at the same time replaces it, as in World.setRudderCommand). Ships steered
 * by a pilot are left out: their restored pilot gives its commands again.
 */
function giveAtCheckpoint(world: World, s: Scenario): void {
  const eps = world.dtS * 1e-6;
  const atCheckpoint = (c: { readonly atS: number }) => Math.abs(c.atS - world.tS) <= eps;
  const lastAt = <T extends { readonly atS: number }>(list: readonly T[]): T | undefined => {
    for (let k = list.length - 1; k >= 0; k--) if (atCheckpoint(list[k])) return list[k];
    return undefined;
  };
  for (let i = 0; i < world.shipCount && i < s.ships.length; i++) {
    const ship = s.ships[i];
    const rudder = world.autopilot(i) ? undefined : lastAt(ship.rudderCommands);
    if (rudder) {
      const had = world.commandHistory(i).at(-1);
      const deg = (rad: number) => recordedRudderCommand({ atS: 0, rad }).deg;
      if (
        !had ||
        !atCheckpoint(had) ||
        deg(had.rad) !== rudder.deg ||
        deg(world.rudderCommandRad(i)) !== rudder.deg
      )
        world.setRudderCommand(i, degToRad(rudder.deg));
    }
    const engine = lastAt(ship.engineCommands ?? []);
    if (engine && isEngineOrder(engine.order)) {
      const had = world.engineHistory(i).at(-1);
      if (!had || !atCheckpoint(had) || had.order !== engine.order || world.engineOrder(i) !== engine.order)
        world.setEngineOrder(i, engine.order);
    }
  }
}

/**
 * The scenario's ships (its generated traffic expanded, as buildWorld would) with no autopilot: the
 * checkpoint gives every ship its pilot, so none is built first (each would identify its steering
 * profile by a trial run: seconds for a fleet of 5 000 route ships).
 */
function withoutPilots(s: Scenario, options: BuildOptions): Scenario {
  const { traffic: _generated, ...rest } = s;
  const ships = scenarioShips(s, options.land ?? null).map(({ autopilot: _pilot, ...ship }) => ship);
  return { ...rest, ships };
}

/**
 * The run of a checkpoint as recorded up to it, for restoreRun when the checkpoint is all there is
 * (IndexedDB keeps no recorded scenario: the command histories are in the checkpoint): the run's
 * own scenario with its scheduled commands up to the checkpoint's time — resumeScenario adds the
 * later ones back, and the checkpoint's histories replace the rest.
 */
export function recordedAtCheckpoint(cp: RunCheckpoint): Scenario {
  const s = cp.scenario;
  const endS = cp.stepCount * s.dtS + s.dtS * 1e-6;
  return {
    ...s,
    ships: s.ships.map((ship) => ({
      ...ship,
      rudderCommands: ship.rudderCommands.filter((c) => c.atS <= endS),
      ...(ship.engineCommands ? { engineCommands: ship.engineCommands.filter((c) => c.atS <= endS) } : {}),
    })),
  };
}

/**
 * A stored checkpoint read back, or null if it is not one: from localStorage `data` is
 * encodePackedCheckpoint's text, from IndexedDB the packed arrays themselves (checked in full
 * when restored: restoreCheckpoint).
 */
export function parseRunCheckpoint(raw: unknown): RunCheckpoint | null {
  if (typeof raw !== 'object' || raw === null) return null;
  const r = raw as Partial<Record<keyof RunCheckpoint, unknown>>;
  if (typeof r.stepCount !== 'number' || !(r.stepCount >= 0)) return null;
  if (typeof r.data !== 'string' && (typeof r.data !== 'object' || r.data === null)) return null;
  try {
    return {
      scenario: validateScenario(r.scenario),
      stepCount: Math.floor(r.stepCount),
      data: typeof r.data === 'string' ? decodePackedCheckpoint(r.data) : (r.data as PackedCheckpoint),
      autopilotOn: r.autopilotOn === true,
      manualDegBeforePilot: typeof r.manualDegBeforePilot === 'number' ? r.manualDegBeforePilot : 0,
    };
  } catch {
    return null;
  }
}

/** The route ship `index` follows (to show it again on the map and in the panel), or null. */
export function pilotRouteDeg(world: World, index = 0): LatLngDeg[] | null {
  const p = index < world.shipCount ? world.autopilot(index) : null;
  if (!(p instanceof RoutePilot)) return null;
  return p.guidance.waypoints.map((w) => ({ lat: radToDeg(w.latRad), lng: radToDeg(w.lngRad) }));
}

/** How a run was restored: wall time, from which step, how many steps were re-simulated. */
export interface RestoreInfo {
  readonly ms: number;
  /** When it was done, ms after the page's navigation start (performance.now). */
  readonly atMs: number;
  readonly fromCheckpoint: boolean;
  readonly replayedSteps: number;
  /** Said after "Restored your run …" when something is worth knowing ("" otherwise). */
  readonly note: string;
  /** Reading the checkpoint from IndexedDB, ms (while the map was being made), if it came from there. */
  readonly readMs?: number;
}

/**
 * Restores a saved run paused at `stepCount`: from its checkpoint when there is one that can be
 * restored, else by replaying the recorded scenario from t = 0 (and says why). Throws if neither works.
 */
export function restoreRun(
  controller: {
    startScenario(s: Scenario, stepCount: number, paused: boolean, from?: RunCheckpoint): void;
  },
  recorded: Scenario,
  stepCount: number,
  checkpoint: RunCheckpoint | undefined,
  now: () => number = () => performance.now(),
): RestoreInfo {
  const t0 = now();
  let note = '';
  if (checkpoint && checkpoint.stepCount <= stepCount) {
    try {
      controller.startScenario(recorded, stepCount, true, checkpoint);
      const t1 = now();
      return {
        ms: t1 - t0,
        atMs: t1,
        fromCheckpoint: true,
        replayedSteps: stepCount - checkpoint.stepCount,
        note,
      };
    } catch (e) {
      note = ` (Its checkpoint could not be used — ${(e as Error).message} — so it was re-simulated from t = 0.)`;
    }
  }
  controller.startScenario(recorded, stepCount, true);
  const t1 = now();
  return { ms: t1 - t0, atMs: t1, fromCheckpoint: false, replayedSteps: stepCount, note };
}

/** Checkpoints for the session take at most this share of the main thread's time. */
const CHECKPOINT_TIME_SHARE = 0.02;

/**
 * Which checkpoint the session saves with the run: a fresh one every save (2 s) while that is
 * cheap; for a big fleet no more often than keeps its cost within CHECKPOINT_TIME_SHARE of the
 * time — between two, the session keeps the last one of the same run, and a reload replays the
 * recorded commands after it. (Whether it fits in the storage is session.ts's to say.)
 */
export class SessionCheckpoints {
  private last: { world: World; cp: RunCheckpoint } | null = null;
  private nextAtMs = 0;
  private costMs = 0;

  /** `take` makes the checkpoint of `world` (the controller's run); null when idle. */
  forSave(
    world: World | null,
    take: () => RunCheckpoint | null,
    nowMs: number,
    leaving = false,
  ): RunCheckpoint | null {
    if (!world) {
      this.last = null;
      return null;
    }
    const mine = this.last && this.last.world === world && this.last.cp.stepCount <= world.stepCount;
    if (!mine && this.last) {
      // Another run (or a replay moved back): its checkpoint is not this one's.
      this.last = null;
      this.nextAtMs = 0;
    }
    if (nowMs >= this.nextAtMs || (leaving && this.costMs < 200)) {
      const t0 = performance.now();
      const cp = take();
      this.costMs = performance.now() - t0;
      this.nextAtMs = nowMs + Math.max(2000, this.costMs / CHECKPOINT_TIME_SHARE);
      this.last = cp ? { world, cp } : null;
    }
    return this.last?.cp ?? null;
  }

  /** What the last checkpoint cost, ms. */
  get lastCostMs(): number {
    return this.costMs;
  }
}
