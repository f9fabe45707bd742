/**
 * The Controls panel's throttle rows for the steering controller: which axis is the engine
 * throttle (or none), lever or pedal, invert, and the position it reads now. Each frame the pad's
 * throttle position goes to `commands.engineThrottle` (the one engine path picks the notch and
 * orders only when the notch changes), unless the pad has no throttle mapped.
 */
import type { SimCommands } from '../../app/run/commands';
import type { PadState } from '../../input/gamepadInput';
import type { KeyValueStorage } from '../../input/gamepadMapping';
import {
  NO_THROTTLE,
  loadThrottle,
  saveThrottle,
  throttleValue,
  type ThrottleKind,
  type ThrottleMapping,
} from '../../input/gamepadThrottle';
import { h, setText } from './controlsDom';

export class ThrottleSettingsView {
  readonly element: HTMLElement;
  private readonly axis: HTMLSelectElement;
  private readonly kind: HTMLSelectElement;
  private readonly invert: HTMLInputElement;
  private readonly reading: HTMLOutputElement;
  private padId: string | null = null;
  private axisCount = -1;
  private mapping: ThrottleMapping = NO_THROTTLE;

  constructor(
    doc: Document,
    private readonly storage: KeyValueStorage,
    private readonly commands: SimCommands,
  ) {
    this.axis = h(doc, 'select', { id: 'mts-throttle-axis' });
    this.kind = h(doc, 'select', { id: 'mts-throttle-kind' });
    for (const [v, t] of [
      ['lever', 'Lever: −1 Full Astern … centre Stop … +1 Full Ahead'],
      ['pedal', 'Pedal: released Stop … pressed Full Ahead'],
    ])
      this.kind.append(h(doc, 'option', { value: v, text: t }));
    this.invert = h(doc, 'input', { id: 'mts-throttle-invert', type: 'checkbox' });
    this.reading = h(doc, 'output', {
      id: 'mts-throttle-reading',
      'aria-label': 'Throttle position',
      text: '—',
    });
    this.element = h(
      doc,
      'div',
      { class: 'mts-throttle', hidden: true },
      h(doc, 'h3', { text: 'Engine throttle' }),
      h(
        doc,
        'div',
        { class: 'mts-row' },
        h(doc, 'label', { for: 'mts-throttle-axis', text: 'Throttle axis' }),
        this.axis,
      ),
      h(
        doc,
        'div',
        { class: 'mts-row' },
        h(doc, 'label', { for: 'mts-throttle-kind', text: 'Throttle type' }),
        this.kind,
      ),
      h(
        doc,
        'div',
        { class: 'mts-row' },
        this.invert,
        h(doc, 'label', { for: 'mts-throttle-invert', text: 'Invert throttle' }),
      ),
      h(doc, 'p', {}, 'Throttle position: ', this.reading),
    );
    const changed = () => {
      if (!this.padId) return;
      this.mapping = {
        axis: this.axis.value === '' ? null : Number(this.axis.value),
        kind: this.kind.value as ThrottleKind,
        invert: this.invert.checked,
      };
      saveThrottle(this.storage, this.padId, this.mapping);
    };
    this.axis.addEventListener('change', changed);
    this.kind.addEventListener('change', changed);
    this.invert.addEventListener('change', changed);
  }

  /** Once per frame with the steering controller (null: none). */
  update(pad: PadState | null): void {
    this.element.hidden = pad === null;
    if (!pad) return;
    if (pad.id !== this.padId || pad.axes.length !== this.axisCount) {
      this.padId = pad.id;
      this.axisCount = pad.axes.length;
      this.mapping = loadThrottle(this.storage, pad.id);
      const doc = this.axis.ownerDocument;
      this.axis.replaceChildren(
        h(doc, 'option', { value: '', text: 'None (telegraph and W/S only)' }),
        ...pad.axes.map((_, i) => h(doc, 'option', { value: i, text: `Axis ${i}` })),
      );
      this.axis.value = this.mapping.axis === null ? '' : String(this.mapping.axis);
      this.kind.value = this.mapping.kind;
      this.invert.checked = this.mapping.invert;
    }
    const v = throttleValue(this.mapping, pad.axes);
    setText(this.reading, v === null ? '—' : v.toFixed(2));
    if (v !== null) this.commands.engineThrottle?.(v, 'gamepad');
  }
}
