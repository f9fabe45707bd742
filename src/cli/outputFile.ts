/**
 * Where a CLI writes a file (`--out`, `--events`): checked before the run, opened only once the run
 * is known to be good, and never destroying what was there. A regular file (or a new one) is written
 * beside its real path as `.partial` and renamed over it at the end, so a failed run leaves it as it
 * was; a symlink is followed to its target (the link stays a link); a FIFO or a device (`/dev/null`,
 * `/dev/stdout`) is written through, never replaced; a directory or a socket is refused. An output
 * that is the input, or another output, is refused: compared by device and inode, and by real path
 * for files that do not exist yet, so `./s.json` or a symlink to it counts as `s.json`.
 */
import {
  createWriteStream,
  lstatSync,
  readlinkSync,
  realpathSync,
  renameSync,
  rmSync,
  statSync,
  writeFileSync,
  type Stats,
} from 'node:fs';
import { once } from 'node:events';
import { basename, dirname, join, resolve } from 'node:path';
import type { Writable } from 'node:stream';
import { UsageError } from './args';

/** A file the CLI reads or writes, as the checks compare them. */
export interface FileIdentity {
  /** `dev:ino` when the file exists. */
  readonly id: string | null;
  /** Its real path (symlinks followed), or where a new file would be created. */
  readonly realPath: string;
}

export interface OutputTarget extends FileIdentity {
  /** The flag that named it, for messages: `--out`. */
  readonly flag: string;
  /** The path as given. */
  readonly path: string;
  /** `file`: written to `partial`, then renamed to `realPath`; `through`: written in place. */
  readonly kind: 'file' | 'through';
  /** Where a `file` grows until the run ends (null for `through`). */
  readonly partial: string | null;
  /** A character device (`/dev/null`, a terminal): two outputs may share it. */
  readonly sharable: boolean;
}

/** Paths that name one of this process's own descriptors (`/dev/stdout`, `/proc/self/fd/1`). */
const OWN_DESCRIPTOR = /^\/(?:dev\/(?:stdout|stderr|stdin|fd\/\d+)|proc\/(?:self|thread-self)\/fd\/\d+)$/;
const STDOUT = /^\/(?:dev\/(?:stdout|fd\/1)|proc\/(?:self|thread-self)\/fd\/1)$/;

const idOf = (st: Stats) => `${st.dev}:${st.ino}`;
const code = (e: unknown) => (e as NodeJS.ErrnoException).code ?? (e as Error).message;

/** The path a chain of symlinks ends at (which may not exist yet), with its directory's real path. */
function followLinks(path: string): string {
  let p = resolve(path);
  for (let hops = 0; hops < 40; hops++) {
    let st: Stats;
    try {
      st = lstatSync(p);
    } catch {
      break; // nothing there (yet): a new file at p
    }
    if (!st.isSymbolicLink()) break;
    p = resolve(dirname(p), readlinkSync(p));
  }
  let dir: string;
  try {
    dir = realpathSync(dirname(p));
  } catch {
    throw new UsageError(`cannot write ${path}: there is no directory ${dirname(p)}`);
  }
  return join(dir, basename(p));
}

/** The input file's identity (read before any output is checked against it). */
export function inputIdentity(path: string): FileIdentity {
  try {
    const st = statSync(path);
    return { id: idOf(st), realPath: st.isFile() ? realpathSync(path) : resolve(path) };
  } catch {
    return { id: null, realPath: resolve(path) };
  }
}

/** Checks where `flag` would write `path`; a UsageError naming both if it cannot be written safely. */
export function outputTarget(flag: string, path: string): OutputTarget {
  const refuse = (why: string) => new UsageError(`${flag}: ${path} ${why}; nothing was written`);
  let st: Stats | null = null;
  try {
    st = statSync(path);
  } catch (e) {
    if (code(e) !== 'ENOENT') throw refuse(`cannot be written (${code(e)})`);
  }
  const through = (): OutputTarget => ({
    flag,
    path,
    kind: 'through',
    partial: null,
    id: st ? idOf(st) : null,
    realPath: resolve(path),
    sharable: st?.isCharacterDevice() ?? false,
  });
  if (OWN_DESCRIPTOR.test(path)) return through();
  if (st?.isDirectory()) throw refuse('is a directory: give a file name');
  if (st?.isSocket()) throw refuse('is a socket: give a file, a FIFO or a device');
  if (st && !st.isFile()) return through(); // a FIFO or a device
  let realPath: string;
  try {
    realPath = st ? realpathSync(path) : followLinks(path);
  } catch (e) {
    if (e instanceof UsageError) throw new UsageError(`${flag}: ${e.message}; nothing was written`);
    throw refuse(`cannot be written (${code(e)})`);
  }
  const partial = `${realPath}.partial`;
  let pst: Stats | null = null;
  try {
    pst = lstatSync(partial);
  } catch {
    // no partial file left over: the usual case
  }
  if (pst && !pst.isFile() && !pst.isSymbolicLink())
    throw refuse(`cannot be written: ${partial}, where the rows go until the run ends, is not a file`);
  return { flag, path, kind: 'file', partial, id: st ? idOf(st) : null, realPath, sharable: false };
}

/** Whether two files are one (same inode, or the same path for files that do not exist yet). */
function same(a: FileIdentity, b: FileIdentity): boolean {
  return (a.id !== null && a.id === b.id) || a.realPath === b.realPath;
}

/**
 * Refuses outputs that would overwrite the input or each other (or each other's `.partial`).
 * Two outputs may share a character device (`--out /dev/null --events /dev/null`).
 */
export function checkOutputsApart(
  input: { path: string } & FileIdentity,
  outputs: readonly OutputTarget[],
): void {
  for (const [i, o] of outputs.entries()) {
    const partialOf = (t: OutputTarget): FileIdentity | null =>
      t.partial === null ? null : { id: null, realPath: t.partial };
    const inputPartial = partialOf(o);
    if (same(o, input) || (inputPartial && same(inputPartial, input)))
      throw new UsageError(
        `${o.flag}: ${o.path} is the scenario file ${input.path} itself; give another file; nothing was written`,
      );
    for (const other of outputs.slice(0, i)) {
      const clash =
        (same(o, other) && !(o.sharable && other.sharable)) ||
        [partialOf(o), partialOf(other)].some((p, k) => p !== null && same(p, k === 0 ? other : o));
      if (clash)
        throw new UsageError(
          `${o.flag}: ${o.path} is where ${other.flag} ${other.path} writes too; give each its own file; nothing was written`,
        );
    }
  }
}

/**
 * An output being written: `commit` puts it in place; `close` only ends it (an interrupted run keeps
 * its rows in the partial file); `abort` leaves what was there.
 */
export interface OpenOutput {
  readonly stream: Writable;
  close(): Promise<void>;
  commit(): Promise<void>;
  abort(): void;
}

async function ended(stream: Writable): Promise<void> {
  if (stream.closed || stream.destroyed) return;
  stream.end();
  await once(stream, 'close');
}

/** Opens a checked target for streaming (after the run is known to be good). */
export function openOutput(t: OutputTarget): OpenOutput {
  if (t.kind === 'through' && STDOUT.test(t.path))
    return { stream: process.stdout, close: async () => {}, commit: async () => {}, abort: () => {} };
  if (t.kind === 'through') {
    // Append: a device or FIFO has no content to lose, and `/dev/fd/N` on a file opened with `>>` keeps it.
    const stream = createWriteStream(t.path, { flags: 'a' });
    return { stream, close: () => ended(stream), commit: () => ended(stream), abort: () => stream.destroy() };
  }
  const partial = t.partial!;
  rmSync(partial, { force: true }); // a stale partial file (or a link: never written through)
  const stream = createWriteStream(partial, { flags: 'wx' });
  return {
    stream,
    close: () => ended(stream),
    commit: async () => {
      await ended(stream);
      renameSync(partial, t.realPath);
    },
    abort: () => {
      stream.destroy();
      rmSync(partial, { force: true });
    },
  };
}

/** Writes a whole small output (the events CSV) to a checked target. */
export function writeOutput(t: OutputTarget, text: string): void {
  if (t.kind === 'through' && STDOUT.test(t.path)) {
    process.stdout.write(text);
    return;
  }
  if (t.kind === 'through') {
    writeFileSync(t.path, text, { flag: 'a' });
    return;
  }
  const partial = t.partial!;
  rmSync(partial, { force: true });
  writeFileSync(partial, text, { flag: 'wx' });
  renameSync(partial, t.realPath);
}
