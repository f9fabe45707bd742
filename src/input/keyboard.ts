/**
 * Keyboard steering handler (after Leaflet's Handler: enable/disable add and remove the listener).
 * Looks the key up in the bindings table by KeyboardEvent.code and turns it into SimCommands.
 * Rudder keys are inert while another source holds the helm (a trial's helmsman): the Controls
 * panel says so; the other keys (pause, time scale, follow, help) keep working.
 *
 * - Keys typed into a form field (input, select, textarea, contenteditable) are left alone.
 * - Keys with Ctrl, Alt or Meta are left to the browser (Ctrl+R, Alt+←…).
 * - A handled key gets preventDefault (no page scroll, no button activation by Space) and
 *   stopPropagation; the listener is in the capture phase on the target (window), so a map's own
 *   keyboard panning on its container never sees the steering keys.
 */
import { maySteer, type SimCommands } from '../app/run/commands';
import { DEFAULT_KEY_STEP_DEG } from './bindings';

import {
  KEY_BINDINGS,
  REPEATING_ACTIONS,
  findBinding,
  rudderAfterAction,
  type KeyAction,
  type KeyBinding,
} from './bindings';
import { isFormField } from './formField';

export interface KeyboardInputOptions {
  readonly bindings?: readonly KeyBinding[];
  readonly stepDeg?: number;
  /** Called for the help action ("?"). */
  readonly onHelp?: () => void;
  /** Called after any handled key (e.g. to show "Active input: Keyboard"). */
  readonly onAction?: (action: KeyAction) => void;
}

/** What the handler needs of a KeyboardEvent (so tests in Node can pass a plain Event). */
interface KeyLike {
  readonly code: string;
  /** The character typed (layout-dependent); only used for "?" on layouts without a US Slash key. */
  readonly key?: string;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly altKey: boolean;
  readonly metaKey: boolean;
  readonly repeat: boolean;
  readonly target: EventTarget | null;
  preventDefault(): void;
  stopPropagation(): void;
}

export class KeyboardInput {
  /** Rudder step for the plain step keys, degrees (Shift gives FINE_STEP_DEG). */
  stepDeg: number;
  private readonly bindings: readonly KeyBinding[];
  private enabled = false;
  private readonly listener = (e: Event): void => this.onKeyDown(e as unknown as KeyLike);

  constructor(
    private readonly target: EventTarget,
    private readonly commands: SimCommands,
    private readonly options: KeyboardInputOptions = {},
  ) {
    this.bindings = options.bindings ?? KEY_BINDINGS;
    this.stepDeg = options.stepDeg ?? DEFAULT_KEY_STEP_DEG;
  }

  enable(): this {
    if (!this.enabled) {
      this.target.addEventListener('keydown', this.listener, { capture: true });
      this.enabled = true;
    }
    return this;
  }

  disable(): this {
    if (this.enabled) {
      this.target.removeEventListener('keydown', this.listener, { capture: true });
      this.enabled = false;
    }
    return this;
  }

  private onKeyDown(e: KeyLike): void {
    if (e.ctrlKey || e.altKey || e.metaKey) return;
    if (isFormField(e.target)) return;
    // Steering keys are by physical position (KeyboardEvent.code); help also answers the "?"
    // character itself, which other layouts (e.g. German: Shift+ß) put elsewhere.
    const binding =
      findBinding(e.code, e.shiftKey, this.bindings) ??
      (e.key === '?' ? this.bindings.find((b) => b.action === 'toggleHelp') : undefined);
    if (!binding) return;
    e.preventDefault();
    e.stopPropagation();
    if (e.repeat && !REPEATING_ACTIONS.has(binding.action)) return;
    this.perform(binding.action);
    this.options.onAction?.(binding.action);
  }

  private perform(action: KeyAction): void {
    const c = this.commands;
    const helm = c.helm();
    const next = rudderAfterAction(action, helm.commandDeg, helm.maxDeg, this.stepDeg);
    if (next !== null) {
      if (maySteer(helm, 'keyboard')) c.setRudderCommandDeg(next, 'keyboard');
      return;
    }
    switch (action) {
      case 'togglePause':
        c.togglePause();
        break;
      case 'timeScaleUp':
        c.timeScaleUp();
        break;
      case 'timeScaleDown':
        c.timeScaleDown();
        break;
      case 'toggleFollow':
        c.toggleFollow();
        break;
      case 'engineAhead':
        c.engineStep?.(1, 'keyboard');
        break;
      case 'engineAstern':
        c.engineStep?.(-1, 'keyboard');
        break;
      case 'toggleHelp':
        this.options.onHelp?.();
        break;
      default:
        break;
    }
  }
}
