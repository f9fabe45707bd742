/**
 * A world checkpoint packed into a few typed arrays: the same content as
 * worldCheckpoint.ts's WorldCheckpoint (which it unpacks to, so restoring goes through the one
 * restoreCheckpoint), but with no object or string per ship — so taking one of a 5 000-ship world
 * is a handful of copies, and handing it to IndexedDB (a structured clone of typed arrays) or
 * encoding it as JSON (one base64 text per array) costs little more than its bytes.
 *
 * One job per file under packed/: layout.ts (the layout and its size), pack.ts (a world → packed),
 * pilotPack.ts / pilotUnpack.ts (the pilots' generic walk, both ways), check.ts (stored data →
 * a checked packed checkpoint), unpack.ts (packed → WorldCheckpoint), text.ts (the JSON text
 * form). This module is their public face: import from here.
 */
export {
  PACKED_CHECKPOINT_VERSION,
  packedByteLength,
  type PackedCheckpoint,
  type PackedHistory,
  type PackedPilots,
  type ShapeToken,
} from './layout';
export { packCheckpoint } from './pack';
export { unpackCheckpoint } from './unpack';
export { decodePackedCheckpoint, encodePackedCheckpoint } from './text';
