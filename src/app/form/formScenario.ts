/**
 * The form's ship as a scenario ship, and its model ghost (pure: no DOM, unit-tested in Node).
 *
 * A ghost is a second ship of the other model (Nomoto K-T ↔ MMG) that starts from the same
 * position and heading and receives the same rudder commands as the own ship, live. It says so in
 * its scenario entry (`"role": "own", "ghostOf": 0`); its name (GHOST_PREFIX) is only a label.
 */
import type { ScenarioShip } from '../../io/scenario';
import { DEFAULT_MAX_RUDDER_DEG } from '../../sim/models/rudder';
import { KVLCC2 } from '../../sim/presets/kvlcc2';
import { MMG_PRESETS } from '../../sim/presets/index';
import type { FieldValues, ModelChoice } from './formValues';

export const GHOST_PREFIX = 'Ghost: ';

/** The preset a Nomoto ship's ghost uses (the only built-in MMG hull). */
export const DEFAULT_GHOST_PRESET = 'KVLCC2';

/** The MMG preset's principal dimensions, m (for the form's read-only L and B). */
export function presetDimensions(preset: string): { lengthM: number; breadthM: number } | null {
  const p = MMG_PRESETS[preset];
  return p ? { lengthM: p.lengthM, breadthM: p.breadthM } : null;
}

/** The own ship as the form describes it (with `commands` as its rudder schedule). */
export function shipFromForm(v: FieldValues, commands: ScenarioShip['rudderCommands']): ScenarioShip {
  const model = v.model ?? { type: 'nomoto' };
  return {
    name: 'Own ship',
    role: 'own',
    model:
      model.type === 'mmg'
        ? { type: 'mmg', preset: model.preset }
        : { type: 'nomoto', kPrime: v.kPrime, tPrime: v.tPrime },
    lengthM: v.lengthM,
    breadthM: v.breadthM,
    speedKn: v.speedKn,
    rudder: { rateDegPerS: v.rudderRateDegPerS, maxDeg: DEFAULT_MAX_RUDDER_DEG },
    start: { latDeg: v.latDeg, lngDeg: v.lngDeg, headingDeg: v.headingDeg },
    rudderCommands: commands,
  };
}

/**
 * The ghost of `own`: the other model, same start, speed, rudder gear and schedule.
 *   - own MMG → a Nomoto ship with the form's K′/T′ and the own ship's L and B;
 *   - own Nomoto → MMG KVLCC2 (its L/B are fixed by the preset, whatever the own ship's size).
 */
export function ghostShipFor(own: ScenarioShip, v: FieldValues, ownIndex = 0): ScenarioShip {
  if (own.model.type === 'mmg') {
    return {
      ...own,
      role: 'own',
      ghostOf: ownIndex,
      name: `${GHOST_PREFIX}Nomoto K-T (K′ ${v.kPrime}, T′ ${v.tPrime})`,
      model: { type: 'nomoto', kPrime: v.kPrime, tPrime: v.tPrime },
    };
  }
  return {
    ...own,
    role: 'own',
    ghostOf: ownIndex,
    name: `${GHOST_PREFIX}MMG ${DEFAULT_GHOST_PRESET}`,
    model: { type: 'mmg', preset: DEFAULT_GHOST_PRESET },
    lengthM: KVLCC2.lengthM,
    breadthM: KVLCC2.breadthM,
  };
}

/** A sentence saying what the ghost will be, for the form (null when the ghost is the same hull). */
export function ghostNote(v: Pick<FieldValues, 'lengthM' | 'breadthM'> & { model?: ModelChoice }): string {
  const model = v.model ?? { type: 'nomoto' };
  if (model.type === 'mmg') return 'The ghost is a Nomoto K-T ship with the K′ and T′ above, same L and B.';
  const same = v.lengthM === KVLCC2.lengthM && v.breadthM === KVLCC2.breadthM;
  return same
    ? `The ghost is MMG ${DEFAULT_GHOST_PRESET} (same L and B).`
    : `The ghost is MMG ${DEFAULT_GHOST_PRESET}: L ${KVLCC2.lengthM} m, B ${KVLCC2.breadthM} m, not your ship's size (no other MMG hull is built in).`;
}

/** Ship indices that take the user's live rudder commands: every "own" ship (ghosts are own ships). */
export function commandTargets(ships: readonly { role?: 'own' | 'traffic' }[]): number[] {
  const out: number[] = [];
  ships.forEach((s, i) => {
    if ((s.role ?? 'own') === 'own') out.push(i);
  });
  return out;
}

/**
 * A ship queued beside the form's ship ("Add ship", to compare hulls): an own ship, so it takes
 * your live commands too and is charted beside yours; not a ghost.
 */
export function queuedShip(ship: ScenarioShip, name: string): ScenarioShip {
  const { ghostOf: _ghostOf, ...rest } = ship;
  return { ...rest, name, role: 'own' };
}
