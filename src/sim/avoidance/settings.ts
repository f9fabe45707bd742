/**
 * Per-ship avoidance settings (the scenario's `"avoidance"` field) and their defaults, in one place.
 * SI units: metres and seconds.
 */

export interface AvoidanceSettings {
  readonly rules: 'colreg';
  /** A target whose predicted CPA is below this (m) is a risk of collision; a manoeuvre must give at least this. */
  readonly safeCpaM: number;
  /** Look this far ahead (s): a target is a risk only when 0 < TCPA ≤ horizonS; candidate courses are checked for land over it. */
  readonly horizonS: number;
  /** The stand-on ship may act on her own only at TCPA ≤ this (s), when the give-way ship is not acting. */
  readonly standOnActS: number;
}

/** `"none"`: the ship keeps no lookout (file ships' default). */
export type AvoidanceOption = 'none' | AvoidanceSettings;

export const DEFAULT_AVOIDANCE: AvoidanceSettings = {
  rules: 'colreg',
  safeCpaM: 1852,
  horizonS: 1200,
  standOnActS: 360,
};

/** Settings with every field not given taken from DEFAULT_AVOIDANCE; throws on values that cannot work. */
export function avoidanceSettings(given: Partial<AvoidanceSettings> = {}): AvoidanceSettings {
  const s: AvoidanceSettings = { ...DEFAULT_AVOIDANCE, ...given };
  if (s.rules !== 'colreg') throw new RangeError(`avoidance rules must be "colreg" (got ${String(s.rules)})`);
  if (!(s.safeCpaM > 0)) throw new RangeError(`safeCpaM must be > 0 (got ${s.safeCpaM})`);
  if (!(s.horizonS > 0)) throw new RangeError(`horizonS must be > 0 (got ${s.horizonS})`);
  if (!(s.standOnActS > 0 && s.standOnActS <= s.horizonS)) {
    throw new RangeError(`standOnActS must be in (0, horizonS] (got ${s.standOnActS})`);
  }
  return s;
}
