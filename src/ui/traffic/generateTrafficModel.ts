/**
 * The "Generate traffic" control's values in the terms of the scenario file's top-level
 * `"traffic"` field — `{ "seed", "count", "area": { "south", "west", "north", "east" } }` or
 * `{ "seed", "count", "lane": { "from": { "latDeg", "lngDeg" }, "to": { … }, "widthM", "oneWay" } }`
 * — and their checks (pure), each message naming its field as the page shows it. Numbers are read
 * as the ship form reads them (fieldDefs.ts readNumber: "1,000" is refused, not read as 1); the
 * bounds are the file's (io/scenarioLimits.ts, as io/trafficSchema.ts reads them) but for the ship
 * count, which the page holds lower (MAX_PAGE_TRAFFIC_SHIPS, and the message says so); the app then
 * validates the whole `"traffic"` field with the file's own schema.
 */
import type { TrafficSpec } from '../../app/traffic/trafficPanels';
import {
  MAX_ABS_LAT_DEG,
  MAX_ABS_LNG_DEG,
  MAX_LANE_WIDTH_M,
  MAX_PAGE_TRAFFIC_SHIPS,
  MAX_TRAFFIC_SHIPS,
} from '../../io/scenarioLimits';
import { readNumber } from '../form/fieldDefs';

export type { TrafficSpec } from '../../app/traffic/trafficPanels';

export type TrafficRegionKind = 'area' | 'lane';

export interface TrafficFormTexts {
  readonly seed: string;
  readonly count: string;
  /** Which region the ships are generated in (default "area"). */
  readonly region?: TrafficRegionKind;
  readonly south: string;
  readonly west: string;
  readonly north: string;
  readonly east: string;
  readonly fromLat?: string;
  readonly fromLng?: string;
  readonly toLat?: string;
  readonly toLng?: string;
  readonly widthM?: string;
  /** "on" when "One way" is ticked. */
  readonly oneWay?: string;
}

/** The page's label of each text field (a contract with the e2e tests and users). */
export const TRAFFIC_LABELS = {
  seed: 'Seed',
  count: 'Ships',
  south: 'South (°)',
  west: 'West (°)',
  north: 'North (°)',
  east: 'East (°)',
  fromLat: 'From latitude (°)',
  fromLng: 'From longitude (°)',
  toLat: 'To latitude (°)',
  toLng: 'To longitude (°)',
  widthM: 'Lane width (m)',
} as const;

/** The spec, or the list of problems (one sentence each, naming the field). */
export function parseTrafficForm(t: TrafficFormTexts): { spec: TrafficSpec } | { errors: string[] } {
  const errors: string[] = [];
  const num = (label: string, text: string | undefined): number => {
    const r = readNumber(text ?? '');
    if (!r.ok) {
      errors.push(
        `${label}: must be a number (got "${text ?? ''}")${r.why.includes('thousands') ? ` — ${r.why}` : ''}`,
      );
      return NaN;
    }
    return r.value;
  };
  const within = (label: string, v: number, max: number) => {
    if (Number.isFinite(v) && Math.abs(v) > max) errors.push(`${label}: must be within ±${max} (got ${v})`);
  };
  const seed = num('Seed', t.seed);
  const count = num('Ships', t.count);
  if (Number.isFinite(seed) && (!Number.isInteger(seed) || seed < 0))
    errors.push(`Seed: must be a whole number ≥ 0 (got ${seed})`);
  if (Number.isFinite(count) && (!Number.isInteger(count) || count < 1 || count > MAX_PAGE_TRAFFIC_SHIPS))
    errors.push(
      `Ships: must be a whole number from 1 to ${MAX_PAGE_TRAFFIC_SHIPS} — the page runs at most ` +
        `${MAX_PAGE_TRAFFIC_SHIPS} generated ships; a scenario file's "traffic" may ask for up to ` +
        `${MAX_TRAFFIC_SHIPS} (got ${count})`,
    );

  if (t.region === 'lane') {
    const L = TRAFFIC_LABELS;
    const fromLat = num(L.fromLat, t.fromLat);
    const fromLng = num(L.fromLng, t.fromLng);
    const toLat = num(L.toLat, t.toLat);
    const toLng = num(L.toLng, t.toLng);
    const widthM = num(L.widthM, t.widthM);
    within(L.fromLat, fromLat, MAX_ABS_LAT_DEG);
    within(L.toLat, toLat, MAX_ABS_LAT_DEG);
    within(L.fromLng, fromLng, MAX_ABS_LNG_DEG);
    within(L.toLng, toLng, MAX_ABS_LNG_DEG);
    if (Number.isFinite(widthM) && (widthM < 0 || widthM > MAX_LANE_WIDTH_M))
      errors.push(`${L.widthM}: must be from 0 to ${MAX_LANE_WIDTH_M} m (got ${widthM})`);
    if (fromLat === toLat && fromLng === toLng) errors.push(`${L.toLat}: the lane's ends must differ`);
    if (errors.length) return { errors };
    const lane = {
      from: { latDeg: fromLat, lngDeg: fromLng },
      to: { latDeg: toLat, lngDeg: toLng },
      widthM,
      ...(t.oneWay === 'on' ? { oneWay: true } : {}),
    };
    return { spec: { seed, count, lane } };
  }

  const south = num('South (°)', t.south);
  const west = num('West (°)', t.west);
  const north = num('North (°)', t.north);
  const east = num('East (°)', t.east);
  within('South (°)', south, MAX_ABS_LAT_DEG);
  within('North (°)', north, MAX_ABS_LAT_DEG);
  within('West (°)', west, MAX_ABS_LNG_DEG);
  within('East (°)', east, MAX_ABS_LNG_DEG);
  if (Number.isFinite(south) && Number.isFinite(north) && south >= north)
    errors.push(`North (°): must be north of South (got ${north} ≤ ${south})`);
  if (Number.isFinite(west) && Number.isFinite(east) && west === east)
    errors.push('East (°): must differ from West');
  if (errors.length) return { errors };
  return { spec: { seed, count, area: { south, west, north, east } } };
}
