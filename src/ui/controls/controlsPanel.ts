/**
 * The Controls panel and the page's steering inputs, mounted with one call:
 *
 *   const controls = mountControls(document.getElementById('controls')!, commands, localStorage);
 *   // in the animation loop: controls.poll(nowMs)
 *
 * It owns the keyboard handler (on window), the gamepad input (navigator.getGamepads, polled in
 * poll()), the help overlay ("?") and the disconnect banner. Input reaches the simulation only
 * through `commands` (SimCommands); while a trial's helmsman holds the helm the keyboard's rudder
 * keys and the controller do not steer, and "Active input" says so.
 */
import type { SimCommands } from '../../app/run/commands';
import { DEFAULT_KEY_STEP_DEG, KEY_STEP_MAX_DEG, KEY_STEP_MIN_DEG } from '../../input/bindings';
import { KEY_BINDINGS, type KeyAction } from '../../input/bindings';
import { GamepadInput, type GamepadSource, type PadState } from '../../input/gamepadInput';
import type { KeyValueStorage } from '../../input/gamepadMapping';
import { controllerName } from '../../input/gamepadName';
import { KeyboardInput } from '../../input/keyboard';

import { fmtDeg, h, setText } from './controlsDom';
import { createBanner } from '../disconnectBanner';
import { createHelpOverlay } from './helpOverlay';
import { PadSettingsView } from './padSettings';
import { ThrottleSettingsView } from './throttleSettings';
import './controls.css';

export interface MountedControls {
  /** Call once per animation frame with the frame's timestamp (ms). */
  poll(nowMs: number): void;
  /** Opens or closes the keyboard help. */
  toggleHelp(): void;
  destroy(): void;
}

export interface MountOptions {
  /** Where keys are listened for and gamepad events arrive (default: the container's window). */
  readonly win?: Window;
  /** Gamepad source (default: navigator). */
  readonly gamepads?: GamepadSource;
}

const STEP_KEY = 'mts.controls.keyboardStepDeg.v1';

export function mountControls(
  container: HTMLElement,
  commands: SimCommands,
  storage: KeyValueStorage,
  options: MountOptions = {},
): MountedControls {
  const doc = container.ownerDocument;
  const win = options.win ?? (doc.defaultView as Window);
  const nav = options.gamepads ?? (win.navigator as unknown as GamepadSource);
  const source: GamepadSource = {
    getGamepads: () => (typeof nav.getGamepads === 'function' ? nav.getGamepads() : []),
  };

  let active = 'Keyboard';
  const setActive = (s: string): void => {
    active = s;
  };

  const stepDeg = readStep(storage);
  const help = createHelpOverlay(doc, KEY_BINDINGS, stepDeg);
  const banner = createBanner(doc);
  const keyboard = new KeyboardInput(win, commands, {
    stepDeg,
    onHelp: () => help.toggle(),
    onAction: (a: KeyAction) => {
      if (a !== 'toggleHelp') setActive('Keyboard');
    },
  });
  const gamepad = new GamepadInput(win, source, commands, storage, {
    onDisconnect: (id, heldDeg) => {
      setActive('Keyboard (controller disconnected)');
      banner.show(
        `${controllerName(id)} disconnected — rudder held at ${fmtDeg(heldDeg)}°; keyboard still steers. Plug it back in to resume.`,
      );
    },
    onReconnect: () => banner.hide(),
    onSteer: (id) => setActive(`Controller: ${controllerName(id)}`),
  });
  gamepad.stepDeg = stepDeg;

  // ---- the panel ----
  const activeOut = h(doc, 'output', { 'aria-label': 'Active input source', text: active });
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
    keyboard.stepDeg = v;
    gamepad.stepDeg = v;
    help.setStepDeg(v);
    try {
      storage.setItem(STEP_KEY, String(v));
    } catch {
      // storage blocked: the step holds for this session
    }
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

  keyboard.enable();
  gamepad.enable();

  return {
    poll(nowMs: number) {
      gamepad.poll(nowMs);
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
            : active,
      );
      setText(commandOut, fmtDeg(helm.commandDeg));
    },
    toggleHelp: () => help.toggle(),
    destroy() {
      keyboard.disable();
      gamepad.disable();
      win.removeEventListener('keydown', onEscape);
      help.destroy();
      banner.destroy();
      section.remove();
    },
  };
}

function readStep(storage: KeyValueStorage): number {
  try {
    const v = Number(storage.getItem(STEP_KEY));
    if (Number.isFinite(v) && v >= KEY_STEP_MIN_DEG && v <= KEY_STEP_MAX_DEG) return v;
  } catch {
    // fall through
  }
  return DEFAULT_KEY_STEP_DEG;
}
