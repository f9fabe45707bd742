/** Messages between the study command and its worker threads. */
import type { RunResult } from '../../io/study/studyRun';

export type ToThread = { readonly variant: number; readonly run: number };

export type FromThread =
  | { readonly type: 'ready' }
  | { readonly type: 'steps'; readonly shipSteps: number }
  | { readonly type: 'result'; readonly result: RunResult }
  | { readonly type: 'failed'; readonly variant: number; readonly run: number; readonly issues: string[] };
