/**
 * Restoring a packed checkpoint into a world built from the scenario it was taken from (or from its
 * recorded form): the world's state (World.importState), then each ship's pilot as it was — a new
 * one of the same kind with every stored field written back — or none, then collision avoidance. Everything is checked and
 * unpacked before the world is touched, so a bad checkpoint leaves the world as it was.
 */
import type { World } from '../world/world';
import { CheckpointError } from './checkpointError';
import { buildPilot } from './pilotConfig';
import { restoreFields } from './plainData';
import { unpackCheckpoint } from './unpack';
import { restoreAvoidance } from './avoidancePack';

/** Puts `world` into the state of `packed` (it may come from storage); throws CheckpointError naming what is wrong. */
export function restoreCheckpoint(world: World, packed: unknown): void {
  const cp = unpackCheckpoint(packed);
  try {
    world.importState(cp.world);
  } catch (e) {
    throw new CheckpointError((e as Error).message);
  }
  cp.pilots.forEach((p, i) => {
    if (!p) {
      world.setAutopilot(i, null);
      return;
    }
    const pilot = buildPilot(world, i, p);
    restoreFields(pilot as unknown as Record<string, unknown>, p.fields);
    world.setAutopilot(i, pilot);
  });
  restoreAvoidance(world, cp.avoidance);
}
