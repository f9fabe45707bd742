/**
 * The packed checkpoint's JSON text form (for a store that keeps only text: the page's fallback
 * when IndexedDB cannot be used), exact: each typed array as base64 of its bytes (Float64Array, Int32Array, Uint8Array),
 * and the numbers JSON cannot hold (NaN, ±Infinity, −0) tagged, so decoded data has the same bits.
 */
import { CheckpointError } from './checkpointError';
import { checkPacked } from './check';
import type { PackedCheckpoint } from './layout';
import { isPlain } from './plainData';

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

function toBase64(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const a = bytes[i];
    const b = i + 1 < bytes.length ? bytes[i + 1] : 0;
    const c = i + 2 < bytes.length ? bytes[i + 2] : 0;
    const n = (a << 16) | (b << 8) | c;
    out += B64[(n >> 18) & 63] + B64[(n >> 12) & 63];
    out += i + 1 < bytes.length ? B64[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.length ? B64[n & 63] : '=';
  }
  return out;
}

function fromBase64(s: string): Uint8Array {
  if (s.length % 4 !== 0 || !/^[A-Za-z0-9+/]*={0,2}$/.test(s)) throw new CheckpointError('bad base64 data');
  const pad = s.endsWith('==') ? 2 : s.endsWith('=') ? 1 : 0;
  const out = new Uint8Array((s.length / 4) * 3 - pad);
  let o = 0;
  for (let i = 0; i < s.length; i += 4) {
    const n =
      (B64.indexOf(s[i]) << 18) |
      (B64.indexOf(s[i + 1]) << 12) |
      ((s[i + 2] === '=' ? 0 : B64.indexOf(s[i + 2])) << 6) |
      (s[i + 3] === '=' ? 0 : B64.indexOf(s[i + 3]));
    if (o < out.length) out[o++] = (n >> 16) & 255;
    if (o < out.length) out[o++] = (n >> 8) & 255;
    if (o < out.length) out[o++] = n & 255;
  }
  return out;
}

function tagNumber(x: number): { $num: string } | number {
  if (Number.isNaN(x)) return { $num: 'NaN' };
  if (x === Infinity) return { $num: 'Infinity' };
  if (x === -Infinity) return { $num: '-Infinity' };
  if (Object.is(x, -0)) return { $num: '-0' };
  return x;
}

const TAGGED: Record<string, number> = { NaN: NaN, Infinity: Infinity, '-Infinity': -Infinity, '-0': -0 };

const bytesOf = (v: ArrayBufferView): string =>
  toBase64(new Uint8Array(v.buffer, v.byteOffset, v.byteLength));

/**
 * Plain data as JSON text, exact: Float64Array, Int32Array and
 * Uint8Array as base64 of their bytes, the numbers JSON cannot hold tagged.
 */
export function encodeData(data: unknown): string {
  return JSON.stringify(data, (_key, value: unknown) => {
    if (value instanceof Float64Array) return { $f64: bytesOf(value) };
    if (value instanceof Int32Array) return { $i32: bytesOf(value) };
    if (value instanceof Uint8Array) return { $u8: bytesOf(value) };
    if (typeof value === 'number') return tagNumber(value);
    return value;
  });
}

/** encodeData's text read back; throws CheckpointError naming what is wrong. */
export function decodeData(text: string): unknown {
  try {
    return JSON.parse(text, (_key, value: unknown) => {
      if (!isPlain(value)) return value;
      if (typeof value.$f64 === 'string') {
        const bytes = fromBase64(value.$f64);
        if (bytes.length % 8 !== 0) throw new CheckpointError('bad Float64Array data');
        return new Float64Array(bytes.buffer, bytes.byteOffset, bytes.length / 8);
      }
      if (typeof value.$i32 === 'string') {
        const bytes = fromBase64(value.$i32);
        if (bytes.length % 4 !== 0) throw new CheckpointError('bad Int32Array data');
        return new Int32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
      }
      if (typeof value.$u8 === 'string') return fromBase64(value.$u8);
      if (typeof value.$num === 'string' && value.$num in TAGGED) return TAGGED[value.$num];
      return value;
    });
  } catch (e) {
    throw e instanceof CheckpointError ? e : new CheckpointError(`not a checkpoint: ${(e as Error).message}`);
  }
}

/** The packed checkpoint as JSON text, exact. */
export function encodePackedCheckpoint(p: PackedCheckpoint): string {
  return encodeData(p);
}

/** A packed checkpoint from encodePackedCheckpoint's text; throws CheckpointError naming what is wrong. */
export function decodePackedCheckpoint(text: string): PackedCheckpoint {
  return checkPacked(decodeData(text));
}
