/** The packed checkpoint's JSON text form (one base64 text per typed array; exact). */
import { decodeData, encodeData } from '../worldCheckpoint';
import { checkPacked } from './check';
import type { PackedCheckpoint } from './layout';

/** The packed checkpoint as JSON text (for a text-only store: the page's fallback), exact. */
export function encodePackedCheckpoint(p: PackedCheckpoint): string {
  return encodeData(p);
}

/** A packed checkpoint from encodePackedCheckpoint's text; throws CheckpointError naming what is wrong. */
export function decodePackedCheckpoint(text: string): PackedCheckpoint {
  return checkPacked(decodeData(text));
}
