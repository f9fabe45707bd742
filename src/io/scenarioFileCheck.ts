/**
 * A scenario file from the user, read and checked the way the page's worker does it (and testable
 * in Node): size limit first (before a byte is read), then the bytes (with progress), then the one
 * loader the CLI uses too (scenarioBytes.ts). Never throws: the result lists the problems.
 */
import { scenarioFromBytes, type LoadResult } from './scenarioBytes';
import { MAX_PAGE_FILE_BYTES } from './scenarioLimits';

export type { LoadResult } from './scenarioBytes';

export type LoadPhase = 'reading' | 'parsing' | 'validating';
export interface LoadProgress {
  readonly phase: LoadPhase;
  /** Share of the phase done, 0…1 (reading only). */
  readonly fraction?: number;
}

const mb = (bytes: number) =>
  bytes < 1024 * 1024 ? `${(bytes / 1024).toFixed(1)} kB` : `${(bytes / 1024 / 1024).toFixed(1)} MB`;

export function fileSizeIssue(bytes: number, maxBytes = MAX_PAGE_FILE_BYTES): string | null {
  if (bytes === 0) return '(file): is empty';
  if (bytes > maxBytes)
    return `(file): is ${mb(bytes)}, more than the ${mb(maxBytes)} limit for a scenario file`;
  return null;
}

/** A source of unknown size (a FIFO, a device, standard input) that went on past the limit. */
export function streamTooLongIssue(maxBytes: number): string {
  return `(file): goes on past the ${mb(maxBytes)} limit for a scenario file (reading stopped there: a device or a pipe that does not end?)`;
}

async function readBytes(file: Blob, onProgress: (p: LoadProgress) => void): Promise<Uint8Array> {
  const out = new Uint8Array(file.size);
  let at = 0;
  const reader = file.stream().getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    out.set(value.subarray(0, Math.max(0, out.length - at)), at);
    at += value.length;
    onProgress({ phase: 'reading', fraction: Math.min(1, at / out.length) });
  }
  return out.subarray(0, Math.min(at, out.length));
}

export async function checkScenarioFile(
  file: Blob,
  onProgress: (p: LoadProgress) => void = () => {},
  maxBytes = MAX_PAGE_FILE_BYTES,
): Promise<LoadResult> {
  const tooBig = file.size > maxBytes ? fileSizeIssue(file.size, maxBytes) : null;
  if (tooBig) return { ok: false, issues: [tooBig] };
  let bytes: Uint8Array;
  try {
    bytes = await readBytes(file, onProgress);
  } catch (e) {
    return { ok: false, issues: [`(file): could not be read: ${(e as Error).message}`] };
  }
  return scenarioFromBytes(bytes, (phase) => onProgress({ phase }));
}
