/**
 * Keyboard bindings as a static data table (after Leaflet's KeyboardHandler `keyCodes`), keyed by
 * KeyboardEvent.code so the physical key counts, not the layout's character: KeyA is the key left
 * of S on QWERTY, AZERTY and Dvorak alike.
 *
 * Rudder sign (DESIGN.md): positive = starboard. Steps are in degrees; the step size is a setting
 * (DEFAULT_KEY_STEP_DEG below), Shift gives the fine step (FINE_STEP_DEG).
 */

/** Keyboard rudder step (Controls panel "Keyboard step (°)"): default and accepted range, °. */
export const DEFAULT_KEY_STEP_DEG = 5;
export const KEY_STEP_MIN_DEG = 0.5;
export const KEY_STEP_MAX_DEG = 35;
/** Shift + a step key, °. */
export const FINE_STEP_DEG = 1;

export type KeyAction =
  | 'portStep'
  | 'starboardStep'
  | 'portStepFine'
  | 'starboardStepFine'
  | 'midships'
  | 'hardPort'
  | 'hardStarboard'
  | 'togglePause'
  | 'timeScaleUp'
  | 'timeScaleDown'
  | 'toggleFollow'
  | 'toggleHelp'
  | 'engineAhead'
  | 'engineAstern';

export interface KeyBinding {
  /** KeyboardEvent.code */
  readonly code: string;
  /** true: only with Shift; false: only without; undefined: either. */
  readonly shift?: boolean;
  readonly action: KeyAction;
  /** What the help overlay shows for the key. */
  readonly label: string;
}

/** First match wins (a Shift-specific row before a Shift-agnostic one for the same code). */
export const KEY_BINDINGS: readonly KeyBinding[] = [
  { code: 'ArrowLeft', shift: false, action: 'portStep', label: '←' },
  { code: 'KeyA', shift: false, action: 'portStep', label: 'A' },
  { code: 'ArrowRight', shift: false, action: 'starboardStep', label: '→' },
  { code: 'KeyD', shift: false, action: 'starboardStep', label: 'D' },
  { code: 'ArrowLeft', shift: true, action: 'portStepFine', label: 'Shift+←' },
  { code: 'KeyA', shift: true, action: 'portStepFine', label: 'Shift+A' },
  { code: 'ArrowRight', shift: true, action: 'starboardStepFine', label: 'Shift+→' },
  { code: 'KeyD', shift: true, action: 'starboardStepFine', label: 'Shift+D' },
  { code: 'Digit0', action: 'midships', label: '0' },
  { code: 'Numpad0', action: 'midships', label: 'Numpad 0' },
  { code: 'KeyQ', action: 'hardPort', label: 'Q' },
  { code: 'Home', action: 'hardPort', label: 'Home' },
  { code: 'KeyE', action: 'hardStarboard', label: 'E' },
  { code: 'End', action: 'hardStarboard', label: 'End' },
  { code: 'Space', action: 'togglePause', label: 'Space' },
  { code: 'BracketRight', action: 'timeScaleUp', label: ']' },
  { code: 'NumpadAdd', action: 'timeScaleUp', label: 'Numpad +' },
  { code: 'BracketLeft', action: 'timeScaleDown', label: '[' },
  { code: 'NumpadSubtract', action: 'timeScaleDown', label: 'Numpad −' },
  { code: 'KeyF', action: 'toggleFollow', label: 'F' },
  { code: 'KeyW', action: 'engineAhead', label: 'W' },
  { code: 'KeyS', action: 'engineAstern', label: 'S' },
  { code: 'Slash', shift: true, action: 'toggleHelp', label: '?' },
  { code: 'F1', action: 'toggleHelp', label: 'F1' },
];

/** One line per action for the help overlay, in this order. */
export const ACTION_DESCRIPTIONS: Readonly<Record<KeyAction, string>> = {
  portStep: 'Rudder one step to port',
  starboardStep: 'Rudder one step to starboard',
  portStepFine: 'Rudder 1° to port',
  starboardStepFine: 'Rudder 1° to starboard',
  midships: 'Midships (rudder 0°)',
  hardPort: 'Hard over to port',
  hardStarboard: 'Hard over to starboard',
  engineAhead: 'Engine telegraph one notch ahead (… Half Ahead → Full Ahead)',
  engineAstern: 'Engine telegraph one notch astern (… Stop → Dead Slow Astern, MMG ships)',
  togglePause: 'Pause / resume',
  timeScaleUp: 'Faster time (time acceleration up)',
  timeScaleDown: 'Slower time (time acceleration down)',
  toggleFollow: 'Follow ship on / off',
  toggleHelp: 'Show / hide this help',
};

/** Actions that a held key (auto-repeat) keeps doing; the others act once per press. */
export const REPEATING_ACTIONS: ReadonlySet<KeyAction> = new Set<KeyAction>([
  'portStep',
  'starboardStep',
  'portStepFine',
  'starboardStepFine',
]);

export function findBinding(
  code: string,
  shiftKey: boolean,
  table: readonly KeyBinding[] = KEY_BINDINGS,
): KeyBinding | undefined {
  for (const b of table) if (b.code === code && (b.shift === undefined || b.shift === shiftKey)) return b;
  return undefined;
}

/** Keys grouped by action, in ACTION_DESCRIPTIONS order, for the help overlay. */
export function bindingsByAction(
  table: readonly KeyBinding[] = KEY_BINDINGS,
): { action: KeyAction; description: string; keys: string[] }[] {
  return (Object.keys(ACTION_DESCRIPTIONS) as KeyAction[])
    .map((action) => ({
      action,
      description: ACTION_DESCRIPTIONS[action],
      keys: table.filter((b) => b.action === action).map((b) => b.label),
    }))
    .filter((row) => row.keys.length > 0);
}

/**
 * The rudder command a rudder action asks for, degrees (hard over is ±maxDeg, the ship's own
 * limit); null for an action that is not a rudder action. Not clamped: the ship clamps each
 * command once (app/run/helm.ts). Pure, so the table's meaning is testable without a DOM.
 */
export function rudderAfterAction(
  action: KeyAction,
  currentDeg: number,
  maxDeg: number,
  stepDeg: number,
): number | null {
  let next: number;
  switch (action) {
    case 'portStep':
      next = currentDeg - stepDeg;
      break;
    case 'starboardStep':
      next = currentDeg + stepDeg;
      break;
    case 'portStepFine':
      next = currentDeg - FINE_STEP_DEG;
      break;
    case 'starboardStepFine':
      next = currentDeg + FINE_STEP_DEG;
      break;
    case 'midships':
      return 0;
    case 'hardPort':
      return -maxDeg;
    case 'hardStarboard':
      return maxDeg;
    default:
      return null;
  }
  return Math.round(next * 1000) / 1000;
}
