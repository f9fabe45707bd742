/**
 * `simulate --out` / `--events` never destroy what is at the path: the input and the other output
 * are refused (however spelled), a symlink is followed, a FIFO or a device is written through and
 * stays what it was, a directory is refused. Real files, links, FIFOs and device nodes in a temp folder.
 */
import { spawn, spawnSync } from 'node:child_process';
import { once } from 'node:events';
import {
  closeSync,
  existsSync,
  lstatSync,
  mkdirSync,
  mkdtempSync,
  openSync,
  readFileSync,
  readlinkSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { TRACK_CSV_HEADER } from '../../../src/io/trackCsv';

const SLOW = 120_000; // each case spawns tsx (and --events loads the coastline)
const dir = mkdtempSync(join(tmpdir(), 'mts-out-'));
const simulate = (...args: string[]) =>
  spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/simulate.ts', ...args], {
    encoding: 'utf8',
    timeout: SLOW,
  });

const scenarioText = JSON.stringify({
  ...JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8')),
  durationS: 20,
});
const rows = 1 + 21; // the header, t = 0 … 20

function scenarioFile(name: string): string {
  const file = join(dir, name);
  writeFileSync(file, scenarioText);
  return file;
}

/** A device node in the temp folder when we may make one (root), else the system's own. */
function deviceNode(name: string, minor: number, system: string): string {
  const node = join(dir, name);
  return spawnSync('mknod', [node, 'c', '1', String(minor)]).status === 0 ? node : system;
}

describe('simulate: outputs never destroy what is at the path', () => {
  it(
    'refuses --out that is the scenario file itself, however spelled (same path, ./.., a symlink to it)',
    () => {
      const s = scenarioFile('s.json');
      mkdirSync(join(dir, 'sub'));
      symlinkSync(s, join(dir, 'link-to-s.json'));
      for (const out of [s, join(dir, 'sub', '..', 's.json'), join(dir, 'link-to-s.json')]) {
        const r = simulate(s, '--out', out);
        expect(r.status, out).toBe(2);
        expect(r.stderr).toContain(`simulate: --out: ${out} is the scenario file ${s} itself`);
        expect(readFileSync(s, 'utf8')).toBe(scenarioText);
      }
      expect(lstatSync(join(dir, 'link-to-s.json')).isSymbolicLink()).toBe(true);
    },
    SLOW,
  );

  it(
    'refuses --out and --events naming one file (nothing written), and --events that is the input',
    () => {
      const x = join(dir, 'x.csv');
      let r = simulate('examples/encounter-crossing.json', '--out', x, '--events', x);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`simulate: --events: ${x} is where --out ${x} writes too`);
      expect(existsSync(x) || existsSync(`${x}.partial`)).toBe(false);
      const s = scenarioFile('e.json');
      r = simulate(s, '--events', s);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`simulate: --events: ${s} is the scenario file ${s} itself`);
      expect(readFileSync(s, 'utf8')).toBe(scenarioText);
    },
    SLOW,
  );

  it(
    'follows a symlink to its target (the link stays a link), also a dangling one',
    () => {
      const s = scenarioFile('for-links.json');
      const target = join(dir, 'target.csv');
      writeFileSync(target, 'old\n');
      const link = join(dir, 'link.csv');
      symlinkSync(target, link);
      let r = simulate(s, '--out', link);
      expect(r.status, r.stderr).toBe(0);
      expect(lstatSync(link).isSymbolicLink()).toBe(true);
      expect(readlinkSync(link)).toBe(target);
      const lines = readFileSync(target, 'utf8').trim().split('\n');
      expect(lines[0]).toBe(TRACK_CSV_HEADER);
      expect(lines.length).toBe(rows);
      const dangling = join(dir, 'dangling.csv');
      symlinkSync(join(dir, 'not-yet.csv'), dangling);
      r = simulate(s, '--out', dangling);
      expect(r.status, r.stderr).toBe(0);
      expect(lstatSync(dangling).isSymbolicLink()).toBe(true);
      expect(readFileSync(join(dir, 'not-yet.csv'), 'utf8').trim().split('\n').length).toBe(rows);
    },
    SLOW,
  );

  it(
    'writes through a FIFO (a reader gets every row; the FIFO stays a FIFO)',
    async () => {
      const s = scenarioFile('for-fifo.json');
      const fifo = join(dir, 'track.fifo');
      expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
      const got = join(dir, 'from-fifo.csv');
      const fd = openSync(got, 'w');
      const reader = spawn('cat', [fifo], { stdio: ['ignore', fd, 'ignore'] });
      const done = once(reader, 'exit');
      const r = simulate(s, '--out', fifo);
      await done;
      closeSync(fd);
      expect(r.status, r.stderr).toBe(0);
      expect(lstatSync(fifo).isFIFO()).toBe(true);
      const lines = readFileSync(got, 'utf8').trim().split('\n');
      expect(lines[0]).toBe(TRACK_CSV_HEADER);
      expect(lines.length).toBe(rows);
    },
    SLOW,
  );

  it(
    'writes through a device: /dev/null-like stays a device (exit 0); /dev/full-like fails (exit 2) and stays a device',
    () => {
      const s = scenarioFile('for-devices.json');
      const nul = deviceNode('null', 3, '/dev/null');
      let r = simulate(s, '--out', nul);
      expect(r.status, r.stderr).toBe(0);
      expect(lstatSync(nul).isCharacterDevice()).toBe(true);
      const full = deviceNode('full', 7, '/dev/full');
      r = simulate(s, '--out', full);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain('ENOSPC');
      expect(lstatSync(full).isCharacterDevice()).toBe(true);
      // two outputs may share a character device
      r = simulate('examples/encounter-crossing.json', '--out', nul, '--events', nul);
      expect(r.status, r.stderr).toBe(0);
      expect(lstatSync(nul).isCharacterDevice()).toBe(true);
    },
    SLOW,
  );

  it(
    'writes --out /dev/stdout to standard output',
    () => {
      const r = simulate(scenarioFile('for-stdout.json'), '--out', '/dev/stdout');
      expect(r.status, r.stderr).toBe(0);
      const lines = r.stdout.trim().split('\n');
      expect(lines[0]).toBe(TRACK_CSV_HEADER);
      expect(lines.length).toBe(rows);
    },
    SLOW,
  );

  it(
    'refuses a directory with a clear message; a missing directory too; nothing written',
    () => {
      const s = scenarioFile('for-dir.json');
      let r = simulate(s, '--out', dir);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`simulate: --out: ${dir} is a directory: give a file name`);
      const nowhere = join(dir, 'no-such-dir', 'a.csv');
      r = simulate(s, '--out', nowhere);
      expect(r.status).toBe(2);
      expect(r.stderr).toContain(`simulate: --out: cannot write ${nowhere}: there is no directory`);
    },
    SLOW,
  );
});
