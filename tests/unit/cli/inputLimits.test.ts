/**
 * The CLIs read their scenario with a hard byte limit whatever it is: `/dev/zero`, a FIFO fed
 * without end, standard input — refused at the limit (named in the message), quickly, exit 2.
 */
import { spawn, spawnSync } from 'node:child_process';
import { once } from 'node:events';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MAX_CLI_FILE_BYTES } from '../../../src/io/scenarioLimits';

const SLOW = 120_000;
const dir = mkdtempSync(join(tmpdir(), 'mts-in-'));
const limitMb = `${(MAX_CLI_FILE_BYTES / 1024 / 1024).toFixed(1)} MB`;
const tooLong = `(file): goes on past the ${limitMb} limit for a scenario file`;
/** Well past the limit's reading time; a CLI that reads without end is killed here (and fails). */
const KILL_AFTER_MS = 60_000;
const cli = (name: string, args: string[], input?: string) =>
  spawnSync(process.execPath, ['--import', 'tsx', `src/cli/${name}.ts`, ...args], {
    encoding: 'utf8',
    timeout: KILL_AFTER_MS,
    ...(input === undefined ? {} : { input }),
  });

describe('CLIs: a hard byte limit on the input, whatever the file is', () => {
  it(
    'simulate /dev/zero and trial /dev/zero: refused at the limit, exit 2, nothing on stdout',
    () => {
      for (const [name, extra] of [
        ['simulate', []],
        ['trial', ['--turning', '35']],
      ] as const) {
        const r = cli(name, ['/dev/zero', ...extra]);
        expect(r.status, `${name}: ${r.stderr}`).toBe(2);
        expect(r.stderr).toContain(`${name}: invalid scenario:\n  ${tooLong}`);
        expect(r.stdout).toBe('');
      }
    },
    SLOW,
  );

  it(
    'a FIFO whose writer sends more than the limit: refused at the limit',
    async () => {
      const fifo = join(dir, 'big.fifo');
      expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
      // A bounded writer (it stops by itself at limit + 1 MB, or at SIGPIPE once the reader closes).
      const writer = spawn('sh', ['-c', `head -c ${MAX_CLI_FILE_BYTES + (1 << 20)} /dev/zero > ${fifo}`]);
      const done = once(writer, 'exit');
      const r = cli('simulate', [fifo]);
      await done;
      expect(r.status, r.stderr).toBe(2);
      expect(r.stderr).toContain(tooLong);
    },
    SLOW,
  );

  it(
    'reads /dev/stdin (a socket or pipe from the caller) like a file',
    () => {
      const r = cli(
        'simulate',
        ['/dev/stdin', '--every', '500'],
        readFileSync('examples/vlcc-35-turn.json', 'utf8'),
      );
      expect(r.status, r.stderr).toBe(0);
      expect(r.stdout.trim().split('\n').length).toBe(1 + 3); // t = 0, 500, 1000
      const z = cli('simulate', ['/dev/stdin'], '');
      expect(z.status).toBe(2);
    },
    SLOW,
  );
});
