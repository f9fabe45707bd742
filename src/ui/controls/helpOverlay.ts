/**
 * The keyboard help overlay ("?"): a modal <dialog> headed "Keyboard controls" that lists the
 * bindings from the table in input/bindings.ts, so the help can never disagree with the keys.
 */
import { DEFAULT_KEY_STEP_DEG } from '../../input/bindings';
import { bindingsByAction, type KeyBinding } from '../../input/bindings';

import { h } from './controlsDom';

export interface HelpOverlay {
  readonly element: HTMLDialogElement;
  toggle(): void;
  open(): void;
  close(): void;
  readonly isOpen: boolean;
  /** Updates the step shown for the plain step keys. */
  setStepDeg(stepDeg: number): void;
  destroy(): void;
}

export function createHelpOverlay(
  doc: Document,
  bindings?: readonly KeyBinding[],
  stepDeg = DEFAULT_KEY_STEP_DEG,
): HelpOverlay {
  const headingId = 'mts-help-heading';
  const stepCells: { cell: HTMLElement; description: string }[] = [];
  const rows = bindingsByAction(bindings).map((r) => {
    const cell = h(doc, 'td', { text: r.description });
    if (r.action === 'portStep' || r.action === 'starboardStep')
      stepCells.push({ cell, description: r.description });
    return h(
      doc,
      'tr',
      {},
      h(doc, 'td', {}, ...r.keys.flatMap((k, i) => [...(i > 0 ? [' '] : []), h(doc, 'kbd', { text: k })])),
      cell,
    );
  });
  const setStepDeg = (deg: number): void => {
    for (const s of stepCells) s.cell.textContent = `${s.description} (${deg}°)`;
  };
  setStepDeg(stepDeg);
  const closeButton = h(doc, 'button', { type: 'button', text: 'Close' });
  const dialog = h(
    doc,
    'dialog',
    { class: 'mts-help', 'aria-labelledby': headingId },
    h(doc, 'h2', { id: headingId, text: 'Keyboard controls' }),
    h(
      doc,
      'table',
      {},
      h(doc, 'thead', {}, h(doc, 'tr', {}, h(doc, 'th', { text: 'Keys' }), h(doc, 'th', { text: 'Action' }))),
      h(doc, 'tbody', {}, ...rows),
    ),
    h(
      doc,
      'p',
      { class: 'mts-help-note' },
      'Keys work anywhere on the page except while typing in a field. Rudder: positive = starboard. Esc closes.',
    ),
    closeButton,
  );
  closeButton.addEventListener('click', () => dialog.close());
  doc.body.append(dialog);

  const overlay: HelpOverlay = {
    element: dialog,
    get isOpen() {
      return dialog.open;
    },
    open() {
      if (dialog.open) return;
      if (typeof dialog.showModal === 'function') dialog.showModal();
      else dialog.setAttribute('open', '');
    },
    close() {
      if (dialog.open) dialog.close();
    },
    toggle() {
      if (dialog.open) overlay.close();
      else overlay.open();
    },
    setStepDeg,
    destroy() {
      dialog.remove();
    },
  };
  return overlay;
}
