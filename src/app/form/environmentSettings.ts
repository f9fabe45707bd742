/**
 * The environment (current, wind) the next Start gives the run, as the page's Environment panel
 * edits it (pure: no DOM). Entries are checked by the scenario file's own schema
 * (io/scenario.ts validateEnvironment), so the page refuses exactly what a file would — drift
 * above 10 kn, wind above 100 kn — with the file's reason, naming the field by its label; a refused entry
 * changes nothing. A loaded file's environment is taken as it is (a point field of currents too,
 * which the panel shows but cannot edit point by point).
 */
import { ScenarioError, validateEnvironment, type Scenario } from '../../io/scenario';
import { readNumber } from './numberText';

export type Environment = NonNullable<Scenario['environment']>;

/** The panel's fields, as typed (degrees and knots; empty = none). */
export interface EnvironmentTexts {
  readonly currentSetDeg: string;
  readonly currentDriftKn: string;
  readonly windFromDeg: string;
  readonly windSpeedKn: string;
  readonly windGustKn: string;
  readonly windSeed: string;
}

export const EMPTY_ENVIRONMENT_TEXTS: EnvironmentTexts = {
  currentSetDeg: '',
  currentDriftKn: '',
  windFromDeg: '',
  windSpeedKn: '',
  windGustKn: '',
  windSeed: '',
};

/**
 * The panel's label of each field (a contract with the e2e tests and users) and the file field it
 * edits: messages name the label, as the ship form's do (ui/form/formCheck.ts problemOfIssue).
 */
export const ENVIRONMENT_FIELDS: Readonly<Record<keyof EnvironmentTexts, { label: string; path: string }>> = {
  currentSetDeg: { label: 'Current set (° to)', path: 'environment.current.setDeg' },
  currentDriftKn: { label: 'Current drift (kn)', path: 'environment.current.driftKn' },
  windFromDeg: { label: 'Wind from (°)', path: 'environment.wind.fromDeg' },
  windSpeedKn: { label: 'Wind speed (kn)', path: 'environment.wind.speedKn' },
  windGustKn: { label: 'Gusts (± kn)', path: 'environment.wind.gustKn' },
  windSeed: { label: 'Gust seed', path: 'environment.wind.seed' },
};

/**
 * A file-schema problem (`environment.current.driftKn: must be ≤ 10 kn … (got 11)`) as the panel
 * says it: by the field's label, without the file's "(got …)" (the value is in the field).
 */
export function panelProblem(issue: string): string {
  const m = /^([\w.]+): (.*)$/s.exec(issue);
  const field = m ? Object.values(ENVIRONMENT_FIELDS).find((f) => f.path === m[1]) : undefined;
  if (!m || !field) return issue;
  const reason = m[2].replace(/ \(got [^)]*\)$/, '').replace(/^must be a finite number$/, 'enter a number');
  return `${field.label}: ${reason}.`.replace(/\.\.$/, '.');
}

/**
 * The environment the texts describe (undefined: still water and air), or the problems, one line
 * each naming the panel's field by its label (`Current drift (kn): …`). Numbers are read as the
 * ship form reads them (ui/form/fieldDefs.ts readNumber: "1,5" is 1.5, "1,000" is refused, not 1).
 */
export function environmentFromTexts(
  t: EnvironmentTexts,
): { env: Environment | undefined } | { issues: string[] } {
  const issues: string[] = [];
  const field = (key: keyof EnvironmentTexts): number | undefined => {
    const text = t[key];
    if (text.trim() === '') return undefined;
    const r = readNumber(text);
    if (r.ok) return r.value;
    issues.push(`${ENVIRONMENT_FIELDS[key].label}: ${r.why}`);
    return NaN;
  };
  const setDeg = field('currentSetDeg');
  const driftKn = field('currentDriftKn');
  const fromDeg = field('windFromDeg');
  const speedKn = field('windSpeedKn');
  const gustKn = field('windGustKn');
  const seed = field('windSeed');
  if (issues.length) return { issues };
  const raw: Record<string, unknown> = {};
  if (setDeg !== undefined || driftKn !== undefined) raw.current = { setDeg, driftKn };
  if (fromDeg !== undefined || speedKn !== undefined || gustKn !== undefined || seed !== undefined)
    raw.wind = { fromDeg, speedKn, gustKn, seed };
  if (!raw.current && !raw.wind) return { env: undefined };
  try {
    return { env: validateEnvironment(raw) };
  } catch (e) {
    if (e instanceof ScenarioError) return { issues: e.issues.map(panelProblem) };
    throw e;
  }
}

/** The texts that show `env` (a point field shows no uniform set/drift: see `describePoints`). */
export function textsFromEnvironment(env: Environment | undefined): EnvironmentTexts {
  const c = env?.current;
  const w = env?.wind;
  const s = (v: number | undefined) => (v === undefined ? '' : String(v));
  return {
    currentSetDeg: c && !c.points ? s(c.setDeg) : '',
    currentDriftKn: c && !c.points ? s(c.driftKn) : '',
    windFromDeg: s(w?.fromDeg),
    windSpeedKn: s(w?.speedKn),
    windGustKn: w && w.gustKn ? s(w.gustKn) : '',
    windSeed: w && w.seed !== 1 ? s(w.seed) : '',
  };
}

/** The environment store: what Start and Save scenario (before a run) use. */
export class EnvironmentSettings {
  private env: Environment | undefined = undefined;
  private readonly listeners = new Set<(env: Environment | undefined) => void>();

  get value(): Environment | undefined {
    return this.env;
  }

  /** Applies the panel's texts; returns the problems (then nothing changed), or [] when applied. */
  apply(t: EnvironmentTexts): string[] {
    const r = environmentFromTexts(t);
    if ('issues' in r) return r.issues;
    // A loaded point field stays unless the user typed a uniform current over it.
    const keepPoints =
      this.env?.current?.points && t.currentSetDeg.trim() === '' && t.currentDriftKn.trim() === '';
    const next: Environment = { ...(r.env ?? {}) };
    if (keepPoints) next.current = this.env!.current;
    this.set(next.current || next.wind ? next : undefined);
    return [];
  }

  /** A loaded file's environment, as it is. */
  set(env: Environment | undefined): void {
    this.env = env;
    for (const h of this.listeners) h(env);
  }

  onChange(handler: (env: Environment | undefined) => void): () => void {
    this.listeners.add(handler);
    return () => this.listeners.delete(handler);
  }
}

/** "a field of 3 measured currents (from the file)", or null for none / a uniform current. */
export function describePoints(env: Environment | undefined): string | null {
  const p = env?.current?.points;
  return p ? `a field of ${p.length} measured current${p.length === 1 ? '' : 's'} (from the file)` : null;
}

/** Where the environment for the next Start is kept across a reload (beside the session's own key). */
const ENVIRONMENT_KEY = 'mts.environment.v1';

/**
 * Keeps `settings` across a reload: what was there (applied in the panel, or a loaded file's) is
 * set again now — checked by the file schema, a stored value it refuses is dropped — and every
 * change is stored. A restored run then sets its own environment over it, as at Start.
 * Storage full or disabled: the environment just is not kept (nothing else depends on it).
 */
export function keepEnvironmentAcrossReload(settings: EnvironmentSettings, storage: Storage): void {
  try {
    const text = storage.getItem(ENVIRONMENT_KEY);
    if (text) settings.set(validateEnvironment(JSON.parse(text)));
  } catch {
    // unreadable, or from an older build: start with still water and air
  }
  settings.onChange((env) => {
    try {
      if (env) storage.setItem(ENVIRONMENT_KEY, JSON.stringify(env));
      else storage.removeItem(ENVIRONMENT_KEY);
    } catch {
      // storage full or disabled
    }
  });
}
