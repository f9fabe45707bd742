/**
 * The page's steering inputs, one object: the keyboard handler (on the window) and the gamepad
 * input (navigator.getGamepads). Input reaches the simulation only as commands (SimCommands). The
 * gamepads are polled on the run stream's beforeFrame (the loop's tick, before the steps), so a
 * pad's command applies in the frame it was read; no panel polls. The keys step from the helm as
 * last published (the stream's helm event, and read once a frame), so a key press goes straight
 * to the command path without asking the controller first.
 *
 * What a panel shows of them (the active source, a disconnected pad) comes out through `listen`.
 */
import type { HelmView, SimCommands } from '../app/run/commands';
import type { RunEvents } from '../app/run/runEvents';
import { DEFAULT_KEY_STEP_DEG, KEY_STEP_MAX_DEG, KEY_STEP_MIN_DEG, type KeyAction } from './bindings';
import { GamepadInput, type GamepadSource } from './gamepadInput';
import type { KeyValueStorage } from './gamepadMapping';
import { controllerName } from './gamepadName';
import { KeyboardInput } from './keyboard';

export interface SteeringInputListener {
  /** The "?" key. */
  help(): void;
  /** The steering pad was unplugged; the rudder holds at `heldDeg`. */
  disconnected(id: string, heldDeg: number): void;
  reconnected(): void;
}

export interface SteeringInputs {
  readonly keyboard: KeyboardInput;
  readonly gamepad: GamepadInput;
  /** The input that steered last, as "Active input" says it. */
  readonly active: string;
  /** The keyboard's (and the pad's buttons') rudder step, degrees; saved for the next visit. */
  stepDeg: number;
  /** Where the panel hears of help, disconnects and reconnects (one listener: the Controls panel). */
  listen(l: SteeringInputListener): void;
  destroy(): void;
}

const STEP_KEY = 'mts.controls.keyboardStepDeg.v1';

export function createSteeringInputs(
  win: Window,
  commands: SimCommands,
  events: Pick<RunEvents, 'on'>,
  storage: KeyValueStorage,
  gamepads: GamepadSource = win.navigator as unknown as GamepadSource,
): SteeringInputs {
  let helm: HelmView = commands.helm();
  events.on('helm', (e) => (helm = e.helm));
  const keyCommands: SimCommands = {
    // Bound, not wrapped: a key's command goes straight into the command path.
    setRudderCommandDeg: commands.setRudderCommandDeg.bind(commands),
    helm: () => helm,
    togglePause: () => commands.togglePause(),
    timeScaleUp: () => commands.timeScaleUp(),
    timeScaleDown: () => commands.timeScaleDown(),
    toggleFollow: () => commands.toggleFollow(),
    ...(commands.engineStep ? { engineStep: (dir, source) => commands.engineStep!(dir, source) } : {}),
    ...(commands.engineThrottle
      ? { engineThrottle: (value, source) => commands.engineThrottle!(value, source) }
      : {}),
  };
  const source: GamepadSource = {
    getGamepads: () => (typeof gamepads.getGamepads === 'function' ? gamepads.getGamepads() : []),
  };
  let listener: SteeringInputListener | null = null;
  let active = 'Keyboard';
  let stepDeg = readStep(storage);
  const keyboard = new KeyboardInput(win, keyCommands, {
    stepDeg,
    onHelp: () => listener?.help(),
    onAction: (a: KeyAction) => {
      if (a !== 'toggleHelp') active = 'Keyboard';
    },
  });
  const gamepad = new GamepadInput(win, source, commands, storage, {
    onDisconnect: (id, heldDeg) => {
      active = 'Keyboard (controller disconnected)';
      listener?.disconnected(id, heldDeg);
    },
    onReconnect: () => listener?.reconnected(),
    onSteer: (id) => (active = `Controller: ${controllerName(id)}`),
  });
  gamepad.stepDeg = stepDeg;
  keyboard.enable();
  gamepad.enable();
  events.on('beforeFrame', ({ nowMs }) => {
    // Once a frame: whatever changed the helm unannounced (an idle limit) is seen by the next key.
    helm = commands.helm();
    gamepad.poll(nowMs);
  });
  return {
    keyboard,
    gamepad,
    get active() {
      return active;
    },
    get stepDeg() {
      return stepDeg;
    },
    set stepDeg(v: number) {
      stepDeg = v;
      keyboard.stepDeg = v;
      gamepad.stepDeg = v;
      try {
        storage.setItem(STEP_KEY, String(v));
      } catch {
        // storage blocked: the step holds for this session
      }
    },
    listen: (l) => (listener = l),
    destroy() {
      keyboard.disable();
      gamepad.disable();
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
