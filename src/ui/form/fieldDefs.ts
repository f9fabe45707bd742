/**
 * The ship and start inputs as a data table: accessible label (a contract — tests and users rely on
 * these exact names), default, limits with the reason shown when a value is refused, the file's
 * name for the field, and the tooltip. The limits are the scenario file's (io/scenarioLimits.ts,
 * the schema reads the same constants), so a field accepts exactly what a file may hold; the
 * cross-field rules are applied by running the file loader's own validation (ui/form/formCheck.ts).
 * Pure: no DOM, so the validation is unit-tested in Node.
 */
import { DEFAULT_MAX_RUDDER_DEG } from '../../sim/models/rudder';
import { DEFAULT_RUDDER_COMMAND_DEG } from '../../app/run/helm';
import type { FieldId } from '../../app/form/formValues';
import * as L from '../../io/scenarioLimits';
import { readNumber } from '../../app/form/numberText';

export type { FieldId, FieldValues, ModelChoice } from '../../app/form/formValues';
export interface FieldDef {
  readonly id: FieldId;
  readonly label: string;
  readonly defaultValue: number;
  readonly min: number;
  readonly max: number;
  /** Whether the minimum itself is allowed (the maximum always is, as in the file). */
  readonly minInclusive: boolean;
  /** The field in a scenario file's ship (`ships[i].<filePath>`): its problems there are this field's. */
  readonly filePath: string;
  readonly step: string;
  readonly tooltip: string;
  /** Changeable while the ship runs (only the rudder command). */
  readonly live?: boolean;
  /** Why a value below the minimum is refused, when there is a physical reason to say. */
  readonly whyPositive?: string;
}

// Defaults: the seed paper's VLCC off Chittagong (Karnaphuli river mouth), a 35° starboard turn.
export const FIELD_DEFS: readonly FieldDef[] = [
  {
    id: 'latDeg',
    label: 'Latitude (°)',
    defaultValue: 22.2,
    min: -L.MAX_ABS_LAT_DEG,
    max: L.MAX_ABS_LAT_DEG,
    minInclusive: true,
    filePath: 'start.latDeg',
    step: 'any',
    tooltip: 'Start latitude in decimal degrees, north positive. Or click the map.',
  },
  {
    id: 'lngDeg',
    label: 'Longitude (°)',
    defaultValue: 91.8,
    min: -L.MAX_ABS_LNG_DEG,
    max: L.MAX_ABS_LNG_DEG,
    minInclusive: true,
    filePath: 'start.lngDeg',
    step: 'any',
    tooltip: 'Start longitude in decimal degrees, east positive. Or click the map.',
  },
  {
    id: 'kPrime',
    label: 'K′',
    defaultValue: 1.4,
    min: 0,
    max: L.MAX_K_PRIME,
    minInclusive: false,
    filePath: 'model.kPrime',
    step: 'any',
    tooltip:
      "Nomoto's non-dimensional turning gain K′ = K·L/U: how strongly the ship turns per unit rudder (a VLCC ≈ 1.4).",
    whyPositive: 'a ship with K′ ≤ 0 would not turn toward its rudder',
  },
  {
    id: 'tPrime',
    label: 'T′',
    defaultValue: 2.9,
    min: 0,
    max: L.MAX_T_PRIME,
    minInclusive: false,
    filePath: 'model.tPrime',
    step: 'any',
    tooltip:
      "Nomoto's non-dimensional time constant T′ = T·U/L: how sluggishly the turn builds up (a VLCC ≈ 2.9).",
    whyPositive: 'the first-order model needs T′ > 0',
  },
  {
    id: 'lengthM',
    label: 'Ship length (m)',
    defaultValue: 320,
    min: L.MIN_LENGTH_M,
    max: L.MAX_LENGTH_M,
    minInclusive: true,
    filePath: 'lengthM',
    step: 'any',
    tooltip: 'Length between perpendiculars L, metres.',
  },
  {
    id: 'breadthM',
    label: 'Ship breadth (m)',
    defaultValue: 58,
    min: 0,
    max: L.MAX_BREADTH_M,
    minInclusive: false,
    filePath: 'breadthM',
    step: 'any',
    tooltip: `Moulded breadth B, metres (draws the hull to scale); at most ${L.MAX_BREADTH_TO_LENGTH} × the length.`,
  },
  {
    id: 'speedKn',
    label: 'Ship speed (kn)',
    defaultValue: 15.5,
    min: L.MIN_SPEED_KN,
    max: L.MAX_SPEED_KN,
    minInclusive: true,
    filePath: 'speedKn',
    step: 'any',
    tooltip:
      'Speed through the water U, knots. The K-T model holds it constant; for MMG it is the approach speed (propeller revolutions are solved to hold it on a straight course) and the speed then varies.',
    whyPositive:
      "a ship slower than that does not answer its rudder (and Nomoto's K = K′U/L and T = T′L/U are undefined at rest)",
  },
  {
    id: 'headingDeg',
    label: 'Heading (°)',
    defaultValue: 0,
    min: -L.MAX_ABS_HEADING_DEG,
    max: L.MAX_ABS_HEADING_DEG,
    minInclusive: true,
    filePath: 'start.headingDeg',
    step: 'any',
    tooltip: 'Initial heading, degrees clockwise from true north (0–360; −90 means 270).',
  },
  {
    id: 'rudderRateDegPerS',
    label: 'Rudder velocity (°/s)',
    defaultValue: 1.76,
    min: L.MIN_RUDDER_RATE_DEG_PER_S,
    max: L.MAX_RUDDER_RATE_DEG_PER_S,
    minInclusive: true,
    filePath: 'rudder.rateDegPerS',
    step: 'any',
    tooltip:
      'Steering-gear rate: how fast the rudder swings toward the command (SOLAS: 35° to 30° in 28 s ≈ 2.3 °/s; a huge value acts as an instantaneous rudder).',
    whyPositive: 'a slower rudder never reaches its command within a run',
  },
  {
    id: 'rudderCommandDeg',
    label: 'Rudder command (°)',
    defaultValue: DEFAULT_RUDDER_COMMAND_DEG,
    min: -DEFAULT_MAX_RUDDER_DEG,
    max: DEFAULT_MAX_RUDDER_DEG,
    minInclusive: true,
    filePath: 'rudderCommands[0].deg',
    step: 'any',
    tooltip: `Ordered rudder angle: positive = starboard, negative = port, limit ±${DEFAULT_MAX_RUDDER_DEG}°. Change it at any time.`,
    live: true,
  },
];

export type FieldResult = { ok: true; value: number } | { ok: false; message: string };

/** How the page reads a typed number (app/form/numberText.ts; the panels import it from here). */
export { readNumber };

/**
 * Validates the text typed into a field (readNumber, then the file's limits); the message names
 * the field (its label) and says why, in words a user understands.
 */
export function validateField(def: FieldDef, text: string): FieldResult {
  const no = (why: string): FieldResult => ({ ok: false, message: `${def.label}: ${why}` });
  const n = readNumber(text);
  if (!n.ok) return no(n.why);
  const v = n.value;
  if (def.minInclusive ? v < def.min : v <= def.min) {
    const bound = def.minInclusive ? `at least ${def.min}` : `greater than ${def.min}`;
    return no(`must be ${bound}${def.whyPositive ? `: ${def.whyPositive}` : ''}.`);
  }
  if (v > def.max) return no(`must be at most ${def.max}.`);
  return { ok: true, value: v };
}
