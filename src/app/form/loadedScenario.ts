/**
 * A scenario file loaded on the page, so that Start replays it exactly as the CLI does: its first
 * ship is shown in the form, and the file keeps, as the template of the form's ship, what the form
 * has no field for — the whole rudder schedule after t = 0, the rudder limit, name and role — and
 * the step dtS. The other ships are queued as they are (schedules, roles, ghosts).
 */
import { ScenarioError, type Scenario, type ScenarioShip } from '../../io/scenario';
import type { FieldId, ModelChoice } from './formValues';

/** What loading needs of the form (ui/form/inputPanel.ts implements it). */
export interface ShipForm {
  setModel(m: ModelChoice): void;
  set(id: FieldId, value: number): void;
  setGhost(on: boolean): void;
  /** The run's step: the form checks its ship against the file's dtS, as the file was checked. */
  setStepS?(dtS: number): void;
}

/** The command in force at t = 0 (the last one due at 0), degrees; 0 without one. */
export function initialCommandDeg(ship: ScenarioShip): number {
  let deg = 0;
  for (const c of [...ship.rudderCommands].sort((a, b) => a.atS - b.atS)) if (c.atS <= 0) deg = c.deg;
  return deg;
}

/**
 * Ship 0's schedule for a Start from the form: the form's command at t = 0, then the loaded
 * ship's commands after t = 0 (none without a loaded template).
 */
export function scheduleFor(
  formCommandDeg: number,
  template: ScenarioShip | null,
): ScenarioShip['rudderCommands'] {
  const later = template ? template.rudderCommands.filter((c) => c.atS > 0) : [];
  return [{ atS: 0, deg: formCommandDeg }, ...later];
}

/** Puts ship 0 of `s` into the form. Throws ScenarioError when the form cannot describe it. */
export function showInForm(form: ShipForm, s: Scenario): void {
  const ship = s.ships[0];
  if (ship.model.type === 'recorded')
    throw new ScenarioError([
      'ships[0].model: a recorded track cannot be your own ship; put the ship you steer first',
    ]);
  if (ship.model.type === 'mmg' && ship.model.preset === undefined)
    throw new ScenarioError([
      'ships[0].model: the page form steers a Nomoto ship or an MMG preset; put one of those first',
    ]);
  form.setStepS?.(s.dtS);
  form.setModel(
    ship.model.type === 'mmg' ? { type: 'mmg', preset: ship.model.preset ?? '' } : { type: 'nomoto' },
  );
  if (ship.model.type === 'nomoto') {
    form.set('kPrime', ship.model.kPrime);
    form.set('tPrime', ship.model.tPrime);
  }
  form.set('lengthM', ship.lengthM);
  form.set('breadthM', ship.breadthM);
  form.set('speedKn', ship.speedKn);
  form.set('rudderRateDegPerS', ship.rudder.rateDegPerS);
  form.set('latDeg', ship.start.latDeg);
  form.set('lngDeg', ship.start.lngDeg);
  form.set('headingDeg', ship.start.headingDeg);
  form.set('rudderCommandDeg', initialCommandDeg(ship));
  // The file's own ghosts (if any) sail as queued ships; the form's ghost would add another.
  form.setGhost(false);
}
