/**
 * The steering controller's part of the Controls panel: live raw axes (bars with numbers) and
 * buttons, the rudder axis and buttons mapped by "move the control you want to use", invert,
 * dead zone, steering mode and rate, and the calibration wizard (full left → full right → centre,
 * each confirmed). Reads the controller through GamepadInput; changes only its mapping.
 * The axis bars are PadAxisMeters (padAxisMeters.ts), the wizard's steps PadCalibrationWizard
 * (padCalibrationWizard.ts); this view builds the rest of the form and runs the mapping tasks.
 */
import { detectAxis, detectButton, releasedInto } from '../../input/gamepadDetect';
import type { GamepadInput, PadState } from '../../input/gamepadInput';
import {
  BUTTON_ACTIONS,
  BUTTON_ACTION_LABELS,
  MAX_DEAD_ZONE,
  defaultMapping,
  type ButtonAction,
  type GamepadMapping,
} from '../../input/gamepadMapping';
import { controllerName } from '../../input/gamepadName';

import { fmtDeg, fmtRaw, h, setText } from './controlsDom';
import { PadAxisMeters } from './padAxisMeters';
import { PadCalibrationWizard, newCalibrationTask, type CalibrationTask } from './padCalibrationWizard';

type Task =
  | { kind: 'axis'; baseline: number[] }
  | { kind: 'button'; action: ButtonAction; baseline: boolean[] }
  | CalibrationTask;

export class PadSettingsView {
  readonly element: HTMLElement;
  private padKey = '';
  private task: Task | null = null;
  private readonly doc: Document;
  private readonly heading: HTMLElement;
  private readonly mappingKind: HTMLElement;
  private readonly axes: PadAxisMeters;
  private readonly buttonsOut: HTMLElement;
  private readonly axisOut: HTMLElement;
  private readonly padCommandOut: HTMLElement;
  private readonly status: HTMLElement;
  private readonly modeSelect: HTMLSelectElement;
  private readonly rateInput: HTMLInputElement;
  private readonly rateLabel: HTMLElement;
  private readonly invertBox: HTMLInputElement;
  private readonly deadZoneInput: HTMLInputElement;
  private readonly mapAxisButton: HTMLButtonElement;
  private readonly buttonRows = new Map<ButtonAction, { out: HTMLElement; btn: HTMLButtonElement }>();
  private readonly calOut: HTMLElement;
  private readonly calButton: HTMLButtonElement;
  private readonly calClear: HTMLButtonElement;
  private readonly wizard: PadCalibrationWizard;
  private readonly cancelButton: HTMLButtonElement;

  constructor(
    doc: Document,
    private readonly gamepad: GamepadInput,
  ) {
    this.doc = doc;
    const d = doc;
    this.heading = h(d, 'h3', { text: 'Steering controller' });
    this.mappingKind = h(d, 'p', { class: 'mts-muted' });
    this.axes = new PadAxisMeters(d);
    this.buttonsOut = h(d, 'output', { 'aria-label': 'Buttons pressed', text: 'none' });
    this.axisOut = h(d, 'output', { 'aria-label': 'Rudder axis', text: 'not mapped' });
    this.padCommandOut = h(d, 'output', { 'aria-label': 'Controller rudder command (°)', text: '—' });
    this.status = h(d, 'p', { class: 'mts-status', role: 'status', 'aria-live': 'polite' });

    this.modeSelect = h(
      d,
      'select',
      { id: 'mts-steer-mode' },
      h(d, 'option', { value: 'followUp', text: 'Follow-up (axis position = rudder command)' }),
      h(d, 'option', { value: 'nonFollowUp', text: 'Non-follow-up (axis moves the rudder at a rate)' }),
    );
    this.rateInput = h(d, 'input', { id: 'mts-steer-rate', type: 'number', min: 0.5, max: 100, step: 0.5 });
    this.rateLabel = h(d, 'label', { for: 'mts-steer-rate', text: 'Rate at full deflection (°/s)' });
    this.invertBox = h(d, 'input', { id: 'mts-invert', type: 'checkbox' });
    this.deadZoneInput = h(d, 'input', {
      id: 'mts-deadzone',
      type: 'number',
      min: 0,
      max: MAX_DEAD_ZONE * 100,
      step: 1,
    });
    this.mapAxisButton = h(d, 'button', { type: 'button', text: 'Map rudder axis' });

    const buttonList = h(d, 'ul', { class: 'mts-button-map', 'aria-label': 'Button mapping' });
    for (const a of BUTTON_ACTIONS) {
      const out = h(d, 'output', { 'aria-label': `${BUTTON_ACTION_LABELS[a]} button`, text: 'none' });
      const btn = h(d, 'button', {
        type: 'button',
        text: `Map ${BUTTON_ACTION_LABELS[a].toLowerCase()} button`,
      });
      btn.addEventListener('click', () => this.startButton(a));
      buttonList.append(h(d, 'li', {}, `${BUTTON_ACTION_LABELS[a]}: `, out, ' ', btn));
      this.buttonRows.set(a, { out, btn });
    }

    this.calOut = h(d, 'output', { 'aria-label': 'Calibration', text: 'none' });
    this.calButton = h(d, 'button', { type: 'button', text: 'Calibrate…' });
    this.calClear = h(d, 'button', { type: 'button', text: 'Clear calibration' });
    this.wizard = new PadCalibrationWizard(d, () => this.confirmCalibration());
    this.cancelButton = h(d, 'button', { type: 'button', text: 'Cancel', hidden: true });
    const resetButton = h(d, 'button', { type: 'button', text: 'Reset mapping to default' });

    this.element = h(
      d,
      'div',
      { class: 'mts-pad', hidden: true },
      this.heading,
      this.mappingKind,
      this.axes.element,
      h(d, 'p', {}, 'Buttons pressed: ', this.buttonsOut),
      h(d, 'p', {}, 'Controller asks for: ', this.padCommandOut, ' °'),
      h(
        d,
        'div',
        { class: 'mts-row' },
        h(d, 'label', { for: 'mts-steer-mode', text: 'Steering mode' }),
        this.modeSelect,
      ),
      h(d, 'div', { class: 'mts-row' }, this.rateLabel, this.rateInput),
      h(d, 'p', {}, 'Rudder axis: ', this.axisOut, ' ', this.mapAxisButton),
      buttonList,
      h(
        d,
        'div',
        { class: 'mts-row' },
        this.invertBox,
        h(d, 'label', { for: 'mts-invert', text: 'Invert rudder axis' }),
      ),
      h(
        d,
        'div',
        { class: 'mts-row' },
        h(d, 'label', { for: 'mts-deadzone', text: 'Dead zone (%)' }),
        this.deadZoneInput,
      ),
      h(d, 'p', {}, 'Calibration: ', this.calOut, ' ', this.calButton, ' ', this.calClear),
      this.wizard.element,
      this.status,
      this.cancelButton,
      h(d, 'p', {}, resetButton),
    );

    this.mapAxisButton.addEventListener('click', () => this.startAxis());
    this.calButton.addEventListener('click', () => this.startCalibration());
    this.calClear.addEventListener('click', () => {
      this.change({ calibration: null });
      this.say('Calibration cleared.');
    });
    this.cancelButton.addEventListener('click', () => this.finish('Cancelled.'));
    resetButton.addEventListener('click', () => {
      const pad = this.gamepad.steeringPad();
      if (!pad) return;
      this.gamepad.setMapping(pad.id, defaultMapping(pad.mapping));
      this.finish('Mapping reset to the default.');
    });
    this.modeSelect.addEventListener('change', () =>
      this.change({ mode: this.modeSelect.value === 'nonFollowUp' ? 'nonFollowUp' : 'followUp' }),
    );
    this.invertBox.addEventListener('change', () => this.change({ invert: this.invertBox.checked }));
    this.deadZoneInput.addEventListener('change', () => {
      const pct = Number(this.deadZoneInput.value);
      if (
        this.deadZoneInput.value.trim() === '' ||
        !Number.isFinite(pct) ||
        pct < 0 ||
        pct > MAX_DEAD_ZONE * 100
      ) {
        this.say(`Dead zone must be a number from 0 to ${MAX_DEAD_ZONE * 100} %.`);
        this.deadZoneInput.setAttribute('aria-invalid', 'true');
        return;
      }
      this.deadZoneInput.removeAttribute('aria-invalid');
      this.change({ deadZone: pct / 100 });
    });
    this.rateInput.addEventListener('change', () => {
      const v = Number(this.rateInput.value);
      if (!Number.isFinite(v) || v < 0.5 || v > 100) {
        this.say('Rate must be a number from 0.5 to 100 °/s.');
        this.rateInput.setAttribute('aria-invalid', 'true');
        return;
      }
      this.rateInput.removeAttribute('aria-invalid');
      this.change({ rateDegPerS: v });
    });
  }

  /** True while mapping or calibrating (Escape should cancel it). */
  get busy(): boolean {
    return this.task !== null;
  }

  cancel(): void {
    if (this.task) this.finish('Cancelled.');
  }

  /** Once per frame, with the steering controller (or null). */
  update(pad: PadState | null): void {
    if (!pad) {
      if (this.task) this.finish('The controller went away; nothing was changed.');
      this.element.hidden = true;
      this.padKey = '';
      return;
    }
    this.element.hidden = false;
    const key = `${pad.index}|${pad.id}|${pad.axes.length}`;
    if (key !== this.padKey) {
      this.padKey = key;
      this.rebuild(pad);
    }
    const m = this.gamepad.mappingFor(pad.id, pad.mapping);
    this.runTask(pad, m);
    this.showValues(pad, m);
  }

  private rebuild(pad: PadState): void {
    if (this.task) this.finish('');
    setText(this.heading, `Steering controller: ${controllerName(pad.id)}`);
    setText(
      this.mappingKind,
      pad.mapping === 'standard'
        ? 'Standard mapping: left stick steers, d-pad ←/→ step, A midships, Start pauses (change below).'
        : 'No standard mapping (usual for wheels): map the rudder axis below by turning the wheel.',
    );
    this.axes.rebuild(pad.axes);
    const m = this.gamepad.mappingFor(pad.id, pad.mapping);
    this.showSettings(m);
  }

  private showSettings(m: GamepadMapping): void {
    this.modeSelect.value = m.mode;
    this.rateInput.value = String(m.rateDegPerS);
    this.invertBox.checked = m.invert;
    this.deadZoneInput.value = String(Math.round(m.deadZone * 1000) / 10);
    this.deadZoneInput.removeAttribute('aria-invalid');
  }

  private showValues(pad: PadState, m: GamepadMapping): void {
    this.axes.show(pad.axes, m.rudderAxis);
    const down = pad.buttons.flatMap((b, i) => (b ? [String(i)] : []));
    setText(this.buttonsOut, down.length ? down.join(', ') : 'none');
    setText(this.axisOut, m.rudderAxis === null ? 'not mapped' : `axis ${m.rudderAxis}`);
    const r = this.gamepad.lastResult();
    setText(
      this.padCommandOut,
      r && r.axisCommandDeg !== null && !this.task ? fmtDeg(r.axisCommandDeg) : '—',
    );
    for (const a of BUTTON_ACTIONS) {
      const row = this.buttonRows.get(a);
      if (row) setText(row.out, m.buttons[a] === null ? 'none' : `button ${m.buttons[a]}`);
    }
    const c = m.calibration;
    setText(
      this.calOut,
      c ? `left ${fmtRaw(c.left)}, centre ${fmtRaw(c.centre)}, right ${fmtRaw(c.right)}` : 'none (raw −1…+1)',
    );
    this.calButton.disabled = m.rudderAxis === null || this.task !== null;
    this.calClear.disabled = c === null || this.task !== null;
    this.mapAxisButton.disabled = this.task !== null;
    for (const row of this.buttonRows.values()) row.btn.disabled = this.task !== null;
    const nonFollow = m.mode === 'nonFollowUp';
    this.rateInput.disabled = !nonFollow;
    this.rateLabel.classList.toggle('mts-muted', !nonFollow);
    if (this.doc.activeElement !== this.modeSelect) this.modeSelect.value = m.mode;
    if (this.doc.activeElement !== this.invertBox) this.invertBox.checked = m.invert;
  }

  private change(part: Partial<GamepadMapping>): void {
    const pad = this.gamepad.steeringPad();
    if (!pad) return;
    this.gamepad.setMapping(pad.id, { ...this.gamepad.mappingFor(pad.id, pad.mapping), ...part });
  }

  private say(text: string): void {
    setText(this.status, text);
  }

  private begin(task: Task, text: string): void {
    this.task = task;
    this.gamepad.suspend(true);
    this.cancelButton.hidden = false;
    this.say(text);
  }

  private finish(text: string): void {
    this.task = null;
    this.gamepad.suspend(false);
    this.cancelButton.hidden = true;
    this.wizard.hide();
    this.say(text);
  }

  private startAxis(): void {
    const pad = this.gamepad.steeringPad();
    if (!pad) return;
    this.begin(
      { kind: 'axis', baseline: pad.axes.slice() },
      'Move the control you want to use as the rudder (turn the wheel or push the stick) …',
    );
  }

  private startButton(action: ButtonAction): void {
    const pad = this.gamepad.steeringPad();
    if (!pad) return;
    this.begin(
      { kind: 'button', action, baseline: pad.buttons.slice() },
      `Press the button you want for ${BUTTON_ACTION_LABELS[action]} …`,
    );
  }

  private startCalibration(): void {
    const pad = this.gamepad.steeringPad();
    if (!pad) return;
    this.begin(newCalibrationTask(), '');
    this.wizard.show();
  }

  private confirmCalibration(): void {
    const pad = this.gamepad.steeringPad();
    const t = this.task;
    if (!pad || !t || t.kind !== 'calibrate') return;
    const m = this.gamepad.mappingFor(pad.id, pad.mapping);
    if (m.rudderAxis === null) return;
    const done = this.wizard.confirm(t, pad.axes[m.rudderAxis]);
    if (!done) return;
    const { cal, problem } = done;
    if (problem) {
      this.finish(`Calibration not saved: ${problem}. Press Calibrate… to try again.`);
      return;
    }
    this.change({ calibration: cal });
    this.finish(
      `Calibrated: left ${fmtRaw(cal.left)}, centre ${fmtRaw(cal.centre)}, right ${fmtRaw(cal.right)}. Saved for this controller.`,
    );
  }

  private runTask(pad: PadState, m: GamepadMapping): void {
    const t = this.task;
    if (!t) return;
    if (t.kind === 'axis') {
      const i = detectAxis(t.baseline, pad.axes);
      if (i === null) return;
      const keepCal = m.rudderAxis === i;
      this.change({ rudderAxis: i, calibration: keepCal ? m.calibration : null });
      this.finish(
        `Rudder axis: axis ${i}. Saved for this controller. If its centre is off or it does not reach the ends, press Calibrate….`,
      );
    } else if (t.kind === 'button') {
      t.baseline = releasedInto(t.baseline, pad.buttons);
      const b = detectButton(t.baseline, pad.buttons);
      if (b === null) return;
      // One button, one action: a button taken from another action leaves that one unmapped.
      const buttons = { ...m.buttons };
      for (const a of BUTTON_ACTIONS) if (buttons[a] === b) buttons[a] = null;
      buttons[t.action] = b;
      this.change({ buttons });
      this.finish(`${BUTTON_ACTION_LABELS[t.action]}: button ${b}. Saved for this controller.`);
    } else if (m.rudderAxis !== null) this.wizard.track(t, m.rudderAxis, pad.axes[m.rudderAxis]);
  }
}
