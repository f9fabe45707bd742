import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { checkScenarioFile, type LoadProgress } from '../../../src/io/scenarioFileCheck';
import { MAX_PAGE_FILE_BYTES, MAX_SHIPS } from '../../../src/io/scenarioLimits';

const exampleText = readFileSync('examples/vlcc-35-turn.json', 'utf8');
const example = JSON.parse(exampleText);
const blob = (parts: BlobPart[]) => new Blob(parts);

describe('scenario file check (what the page’s worker runs)', () => {
  it('accepts a valid file, reporting reading, parsing and validating', async () => {
    const seen: LoadProgress[] = [];
    const r = await checkScenarioFile(blob([exampleText]), (p) => seen.push(p));
    expect(r.ok && r.scenario.ships[0].name).toBe('VLCC');
    expect(seen.at(-3)).toEqual({ phase: 'reading', fraction: 1 });
    expect(seen.slice(-2)).toEqual([{ phase: 'parsing' }, { phase: 'validating' }]);
  });

  it('refuses a file above the size limit before reading it, naming the limit and the size', async () => {
    const big = {
      size: MAX_PAGE_FILE_BYTES + 1,
      stream: () => {
        throw new Error('must not be read');
      },
    } as unknown as Blob;
    expect(await checkScenarioFile(big)).toEqual({
      ok: false,
      issues: ['(file): is 16.0 MB, more than the 16.0 MB limit for a scenario file'],
    });
    const r = await checkScenarioFile(blob(['x'.repeat(3000)]), () => {}, 2048);
    expect(r).toEqual({
      ok: false,
      issues: ['(file): is 2.9 kB, more than the 2.0 kB limit for a scenario file'],
    });
  });

  it('refuses too many ships, naming the limit and the number found', async () => {
    const many = { ...example, ships: Array.from({ length: MAX_SHIPS + 5 }, () => example.ships[0]) };
    expect(await checkScenarioFile(blob([JSON.stringify(many)]))).toEqual({
      ok: false,
      issues: [`ships: lists ${MAX_SHIPS + 5} ships, more than the limit of ${MAX_SHIPS} per file`],
    });
  });

  it('empty, non-UTF-8, malformed and schema-invalid files: a message naming the problem', async () => {
    expect(await checkScenarioFile(blob([]))).toEqual({ ok: false, issues: ['(file): is empty'] });
    expect(await checkScenarioFile(blob([new Uint8Array([0x7b, 0xff, 0xfe, 0x7d])]))).toEqual({
      ok: false,
      issues: [
        '(file): is not UTF-8 text: byte 2 (line 1, column 2, after "{") is 0xFF, which UTF-8 does not allow there; a scenario file is JSON text: save it as UTF-8',
      ],
    });
    const bad = await checkScenarioFile(blob(['{"version": 1,']));
    expect(!bad.ok && bad.issues[0]).toMatch(/^not valid JSON: /);
    const wrong = await checkScenarioFile(blob([JSON.stringify({ ...example, dtS: 1e-9 })]));
    expect(!wrong.ok && wrong.issues[0]).toMatch(/^dtS: must be ≥ 0\.001 s/);
    const white = await checkScenarioFile(blob([' '.repeat(2_000_000)]));
    expect(!white.ok && white.issues[0]).toMatch(/^not valid JSON: /);
  });
});
