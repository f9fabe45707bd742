/**
 * The one loader (io/scenarioBytes.ts), bytes → scenario or the refusal: how bytes decode (BOM,
 * UTF-16, invalid UTF-8 named where), keys given twice, and the run's rules decided there
 * (checkEveryS, a duration of at least one step).
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { scenarioFromBytes } from '../../../src/io/scenarioBytes';

const exampleText = readFileSync('examples/vlcc-35-turn.json', 'utf8');
const utf8 = (s: string) => new TextEncoder().encode(s);
const cat = (...parts: (Uint8Array | number[])[]) => {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
};
function utf16(s: string, littleEndian: boolean): Uint8Array {
  const out = new Uint8Array(2 + 2 * s.length);
  out.set(littleEndian ? [0xff, 0xfe] : [0xfe, 0xff]);
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    out[2 + 2 * i + (littleEndian ? 0 : 1)] = c & 0xff;
    out[2 + 2 * i + (littleEndian ? 1 : 0)] = c >> 8;
  }
  return out;
}
const issues = (bytes: Uint8Array) => {
  const r = scenarioFromBytes(bytes);
  return r.ok ? [] : r.issues;
};
const withPatch = (patch: Record<string, unknown>) =>
  utf8(JSON.stringify({ ...JSON.parse(exampleText), ...patch }));

describe('scenario loader: bytes to text', () => {
  const plain = scenarioFromBytes(utf8(exampleText));

  it('drops a UTF-8 byte-order mark; reads UTF-16 LE and BE by theirs: the same scenario', () => {
    expect(plain.ok).toBe(true);
    for (const bytes of [
      cat([0xef, 0xbb, 0xbf], utf8(exampleText)),
      utf16(exampleText, true),
      utf16(exampleText, false),
    ])
      expect(scenarioFromBytes(bytes)).toEqual(plain);
  });

  it('a name with non-ASCII characters survives UTF-16 as it does UTF-8', () => {
    const named = JSON.stringify({ ...JSON.parse(exampleText), name: 'Ålesund → 東京 🚢' });
    const a = scenarioFromBytes(utf8(named));
    const b = scenarioFromBytes(utf16(named, false));
    expect(a.ok && a.scenario.name).toBe('Ålesund → 東京 🚢');
    expect(b).toEqual(a);
  });

  it('refuses invalid UTF-8 in a name, saying where (byte, line, column, the text before it)', () => {
    const [before, after] = exampleText.split('"VLCC"');
    const bytes = cat(utf8(`${before}"VL`), [0xc3, 0x28], utf8(`CC"${after}`));
    const line = before.split('\n').length;
    const column = before.split('\n').at(-1)!.length + 4;
    expect(issues(bytes)).toEqual([
      `(file): is not UTF-8 text: byte ${utf8(before).length + 4} (line ${line}, column ${column}, after ${JSON.stringify(`${before.split('\n').at(-1)!.trimStart()}"VL`.slice(-24))}) is 0xC3, which UTF-8 does not allow there; a scenario file is JSON text: save it as UTF-8`,
    ]);
    // overlong, surrogate, cut short at the end
    expect(issues(cat(utf8('{"a":"'), [0xc0, 0xaf], utf8('"}')))[0]).toContain('byte 7 (line 1, column 7');
    expect(issues(cat(utf8('{"a":"'), [0xed, 0xa0, 0x80], utf8('"}')))[0]).toContain('is 0xED');
    expect(issues(cat(utf8('{"a":"x"} '), [0xe2, 0x82]))[0]).toContain('byte 11 (line 1, column 11');
  });

  it('UTF-16 without a byte-order mark, UTF-32, a cut UTF-16 file: a clear message, not a garbled one', () => {
    const noBom = utf16(exampleText, true).subarray(2);
    expect(issues(noBom)).toEqual([
      '(file): has a NUL byte at byte 2 (line 1, column 2, after "{"), which no JSON text has (UTF-16 without a byte-order mark?); a scenario file is JSON text: save it as UTF-8',
    ]);
    expect(issues(cat([0xff, 0xfe, 0, 0], [0x7b, 0, 0, 0]))).toEqual([
      '(file): is UTF-32 text; a scenario file is JSON text: save it as UTF-8',
    ]);
    expect(issues(utf16(exampleText, true).subarray(0, 101))).toEqual([
      '(file): is UTF-16 text with an odd number of bytes (cut short?); a scenario file is JSON text: save it as UTF-8',
    ]);
    expect(issues(cat([0xff, 0xfe], [0x00, 0xd8, 0x7b, 0x00]))).toEqual([
      '(file): is UTF-16 text with a broken character (an unpaired surrogate); a scenario file is JSON text: save it as UTF-8',
    ]);
    expect(issues(new Uint8Array())).toEqual(['(file): is empty']);
  });
});

describe('scenario loader: keys given twice', () => {
  it('refuses a key given twice in one object, naming its path (also when spelled with escapes)', () => {
    const dup = exampleText.replace('"speedKn": 15.5', '"speedKn": 5, "speedKn": 15.5');
    expect(dup).not.toBe(exampleText);
    expect(issues(utf8(dup))).toEqual([
      'ships[0].speedKn: is given twice in one object (JSON would keep only the last, silently): give it once',
    ]);
    expect(issues(utf8(exampleText.replace('"version": 1', '"version": 1, "vers\\u0069on": 1')))).toEqual([
      'version: is given twice in one object (JSON would keep only the last, silently): give it once',
    ]);
    const cmd = exampleText.replace(
      '{ "atS": 0, "deg": 35 }',
      '{ "atS": 0, "deg": 35 }, { "atS": 9, "deg": 1, "deg": 2 }',
    );
    expect(cmd).not.toBe(exampleText);
    expect(issues(utf8(cmd))).toEqual([
      'ships[0].rudderCommands[1].deg: is given twice in one object (JSON would keep only the last, silently): give it once',
    ]);
  });

  it('equal keys in different objects, and quotes or brackets inside strings, are no duplicates', () => {
    const s = JSON.parse(exampleText);
    s.name = 'a "quoted" {name}, [with] \\ backslashes\\';
    s.ships.push({ ...s.ships[0], name: 'B' });
    expect(scenarioFromBytes(utf8(JSON.stringify(s))).ok).toBe(true);
  });
});

describe('scenario loader: the run’s rules, in one place', () => {
  it('encounters.checkEveryS must be whole steps of dtS; durationS at least one step', () => {
    expect(issues(withPatch({ encounters: { checkEveryS: 0.001 } }))).toEqual([
      'encounters.checkEveryS: must be a whole number of steps of 0.05 s (dtS) (got 0.001)',
    ]);
    expect(issues(withPatch({ encounters: { checkEveryS: 0.5 } }))).toEqual([]);
    expect(issues(withPatch({ durationS: 0.01 }))).toEqual([
      'durationS: must be at least one step, dtS = 0.05 s (shorter, the run is only its t = 0 row) (got 0.01)',
    ]);
    expect(issues(withPatch({ durationS: 0.05 }))).toEqual([]);
  });
});
