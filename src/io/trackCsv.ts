/**
 * Track CSV (DESIGN.md "Contracts"): one row per ship every `everyS` seconds of simulated time,
 * from t = 0 to the end inclusive. Column names are a contract; keep them exactly.
 */
import type { ShipSnapshot } from '../sim/ship';
import type { World } from '../sim/world/world';
import type { LandIndex } from '../sim/traffic/landIndex';
import { buildWorld, type Scenario } from './scenario';

export const TRACK_CSV_HEADER =
  't_s,ship,lat_deg,lng_deg,north_m,east_m,heading_deg,rot_deg_s,rudder_deg,speed_kn';

/** Appended (never inserted) once the scenario has an environment: over-ground speed and course. */
export const TRACK_CSV_GROUND_COLUMNS = 'sog_kn,cog_deg';

/**
 * A text cell (a ship name): quoted when it holds a comma, quote or line break, and defused when it
 * starts like a formula (`=`, `+`, `-`, `@`, tab, CR: OWASP's list), by a leading `'`, so a
 * spreadsheet shows `=HYPERLINK(…)` as text instead of running it. Numeric cells never pass here:
 * a negative longitude stays a number.
 */
export function csvTextCell(s: string): string {
  const safe = /^[=+\-@\t\r]/.test(s) ? `'${s}` : s;
  return /[",\r\n]/.test(safe) ? `"${safe.replace(/"/g, '""')}"` : safe;
}

/** The events CSV's name for the same cell. */
export const csvField = csvTextCell;

/** `toFixed` without "-0.000". */
export function fixed(x: number, digits: number): string {
  const s = x.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

/** Rounded, then wrapped, so rounding never prints the excluded end of a range (360, −180). */
export function fixedWrapped(x: number, digits: number, lo: number, hi: number, includeHi: boolean): string {
  let v = Number(x.toFixed(digits));
  const span = hi - lo;
  if (includeHi ? v <= lo : v >= hi) v += includeHi ? span : -span;
  return fixed(v, digits);
}

/**
 * Fixed decimals: enough for a report (lat/lng to ~1 mm, heading to 1e-6°). With `ground`, the
 * over-ground columns (TRACK_CSV_GROUND_COLUMNS) follow at the end.
 */
export function trackCsvRow(s: ShipSnapshot, ground = false): string {
  const row = [
    s.tS.toFixed(3),
    csvTextCell(s.name),
    fixed(s.latDeg, 8),
    fixedWrapped(s.lngDeg, 8, -180, 180, true), // (−180, 180]
    fixed(s.northM, 3),
    fixed(s.eastM, 3),
    fixedWrapped(s.headingDeg, 6, 0, 360, false), // [0, 360)
    fixed(s.rotDegPerS, 6),
    fixed(s.rudderDeg, 4),
    fixed(s.speedKn, 4),
  ];
  if (ground)
    row.push(fixed(s.sogKn ?? s.speedKn, 4), fixedWrapped(s.cogDeg ?? s.courseDeg, 6, 0, 360, false));
  return row.join(',');
}

/** The track CSV header for this scenario (the over-ground columns once it has an environment). */
export function trackCsvHeader(scenario: Scenario): string {
  return scenario.environment ? `${TRACK_CSV_HEADER},${TRACK_CSV_GROUND_COLUMNS}` : TRACK_CSV_HEADER;
}

/** Whole steps between two rows; throws a RangeError when `everyS` is not a multiple of dt. */
export function stepsPerRow(everyS: number, dtS: number): number {
  const n = Math.round(everyS / dtS);
  if (!(everyS > 0) || n < 1 || Math.abs(n * dtS - everyS) > 1e-9 * Math.max(1, everyS)) {
    throw new RangeError(`--every: must be a positive multiple of dtS = ${dtS} s (got ${everyS})`);
  }
  return n;
}

export interface RunOptions {
  /** The coastline: ships starting on land are refused, traffic is generated on water. */
  readonly land?: LandIndex | null;
  /** Called once with the built world at t = 0 and after every step (e.g. the encounter monitor). */
  readonly afterStep?: (world: World) => void;
}

/** A run whose motion stopped being a number (a model integrated at a step it cannot take). */
export class NonFiniteRunError extends Error {}

function requireFinite(s: ShipSnapshot): void {
  const bad = (['latDeg', 'lngDeg', 'northM', 'eastM', 'headingDeg', 'rotDegPerS', 'speedKn'] as const).find(
    (k) => !Number.isFinite(s[k]),
  );
  if (bad)
    throw new NonFiniteRunError(
      `ships[${s.index}] ("${s.name.slice(0, 40)}"): its motion stopped being finite at t = ${s.tS.toFixed(3)} s (${bad} = ${s[bad]}); this model cannot be integrated at this step: give a smaller dtS`,
    );
}

/**
 * A track-CSV run that can be advanced a slice at a time (so the CLI streams its output, reports
 * progress and answers Ctrl-C): one row per ship at t = 0, every `everyS`, and at the end.
 * Throws NonFiniteRunError rather than print NaN.
 */
export class TrackCsvRun {
  readonly world: World;
  readonly totalSteps: number;
  private readonly every: number;
  private readonly header: string;
  private readonly ground: boolean;
  private k = 0;

  constructor(
    scenario: Scenario,
    durationS: number,
    everyS: number,
    private readonly options: RunOptions = {},
  ) {
    this.world = buildWorld(scenario, { land: options.land });
    this.every = stepsPerRow(everyS, scenario.dtS);
    this.totalSteps = Math.round(durationS / scenario.dtS);
    this.header = trackCsvHeader(scenario);
    this.ground = scenario.environment !== undefined;
    options.afterStep?.(this.world);
  }

  get stepsDone(): number {
    return this.k;
  }

  get done(): boolean {
    return this.k >= this.totalSteps;
  }

  /** The header and the t = 0 rows. */
  start(write: (line: string) => void): void {
    write(this.header);
    this.emit(write);
  }

  /** Up to `maxSteps` more steps, writing the rows due; returns whether the run is complete. */
  advance(maxSteps: number, write: (line: string) => void): boolean {
    const end = Math.min(this.totalSteps, this.k + maxSteps);
    while (this.k < end) {
      this.world.step();
      this.options.afterStep?.(this.world);
      this.k++;
      if (this.k % this.every === 0 || this.k === this.totalSteps) this.emit(write);
    }
    return this.done;
  }

  private emit(write: (line: string) => void): void {
    for (let i = 0; i < this.world.shipCount; i++) {
      const snap = this.world.shipSnapshot(i);
      requireFinite(snap);
      write(trackCsvRow(snap, this.ground));
    }
  }
}

/**
 * Runs the scenario for `durationS` and hands each CSV line (header first) to `write`.
 * Returns the world at the end.
 */
export function runTrackCsv(
  scenario: Scenario,
  durationS: number,
  everyS: number,
  write: (line: string) => void,
  options: RunOptions = {},
): World {
  const run = new TrackCsvRun(scenario, durationS, everyS, options);
  run.start(write);
  run.advance(Infinity, write);
  return run.world;
}
