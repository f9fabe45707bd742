/**
 * Gamepad steering in the page: polled once per frame (`poll(nowMs)` from the animation loop),
 * reading navigator.getGamepads() (a fresh snapshot each call in Chromium). Connection is tracked
 * both from gamepadconnected/gamepaddisconnected and from what each poll sees, so a controller
 * that appears or vanishes without an event is still noticed.
 *
 * One controller steers (the user picks it; the first one connected by default, remembered by id).
 * When it disconnects, the rudder command is left as it was — the ship goes on with it and the
 * keyboard still steers — and `onDisconnect` reports the held command; when a controller with the
 * same id comes back it steers again without a reload.
 */
import { maySteer, type SimCommands } from '../app/run/commands';
import { DEFAULT_KEY_STEP_DEG } from './bindings';

import { loadMapping, saveMapping, type GamepadMapping, type KeyValueStorage } from './gamepadMapping';
import { FRESH_MEMORY, steerFrame, type SteeringMemory, type SteeringResult } from './gamepadSteering';

/** What we read of a Gamepad (so a plain object can stand in for one). */
export interface GamepadLike {
  readonly id: string;
  readonly index: number;
  readonly connected: boolean;
  readonly mapping: string;
  readonly timestamp: number;
  readonly axes: readonly number[];
  readonly buttons: readonly { readonly pressed: boolean; readonly value: number }[];
}

export interface GamepadSource {
  getGamepads(): readonly (GamepadLike | null)[];
}

export interface PadState {
  readonly index: number;
  readonly id: string;
  /** "standard" or "" (no standard mapping). */
  readonly mapping: string;
  readonly axes: readonly number[];
  readonly buttons: readonly boolean[];
}

export interface GamepadInputEvents {
  /** The set of connected controllers changed. */
  onPadsChanged?(pads: readonly PadState[]): void;
  /** The steering controller went away; the rudder command stays at `heldDeg`. */
  onDisconnect?(id: string, heldDeg: number): void;
  /** The steering controller is back (or another one was picked). */
  onReconnect?(id: string): void;
  /** The steering controller changed the rudder command or paused. */
  onSteer?(id: string): void;
}

const STEERING_KEY = 'mts.gamepad.steering.v1';
const MAX_DT_S = 0.1;

export class GamepadInput {
  /** Step for mapped port/starboard buttons in follow-up mode, degrees. */
  stepDeg = DEFAULT_KEY_STEP_DEG;
  private readonly pads = new Map<number, PadState>();
  private readonly mappings = new Map<string, GamepadMapping>();
  private steeringId: string | null = null;
  /** The id remembered from an earlier visit: preferred when it is connected. */
  private readonly preferredId: string | null;
  private keyboardOnly = false;
  private suspended = false;
  private steeringIndex: number | null = null;
  private memory: SteeringMemory = FRESH_MEMORY;
  private lastNowMs: number | null = null;
  private last: SteeringResult | null = null;
  private enabled = false;
  private held = false;
  private readonly onConnected = (e: Event): void => this.noticePad((e as GamepadEvent).gamepad ?? null);
  private readonly onDisconnected = (e: Event): void => {
    const pad = (e as GamepadEvent).gamepad as GamepadLike | undefined;
    if (pad && Number.isInteger(pad.index)) this.forgetPad(pad.index);
  };

  constructor(
    private readonly win: EventTarget,
    private readonly source: GamepadSource,
    private readonly commands: SimCommands,
    private readonly storage: KeyValueStorage,
    private readonly events: GamepadInputEvents = {},
  ) {
    this.preferredId = readOr(storage, STEERING_KEY);
  }

  enable(): this {
    if (!this.enabled) {
      this.win.addEventListener('gamepadconnected', this.onConnected);
      this.win.addEventListener('gamepaddisconnected', this.onDisconnected);
      this.enabled = true;
    }
    return this;
  }

  disable(): this {
    if (this.enabled) {
      this.win.removeEventListener('gamepadconnected', this.onConnected);
      this.win.removeEventListener('gamepaddisconnected', this.onDisconnected);
      this.enabled = false;
    }
    return this;
  }

  /** Connected controllers, by index. */
  list(): PadState[] {
    return [...this.pads.values()].sort((a, b) => a.index - b.index);
  }

  /** The controller that steers now (connected), or null. */
  steeringPad(): PadState | null {
    return this.steeringIndex === null ? null : (this.pads.get(this.steeringIndex) ?? null);
  }

  /** The id chosen to steer (may be disconnected), or null. */
  get chosenId(): string | null {
    return this.steeringId;
  }

  /** True while the chosen controller is disconnected and its last command is being held. */
  get isHolding(): boolean {
    return this.held;
  }

  /** The last frame's steering result of the steering controller (for the panel's readouts). */
  lastResult(): SteeringResult | null {
    return this.last;
  }

  /** Picks the steering controller by index (null: none, keyboard only). */
  choose(index: number | null): void {
    const pad = index === null ? null : (this.pads.get(index) ?? null);
    this.steeringId = pad ? pad.id : null;
    this.steeringIndex = pad ? pad.index : null;
    this.keyboardOnly = pad === null;
    this.memory = FRESH_MEMORY;
    this.last = null;
    try {
      if (pad) this.storage.setItem(STEERING_KEY, pad.id);
      else this.storage.removeItem(STEERING_KEY);
    } catch {
      // storage blocked: the choice holds for this session
    }
    if (this.held) {
      this.held = false;
      if (pad) this.events.onReconnect?.(pad.id);
    }
  }

  mappingFor(id: string, gamepadMapping = ''): GamepadMapping {
    let m = this.mappings.get(id);
    if (!m) {
      m = loadMapping(this.storage, id, gamepadMapping);
      this.mappings.set(id, m);
    }
    return m;
  }

  setMapping(id: string, m: GamepadMapping): void {
    this.mappings.set(id, m);
    saveMapping(this.storage, id, m);
    if (this.steeringId === id) this.memory = FRESH_MEMORY; // follow-up re-sends the axis position
  }

  /**
   * While suspended (mapping or calibrating), the steering controller is read but does not steer;
   * on resume a follow-up axis re-sends its position.
   */
  suspend(on: boolean): void {
    this.suspended = on;
    this.memory = FRESH_MEMORY;
  }

  /** Once per animation frame. */
  poll(nowMs: number): void {
    const dtS =
      this.lastNowMs === null ? 0 : Math.min(MAX_DT_S, Math.max(0, (nowMs - this.lastNowMs) / 1000));
    this.lastNowMs = nowMs;
    let list: readonly (GamepadLike | null)[] = [];
    try {
      const got: unknown = this.source.getGamepads();
      list = Array.isArray(got) ? got : []; // a broken shim may return anything
    } catch {
      list = []; // blocked by a permissions policy: no gamepads
    }
    const seen = new Set<number>();
    let changed = false;
    for (const p of list) {
      const state = p && p.connected === true ? toState(p) : null;
      if (!state) continue;
      seen.add(state.index);
      const prev = this.pads.get(state.index);
      if (!prev || prev.id !== state.id) changed = true;
      this.pads.set(state.index, state);
    }
    for (const index of [...this.pads.keys()])
      if (!seen.has(index)) {
        this.pads.delete(index);
        changed = true;
      }
    if (changed) this.reconcile();
    this.steer(dtS);
  }

  private noticePad(p: GamepadLike | null): void {
    const state = p ? toState(p) : null;
    if (!state) return;
    this.pads.set(state.index, state);
    this.reconcile();
  }

  private forgetPad(index: number): void {
    if (!this.pads.delete(index)) return;
    this.reconcile();
  }

  /** After the set of pads changed: resolve the steering pad, raise disconnect/reconnect. */
  private reconcile(): void {
    const pads = this.list();
    const before = this.steeringIndex;
    if (this.steeringId === null && pads.length > 0 && !this.held && !this.keyboardOnly)
      this.steeringId = (pads.find((p) => p.id === this.preferredId) ?? pads[0]).id;
    const same = pads.find((p) => p.index === before && p.id === this.steeringId);
    const match = same ?? pads.find((p) => p.id === this.steeringId) ?? null;
    this.steeringIndex = match ? match.index : null;
    if (before !== null && match === null && this.steeringId !== null) {
      this.held = true;
      this.memory = FRESH_MEMORY;
      this.last = null;
      this.events.onDisconnect?.(this.steeringId, this.commands.helm().commandDeg);
    } else if (match !== null && this.held) {
      this.held = false;
      this.memory = FRESH_MEMORY;
      this.events.onReconnect?.(match.id);
    } else if (match !== null && before === null) {
      this.memory = FRESH_MEMORY;
    }
    this.events.onPadsChanged?.(pads);
  }

  private steer(dtS: number): void {
    const pad = this.steeringPad();
    if (!pad || this.suspended) return;
    const m = this.mappingFor(pad.id, pad.mapping);
    const c = this.commands;
    const helm = c.helm();
    const current = helm.commandDeg;
    const r = steerFrame(m, pad, this.memory, current, helm.maxDeg, this.stepDeg, dtS);
    this.memory = r.memory;
    this.last = r;
    let acted = false;
    // While another source holds the helm the wheel is read (the panel's meters move) but does not steer.
    if (r.commandDeg !== null && r.commandDeg !== current && maySteer(helm, 'gamepad')) {
      c.setRudderCommandDeg(r.commandDeg, 'gamepad');
      acted = true;
    }
    if (r.togglePause) {
      c.togglePause();
      acted = true;
    }
    if (acted) this.events.onSteer?.(pad.id);
  }
}

/**
 * What a pad reports, made safe: a broken driver or shim may give no axes, non-numbers, null
 * buttons or a bad index. Unusable pads (no whole index ≥ 0) are ignored; a non-finite axis reads
 * as NaN, which the curves take as centre.
 */
function toState(p: GamepadLike): PadState | null {
  if (!Number.isInteger(p.index) || p.index < 0) return null;
  const list = <T>(x: unknown): readonly T[] =>
    x !== null && typeof x === 'object' && typeof (x as { length?: unknown }).length === 'number'
      ? Array.from(x as ArrayLike<T>)
      : [];
  return {
    index: p.index,
    id: typeof p.id === 'string' ? p.id : String(p.id ?? ''),
    mapping: typeof p.mapping === 'string' ? p.mapping : '',
    axes: list<unknown>(p.axes).map((v) => (typeof v === 'number' && Number.isFinite(v) ? v : NaN)),
    buttons: list<{ pressed?: unknown; value?: unknown } | null>(p.buttons).map(
      (b) => !!b && (b.pressed === true || (typeof b.value === 'number' && b.value > 0.5)),
    ),
  };
}

function readOr(storage: KeyValueStorage, key: string): string | null {
  try {
    return storage.getItem(key);
  } catch {
    return null;
  }
}
