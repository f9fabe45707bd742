/**
 * "A ship whose start is on land is refused" on the page, through the encounter
 * worker's coastline (encounterClient.ts): a loaded file's ships, and the map click that would put
 * the own ship's start there. The messages are the CLI's (io/trafficScenario.ts shipsOnLand) for
 * files, and one naming the ship and the point for a click.
 *
 * A user's action never waits for the coastline index (built seconds after page load): main.ts
 * applies a click, or a load while the index is still being built, at once, and puts things back
 * (saying why, naming the ship) when the answer comes and it is on land. The page then ends as the
 * CLI would: a run started from such a file before the answer came is stopped (the CLI never runs
 * it) and the page goes back to what was there before the load — form, file, queue, and the run
 * the load replaced one Undo away again (lateLandCheck.ts decides what "before" is when several
 * unchecked loads came one over another). A file the CLI accepts keeps all its ships running.
 */
import type { ScenarioShip } from '../../io/scenario';
import { shipFromForm } from '../form/formScenario';
import type { FieldValues } from '../form/formValues';

export interface LandChecker {
  startsOnLand(ships: readonly ScenarioShip[], fileShips?: number): Promise<string[] | null>;
}

/** A probe where the form gives no hull: a point (the smallest hull the schema allows). */
const POINT_HULL = { lengthM: 1, breadthM: 0.5 };

/**
 * The message to show when a start at (latDeg, lngDeg) for the form's ship would be on land, or
 * null when it is on water (or no coastline could be loaded: nothing to refuse with).
 */
export async function clickedStartOnLand(
  land: LandChecker,
  v: FieldValues | null,
  latDeg: number,
  lngDeg: number,
  name: string | null = null,
): Promise<string | null> {
  const form: ScenarioShip | null = v ? shipFromForm(v, []) : null;
  const base = form && name ? { ...form, name } : form;
  const probe = {
    ...(base ?? { name: name ?? 'The ship', ...POINT_HULL }),
    start: { latDeg, lngDeg, headingDeg: base?.start.headingDeg ?? 0 },
  } as ScenarioShip;
  const issues = await land.startsOnLand([probe]);
  if (!issues?.length) return null;
  return `${latDeg.toFixed(5)}°, ${lngDeg.toFixed(5)}° is on land: "${probe.name}" cannot start there (its hull outline meets the coastline).`;
}
