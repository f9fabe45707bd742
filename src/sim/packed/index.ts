/**
 * Exact checkpoints of a running world, packed into a few typed arrays: everything World.step
 * reads and carries from one step to the next — so restoring one into a world built from the same
 * scenario and stepping on gives bit for bit the run that was checkpointed (tests/unit/sim/packed).
 * Used to restore a reloaded page in constant time (app/persist/) and to jump on a replay's
 * timeline (app/replay/replayIndex.ts).
 *
 * What is in it (a walk of the store, not a hand-written list): every ship column (SHIP_COLUMN_NAMES:
 * position, rudder angle and command, the ramp's rate and limit, Nomoto K/T/U and speed order,
 * propeller revolutions in use and ordered, current at the ship, next schedule times …), each
 * state vector, the engine orders, each model's propeller revolutions (an autopilot engaging later
 * reads them), optionally the command histories, and each ship's pilot (sim/autopilot): its kind,
 * configuration and every own data field, recursively — walked generically, so a field added to a
 * pilot later is kept too. What is not, because it is not state: specs, models, schedules (the
 * scenario rebuilds them; a schedule's cursor follows from the time), the wind (a pure function of
 * time and its seed), the current field (steady), solver scratch.
 *
 * With no object or string per ship, taking one of a 5 000-ship world is a handful of copies, and
 * handing it to IndexedDB (a structured clone of typed arrays) or encoding it as JSON (one base64
 * text per array) costs little more than its bytes.
 *
 * One job per file: layout.ts (the layout and its size), pack.ts (a world → packed),
 * pilotPack.ts / pilotUnpack.ts (the pilots' generic walk, both ways), pilotConfig.ts (what
 * builds a pilot again), plainData.ts (pilot data written back safely), check.ts (stored data → a
 * checked packed checkpoint), unpack.ts (packed → world state and pilots), restore.ts (into a
 * world), text.ts (the JSON text form), checkpointError.ts. This module is their public face:
 * import from here.
 */
export {
  PACKED_CHECKPOINT_VERSION,
  packedByteLength,
  type PackedCheckpoint,
  type PackedHistory,
  type PackedPilots,
  type ShapeToken,
} from './layout';
export { CheckpointError } from './checkpointError';
export { packCheckpoint } from './pack';
export { unpackCheckpoint, type UnpackedCheckpoint } from './unpack';
export { restoreCheckpoint } from './restore';
export { decodePackedCheckpoint, encodePackedCheckpoint } from './text';
export type { PilotCheckpoint, PilotConfig } from './pilotConfig';
export type { PlainData, PlainRecord } from './plainData';
