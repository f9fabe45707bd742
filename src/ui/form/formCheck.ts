/**
 * The whole form's check, one set of rules with the file loader: each field against the file's own
 * limits (fieldDefs.ts), then the scenario Start would run — the form's ship and its ghost —
 * through the file loader's validation (io/scenario.ts validateScenario: the schema and the
 * cross-field rules such as breadth ≤ 0.6 L, the Nomoto time constant against the step, the rudder
 * command within the ship's limit). So the form accepts exactly what a file would, and a problem
 * found there is shown at the field it belongs to, named by its label (a file names it by its JSON
 * path). Pure: no DOM (the page's inputPanel.ts and the fuzz test both call it).
 */
import { ghostShipFor, shipFromForm } from '../../app/form/formScenario';
import { ScenarioError, validateScenario, type Scenario } from '../../io/scenario';
import { FIELD_DEFS, validateField, type FieldDef } from './fieldDefs';
import type { FieldId, FieldValues, ModelChoice } from '../../app/form/formValues';

export interface FormContext {
  readonly model: ModelChoice;
  readonly ghost: boolean;
  /** The run's step, s: a loaded file's dtS, else the default. */
  readonly dtS: number;
  /** The steered ship's rudder limit, degrees (the rudder command field accepts ±this). */
  readonly maxRudderDeg: number;
}

export interface FieldProblem {
  /** The field it belongs to (null only for a problem no field can mend; none is known). */
  readonly field: FieldId | null;
  /** Starts with the field's label. */
  readonly message: string;
}

export interface FormCheck {
  /** The values, or null while there is any problem. */
  readonly values: FieldValues | null;
  /** Field order; at most one per field. */
  readonly problems: readonly FieldProblem[];
  /** The scenario the form describes (validated), or null while there is any problem. */
  readonly scenario: Scenario | null;
}

/** K′/T′ apply to a Nomoto own ship, or to the Nomoto ghost of an MMG ship. */
export function fieldApplies(id: FieldId, ctx: Pick<FormContext, 'model' | 'ghost'>): boolean {
  return !((id === 'kPrime' || id === 'tPrime') && ctx.model.type === 'mmg' && !ctx.ghost);
}

/** The field's definition with the steered ship's rudder limit. */
export function defFor(def: FieldDef, maxRudderDeg: number): FieldDef {
  return def.id === 'rudderCommandDeg' ? { ...def, min: -maxRudderDeg, max: maxRudderDeg } : def;
}

/** The file's words in a loader message, as the page says them (the page has no dtS field). */
const PAGE_WORDS: readonly [RegExp, string][] = [
  [/\blengthM\b/g, 'the length'],
  [/\bbreadthM\b/g, 'the breadth'],
  [/\bspeedKn\b/g, 'the speed'],
  [/\bkPrime\b/g, 'K′'],
  [/\btPrime\b/g, 'T′'],
  [/\brudder\.maxDeg\b/g, 'rudder limit'],
  [/, or a smaller dtS\b/g, ''],
  [/\bthe step dtS\b/g, 'the step'],
  [/\bdtS\b/g, 'the step'],
];

/** A loader problem (`ships[i].<path>: reason (got x)`) as the form shows it, at its field. */
export function problemOfIssue(issue: string): FieldProblem {
  const m = /^ships\[\d+\]\.([\w.[\]]+): (.*)$/s.exec(issue);
  const def = m ? FIELD_DEFS.find((d) => d.filePath === m[1]) : undefined;
  if (!m || !def) return { field: null, message: issue };
  let reason = m[2].replace(/ \(got [^)]*\)$/, '');
  for (const [re, word] of PAGE_WORDS) reason = reason.replace(re, word);
  return { field: def.id, message: `${def.label}: ${reason}.`.replace(/\.\.$/, '.') };
}

/** The form's ship (and ghost) as the scenario Start runs, with the file's rules applied. */
export function formScenario(v: FieldValues, ctx: FormContext): Scenario {
  const own = shipFromForm(v, [{ atS: 0, deg: v.rudderCommandDeg }]);
  const ship = { ...own, rudder: { ...own.rudder, maxDeg: ctx.maxRudderDeg } };
  const ships = v.ghost ? [ship, ghostShipFor(ship, v)] : [ship];
  return validateScenario({ version: 1, name: 'Interactive run', dtS: ctx.dtS, ships });
}

/** Checks the typed texts (by field id) as the page does on every keystroke. */
export function checkForm(texts: Readonly<Record<FieldId, string>>, ctx: FormContext): FormCheck {
  const problems: FieldProblem[] = [];
  const out: Partial<Record<FieldId, number>> = {};
  for (const def of FIELD_DEFS) {
    const r = validateField(defFor(def, ctx.maxRudderDeg), texts[def.id] ?? '');
    if (r.ok) out[def.id] = r.value;
    else if (fieldApplies(def.id, ctx)) problems.push({ field: def.id, message: r.message });
    // A field that does not apply and does not parse takes its default (it is not used).
    else out[def.id] = def.defaultValue;
  }
  if (problems.length > 0) return { values: null, problems, scenario: null };
  const values: FieldValues = { ...(out as Record<FieldId, number>), model: ctx.model, ghost: ctx.ghost };
  try {
    return { values, problems: [], scenario: formScenario(values, ctx) };
  } catch (e) {
    if (!(e instanceof ScenarioError)) throw e;
    const seen = new Set<FieldId | null>();
    for (const p of e.issues.map(problemOfIssue))
      if (!seen.has(p.field)) {
        seen.add(p.field);
        problems.push(p);
      }
    const order = (p: FieldProblem) =>
      p.field === null ? FIELD_DEFS.length : FIELD_DEFS.findIndex((d) => d.id === p.field);
    problems.sort((a, b) => order(a) - order(b));
    return { values: null, problems, scenario: null };
  }
}

/** One line saying what keeps the form from starting (the first problem, by its field's label), or null. */
export function formProblem(check: FormCheck): string | null {
  const p = check.problems;
  if (p.length === 0) return null;
  return `${p[0].message}${p.length > 1 ? ` (and ${p.length - 1} more field${p.length > 2 ? 's' : ''} marked)` : ''}`;
}
