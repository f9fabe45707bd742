/**
 * One loader, one verdict: ≥ 10 000 generated files (seeded), each given to the page's path (the
 * function the worker runs, checkScenarioFile on a Blob) and to the CLI's (readScenarioFile on the
 * same bytes written to a file): both accept with the same scenario, or both refuse with the same
 * messages, message for message. The files mix valid and broken scenarios with byte-level damage:
 * byte-order marks, UTF-16, invalid UTF-8, NUL bytes, cuts, keys given twice, random bytes.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checkScenarioFile, type LoadResult } from '../../../src/io/scenarioFileCheck';
import { readScenarioFile } from '../../../src/cli/cliCommon';
import { ScenarioError } from '../../../src/io/scenario';

const RUNS = 10_000;
const dir = mkdtempSync(join(tmpdir(), 'mts-parity-'));
const file = join(dir, 'fuzz.json');
const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

/** The CLI's verdict on `bytes`, as the page's LoadResult. */
function cliVerdict(bytes: Uint8Array): LoadResult {
  writeFileSync(file, bytes);
  try {
    return { ok: true, scenario: readScenarioFile(file) };
  } catch (e) {
    if (e instanceof ScenarioError) return { ok: false, issues: [...e.issues] };
    throw e;
  }
}

const odd = fc.oneof(
  fc.constant(undefined),
  fc.constant(null),
  fc.constant('x'),
  fc.constant(0),
  fc.constant(-1),
  fc.constant(1e9),
  fc.double({ noNaN: true }),
);
/** Mostly the value, sometimes an odd one (so about as many files are accepted as refused). */
const maybe = <T>(a: fc.Arbitrary<T>) =>
  fc.oneof({ arbitrary: a, weight: 30 }, { arbitrary: odd, weight: 1 });

/** Mostly `usual`, now and then a value at or past an edge. */
const mostly = <T>(usual: T, ...edges: T[]) =>
  fc.oneof(
    { arbitrary: fc.constant(usual), weight: 12 },
    { arbitrary: fc.constantFrom(...edges), weight: 1 },
  );

const ship = fc.record({
  name: maybe(
    fc.oneof(
      { arbitrary: fc.string({ minLength: 1 }), weight: 5 },
      { arbitrary: fc.string({ unit: 'grapheme', minLength: 1 }), weight: 5 },
      { arbitrary: fc.constantFrom('', 'A'.repeat(201)), weight: 1 },
    ),
  ),
  speedKn: maybe(mostly(15.5, 0.1, 0.05, 60, 61)),
  lengthM: maybe(mostly(320, 600, 601, 96)),
  breadthM: maybe(mostly(58, 120, 121)),
  tPrime: maybe(mostly(2.9, 0.001, 100)),
  latDeg: maybe(mostly(22.2, 89, 90)),
  commandDeg: maybe(mostly(35, 36, -35)),
});

const scenario = fc.record({
  version: maybe(fc.constant(1)),
  dtS: maybe(mostly(0.05, 0.1, 0.001, 1, 0.07)),
  durationS: maybe(mostly<number | undefined>(10, undefined, 0.01, 0.05, 1e7, 1e8)),
  name: fc.oneof(fc.constant(undefined), fc.string({ unit: 'grapheme' })),
  ships: fc.oneof(
    { arbitrary: fc.array(ship, { minLength: 1, maxLength: 3 }), weight: 20 },
    { arbitrary: fc.constant([] as (typeof ship extends fc.Arbitrary<infer S> ? S : never)[]), weight: 1 },
  ),
  traffic: fc.option(fc.constantFrom(1, 3, 20_001), { nil: undefined, freq: 2 }),
  checkEveryS: fc.option(fc.constantFrom(0.001, 0.05, 0.5, 1, 0.07, 3601), { nil: undefined, freq: 2 }),
});

function toJson(s: {
  version: unknown;
  dtS: unknown;
  durationS: unknown;
  name: unknown;
  ships: { [k: string]: unknown }[];
  traffic: number | undefined;
  checkEveryS: number | undefined;
}): unknown {
  const base = example.ships[0];
  return {
    version: s.version,
    ...(s.name === undefined ? {} : { name: s.name }),
    dtS: s.dtS,
    ...(s.durationS === undefined ? {} : { durationS: s.durationS }),
    ships: s.ships.map((x) => ({
      ...base,
      name: x.name,
      speedKn: x.speedKn,
      lengthM: x.lengthM,
      breadthM: x.breadthM,
      model: { ...base.model, tPrime: x.tPrime },
      start: { ...base.start, latDeg: x.latDeg },
      rudderCommands: [{ atS: 0, deg: x.commandDeg }],
    })),
    ...(s.traffic === undefined
      ? {}
      : {
          traffic: {
            seed: 1,
            count: s.traffic,
            lane: { from: { latDeg: 1.5, lngDeg: 104.5 }, to: { latDeg: 1.9, lngDeg: 106 }, widthM: 30000 },
          },
        }),
    ...(s.checkEveryS === undefined ? {} : { encounters: { checkEveryS: s.checkEveryS } }),
  };
}

const utf8 = (s: string) => new TextEncoder().encode(s);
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
const splice = (b: Uint8Array, at: number, insert: number[], cut = 0) => {
  const i = Math.min(at, b.length);
  const out = new Uint8Array(b.length + insert.length - Math.min(cut, b.length - i));
  out.set(b.subarray(0, i));
  out.set(insert, i);
  out.set(b.subarray(i + Math.min(cut, b.length - i)), i + insert.length);
  return out;
};

/** How the text becomes bytes: as saved, or damaged. */
const damage = fc.oneof(
  { arbitrary: fc.constant({ kind: 'plain' as const }), weight: 6 },
  { arbitrary: fc.constant({ kind: 'bom' as const }), weight: 2 },
  { arbitrary: fc.constant({ kind: 'utf16le' as const }), weight: 2 },
  { arbitrary: fc.constant({ kind: 'utf16be' as const }), weight: 2 },
  fc.record({
    kind: fc.constant('bytes' as const),
    at: fc.nat(),
    insert: fc.array(fc.integer({ min: 0, max: 255 }), { minLength: 1, maxLength: 4 }),
  }),
  fc.record({ kind: fc.constant('cut' as const), at: fc.nat() }),
  fc.record({
    kind: fc.constant('twice' as const),
    key: fc.constantFrom('dtS', 'speedKn', 'name', 'latDeg'),
  }),
  fc.record({ kind: fc.constant('random' as const), bytes: fc.uint8Array({ maxLength: 64 }) }),
);

type Damage = typeof damage extends fc.Arbitrary<infer D> ? D : never;

function bytesOf(text: string, d: Damage): Uint8Array {
  const b = utf8(text);
  switch (d.kind) {
    case 'plain':
      return b;
    case 'bom':
      return splice(b, 0, [0xef, 0xbb, 0xbf]);
    case 'utf16le':
      return utf16(text, true);
    case 'utf16be':
      return utf16(text, false);
    case 'bytes':
      return splice(b, d.at % (b.length + 1), d.insert);
    case 'cut':
      return b.subarray(0, d.at % (b.length + 1));
    case 'twice':
      return utf8(text.replace(`"${d.key}":`, `"${d.key}": 1, "${d.key}":`));
    case 'random':
      return d.bytes;
  }
}

describe('page and CLI: one loader, one verdict', () => {
  it(`${RUNS} generated files: the same scenario, or the same messages`, async () => {
    const tally = { accepted: 0, refused: 0 };
    const kinds = new Set<string>();
    await fc.assert(
      fc.asyncProperty(scenario, damage, fc.boolean(), async (s, d, pretty) => {
        const text = JSON.stringify(toJson(s), null, pretty ? 2 : undefined);
        const bytes = bytesOf(text, d);
        const page = await checkScenarioFile(new Blob([bytes as Uint8Array<ArrayBuffer>]));
        const cli = cliVerdict(bytes);
        expect(cli).toEqual(page);
        tally[page.ok ? 'accepted' : 'refused']++;
        if (!page.ok) kinds.add(page.issues[0].replace(/:.*$/s, ''));
      }),
      { numRuns: RUNS, seed: 20261222 },
    );
    // The files reached both verdicts, and refusals of many kinds (decoding, JSON, fields, rules).
    expect(tally.accepted).toBeGreaterThan(200);
    expect(tally.refused).toBeGreaterThan(2000);
    for (const k of [
      '(file)',
      'not valid JSON',
      'dtS',
      'durationS',
      'traffic.count',
      'encounters.checkEveryS',
    ])
      expect(kinds, k).toContain(k);
  }, 600_000);
});
