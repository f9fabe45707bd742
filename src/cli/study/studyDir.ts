/**
 * The study's output folder: DIR/runs/ keeps one file per finished run (v<variant>-r<run>.json,
 * with the study's digest), so an interrupted study rerun with the same DIR does only the runs
 * still missing; the output files are written from all of them at the end, each through
 * outputFile.ts (beside itself, then renamed into place). A DIR holding runs of another study is
 * refused rather than mixed.
 */
import { createHash } from 'node:crypto';
import { mkdirSync, readdirSync, readFileSync, renameSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { LoadedStudy } from '../../io/study/studyFile';
import type { RunResult } from '../../io/study/studyRun';
import { UsageError } from '../args';

/** What makes two studies the same: every field and the resolved scenario of every variant. */
export function studyDigest(study: LoadedStudy): string {
  const canonical = JSON.stringify({ file: study.file, variants: study.variants });
  return createHash('sha256').update(canonical).digest('hex');
}

const RUN_FILE = /^v(\d+)-r(\d+)\.json$/;
export const runFileName = (variant: number, run: number) => `v${variant}-r${run}.json`;

/** Checks `dir` can be the study's folder (an existing folder, or a new one in an existing folder). */
export function checkStudyDir(dir: string): void {
  try {
    if (!statSync(dir).isDirectory())
      throw new UsageError(`--out: ${dir} is not a folder; nothing was written`);
  } catch (e) {
    if (e instanceof UsageError) throw e;
    if ((e as NodeJS.ErrnoException).code !== 'ENOENT')
      throw new UsageError(
        `--out: ${dir} cannot be used (${(e as NodeJS.ErrnoException).code}); nothing was written`,
      );
  }
}

/** The runs already finished in DIR/runs for this study (created when missing). */
export function finishedRuns(dir: string, study: LoadedStudy, digest: string): RunResult[] {
  const runs = join(dir, 'runs');
  try {
    mkdirSync(runs, { recursive: true });
  } catch (e) {
    throw new UsageError(
      `--out: cannot make ${runs} (${(e as NodeJS.ErrnoException).code}); nothing was written`,
    );
  }
  const kept: RunResult[] = [];
  for (const name of readdirSync(runs).sort()) {
    const m = RUN_FILE.exec(name);
    if (!m) continue;
    let stored: { digest?: string; result?: RunResult };
    try {
      stored = JSON.parse(readFileSync(join(runs, name), 'utf8')) as typeof stored;
    } catch {
      continue; // a torn file: the run is done again
    }
    if (stored.digest !== digest)
      throw new UsageError(
        `--out: ${dir} holds runs of another study (${join(runs, name)}): give another folder, or empty ${runs}; nothing was written`,
      );
    const r = stored.result;
    const [v, i] = [Number(m[1]), Number(m[2])];
    if (r && r.variant === v && r.run === i && v < study.variants.length && i < study.file.runs) kept.push(r);
  }
  return kept;
}

/** Keeps a finished run (written beside, then renamed: a run file is whole or absent). */
export function keepRun(dir: string, digest: string, result: RunResult): void {
  const path = join(dir, 'runs', runFileName(result.variant, result.run));
  writeFileSync(`${path}.partial`, JSON.stringify({ digest, result }));
  renameSync(`${path}.partial`, path);
}
