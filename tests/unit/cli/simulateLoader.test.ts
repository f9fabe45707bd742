/**
 * The CLI loads files with the page's loader (io/scenarioBytes.ts): a UTF-8 byte-order mark is
 * read (it failed with "Unexpected token"), invalid UTF-8 in a name is refused saying where (it was
 * written as U+FFFD into every row), a key given twice is refused by its path; `--duration` shorter
 * than one step is refused like the file's `durationS`.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const SLOW = 120_000;
const dir = mkdtempSync(join(tmpdir(), 'mts-loader-'));
const simulate = (...args: string[]) =>
  spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/simulate.ts', ...args], {
    encoding: 'utf8',
    timeout: SLOW,
  });
const text = readFileSync('examples/vlcc-35-turn.json', 'utf8');

function file(name: string, bytes: Buffer): string {
  const f = join(dir, name);
  writeFileSync(f, bytes);
  return f;
}

describe('simulate: the page’s loader', () => {
  it(
    'reads a UTF-8 file with a byte-order mark; refuses invalid UTF-8 in a name, and a key given twice',
    () => {
      let r = simulate(
        file('bom.json', Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from(text)])),
        '--every',
        '500',
      );
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout.trim().split('\n').length).toBe(4);
      const [before, after] = text.split('"VLCC"');
      r = simulate(
        file(
          'bad-name.json',
          Buffer.concat([Buffer.from(`${before}"VL`), Buffer.from([0xff]), Buffer.from(`CC"${after}`)]),
        ),
      );
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('simulate: invalid scenario:\n  (file): is not UTF-8 text: byte ');
      expect(r.stderr).toContain(', after "\\"name\\": \\"VL") is 0xFF');
      expect(r.stdout).toBe('');
      r = simulate(file('twice.json', Buffer.from(text.replace('"dtS": 0.05', '"dtS": 0.05, "dtS": 0.5'))));
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('dtS: is given twice in one object');
      r = simulate('examples/vlcc-35-turn.json', '--duration', '0.01');
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('simulate: --duration: must be at least one step, dtS = 0.05 s');
    },
    SLOW,
  );
});
