/**
 * The one engine-order path (the telegraph), as app/run/helm.ts is the one rudder path. Every source —
 * the telegraph control on the page, the keyboard (W/S), a gamepad throttle axis, a trial — calls
 * `order(source, order)` (or `step`/`throttle`, which pick an order and call it); the order goes to
 * every own ship (the steered ship and its ghosts) through World.setEngineOrder, which records it
 * like a rudder command, so a saved run carries it as `engineCommands` and replays exactly.
 *
 * Astern: refused (with the reason) when the steered ship's model has none (Nomoto); a ghost
 * without astern under an astern order gets "stop" instead. Before a run (no world) the order is
 * the one Start gives the form's ship at t = 0 (`startCommands`). What the views show is read back
 * from the world (`view()`), so no view keeps its own copy.
 */
import {
  ASTERN_REFUSED,
  ENGINE_ORDERS,
  isAsternOrder,
  isEngineOrder,
  supportsAstern,
  type EngineCommand,
  type EngineOrder,
} from '../../sim/models/engine';
import type { World } from '../../sim/world/world';
import { revPerSToRpm } from '../../units/units';

/** Who gave an engine order. */
export type EngineSource = 'control' | 'keyboard' | 'gamepad' | 'trial';

/** The telegraph's notches, astern to ahead (one step of W/S moves one notch). */
export const TELEGRAPH_NOTCHES: readonly EngineOrder[] = [
  'full_astern',
  'half_astern',
  'slow_astern',
  'dead_slow_astern',
  'stop',
  'dead_slow_ahead',
  'slow_ahead',
  'half_ahead',
  'full_ahead',
];

/** The order names as a telegraph dial shows them. */
export const ENGINE_ORDER_LABELS: Readonly<Record<EngineOrder, string>> = {
  full_ahead: 'Full Ahead',
  half_ahead: 'Half Ahead',
  slow_ahead: 'Slow Ahead',
  dead_slow_ahead: 'Dead Slow Ahead',
  stop: 'Stop',
  dead_slow_astern: 'Dead Slow Astern',
  slow_astern: 'Slow Astern',
  half_astern: 'Half Astern',
  full_astern: 'Full Astern',
};

const STOP_NOTCH = TELEGRAPH_NOTCHES.indexOf('stop');

export interface TelegraphView {
  /** The order in force on the steered ship (before a run: the one Start gives). */
  readonly order: EngineOrder;
  /** Whether the steered ship (before a run: the form's model) can go astern. */
  readonly asternAvailable: boolean;
  /** Propeller revolutions in use, rev/min (MMG ships in a run), else null. */
  readonly revPerMin: number | null;
}

/**
 * The notch a throttle axis at `value` (−1 full astern … 0 stop … +1 full ahead) stands in: nine
 * equal bands. Without astern the astern half reads as Stop.
 */
export function orderForThrottle(value: number, asternAvailable: boolean): EngineOrder {
  const v = Number.isFinite(value) ? Math.max(-1, Math.min(1, value)) : 0;
  let k = Math.round(v * STOP_NOTCH) + STOP_NOTCH;
  if (!asternAvailable) k = Math.max(k, STOP_NOTCH);
  return TELEGRAPH_NOTCHES[k];
}

export class Telegraph {
  private world: World | null = null;
  private targets: readonly number[] = [];
  private pending: EngineOrder = 'full_ahead';
  private idleAstern = false;
  private lastThrottle: EngineOrder | null = null;
  private shown: TelegraphView | null = null;
  private readonly listeners = new Set<(v: TelegraphView) => void>();

  /** Orders to `world`'s own ships `targets` from now on (null: no run; the pending order stays). */
  attach(world: World | null, targets: readonly number[] = []): void {
    this.world = world;
    this.targets = targets;
    this.lastThrottle = null;
    if (world) this.pending = 'full_ahead';
    this.publish();
  }

  /** Before a run: whether the ship the next Start builds can go astern (the form's model). */
  setIdleAstern(ok: boolean): void {
    this.idleAstern = ok;
    if (!ok && isAsternOrder(this.pending)) this.pending = 'stop';
    this.publish();
  }

  /**
   * The one order function. Returns null when given, or the reason it was refused (nothing changed):
   * an unknown name, astern for a ship without it, no own ship.
   */
  order(_source: EngineSource, order: string): string | null {
    if (!isEngineOrder(order))
      return `engine order: must be one of ${ENGINE_ORDERS.join(', ')} (got ${order})`;
    const astern = isAsternOrder(order);
    const w = this.world;
    if (!w) {
      if (astern && !this.idleAstern) return `engine order ${ENGINE_ORDER_LABELS[order]}: ${ASTERN_REFUSED}`;
      this.pending = order;
      this.publish();
      return null;
    }
    if (this.targets.length === 0) return 'engine order: no own ship takes it';
    if (astern && !supportsAstern(w.spec(this.targets[0]).model))
      return `engine order ${ENGINE_ORDER_LABELS[order]}: ${ASTERN_REFUSED}`;
    for (const i of this.targets)
      w.setEngineOrder(i, astern && !supportsAstern(w.spec(i).model) ? 'stop' : order);
    this.publish();
    return null;
  }

  /** One notch ahead (+1) or astern (−1) from the order in force (at the end stop: nothing). */
  step(source: EngineSource, dir: 1 | -1): string | null {
    const v = this.view();
    const k = TELEGRAPH_NOTCHES.indexOf(v.order) + dir;
    const lowest = v.asternAvailable ? 0 : STOP_NOTCH;
    if (k < lowest || k >= TELEGRAPH_NOTCHES.length) return null;
    return this.order(source, TELEGRAPH_NOTCHES[k]);
  }

  /**
   * A throttle axis (−1…1): gives the notch it stands in when that notch changes, so a resting
   * lever does not fight the keyboard or the control.
   */
  throttle(source: EngineSource, value: number): string | null {
    const o = orderForThrottle(value, this.view().asternAvailable);
    if (o === this.lastThrottle) return null;
    this.lastThrottle = o;
    return this.order(source, o);
  }

  /** Ship 0's engine schedule for a Start from the form: the pending order at t = 0 (none for Full Ahead). */
  startCommands(): EngineCommand[] {
    return this.pending === 'full_ahead' ? [] : [{ atS: 0, order: this.pending }];
  }

  view(): TelegraphView {
    const w = this.world;
    if (!w || this.targets.length === 0)
      return { order: this.pending, asternAvailable: this.idleAstern, revPerMin: null };
    const i = this.targets[0];
    const model = w.spec(i).model;
    return {
      order: w.engineOrder(i),
      asternAvailable: supportsAstern(model),
      revPerMin: model.fullRevPerS === undefined ? null : revPerSToRpm(w.propRevPerS(i)),
    };
  }

  /** Subscribes to changes of the view; returns the unsubscribe function. */
  onChange(handler: (v: TelegraphView) => void): () => void {
    this.listeners.add(handler);
    handler(this.view());
    return () => this.listeners.delete(handler);
  }

  /** Tells the listeners the view when it changed (call per frame: scheduled orders and the revs move). */
  publish(): void {
    const v = this.view();
    const s = this.shown;
    if (s && s.order === v.order && s.asternAvailable === v.asternAvailable && s.revPerMin === v.revPerMin)
      return;
    this.shown = v;
    for (const h of this.listeners) h(v);
  }
}
