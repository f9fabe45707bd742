/**
 * The one rudder command path. Every source — keyboard, gamepad, form, autopilot, the trial's
 * helmsman — calls `command(source, rad)`; the command goes to every own ship (the steered ship and
 * its ghosts; traffic ships sail their schedule), and each ship's world entry clamps it once
 * against that ship's own limit. What the views show is read back from the world (`view()`), so
 * no view keeps its own copy and no echo needs suppressing.
 *
 * Before a run (no world) the command is the one the next Start gives the form's ship: kept here,
 * clamped with the same clampCommand against that ship's limit.
 *
 * A source may hold the helm (the trial's helmsman): the manual sources are then switched off —
 * the inputs and the form read `heldBy` and say so — and a manual command that still arrives is
 * dropped.
 */
import { clampCommand } from '../../sim/models/rudder';
import { degToRad, radToDeg } from '../../units/units';
import type { World } from '../../sim/world/world';
import { maySteer, type CommandSource, type HelmView } from './commands';
import { DEFAULT_MAX_RUDDER_DEG } from '../../sim/models/rudder';

/** The form's rudder command at first visit: the seed paper's 35° starboard turn, °. */
export const DEFAULT_RUDDER_COMMAND_DEG = 35;

export class Helm {
  private world: World | null = null;
  /** Ship indices that take the live commands (own ships); the first is the steered ship. */
  private targets: readonly number[] = [];
  private pendingRad = degToRad(DEFAULT_RUDDER_COMMAND_DEG);
  private idleMaxRad = degToRad(DEFAULT_MAX_RUDDER_DEG);
  private holder: CommandSource | null = null;

  /** Steers `world`'s own ships `targets` from now on (null: no run). */
  attach(world: World | null, targets: readonly number[] = []): void {
    this.world = world;
    this.targets = targets;
    if (!world) this.holder = null;
  }

  /** The rudder limit of the ship the next Start builds (a loaded file's own), rad. */
  setIdleLimit(maxRad: number): void {
    this.idleMaxRad = maxRad;
    this.pendingRad = clampCommand(this.pendingRad, maxRad);
  }

  /** The one command function. Returns false if dropped (no own ship, or a manual source while held). */
  command(source: CommandSource, rad: number): boolean {
    if (!Number.isFinite(rad) || !maySteer(this.view(), source)) return false;
    const w = this.world;
    if (!w) {
      this.pendingRad = clampCommand(rad, this.idleMaxRad);
      return true;
    }
    if (this.targets.length === 0) return false;
    for (const i of this.targets) w.setRudderCommand(i, rad);
    return true;
  }

  /** `source` takes the helm: the manual sources are off until release(). */
  hold(source: CommandSource): void {
    this.holder = source;
  }

  release(): void {
    this.holder = null;
  }

  /** The index of the steered ship (the first own ship), or null. */
  private get steered(): number | null {
    return this.world && this.targets.length ? this.targets[0] : null;
  }

  /** The helm as the steered ship has it now (before a run: the command Start will give). */
  view(): HelmView {
    const w = this.world;
    const i = this.steered;
    if (!w || i === null)
      return {
        commandDeg: radToDeg(this.pendingRad),
        maxDeg: radToDeg(this.idleMaxRad),
        heldBy: this.holder,
      };
    return {
      commandDeg: radToDeg(w.rudderCommandRad(i)),
      maxDeg: radToDeg(w.spec(i).rudder.maxRad),
      heldBy: this.holder,
    };
  }
}
