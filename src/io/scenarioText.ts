/**
 * A scenario file's bytes as text, decoded one way for the page and the CLI: UTF-8 (a byte-order
 * mark is dropped), or UTF-16 recognised by its byte-order mark (what Windows tools write as
 * "Unicode"). Anything else is refused, saying where: an invalid UTF-8 byte by its offset, line and
 * the text before it; a NUL byte (JSON has none: often UTF-16 without a byte-order mark); UTF-32.
 */

export type DecodeResult = { ok: true; text: string } | { ok: false; issue: string };

const SAVE_AS_UTF8 = 'a scenario file is JSON text: save it as UTF-8';

const hex = (b: number) => `0x${b.toString(16).toUpperCase().padStart(2, '0')}`;

/** The offset of the first byte that breaks UTF-8 (from `from`), or −1. */
function firstInvalidUtf8(b: Uint8Array, from: number): number {
  for (let i = from; i < b.length; ) {
    const c = b[i];
    if (c < 0x80) {
      i++;
      continue;
    }
    const more = c >= 0xc2 && c <= 0xdf ? 1 : c >= 0xe0 && c <= 0xef ? 2 : c >= 0xf0 && c <= 0xf4 ? 3 : 0;
    if (more === 0 || i + more >= b.length) return i; // not a lead byte, or cut short at the end
    // The second byte's range excludes overlong forms, surrogates and code points above U+10FFFF.
    const lo = c === 0xe0 ? 0xa0 : c === 0xf0 ? 0x90 : 0x80;
    const hi = c === 0xed ? 0x9f : c === 0xf4 ? 0x8f : 0xbf;
    if (b[i + 1] < lo || b[i + 1] > hi) return i;
    for (let k = 2; k <= more; k++) if ((b[i + k] & 0xc0) !== 0x80) return i;
    i += more + 1;
  }
  return -1;
}

/** "byte 41 (line 3, column 12, after "name": "Ca")" for the byte at `at` (text before it is valid). */
function where(b: Uint8Array, at: number, start: number): string {
  let line = 1;
  let lineStart = start;
  for (let i = start; i < at; i++)
    if (b[i] === 0x0a) {
      line++;
      lineStart = i + 1;
    }
  const before = new TextDecoder().decode(b.subarray(lineStart, at));
  const chars = [...before];
  const shown = chars.slice(-24).join('').trimStart(); // the indentation says nothing
  const after = shown === '' ? '' : `, after ${JSON.stringify((chars.length > 24 ? '…' : '') + shown)}`;
  return `byte ${at + 1} (line ${line}, column ${chars.length + 1}${after})`;
}

function decodeUtf16(b: Uint8Array, littleEndian: boolean): DecodeResult {
  const body = b.subarray(2);
  if (body.length % 2 !== 0)
    return {
      ok: false,
      issue: `(file): is UTF-16 text with an odd number of bytes (cut short?); ${SAVE_AS_UTF8}`,
    };
  let le = body;
  if (!littleEndian) {
    le = new Uint8Array(body.length);
    for (let i = 0; i < body.length; i += 2) {
      le[i] = body[i + 1];
      le[i + 1] = body[i];
    }
  }
  try {
    return { ok: true, text: new TextDecoder('utf-16le', { fatal: true }).decode(le) };
  } catch {
    return {
      ok: false,
      issue: `(file): is UTF-16 text with a broken character (an unpaired surrogate); ${SAVE_AS_UTF8}`,
    };
  }
}

/** The file's text, or the one line that says why it is not text this loader reads. */
export function decodeScenarioBytes(b: Uint8Array): DecodeResult {
  if (
    (b[0] === 0xff && b[1] === 0xfe && b[2] === 0 && b[3] === 0) ||
    (b[0] === 0 && b[1] === 0 && b[2] === 0xfe && b[3] === 0xff)
  )
    return { ok: false, issue: `(file): is UTF-32 text; ${SAVE_AS_UTF8}` };
  if (b[0] === 0xff && b[1] === 0xfe) return decodeUtf16(b, true);
  if (b[0] === 0xfe && b[1] === 0xff) return decodeUtf16(b, false);
  const start = b[0] === 0xef && b[1] === 0xbb && b[2] === 0xbf ? 3 : 0;
  const nul = b.indexOf(0, start);
  if (nul >= 0)
    return {
      ok: false,
      issue: `(file): has a NUL byte at ${where(b, nul, start)}, which no JSON text has (UTF-16 without a byte-order mark?); ${SAVE_AS_UTF8}`,
    };
  try {
    return {
      ok: true,
      text: new TextDecoder('utf-8', { fatal: true, ignoreBOM: true }).decode(b.subarray(start)),
    };
  } catch {
    const at = firstInvalidUtf8(b, start);
    return {
      ok: false,
      issue: `(file): is not UTF-8 text: ${at >= 0 ? `${where(b, at, start)} is ${hex(b[at])}, which UTF-8 does not allow there` : 'a character is broken'}; ${SAVE_AS_UTF8}`,
    };
  }
}
