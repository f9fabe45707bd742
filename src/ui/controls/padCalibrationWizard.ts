/**
 * The steering controller's calibration wizard in the Controls panel: full left → full right →
 * centre, each confirmed, with the rudder axis's live raw value and the range swept so far. It
 * only shows the steps and gathers the sweeps; the settings view starts, ends and saves it.
 */
import {
  calibrationFromSweeps,
  calibrationProblem,
  extendSweep,
  type AxisCalibration,
  type Sweep,
} from '../../input/gamepadCalibration';

import { fmtRaw, h, setText } from './controlsDom';

/** A calibration in progress: the step shown, the sweeps confirmed, the one being swept. */
export interface CalibrationTask {
  kind: 'calibrate';
  step: 0 | 1 | 2;
  sweeps: Sweep[];
  sweep: Sweep | null;
}

const CAL_PROMPTS = [
  'Step 1 of 3: turn the control fully LEFT (port), then press Confirm (you may let go first: the farthest point counts).',
  'Step 2 of 3: turn the control fully RIGHT (starboard), then press Confirm (the farthest point counts).',
  'Step 3 of 3: let the control rest at its CENTRE, then press Confirm.',
];

export function newCalibrationTask(): CalibrationTask {
  return { kind: 'calibrate', step: 0, sweeps: [], sweep: null };
}

export class PadCalibrationWizard {
  readonly element: HTMLElement;
  private readonly text: HTMLElement;
  private readonly raw: HTMLElement;

  /** `onConfirm` runs when its Confirm button is pressed. */
  constructor(doc: Document, onConfirm: () => void) {
    const d = doc;
    this.text = h(d, 'p', { class: 'mts-wizard-text' });
    this.raw = h(d, 'p', { class: 'mts-wizard-raw' });
    const confirm = h(d, 'button', { type: 'button', text: 'Confirm' });
    this.element = h(
      d,
      'div',
      { class: 'mts-wizard', role: 'group', 'aria-label': 'Calibration wizard', hidden: true },
      this.text,
      this.raw,
      confirm,
    );
    confirm.addEventListener('click', onConfirm);
  }

  /** Shows the wizard at its first step. */
  show(): void {
    this.element.hidden = false;
    setText(this.text, CAL_PROMPTS[0]);
  }

  hide(): void {
    this.element.hidden = true;
  }

  /**
   * Confirm with the rudder axis at `raw`: on the left and right steps, the sweep is kept and the
   * next step shown (null); on the centre step, the calibration and why it is refused (or null).
   */
  confirm(t: CalibrationTask, raw: number): { cal: AxisCalibration; problem: string | null } | null {
    if (t.step < 2) {
      const sweep = extendSweep(t.sweep, raw);
      if (!sweep) return null;
      t.sweeps.push(sweep);
      t.sweep = null;
      t.step = (t.step + 1) as 1 | 2;
      setText(this.text, CAL_PROMPTS[t.step]);
      return null;
    }
    const cal = calibrationFromSweeps(t.sweeps[0], t.sweeps[1], raw);
    return { cal, problem: calibrationProblem(cal) };
  }

  /** Once per frame: extends the current sweep and shows the axis's raw value. */
  track(t: CalibrationTask, axis: number, raw: number): void {
    if (t.step < 2) {
      t.sweep = extendSweep(t.sweep, raw);
      setText(
        this.raw,
        `Axis ${axis} now: ${fmtRaw(raw)} (range so far ${fmtRaw(t.sweep?.min ?? raw)} … ${fmtRaw(t.sweep?.max ?? raw)})`,
      );
    } else setText(this.raw, `Axis ${axis} now: ${fmtRaw(raw)}`);
  }
}
