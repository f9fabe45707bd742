/**
 * AIS tracks (aisCsv.ts) as scenario ships: each vessel a "recorded" ship (sim/models/recordedTrack.ts)
 * with role "traffic", its track the reported fixes (heading as reported, else the course over
 * ground, else the leg's course), its size from the file's Length/Width where given (else a
 * DEFAULT_LENGTH_M × DEFAULT_BREADTH_M coaster, said in the notes). The scenario's rules still
 * apply when the ships are loaded with the own ship (io/scenario.ts validateScenario).
 */
import type { ScenarioShip } from '../scenario';
import { MAX_BREADTH_TO_LENGTH, MAX_NAME_LENGTH, MIN_LENGTH_M, MIN_SPEED_KN } from '../scenarioLimits';
import type { AisImport } from './aisCsv';

export const DEFAULT_LENGTH_M = 50;
export const DEFAULT_BREADTH_M = 10;
/** The scenario's start latitude bound (a ship's start must be within ±89°). */
const MAX_START_LAT_DEG = 89;

export interface AisShips {
  readonly ships: ScenarioShip[];
  /** What was assumed or left out, in words (sizes assumed, vessels outside ±89°). */
  readonly notes: string[];
  /** Seconds from the first report to the last. */
  readonly spanS: number;
}

export function aisTrafficShips(imp: AisImport): AisShips {
  const ships: ScenarioShip[] = [];
  let sized = 0;
  let polar = 0;
  let spanS = 0;
  for (const v of imp.vessels) {
    if (v.fixes.length === 0) continue;
    if (v.fixes.some((f) => Math.abs(f.latDeg) > MAX_START_LAT_DEG)) {
      polar++;
      continue;
    }
    spanS = Math.max(spanS, v.fixes.at(-1)!.tS);
    const lengthM = v.lengthM !== null && v.lengthM >= MIN_LENGTH_M && v.lengthM <= 600 ? v.lengthM : null;
    if (lengthM === null) sized++;
    const L = lengthM ?? DEFAULT_LENGTH_M;
    const widthM =
      lengthM !== null && v.widthM !== null ? v.widthM : lengthM === null ? DEFAULT_BREADTH_M : L / 6;
    const B = Math.min(widthM, MAX_BREADTH_TO_LENGTH * L);
    const first = v.fixes[0];
    const track = v.fixes.map((f) => {
      const h = Number.isFinite(f.headingDeg) ? f.headingDeg : f.cogDeg;
      return {
        atS: f.tS,
        latDeg: f.latDeg,
        lngDeg: f.lngDeg,
        ...(Number.isFinite(h) ? { headingDeg: h } : {}),
      };
    });
    const sog = v.fixes.find((f) => Number.isFinite(f.sogKn))?.sogKn ?? 1;
    ships.push({
      name: v.name.slice(0, MAX_NAME_LENGTH),
      role: 'traffic',
      model: { type: 'recorded', mmsi: v.mmsi, track },
      lengthM: L,
      breadthM: B,
      // Not used by a recorded ship (its track sets its speed); within the schema's bounds.
      speedKn: Math.min(60, Math.max(MIN_SPEED_KN, sog)),
      rudder: { rateDegPerS: 2.5, maxDeg: 35 },
      start: { latDeg: first.latDeg, lngDeg: first.lngDeg, headingDeg: track[0].headingDeg ?? 0 },
      rudderCommands: [],
    });
  }
  const notes: string[] = [];
  if (sized > 0)
    notes.push(
      `${sized} vessel(s) without a usable Length drawn as ${DEFAULT_LENGTH_M} × ${DEFAULT_BREADTH_M} m`,
    );
  if (polar > 0) notes.push(`${polar} vessel(s) beyond ±${MAX_START_LAT_DEG}° latitude left out`);
  return { ships, notes, spanS };
}
