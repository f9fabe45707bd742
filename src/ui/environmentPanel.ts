/**
 * The "Environment" panel: a uniform current (set = where the water flows TO, drift) and a wind
 * (from = where it blows FROM, speed, gusts ±, gust seed), degrees and knots as in the scenario
 * file. "Apply" hands the texts to the app, which checks them by the file schema's rules; a refused
 * entry is named in the panel's alert line and nothing changes. Start and Save scenario use what
 * was applied; a loaded file's environment is shown here. While a run is on, the run keeps the
 * environment it started with: the fields are read-only until Reset.
 */
import {
  EMPTY_ENVIRONMENT_TEXTS,
  ENVIRONMENT_FIELDS,
  describePoints,
  textsFromEnvironment,
  type Environment,
  type EnvironmentTexts,
} from '../app/form/environmentSettings';
import { MAX_CURRENT_DRIFT_KN, MAX_WIND_KN } from '../io/scenarioLimits';

export interface EnvironmentPanel {
  /** Shows `env` (applied or loaded) in the fields. */
  show(env: Environment | undefined): void;
  /** A run is on: the fields are read-only. */
  setRunning(on: boolean): void;
}

const FIELDS: readonly { key: keyof EnvironmentTexts; label: string; title: string }[] = [
  {
    key: 'currentSetDeg',
    label: ENVIRONMENT_FIELDS.currentSetDeg.label,
    title: 'Direction the water flows toward, degrees true',
  },
  {
    key: 'currentDriftKn',
    label: ENVIRONMENT_FIELDS.currentDriftKn.label,
    title: `Speed of the current, 0–${MAX_CURRENT_DRIFT_KN} kn (empty: no current)`,
  },
  {
    key: 'windFromDeg',
    label: ENVIRONMENT_FIELDS.windFromDeg.label,
    title: 'Direction the wind blows from, degrees true',
  },
  {
    key: 'windSpeedKn',
    label: ENVIRONMENT_FIELDS.windSpeedKn.label,
    title: `Mean true wind speed, 0–${MAX_WIND_KN} kn (empty: no wind)`,
  },
  {
    key: 'windGustKn',
    label: ENVIRONMENT_FIELDS.windGustKn.label,
    title: `Largest gust above or below the mean, 0–${MAX_WIND_KN} kn (empty: none)`,
  },
  {
    key: 'windSeed',
    label: ENVIRONMENT_FIELDS.windSeed.label,
    title: 'Integer: the same seed gives the same gusts (empty: 1)',
  },
];

export const WIND_NOTE =
  'Wind acts on MMG ships only (their windage, Isherwood 1972); a Nomoto K-T ship has no windage and no leeway. The current carries every ship.';

export function mountEnvironmentPanel(
  container: HTMLElement,
  apply: (t: EnvironmentTexts) => string[],
): EnvironmentPanel {
  const root = document.createElement('section');
  root.className = 'environment-panel';
  root.setAttribute('aria-labelledby', 'environment-title');
  const title = document.createElement('h2');
  title.id = 'environment-title';
  title.textContent = 'Environment';
  const grid = document.createElement('div');
  grid.className = 'readout-grid';
  const inputs = new Map<keyof EnvironmentTexts, HTMLInputElement>();
  for (const f of FIELDS) {
    const input = document.createElement('input');
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.id = `env-${f.key}`;
    input.title = f.title;
    const label = document.createElement('label');
    label.htmlFor = input.id;
    label.textContent = f.label;
    label.title = f.title;
    grid.append(label, input);
    inputs.set(f.key, input);
  }
  const applyButton = document.createElement('button');
  applyButton.type = 'button';
  applyButton.textContent = 'Apply environment';
  applyButton.title = 'Check the entries; the next Start (and Save scenario) uses them';
  const error = document.createElement('p');
  error.className = 'field-error';
  error.id = 'environment-error';
  error.setAttribute('role', 'alert');
  const status = document.createElement('p');
  status.id = 'environment-status';
  status.setAttribute('role', 'status');
  const note = document.createElement('p');
  note.className = 'telegraph-note';
  note.textContent = WIND_NOTE;
  root.append(title, grid, applyButton, error, status, note);
  container.append(root);

  const texts = (): EnvironmentTexts => {
    const out: Record<string, string> = { ...EMPTY_ENVIRONMENT_TEXTS };
    for (const [k, el] of inputs) out[k] = el.value;
    return out as unknown as EnvironmentTexts;
  };
  const describe = (env: Environment | undefined): string => {
    const parts: string[] = [];
    const points = describePoints(env);
    const c = env?.current;
    if (points) parts.push(`current: ${points}`);
    else if (c) parts.push(`current ${c.driftKn} kn to ${c.setDeg}°`);
    const w = env?.wind;
    if (w) parts.push(`wind ${w.speedKn} kn from ${w.fromDeg}°${w.gustKn ? `, gusts ±${w.gustKn} kn` : ''}`);
    return parts.length ? `Next Start: ${parts.join('; ')}.` : 'Next Start: still water, no wind.';
  };
  const panel: EnvironmentPanel = {
    show(env) {
      const t = textsFromEnvironment(env);
      for (const [k, el] of inputs) el.value = t[k];
      status.textContent = describe(env);
    },
    setRunning(on) {
      for (const el of inputs.values()) el.readOnly = on;
      applyButton.disabled = on;
      applyButton.title = on
        ? 'The run keeps the environment it started with: Reset to change it'
        : 'Check the entries; the next Start (and Save scenario) uses them';
    },
  };
  const doApply = () => {
    const issues = apply(texts());
    error.textContent = issues.length ? `Not applied, nothing changed — ${issues.join('; ')}` : '';
    for (const f of FIELDS) {
      // A problem names its field by its label ("Current drift (kn): …"), or a whole group by the
      // file's path ("environment.current: …").
      const group = ENVIRONMENT_FIELDS[f.key].path.replace(/\.[^.]+$/, '');
      const bad = issues.some((i) => i.startsWith(`${f.label}:`) || i.startsWith(`${group}:`));
      inputs.get(f.key)!.setAttribute('aria-invalid', String(bad));
    }
  };
  applyButton.addEventListener('click', doApply);
  for (const el of inputs.values())
    el.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') doApply();
    });
  panel.show(undefined);
  return panel;
}
