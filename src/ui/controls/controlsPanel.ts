/**
 * The Controls panel, over the page's steering inputs (input/steeringInputs.ts, which poll the
 * gamepads on the loop's beforeFrame):
 *
 *   const inputs = createSteeringInputs(window, commands, localStorage);
 *   const controls = mountControls(document.getElementById('controls')!, commands, inputs, localStorage);
 *   // after each frame: controls.show()
 *
 * It shows the active input, the resulting command, the pads and their settings, the help overlay
 * ("?") and the disconnect banner; it polls nothing. While a trial's helmsman holds the helm the
 * keyboard's rudder keys and the controller do not steer, and "Active input" says so.
 */
import type { SimCommands } from '../../app/run/commands';
import { KEY_STEP_MAX_DEG, KEY_STEP_MIN_DEG } from '../../input/bindings';
import { KEY_BINDINGS } from '../../input/bindings';
import type { PadState } from '../../input/gamepadInput';
import type { KeyValueStorage } from '../../input/gamepadMapping';
import { controllerName } from '../../input/gamepadName';
import type { SteeringInputs } from '../../input/steeringInputs';

import { fmtDeg, h, setText } from './controlsDom';
import { createBanner } from '../disconnectBanner';
import { createHelpOverlay } from './helpOverlay';
import { PadSettingsView } from './padSettings';
import { ThrottleSettingsView } from './throttleSettings';
import './controls.css';

export interface MountedControls {
  /** Shows the inputs as they are now (once per animation frame, after the frame's steps). */
  show(): void;
  /** Opens or closes the keyboard help. */
  toggleHelp(): void;
  destroy(): void;
}

export function mountControls(
  container: HTMLElement,
  commands: SimCommands,
  inputs: SteeringInputs,
  storage: KeyValueStorage,
): MountedControls {
  const doc = container.ownerDocument;
  const win = doc.defaultView as Window;
  const { gamepad } = inputs;
  const stepDeg = inputs.stepDeg;
  const help = createHelpOverlay(doc, KEY_BINDINGS, stepDeg);
  const banner = createBanner(doc);
  inputs.listen({
    help: () => help.toggle(),
    disconnected: (id, heldDeg) =>
      banner.show(
        `${controllerName(id)} disconnected — rudder held at ${fmtDeg(heldDeg)}°; keyboard still steers. Plug it back in to resume.`,
      ),
    reconnected: () => banner.hide(),
  });

  // ---- the panel ----
  const activeOut = h(doc, 'output', { 'aria-label': 'Active input source', text: inputs.active });
  const commandOut = h(doc, 'output', { 'aria-label': 'Resulting rudder command (°)', text: '0.0' });
  const stepInput = h(doc, 'input', {
    id: 'mts-key-step',
    type: 'number',
    min: KEY_STEP_MIN_DEG,
    max: KEY_STEP_MAX_DEG,
    step: 0.5,
    value: stepDeg,
  });
  const stepError = h(doc, 'span', { class: 'mts-error', role: 'status' });
  const helpButton = h(doc, 'button', { type: 'button', text: 'Keyboard help (?)' });
  const padList = h(doc, 'ul', { class: 'mts-pads', 'aria-label': 'Connected controllers' });
  const noPads = h(doc, 'p', {
    class: 'mts-muted',
    text: 'No controller connected. Plug in a wheel, joystick or gamepad and press one of its buttons.',
  });
  const picker = h(doc, 'select', { id: 'mts-steering-pad' });
  const pickerRow = h(
    doc,
    'div',
    { class: 'mts-row' },
    h(doc, 'label', { for: 'mts-steering-pad', text: 'Steering controller' }),
    picker,
  );
  const padView = new PadSettingsView(doc, gamepad);
  const throttleView = new ThrottleSettingsView(doc, storage, commands);

  const section = h(
    doc,
    'section',
    { class: 'mts-controls', 'aria-labelledby': 'mts-controls-heading' },
    h(doc, 'h2', { id: 'mts-controls-heading', text: 'Controls' }),
    h(doc, 'p', {}, 'Active input: ', activeOut),
    h(doc, 'p', {}, 'Rudder command: ', commandOut, ' °'),
    h(
      doc,
      'div',
      { class: 'mts-row' },
      h(doc, 'label', { for: 'mts-key-step', text: 'Keyboard step (°)' }),
      stepInput,
      stepError,
    ),
    h(doc, 'p', {}, helpButton),
    h(doc, 'h3', { text: 'Controllers' }),
    noPads,
    padList,
    pickerRow,
    padView.element,
    throttleView.element,
  );
  container.append(section);

  helpButton.addEventListener('click', () => help.toggle());
  stepInput.addEventListener('change', () => {
    const v = Number(stepInput.value);
    if (
      stepInput.value.trim() === '' ||
      !Number.isFinite(v) ||
      v < KEY_STEP_MIN_DEG ||
      v > KEY_STEP_MAX_DEG
    ) {
      stepError.textContent = `Step must be ${KEY_STEP_MIN_DEG} to ${KEY_STEP_MAX_DEG} °.`;
      stepInput.setAttribute('aria-invalid', 'true');
      return;
    }
    stepError.textContent = '';
    stepInput.removeAttribute('aria-invalid');
    inputs.stepDeg = v;
    help.setStepDeg(v);
  });
  picker.addEventListener('change', () => {
    gamepad.choose(picker.value === '' ? null : Number(picker.value));
  });
  const onEscape = (e: KeyboardEvent): void => {
    if (e.code === 'Escape' && padView.busy) padView.cancel();
  };
  win.addEventListener('keydown', onEscape);

  let listKey = '';
  const renderList = (pads: readonly PadState[]): void => {
    const steering = gamepad.steeringPad();
    const key =
      pads.map((p) => `${p.index}:${p.id}`).join('|') + `#${steering?.index ?? ''}#${gamepad.chosenId}`;
    if (key === listKey) return;
    listKey = key;
    noPads.hidden = pads.length > 0;
    padList.replaceChildren(
      ...pads.map((p) =>
        h(
          doc,
          'li',
          { title: p.id },
          `${controllerName(p.id)} `,
          h(doc, 'span', {
            class: 'mts-muted',
            text: `(#${p.index}, ${p.mapping === 'standard' ? 'standard mapping' : 'no standard mapping'}, ${p.axes.length} axes, ${p.buttons.length} buttons)${steering?.index === p.index ? ' — steering' : ''}`,
          }),
        ),
      ),
    );
    const options = [h(doc, 'option', { value: '', text: 'None (keyboard only)' })];
    for (const p of pads)
      options.push(h(doc, 'option', { value: p.index, text: `${controllerName(p.id)} (#${p.index})` }));
    if (gamepad.isHolding && gamepad.chosenId)
      options.push(
        h(doc, 'option', {
          value: 'held',
          text: `${controllerName(gamepad.chosenId)} (disconnected)`,
          disabled: true,
        }),
      );
    picker.replaceChildren(...options);
    picker.value = steering ? String(steering.index) : gamepad.isHolding ? 'held' : '';
    pickerRow.hidden = pads.length === 0 && !gamepad.isHolding;
  };

  return {
    show() {
      renderList(gamepad.list());
      padView.update(gamepad.steeringPad());
      // The throttle is read only while the pad is not being mapped or calibrated.
      throttleView.update(padView.busy ? null : gamepad.steeringPad());
      // Read back from the published helm every frame: the panel keeps no copy of the command.
      const helm = commands.helm();
      setText(
        activeOut,
        helm.heldBy === 'helmsman'
          ? 'Automatic helmsman (trial): keyboard and controller steering off'
          : helm.heldBy
            ? `${helm.heldBy}: keyboard and controller steering off`
            : inputs.active,
      );
      setText(commandOut, fmtDeg(helm.commandDeg));
    },
    toggleHelp: () => help.toggle(),
    destroy() {
      win.removeEventListener('keydown', onEscape);
      help.destroy();
      banner.destroy();
      section.remove();
    },
  };
}
