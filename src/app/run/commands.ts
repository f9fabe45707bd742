/**
 * The commands user input may give. Keyboard, gamepad, panels and map clicks change the simulation
 * only through these (DESIGN.md: input enters only as commands).
 */

import type { EngineSource } from './telegraph';

/** Who gave a rudder command. The manual sources are switched off while another source holds the helm. */
export type CommandSource = 'keyboard' | 'gamepad' | 'form' | 'autopilot' | 'helmsman' | 'replay';

export const MANUAL_SOURCES: readonly CommandSource[] = ['keyboard', 'gamepad', 'form'];

/** The helm as published (read back after every command, never a copy kept by a view). */
export interface HelmView {
  /** The steered ship's rudder command, degrees (positive = starboard), as the ship took it. */
  readonly commandDeg: number;
  /** The steered ship's own rudder limit, degrees (its spec). */
  readonly maxDeg: number;
  /** The source that holds the helm (the trial's helmsman), or null: then the manual sources steer. */
  readonly heldBy: CommandSource | null;
}

export interface SimCommands {
  /**
   * The one rudder command path: degrees (positive = starboard) from `source`, clamped once by
   * each own ship against its own limit. Read the result back from helm().
   */
  setRudderCommandDeg(deg: number, source: CommandSource): void;
  helm(): HelmView;
  togglePause(): void;
  timeScaleUp(): void;
  timeScaleDown(): void;
  toggleFollow(): void;
  /** One engine-telegraph notch ahead (+1) or astern (−1): the one engine path (app/run/telegraph.ts). */
  engineStep?(dir: 1 | -1, source: EngineSource): void;
  /** A throttle axis position, −1 (Full Astern) … +1 (Full Ahead): ordered when its notch changes. */
  engineThrottle?(value: number, source: EngineSource): void;
}

/** Whether `source` may steer now (a held helm switches the manual sources off). */
export function maySteer(helm: HelmView, source: CommandSource): boolean {
  return helm.heldBy === null || helm.heldBy === source || !MANUAL_SOURCES.includes(source);
}
