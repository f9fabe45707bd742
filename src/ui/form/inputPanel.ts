/**
 * The ship-and-start form: one labelled input per FIELD_DEFS row, validated as you type
 * (aria-invalid + the reason in text beside it, wired with aria-describedby). While a ship runs,
 * every field but the rudder command is read-only; the rudder command takes effect at once.
 *
 * Above K′ sits the model picker: "Model" (Nomoto K-T | MMG 3-DOF), "Nomoto preset" (fills K′/T′
 * from NOMOTO_PRESETS and names the source) and "MMG preset". With MMG, K′ and T′ are disabled
 * (unless the Nomoto ghost needs them) and L/B are the preset's, read-only. After the fields, the
 * "Ghost: run the other model too" checkbox.
 */
import { ghostNote, presetDimensions } from '../../app/form/formScenario';
import { MMG_PRESET_NAMES } from '../../sim/presets/index';
import { NOMOTO_PRESETS } from '../../sim/presets/nomotoPresets';
import { DEFAULT_DT_S } from '../../sim/world/world';
import {
  FIELD_DEFS,
  validateField,
  type FieldDef,
  type FieldId,
  type FieldValues,
  type ModelChoice,
} from './fieldDefs';
import { checkForm, defFor, fieldApplies, formProblem, type FormCheck } from './formCheck';

export interface InputPanel {
  /** All values, or null while any field is invalid. */
  values(): FieldValues | null;
  isValid(): boolean;
  /** What keeps the form from starting (the first field's problem, by its label), or null. */
  problem(): string | null;
  /** The run's step (a loaded file's dtS): the form checks its ship against it, as a file is. */
  setStepS(dtS: number): void;
  set(id: FieldId, value: number, digits?: number): void;
  setRunning(running: boolean): void;
  /** Called whenever validity or a value changes (typed or set). */
  onChange(handler: (id: FieldId) => void): void;
  /** Called when the user types a valid rudder command (a command from the form; set() never calls it). */
  onRudderCommand(handler: (deg: number) => void): void;
  /** The steered ship's own rudder limit, degrees: the rudder command field accepts ±this. */
  setRudderLimit(maxDeg: number): void;
  /** While another source holds the helm (a trial), the rudder command field is read-only and says so. */
  setRudderHeld(held: boolean): void;
  element(id: FieldId): HTMLInputElement;
  /** One field's value as validation reads it (e.g. "15,5" → 15.5), or null while it is invalid. */
  value(id: FieldId): number | null;
  /** The model picked in the form. */
  model(): ModelChoice;
  /** Picks a model (e.g. from a loaded scenario); MMG fills L and B from the preset. */
  setModel(m: ModelChoice): void;
  /** Ticks or clears "Ghost: run the other model too". */
  setGhost(on: boolean): void;
  /** Raw texts, to keep the user's inputs across a reload. */
  texts(): Record<string, string>;
  restoreTexts(texts: Record<string, string>): void;
}

export function mountInputPanel(container: HTMLElement): InputPanel {
  const form = document.createElement('form');
  form.className = 'input-form';
  form.noValidate = true;
  form.addEventListener('submit', (e) => e.preventDefault());
  const inputs = new Map<FieldId, HTMLInputElement>();
  const errors = new Map<FieldId, HTMLElement>();
  let handler: (id: FieldId) => void = () => {};
  let rudderHandler: (deg: number) => void = () => {};
  let running = false;
  let held = false;
  let rudderLimitDeg = FIELD_DEFS.find((d) => d.id === 'rudderCommandDeg')!.max;
  let stepS: number = DEFAULT_DT_S;
  /** The field's definition, with the rudder command's limit the steered ship's own. */
  const defOf = (def: FieldDef): FieldDef => defFor(def, rudderLimitDeg);
  /** The last whole-form check (formCheck.ts: the file loader's rules). */
  let check: FormCheck = { values: null, problems: [], scenario: null };

  // ---- model picker ------------------------------------------------------------------------
  const modelBlock = document.createElement('div');
  modelBlock.className = 'model-picker';
  const modelSel = select('field-model', 'Model', [
    ['nomoto', 'Nomoto K-T'],
    ['mmg', 'MMG 3-DOF'],
  ]);
  modelSel.select.title =
    'Ship model: Nomoto first-order K-T (constant speed), or the MMG standard method 3-DOF (Yasukawa & Yoshimura 2015: surge, sway, yaw; speed varies).';
  const nomotoSel = select('field-nomoto-preset', 'Nomoto preset', [
    ['', 'Custom K′/T′'],
    ...NOMOTO_PRESETS.map((p, i): [string, string] => [
      String(i),
      `${p.name}: K′ ${p.kPrime}, T′ ${p.tPrime}`,
    ]),
  ]);
  nomotoSel.select.title = 'Fills K′ and T′ from a published source (named below).';
  const mmgSel = select(
    'field-mmg-preset',
    'MMG preset',
    MMG_PRESET_NAMES.map((n): [string, string] => [n, n]),
  );
  mmgSel.select.title =
    'MMG parameter set: KVLCC2 full scale (L 320 m, B 58 m), coefficients of Yasukawa & Yoshimura (2015); sources in src/sim/presets/kvlcc2.ts.';
  const modelNote = document.createElement('p');
  modelNote.className = 'model-note';
  modelNote.id = 'model-note';
  modelNote.setAttribute('aria-live', 'polite');
  modelBlock.append(modelSel.row, nomotoSel.row, mmgSel.row, modelNote);

  const ghostRow = document.createElement('div');
  ghostRow.className = 'ghost-row';
  const ghostLabel = document.createElement('label');
  ghostLabel.className = 'inline-check';
  const ghostBox = document.createElement('input');
  ghostBox.type = 'checkbox';
  ghostBox.id = 'field-ghost';
  ghostBox.title =
    'On Start, a second ship of the other model (Nomoto ↔ MMG) starts from the same position and heading and takes the same rudder commands, live.';
  ghostLabel.append(ghostBox, document.createTextNode(' Ghost: run the other model too'));
  const ghostInfo = document.createElement('p');
  ghostInfo.className = 'model-note';
  ghostInfo.id = 'ghost-note';
  ghostRow.append(ghostLabel, ghostInfo);

  function select(id: string, labelText: string, options: [string, string][]) {
    const row = document.createElement('div');
    row.className = 'field';
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = labelText;
    const sel = document.createElement('select');
    sel.id = id;
    for (const [value, text] of options) {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = text;
      sel.append(o);
    }
    row.append(label, sel);
    return { row, select: sel };
  }

  for (const def of FIELD_DEFS) {
    const row = document.createElement('div');
    row.className = 'field';
    const label = document.createElement('label');
    label.htmlFor = `field-${def.id}`;
    label.textContent = def.label;
    label.title = def.tooltip;
    const input = document.createElement('input');
    input.id = `field-${def.id}`;
    input.name = def.id;
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.value = String(def.defaultValue);
    input.title = def.tooltip;
    const err = document.createElement('span');
    err.id = `error-${def.id}`;
    err.className = 'field-error';
    err.setAttribute('aria-live', 'polite');
    input.setAttribute('aria-describedby', err.id);
    input.addEventListener('input', () => {
      refresh();
      handler(def.id);
      if (def.id === 'rudderCommandDeg') {
        const v = panel.value('rudderCommandDeg');
        if (v !== null) rudderHandler(v);
      }
    });
    row.append(label, input, err);
    if (def.id === 'kPrime') form.append(modelBlock);
    form.append(row);
    inputs.set(def.id, input);
    errors.set(def.id, err);
  }
  form.append(ghostRow);
  container.append(form);

  const isMmg = () => modelSel.select.value === 'mmg';
  /** K′/T′ apply to a Nomoto own ship, or to the Nomoto ghost of an MMG ship. */
  const ktApplies = () => !isMmg() || ghostBox.checked;

  function currentModel(): ModelChoice {
    return isMmg() ? { type: 'mmg', preset: mmgSel.select.value } : { type: 'nomoto' };
  }

  /** Locks and notes that follow from the model choice (and the run state). */
  function applyModel(): void {
    const mmg = isMmg();
    nomotoSel.row.hidden = mmg;
    mmgSel.row.hidden = !mmg;
    const dims = mmg ? presetDimensions(mmgSel.select.value) : null;
    if (dims) {
      for (const [id, v] of [
        ['lengthM', dims.lengthM],
        ['breadthM', dims.breadthM],
      ] as const) {
        const input = inputs.get(id)!;
        if (Number(input.value) !== v || input.value.trim() === '') input.value = String(v);
      }
    }
    for (const def of FIELD_DEFS) {
      const input = inputs.get(def.id)!;
      const presetLocked = mmg && (def.id === 'lengthM' || def.id === 'breadthM');
      input.readOnly = (running && !def.live) || presetLocked || (def.id === 'rudderCommandDeg' && held);
      if (def.id === 'kPrime' || def.id === 'tPrime') input.disabled = !ktApplies();
      input.closest('.field')?.classList.toggle('not-applicable', input.disabled);
    }
    modelSel.select.disabled = running;
    nomotoSel.select.disabled = running;
    mmgSel.select.disabled = running;
    ghostBox.disabled = running;
    const preset = NOMOTO_PRESETS[Number(nomotoSel.select.value)];
    if (mmg)
      modelNote.textContent =
        `MMG 3-DOF, preset ${mmgSel.select.value}: L and B are the preset's (read-only); the speed is the approach speed ` +
        '(propeller revolutions solved to hold it) and drops in a turn.' +
        (ghostBox.checked ? ' K′ and T′ are used by the Nomoto ghost.' : ' K′ and T′ do not apply.');
    else if (nomotoSel.select.value !== '' && preset) modelNote.textContent = `Source: ${preset.source}.`;
    else modelNote.textContent = '';
    const p = parsed();
    ghostInfo.textContent = ghostBox.checked
      ? ghostNote({ lengthM: p.lengthM ?? NaN, breadthM: p.breadthM ?? NaN, model: currentModel() })
      : '';
  }

  /** The Nomoto preset select follows K′/T′: "Custom" once they differ from the preset. */
  function syncNomotoPreset(): void {
    const k = Number(inputs.get('kPrime')!.value);
    const t = Number(inputs.get('tPrime')!.value);
    const i = NOMOTO_PRESETS.findIndex((p) => p.kPrime === k && p.tPrime === t);
    const want = i >= 0 ? String(i) : '';
    if (nomotoSel.select.value !== want) nomotoSel.select.value = want;
  }

  modelSel.select.addEventListener('change', () => {
    applyModel();
    refresh();
    handler('lengthM');
  });
  mmgSel.select.addEventListener('change', () => {
    applyModel();
    refresh();
    handler('lengthM');
  });
  nomotoSel.select.addEventListener('change', () => {
    const p = NOMOTO_PRESETS[Number(nomotoSel.select.value)];
    if (nomotoSel.select.value !== '' && p) {
      inputs.get('kPrime')!.value = String(p.kPrime);
      inputs.get('tPrime')!.value = String(p.tPrime);
    }
    applyModel();
    refresh();
    handler('kPrime');
  });
  ghostBox.addEventListener('change', () => {
    applyModel();
    refresh();
    handler('kPrime');
  });

  function parsed(): Partial<FieldValues> {
    const out: Partial<FieldValues> = {};
    for (const def of FIELD_DEFS) {
      const r = validateField(defOf(def), inputs.get(def.id)!.value);
      if (r.ok) out[def.id] = r.value;
    }
    return out;
  }

  function fieldTexts(): Record<FieldId, string> {
    const t = {} as Record<FieldId, string>;
    for (const [id, input] of inputs) t[id] = input.value;
    return t;
  }

  function refresh(): void {
    const ctx = { model: currentModel(), ghost: ghostBox.checked, dtS: stepS, maxRudderDeg: rudderLimitDeg };
    check = checkForm(fieldTexts(), ctx);
    for (const def of FIELD_DEFS) {
      const input = inputs.get(def.id)!;
      const p = fieldApplies(def.id, ctx) ? check.problems.find((q) => q.field === def.id) : undefined;
      const message = p?.message ?? '';
      input.setAttribute('aria-invalid', message ? 'true' : 'false');
      errors.get(def.id)!.textContent = message;
    }
    syncNomotoPreset();
    const p = parsed();
    if (ghostBox.checked)
      ghostInfo.textContent = ghostNote({
        lengthM: p.lengthM ?? NaN,
        breadthM: p.breadthM ?? NaN,
        model: currentModel(),
      });
  }
  applyModel();
  refresh();

  const panel: InputPanel = {
    values() {
      // Disabled fields (K′/T′ of an MMG ship without a ghost) take their default and block nothing.
      return check.values;
    },
    isValid() {
      return check.values !== null;
    },
    problem() {
      return formProblem(check);
    },
    setStepS(dtS) {
      if (dtS === stepS) return;
      stepS = dtS;
      refresh();
      handler('kPrime');
    },
    set(id, value, digits) {
      const input = inputs.get(id)!;
      input.value = digits === undefined ? String(value) : value.toFixed(digits);
      refresh();
      handler(id);
    },
    setRunning(on) {
      running = on;
      applyModel();
      form.classList.toggle('running', on);
    },
    onChange(h) {
      handler = h;
    },
    onRudderCommand(h) {
      rudderHandler = h;
    },
    setRudderLimit(maxDeg) {
      if (maxDeg === rudderLimitDeg) return;
      rudderLimitDeg = maxDeg;
      refresh();
    },
    setRudderHeld(on) {
      if (on === held) return;
      held = on;
      const input = inputs.get('rudderCommandDeg')!;
      input.title = on
        ? 'The trial’s automatic helmsman has the helm: press "Stop trial" (or Reset) to steer yourself.'
        : FIELD_DEFS.find((d) => d.id === 'rudderCommandDeg')!.tooltip;
      applyModel();
    },
    element(id) {
      return inputs.get(id)!;
    },
    value(id) {
      const input = inputs.get(id)!;
      if (input.getAttribute('aria-invalid') !== 'false') return null;
      const r = validateField(defOf(FIELD_DEFS.find((d) => d.id === id)!), input.value);
      return r.ok ? r.value : null;
    },
    model: currentModel,
    setModel(m) {
      modelSel.select.value = m.type;
      if (m.type === 'mmg' && MMG_PRESET_NAMES.includes(m.preset)) mmgSel.select.value = m.preset;
      applyModel();
      refresh();
      handler('lengthM');
    },
    setGhost(on) {
      if (ghostBox.checked === on) return;
      ghostBox.checked = on;
      applyModel();
      refresh();
      handler('kPrime');
    },
    texts() {
      const t: Record<string, string> = {};
      for (const [id, input] of inputs) t[id] = input.value;
      t.model = modelSel.select.value;
      t.mmgPreset = mmgSel.select.value;
      t.ghost = ghostBox.checked ? 'on' : '';
      return t;
    },
    restoreTexts(texts) {
      for (const [id, input] of inputs) if (typeof texts[id] === 'string') input.value = texts[id];
      if (texts.model === 'mmg' || texts.model === 'nomoto') modelSel.select.value = texts.model;
      if (typeof texts.mmgPreset === 'string' && MMG_PRESET_NAMES.includes(texts.mmgPreset))
        mmgSel.select.value = texts.mmgPreset;
      ghostBox.checked = texts.ghost === 'on';
      applyModel();
      refresh();
    },
  };
  return panel;
}
