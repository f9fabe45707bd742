/**
 * One frame of gamepad steering, pure: from the mapping, the steering controller's raw state and
 * the current rudder command, what to command. Degrees, positive = starboard; dtS in seconds.
 *
 * Follow-up: the axis position is the command, sent only when it changes (by the 0.1° quantum),
 *   so a keyboard step stays until the wheel is moved again (last mover wins).
 * Non-follow-up: the axis deflection, or a held port/starboard button, moves the command at
 *   `rateDegPerS`; centred (inside the dead zone) it leaves the command alone.
 * Buttons act on the press (rising edge): midships → 0, pause → toggle, and in follow-up mode
 *   port/starboard step by `stepDeg`.
 */
import { normaliseAxis } from './gamepadCalibration';
import { applyDeadZone, followUpCommandDeg, nonFollowUpCommandDeg, quantiseDeg } from './gamepadCurves';
import type { GamepadMapping } from './gamepadMapping';

export interface PadInput {
  readonly axes: readonly number[];
  readonly buttons: readonly boolean[];
}

export interface SteeringMemory {
  /** Buttons pressed last frame (for edges). */
  readonly prevButtons: readonly boolean[];
  /** Follow-up: the command last sent from the axis, or null before the first frame. */
  readonly lastAxisDeg: number | null;
}

export const FRESH_MEMORY: SteeringMemory = { prevButtons: [], lastAxisDeg: null };

export interface SteeringResult {
  /** New rudder command, or null to leave it alone. */
  readonly commandDeg: number | null;
  readonly togglePause: boolean;
  /** The mapped axis after calibration, invert and dead zone, −1…+1 (null: no axis mapped/present). */
  readonly axisValue: number | null;
  /** What the axis alone asks for in follow-up mode, degrees (null: no axis). */
  readonly axisCommandDeg: number | null;
  readonly memory: SteeringMemory;
}

/** The mapped axis after calibration, invert and dead zone, or null. */
export function mappedAxisValue(m: GamepadMapping, axes: readonly number[]): number | null {
  if (m.rudderAxis === null || m.rudderAxis >= axes.length) return null;
  const n = normaliseAxis(axes[m.rudderAxis], m.calibration);
  return applyDeadZone(m.invert ? -n : n, m.deadZone);
}

export function steerFrame(
  m: GamepadMapping,
  pad: PadInput,
  memory: SteeringMemory,
  currentDeg: number,
  maxDeg: number,
  stepDeg: number,
  dtS: number,
): SteeringResult {
  const pressed = (i: number | null): boolean => i !== null && pad.buttons[i] === true;
  const edge = (i: number | null): boolean => pressed(i) && !(i !== null && memory.prevButtons[i] === true);

  const axisValue = mappedAxisValue(m, pad.axes);
  const axisCommandDeg = axisValue === null ? null : quantiseDeg(followUpCommandDeg(axisValue, maxDeg));
  let command: number | null = null;
  let lastAxisDeg = memory.lastAxisDeg;

  if (m.mode === 'followUp') {
    if (axisCommandDeg !== null && axisCommandDeg !== memory.lastAxisDeg) {
      command = axisCommandDeg;
      lastAxisDeg = axisCommandDeg;
    }
    // Not clamped here: the ship clamps each command once against its own limit (app/run/helm.ts).
    if (edge(m.buttons.portStep)) command = (command ?? currentDeg) - stepDeg;
    if (edge(m.buttons.starboardStep)) command = (command ?? currentDeg) + stepDeg;
  } else {
    let deflection = axisValue ?? 0;
    if (pressed(m.buttons.portStep)) deflection -= 1;
    if (pressed(m.buttons.starboardStep)) deflection += 1;
    if (deflection !== 0) {
      const next = nonFollowUpCommandDeg(currentDeg, deflection, m.rateDegPerS, dtS, maxDeg);
      command = Math.round(next * 1000) / 1000;
    }
  }
  if (edge(m.buttons.midships)) command = 0;

  return {
    commandDeg: command,
    togglePause: edge(m.buttons.pause),
    axisValue,
    axisCommandDeg,
    memory: { prevButtons: pad.buttons.slice(), lastAxisDeg },
  };
}
