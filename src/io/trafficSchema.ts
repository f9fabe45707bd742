/**
 * Scenario fields for generated traffic and encounter alarms (DESIGN.md "Generated traffic",
 * "Encounters"). Names are a contract with users' files: keep them exactly. Defaults live in
 * sim/traffic (generator.ts TRAFFIC_DEFAULTS, encounters.ts DEFAULT_ENCOUNTERS), not here; the
 * bounds in io/scenarioLimits.ts (the page's Generate traffic form reads the same ones).
 *
 *   "traffic": { "seed": 1, "count": 200,
 *                "area": { "south": 1.1, "west": 103.6, "north": 1.4, "east": 104.2 }      (degrees)
 *              | "lane": { "from": { "latDeg", "lngDeg" }, "to": { … }, "widthM": 4000, "oneWay": false },
 *                optional ranges { "min", "max" }: "lengthM", "lengthToBreadth", "speedKn", "kPrime", "tPrime",
 *                "model": "nomoto" | "mmg" (KVLCC2 preset), "rudder": { "rateDegPerS", "maxDeg" }, "namePrefix",
 *                "avoidance": "none" | { "rules": "colreg", … } (default "none", for now) }
 *   "encounters": { "cpaAlarmM": 1852, "tcpaAlarmS": 720, "checkEveryS": 1 }
 */
import './zodSetup'; // before any schema: no eval (CSP)
import { z } from 'zod';
import { RUDDER_LIMIT_CAP_DEG } from './scenarioLimits';
import * as L from './scenarioLimits';
import { avoidanceSchema } from './avoidanceSchema';

const finite = (what = 'must be a finite number') => z.number({ error: what }).refine(Number.isFinite, what);
const between = (lo: number, hi: number, unit = '') =>
  finite().gte(lo, `must be ≥ ${lo}${unit}`).lte(hi, `must be ≤ ${hi}${unit}`);

const range = (lo: number, hi: number, unit = '') =>
  z
    .object({ min: between(lo, hi, unit), max: between(lo, hi, unit) })
    .strict()
    .refine((r) => r.min <= r.max, { message: 'min must be ≤ max', path: ['min'] });

const latDeg = () => between(-L.MAX_ABS_LAT_DEG, L.MAX_ABS_LAT_DEG, '°');
const lngDeg = () => between(-L.MAX_ABS_LNG_DEG, L.MAX_ABS_LNG_DEG, '°');
const point = z.object({ latDeg: latDeg(), lngDeg: lngDeg() }).strict();

export const trafficSchema = z
  .object({
    seed: z.int('must be a whole number'),
    count: z
      .int('must be a whole number')
      .gte(1, 'must be ≥ 1')
      .lte(L.MAX_TRAFFIC_SHIPS, `must be ≤ ${L.MAX_TRAFFIC_SHIPS}`),
    area: z
      .object({ south: latDeg(), west: lngDeg(), north: latDeg(), east: lngDeg() })
      .strict()
      .refine((a) => a.north > a.south, { message: 'must be north of south', path: ['north'] })
      .refine((a) => a.east !== a.west, { message: 'must differ from west', path: ['east'] })
      .optional(),
    lane: z
      .object({
        from: point,
        to: point,
        widthM: between(0, L.MAX_LANE_WIDTH_M, ' m'),
        oneWay: z.boolean().optional(),
      })
      .strict()
      .refine((l) => l.from.latDeg !== l.to.latDeg || l.from.lngDeg !== l.to.lngDeg, {
        message: 'must differ from lane.from',
        path: ['to'],
      })
      .optional(),
    model: z.enum(['nomoto', 'mmg'], 'must be "nomoto" or "mmg"').optional(),
    lengthM: range(L.MIN_LENGTH_M, L.MAX_LENGTH_M, ' m').optional(),
    lengthToBreadth: range(L.MIN_LENGTH_TO_BREADTH, L.MAX_LENGTH_TO_BREADTH).optional(),
    speedKn: range(L.MIN_SPEED_KN, L.MAX_SPEED_KN, ' kn').optional(),
    kPrime: range(L.MIN_GENERATED_NOMOTO_PRIME, L.MAX_K_PRIME).optional(),
    tPrime: range(L.MIN_GENERATED_NOMOTO_PRIME, L.MAX_T_PRIME).optional(),
    rudder: z
      .object({
        rateDegPerS: between(L.MIN_RUDDER_RATE_DEG_PER_S, L.MAX_RUDDER_RATE_DEG_PER_S, '°/s').optional(),
        maxDeg: between(L.MIN_RUDDER_LIMIT_DEG, RUDDER_LIMIT_CAP_DEG, '°').optional(),
      })
      .strict()
      .optional(),
    namePrefix: z.string().min(1, 'must not be empty').optional(),
    /** The generated ships' collision avoidance (avoidanceSchema.ts); absent: TRAFFIC_AVOIDANCE_DEFAULT. */
    avoidance: avoidanceSchema.optional(),
  })
  .strict()
  .refine((t) => (t.area === undefined) !== (t.lane === undefined), {
    message: 'give exactly one of "area" or "lane"',
  });

export const encountersSchema = z
  .object({
    cpaAlarmM: between(1, L.MAX_CPA_ALARM_M, ' m').optional(),
    tcpaAlarmS: between(1, L.MAX_TCPA_ALARM_S, ' s').optional(),
    checkEveryS: between(L.MIN_CHECK_EVERY_S, L.MAX_CHECK_EVERY_S, ' s').optional(),
  })
  .strict();

export type TrafficInput = z.output<typeof trafficSchema>;
export type EncountersInput = z.output<typeof encountersSchema>;
