/**
 * Events CSV (DESIGN.md "Events CSV"): one row per traffic event (sim/traffic/encounters.ts) and per
 * avoidance decision (sim/world/systems/avoidance.ts: avoid_head_on, avoid_crossing,
 * avoid_overtaking, avoid_stand_on — `ship` acts for `other`, the CPA columns when she decided —
 * and resume), header `t_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg`; `ship`/`other` are ship
 * names; a cell is empty where the column does not apply (`other` for a grounding, the CPA columns
 * for a collision or grounding). Column names are a contract; keep them exactly.
 */
import type { TrafficEvent } from '../sim/traffic/encounters';
import type { AvoidanceEvent } from '../sim/world/world';
import { csvField, fixed, fixedWrapped } from './trackCsv';

export const EVENTS_CSV_HEADER = 't_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg';

/** A row of the file: the monitor's events and the avoidance decisions are one stream. */
export type EventsCsvEvent = TrafficEvent | AvoidanceEvent;

/**
 * The monitor's log and the avoidance log as one stream in time order. At one time the monitor's
 * check comes first: it saw the world after the step that reached t; the lookout decided at the
 * start of the next step, on that same world.
 */
export function mergedEvents(
  monitor: readonly TrafficEvent[],
  avoidance: readonly AvoidanceEvent[],
): EventsCsvEvent[] {
  if (avoidance.length === 0) return monitor.slice();
  const out: EventsCsvEvent[] = [];
  let a = 0;
  for (const e of monitor) {
    while (a < avoidance.length && avoidance[a].tS < e.tS) out.push(avoidance[a++]);
    out.push(e);
  }
  while (a < avoidance.length) out.push(avoidance[a++]);
  return out;
}

/** One row; `name(i)` gives ship i's name. CPA to the decimetre, TCPA to 0.1 s, positions as in the track CSV. */
export function eventsCsvRow(e: EventsCsvEvent, name: (index: number) => string): string {
  return [
    e.tS.toFixed(3),
    e.kind,
    csvField(name(e.ship)),
    e.other === null ? '' : csvField(name(e.other)),
    e.cpaM === null ? '' : fixed(e.cpaM, 1),
    e.tcpaS === null ? '' : fixed(e.tcpaS, 1),
    fixed(e.latDeg, 8),
    fixedWrapped(e.lngDeg, 8, -180, 180, true),
  ].join(',');
}

/** The whole file: header and one line per event, newline-terminated. */
export function eventsCsv(events: readonly EventsCsvEvent[], name: (index: number) => string): string {
  return [EVENTS_CSV_HEADER, ...events.map((e) => eventsCsvRow(e, name))].join('\n') + '\n';
}
