/**
 * A controller axis used as the engine throttle (the telegraph lever), per controller id,
 * persisted like the steering mapping (its own storage key, so the steering record is untouched).
 *   - lever: the axis's travel −1…+1 is Full Astern … Stop (centre) … Full Ahead, e.g. a
 *     joystick's throttle slider or a stick axis;
 *   - pedal: a pedal resting at one end (a G29's pedals read +1 released, −1 pressed) gives
 *     Stop released … Full Ahead pressed home (astern needs the keyboard or the telegraph).
 * `throttleValue` turns the raw axis into −1…+1 (app/run/telegraph.ts picks the notch); a missing or
 * non-finite axis reads as null (nothing is ordered), never as full power.
 */
import type { KeyValueStorage } from './gamepadMapping';

export type ThrottleKind = 'lever' | 'pedal';

export interface ThrottleMapping {
  /** Axis index used as throttle; null: no throttle (the default). */
  readonly axis: number | null;
  readonly kind: ThrottleKind;
  /** Reverse the axis (a lever that reads −1 forward, a pedal that rests at −1). */
  readonly invert: boolean;
}

export const NO_THROTTLE: ThrottleMapping = { axis: null, kind: 'lever', invert: false };

const KEY_PREFIX = 'mts.gamepad.throttle.v1:';

export function throttleStorageKey(controllerId: string): string {
  return KEY_PREFIX + controllerId;
}

/** The throttle position −1…+1 the pad's axes give under `m`, or null (no throttle, no such axis). */
export function throttleValue(m: ThrottleMapping, axes: readonly number[]): number | null {
  if (m.axis === null || m.axis >= axes.length) return null;
  const raw = axes[m.axis];
  if (!Number.isFinite(raw)) return null;
  const a = Math.max(-1, Math.min(1, m.invert ? -raw : raw));
  // Pedal: released at +1 → 0 (Stop), pressed to −1 → 1 (Full Ahead).
  return m.kind === 'pedal' ? (1 - a) / 2 : a;
}

/** The stored throttle mapping of a controller (a damaged record: none). */
export function loadThrottle(storage: KeyValueStorage, controllerId: string): ThrottleMapping {
  try {
    const text = storage.getItem(throttleStorageKey(controllerId));
    if (!text) return NO_THROTTLE;
    const o = JSON.parse(text) as Partial<ThrottleMapping>;
    const axis =
      o.axis === null || (Number.isInteger(o.axis) && (o.axis as number) >= 0) ? o.axis : undefined;
    if (axis === undefined || (o.kind !== 'lever' && o.kind !== 'pedal') || typeof o.invert !== 'boolean')
      return NO_THROTTLE;
    return { axis, kind: o.kind, invert: o.invert };
  } catch {
    return NO_THROTTLE;
  }
}

export function saveThrottle(storage: KeyValueStorage, controllerId: string, m: ThrottleMapping): void {
  try {
    storage.setItem(throttleStorageKey(controllerId), JSON.stringify(m));
  } catch {
    // storage blocked: the mapping holds for this session
  }
}
