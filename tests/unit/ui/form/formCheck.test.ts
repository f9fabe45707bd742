/**
 * The whole form's check (src/ui/form/formCheck.ts): cross-field rules come from the file loader
 * (io/scenarioRules.ts through validateScenario) and land on the field they belong to, named by
 * its label; Start's tooltip line says which field and what is wrong.
 */
import { describe, expect, it } from 'vitest';
import { FIELD_DEFS, type FieldId } from '../../../../src/ui/form/fieldDefs';
import { checkForm, problemOfIssue, formProblem, type FormContext } from '../../../../src/ui/form/formCheck';

const defaults = Object.fromEntries(FIELD_DEFS.map((d) => [d.id, String(d.defaultValue)])) as Record<
  FieldId,
  string
>;
const nomoto: FormContext = { model: { type: 'nomoto' }, ghost: false, dtS: 0.05, maxRudderDeg: 35 };
const texts = (patch: Partial<Record<FieldId, string>>) => ({ ...defaults, ...patch });

describe('the form, checked by the file loader’s rules', () => {
  it('the defaults pass, and give the scenario Start runs', () => {
    const c = checkForm(defaults, nomoto);
    expect(c.problems).toEqual([]);
    expect(c.scenario?.ships[0].breadthM).toBe(58);
    expect(formProblem(c)).toBeNull();
  });

  it('breadth against length: the file’s 0.6 × L bound, at the breadth field, by its label', () => {
    const c = checkForm(texts({ lengthM: '50', breadthM: '40' }), nomoto);
    expect(c.values).toBeNull();
    expect(c.problems).toEqual([
      {
        field: 'breadthM',
        message: 'Ship breadth (m): must be ≤ 0.6 × the length = 30 m for a ship 50 m long.',
      },
    ]);
    expect(formProblem(c)).toBe('Ship breadth (m): must be ≤ 0.6 × the length = 30 m for a ship 50 m long.');
    // 30 m is the bound itself: allowed, as in a file.
    expect(checkForm(texts({ lengthM: '50', breadthM: '30' }), nomoto).problems).toEqual([]);
  });

  it('T′ against the step: the run’s own dtS (a loaded file’s) decides, as it does for the file', () => {
    // T = T′·L/U = 0.02 · 320 m / 7.97 m/s = 0.80 s: fine at 0.05 s, unstable at 1 s.
    expect(checkForm(texts({ tPrime: '0.02' }), nomoto).problems).toEqual([]);
    const c = checkForm(texts({ tPrime: '0.02' }), { ...nomoto, dtS: 1 });
    expect(c.problems).toHaveLength(1);
    expect(c.problems[0].field).toBe('tPrime');
    expect(c.problems[0].message).toMatch(
      /^T′: gives a time constant T = T′·L\/U = 0\.803 s, shorter than the step = 1 s/,
    );
    expect(c.problems[0].message).toMatch(/need T′ ≥ 0\.0249 for L = 320 m/);
    expect(c.problems[0].message).not.toMatch(/dtS|tPrime|got/);
  });

  it('the MMG ship’s Nomoto ghost is checked too, and its problem is the K′/T′ field’s', () => {
    const mmg: FormContext = { ...nomoto, model: { type: 'mmg', preset: 'KVLCC2' }, dtS: 1 };
    const t = texts({ tPrime: '0.02' });
    // Without the ghost, K′/T′ do not apply (even unparsable); with it, T′ is too short for dtS 1 s.
    expect(checkForm({ ...t, kPrime: 'abc' }, mmg).problems).toEqual([]);
    const c = checkForm(t, { ...mmg, ghost: true });
    expect(c.problems.map((p) => p.field)).toEqual(['tPrime']);
  });

  it('field problems come first and in field order, one per field', () => {
    const c = checkForm(texts({ speedKn: 'x', latDeg: '95', kPrime: '1,000' }), nomoto);
    expect(c.problems.map((p) => p.field)).toEqual(['latDeg', 'kPrime', 'speedKn']);
    expect(formProblem(c)).toBe('Latitude (°): must be at most 89. (and 2 more fields marked)');
  });

  it('a loader problem maps to its field by the file path, in the page’s words', () => {
    expect(problemOfIssue('ships[1].rudder.rateDegPerS: must be ≥ 0.01 °/s (got 0)')).toEqual({
      field: 'rudderRateDegPerS',
      message: 'Rudder velocity (°/s): must be ≥ 0.01 °/s.',
    });
    expect(
      problemOfIssue(
        "ships[0].rudderCommands[0].deg: must be within ±35° (this ship's rudder.maxDeg) (got 40)",
      ),
    ).toEqual({
      field: 'rudderCommandDeg',
      message: "Rudder command (°): must be within ±35° (this ship's rudder limit).",
    });
    expect(problemOfIssue('dtS: must be ≥ 0.001 s').field).toBeNull();
  });
});
