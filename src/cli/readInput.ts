/**
 * Reads a CLI's input file with a hard byte limit, whatever it is: a regular file (its size is
 * checked before a byte is read), or a FIFO, a device or `/dev/stdin`, whose `stat` size says
 * nothing (0 for `/dev/zero`): those are read until the limit and no further.
 */
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { fileSizeIssue, streamTooLongIssue } from '../io/scenarioFileCheck';
import { ScenarioError } from '../io/scenario';
import { UsageError } from './args';

/** This process's standard input, which is read from its descriptor (a socket cannot be opened by path). */
const STDIN = /^(?:-|\/dev\/stdin|\/dev\/fd\/0|\/proc\/(?:self|thread-self)\/fd\/0)$/;
const CHUNK_BYTES = 1 << 20;

const errCode = (e: unknown) => (e as NodeJS.ErrnoException).code ?? (e as Error).message;

/** Sleeps a moment (a non-blocking descriptor with nothing to read yet). */
const pause = () => Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 20);

/**
 * The bytes of `file`, at most `maxBytes`: more is a ScenarioError naming the limit; a missing or
 * unreadable file is a UsageError.
 */
export function readInputBytes(file: string, maxBytes: number): Uint8Array {
  const stdin = STDIN.test(file);
  let fd: number;
  try {
    fd = stdin ? 0 : openSync(file, 'r');
  } catch (e) {
    throw new UsageError(`cannot read ${file}: ${errCode(e)}`);
  }
  try {
    const st = fstatSync(fd);
    if (st.isDirectory()) throw new UsageError(`cannot read ${file}: it is a directory`);
    if (st.isFile() && st.size > maxBytes) throw new ScenarioError([fileSizeIssue(st.size, maxBytes)!]);
    const chunks: Buffer[] = [];
    let total = 0;
    const buf = Buffer.allocUnsafe(CHUNK_BYTES);
    for (;;) {
      let n: number;
      try {
        n = readSync(fd, buf, 0, buf.length, null);
      } catch (e) {
        if (errCode(e) === 'EAGAIN') {
          pause();
          continue;
        }
        throw new UsageError(`cannot read ${file}: ${errCode(e)}`);
      }
      if (n === 0) break;
      total += n;
      if (total > maxBytes) throw new ScenarioError([streamTooLongIssue(maxBytes)]);
      chunks.push(Buffer.from(buf.subarray(0, n)));
    }
    return Buffer.concat(chunks);
  } finally {
    if (!stdin) closeSync(fd);
  }
}
