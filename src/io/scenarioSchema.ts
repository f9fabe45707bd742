/**
 * The scenario file's schema (DESIGN.md "Contracts"), version 1. Field names are a contract with
 * users' files and other tools: keep them exactly. Ranges reject absurd values with a message that
 * names the field; the loader (scenario.ts) formats every issue as `path: reason (got value)`.
 */
import './zodSetup';
import { z } from 'zod';
import { ENGINE_ORDERS, engineOrderError } from '../sim/models/engine';
import { MMG_PRESET_NAMES } from '../sim/presets/index';
import * as L from './scenarioLimits';
import { DEFAULT_DT_S } from '../sim/world/world';
import { DEFAULT_MAX_RUDDER_DEG } from '../sim/models/rudder';
import { RUDDER_LIMIT_CAP_DEG } from './scenarioLimits';
import { encountersSchema, trafficSchema } from './trafficSchema';
import { avoidanceSchema } from './avoidanceSchema';

const finite = (what = 'must be a finite number') => z.number({ error: what }).refine(Number.isFinite, what);
const positive = (max: number, unit: string) =>
  finite().gt(0, 'must be > 0').lte(max, `must be ≤ ${max}${unit} (an absurd value for a ship)`);
/** A number in [min, max] with both bounds named. */
const within = (min: number, max: number, unit: string, why = '') =>
  finite()
    .gte(min, `must be ≥ ${min}${unit}${why}`)
    .lte(max, `must be ≤ ${max}${unit} (an absurd value for a ship)`);
/**
 * An array whose elements are checked one by one, and no further once MAX_ISSUES_SHOWN problems
 * are found: a file of a million bad entries costs what twenty do (zod's own array check lists
 * every problem, which took 48 s and 2 GB and then overflowed the stack for 10⁶ bad commands).
 */
function boundedArray<T extends z.ZodType>(
  element: T,
  bounds: { min?: [number, string]; max?: [number, string] },
) {
  let a = z.array(z.unknown(), { error: 'must be a list […]' });
  if (bounds.min) a = a.min(bounds.min[0], bounds.min[1]);
  if (bounds.max) a = a.max(bounds.max[0], bounds.max[1]);
  return a.transform((items, ctx) => {
    const out: z.output<T>[] = [];
    for (let i = 0; i < items.length; i++) {
      const r = element.safeParse(items[i], { reportInput: true });
      if (r.success) out.push(r.data);
      else
        for (const issue of r.error.issues) {
          if (ctx.issues.length > L.MAX_ISSUES_SHOWN) return z.NEVER;
          ctx.issues.push({ ...issue, path: [i, ...issue.path] } as (typeof ctx.issues)[number]);
        }
    }
    return out;
  });
}

/** A latitude or longitude within the limits (ships' starts, waypoints, track and current points). */
const latDeg = () =>
  finite()
    .gte(-L.MAX_ABS_LAT_DEG, `must be ≥ −${L.MAX_ABS_LAT_DEG}`)
    .lte(L.MAX_ABS_LAT_DEG, `must be ≤ ${L.MAX_ABS_LAT_DEG}`);
const lngDeg = () =>
  finite()
    .gte(-L.MAX_ABS_LNG_DEG, `must be ≥ −${L.MAX_ABS_LNG_DEG}`)
    .lte(L.MAX_ABS_LNG_DEG, `must be ≤ ${L.MAX_ABS_LNG_DEG}`);

const name = (what: string) =>
  z
    .string({ error: `must be text (the ${what}'s name)` })
    .max(L.MAX_NAME_LENGTH, `must be at most ${L.MAX_NAME_LENGTH} characters`);

export const nomotoModelSchema = z
  .object({
    type: z.literal('nomoto'),
    kPrime: positive(L.MAX_K_PRIME, ''),
    tPrime: positive(L.MAX_T_PRIME, ''),
  })
  .strict();

export const mmgModelSchema = z
  .object({
    type: z.literal('mmg'),
    /** Name of a built-in parameter set, e.g. "KVLCC2". */
    preset: z
      .string({ error: 'must be the name of a built-in preset' })
      .refine((p) => MMG_PRESET_NAMES.includes(p), {
        error: `must be a built-in MMG preset: ${MMG_PRESET_NAMES.map((n) => `"${n}"`).join(', ')}`,
      })
      .optional(),
    /** A full MMG parameter set (names and units in src/sim/models/mmg.ts). */
    params: z.record(z.string(), finite()).optional(),
  })
  .strict()
  .refine((m) => (m.preset === undefined) !== (m.params === undefined), {
    message: 'give exactly one of "preset" or "params"',
  });

// --- Recorded ships (sim/models/recordedTrack.ts, io/import/aisScenario.ts): a ship that
// replays a recorded track (e.g. AIS reports) instead of answering a rudder. ---
export const trackPointSchema = z
  .object({
    atS: finite().gte(0, 'must be ≥ 0'),
    latDeg: latDeg(),
    lngDeg: lngDeg(),
    /** Reported heading; without it the leg's course is used. */
    headingDeg: finite().gte(0, 'must be ≥ 0').lt(360, 'must be < 360').optional(),
  })
  .strict();

export const recordedModelSchema = z
  .object({
    type: z.literal('recorded'),
    /** The vessel's MMSI in the source (kept for the user; the NMEA output numbers ships itself). */
    mmsi: z.number().int('must be a whole number').gte(0).lte(999_999_999).optional(),
    track: boundedArray(trackPointSchema, { min: [1, 'must list at least one point'] }),
  })
  .strict()
  .superRefine((m, ctx) => {
    const i = m.track.findIndex((p, k) => k > 0 && !(p.atS > m.track[k - 1].atS));
    if (i > 0)
      ctx.addIssue({
        code: 'custom',
        path: ['track', i, 'atS'],
        message: `must be later than the point before (${m.track[i - 1].atS} s)`,
        input: m.track[i].atS,
      });
  });
// --- end recorded ships ---

export const modelSchema = z.discriminatedUnion(
  'type',
  [nomotoModelSchema, mmgModelSchema, recordedModelSchema],
  {
    error: 'must be { "type": "nomoto", … } or { "type": "mmg", … } (or a recorded track, "recorded")',
  },
);

export const rudderCommandSchema = z
  .object({
    atS: finite().gte(0, 'must be ≥ 0'),
    deg: finite(),
  })
  .strict();

// --- Environment and engine orders (DESIGN.md "Environment"): current set = where the
// water flows TO, wind from = where it blows FROM, degrees clockwise from true north. ---
const driftKn = finite()
  .gte(0, 'must be ≥ 0')
  .lte(L.MAX_CURRENT_DRIFT_KN, `must be ≤ ${L.MAX_CURRENT_DRIFT_KN} kn (no sea current runs faster)`);

export const currentPointSchema = z
  .object({
    latDeg: latDeg(),
    lngDeg: lngDeg(),
    setDeg: finite(),
    driftKn,
  })
  .strict();

export const currentSchema = z
  .object({
    setDeg: finite().optional(),
    driftKn: driftKn.optional(),
    points: z.array(currentPointSchema).min(1, 'must list at least one point').optional(),
  })
  .strict()
  .superRefine((c, ctx) => {
    const uniform = c.setDeg !== undefined || c.driftKn !== undefined;
    if (uniform && c.points !== undefined)
      ctx.addIssue({
        code: 'custom',
        message: 'give either "setDeg" and "driftKn" or "points", not both',
        input: c,
      });
    else if (!uniform && c.points === undefined)
      ctx.addIssue({ code: 'custom', message: 'give "setDeg" and "driftKn", or "points"', input: c });
    else if (uniform && (c.setDeg === undefined || c.driftKn === undefined))
      ctx.addIssue({
        code: 'custom',
        path: [c.setDeg === undefined ? 'setDeg' : 'driftKn'],
        message: 'is needed with a uniform current',
        input: undefined,
      });
  });

export const windSchema = z
  .object({
    fromDeg: finite(),
    speedKn: finite()
      .gte(0, 'must be ≥ 0')
      .lte(L.MAX_WIND_KN, `must be ≤ ${L.MAX_WIND_KN} kn (beyond any wind a ship sails in)`),
    gustKn: finite().gte(0, 'must be ≥ 0').lte(L.MAX_WIND_KN, `must be ≤ ${L.MAX_WIND_KN} kn`).default(0),
    seed: z.number().int('must be an integer').default(1),
  })
  .strict();

export const environmentSchema = z
  .object({ current: currentSchema.optional(), wind: windSchema.optional() })
  .strict();

export const engineCommandSchema = z
  .object({
    atS: finite().gte(0, 'must be ≥ 0'),
    order: z.string({ error: `must be one of ${ENGINE_ORDERS.join(', ')}` }).superRefine((o, ctx) => {
      const why = engineOrderError(o);
      if (why) ctx.addIssue({ code: 'custom', message: why, input: o });
    }),
  })
  .strict();
// --- end environment and engine orders ---
// --- Autopilot (src/sim/autopilot): per ship, optional --------------------------------
export const waypointSchema = z
  .object({
    latDeg: latDeg(),
    lngDeg: lngDeg(),
  })
  .strict();

export const autopilotSchema = z.discriminatedUnion(
  'mode',
  [
    z.object({ mode: z.literal('heading'), headingDeg: finite() }).strict(),
    z
      .object({
        mode: z.literal('route'),
        waypoints: z.array(waypointSchema).min(1, 'must list at least one waypoint'),
      })
      .strict(),
  ],
  { error: 'must be { "mode": "heading", "headingDeg": … } or { "mode": "route", "waypoints": [ … ] }' },
);
// --- end autopilot ---------------------------------------------------------------------------

export const shipSchema = z
  .object({
    name: name('ship').min(1, 'must not be empty'),
    /** "own": takes the user's live commands; "traffic": only its autopilot or schedule (DESIGN.md). */
    role: z.enum(['own', 'traffic'], { error: 'must be "own" or "traffic"' }).default('own'),
    /** A ghost (compare run) of ships[ghostOf]: same start and commands, another model. */
    ghostOf: z
      .number({ error: 'must be a ship index' })
      .int('must be a whole ship index')
      .gte(0, 'must be ≥ 0')
      .optional(),
    model: modelSchema,
    lengthM: within(L.MIN_LENGTH_M, L.MAX_LENGTH_M, ' m'),
    breadthM: positive(L.MAX_BREADTH_M, ' m'),
    speedKn: within(
      L.MIN_SPEED_KN,
      L.MAX_SPEED_KN,
      ' kn',
      ' (a ship slower than that does not answer its rudder)',
    ),
    rudder: z
      .object({
        // A very large rate acts as an instantaneous rudder (JSON has no Infinity).
        rateDegPerS: within(L.MIN_RUDDER_RATE_DEG_PER_S, L.MAX_RUDDER_RATE_DEG_PER_S, ' °/s'),
        maxDeg: positive(RUDDER_LIMIT_CAP_DEG, '°').default(DEFAULT_MAX_RUDDER_DEG),
      })
      .strict(),
    start: z
      .object({
        latDeg: latDeg(),
        lngDeg: lngDeg(),
        headingDeg: finite()
          .gte(-L.MAX_ABS_HEADING_DEG, `must be ≥ −${L.MAX_ABS_HEADING_DEG}°`)
          .lte(L.MAX_ABS_HEADING_DEG, `must be ≤ ${L.MAX_ABS_HEADING_DEG}°`),
      })
      .strict(),
    rudderCommands: boundedArray(rudderCommandSchema, {}).default([]),
    engineCommands: z.array(engineCommandSchema).optional(),
    autopilot: autopilotSchema.optional(),
    /** Collision avoidance while a pilot steers her (avoidanceSchema.ts); absent: "none". */
    avoidance: avoidanceSchema.optional(),
  })
  .strict();

export const scenarioSchema = z
  .object({
    version: z.literal(1, 'must be 1 (the only scenario version this simulator reads)'),
    name: name('scenario').optional(),
    dtS: within(L.MIN_DT_S, L.MAX_DT_S, ' s', ' (a finer step only costs time)').default(DEFAULT_DT_S),
    durationS: positive(L.MAX_DURATION_S, ' s').optional(),
    environment: environmentSchema.optional(),
    ships: boundedArray(shipSchema, {
      min: [1, 'must list at least one ship'],
      max: [L.MAX_SHIPS, `must list at most ${L.MAX_SHIPS} ships`],
    }),
    traffic: trafficSchema.optional(),
    encounters: encountersSchema.optional(),
  })
  .strict();

export type Scenario = z.output<typeof scenarioSchema>;
export type ScenarioShip = Scenario['ships'][number];
export type ModelSpec = ScenarioShip['model'];
