/**
 * Replay with a timeline: a recorded run — the page's run so far, or a loaded
 * scenario file with its commands — replays deterministically in the page's own run (map, graphs,
 * readouts as ever), with play/pause, speed and a scrubber that jumps to any time by re-simulating
 * from the nearest in-memory checkpoint (replayIndex.ts). While the replay is open it holds the
 * helm, so nothing but the recorded commands steers; closing it leaves the ship where the replay
 * is, under your command again. Indexing runs in short slices between frames.
 */
import type { Geodesy } from '../../geo/geodesy';
import type { Scenario } from '../../io/scenario';
import type { Controller } from '../run/controller';
import { ReplayIndex } from './replayIndex';

/** Wall time per indexing slice, ms (keeps frames flowing while the timeline is indexed). */
const SLICE_MS = 12;

export interface ReplayDeps {
  readonly controller: Controller;
  /** What "Replay run" replays now (the run so far, or the loaded file), or null. */
  source(): { readonly scenario: Scenario; readonly endS: number } | null;
  /** Called before a replay replaces the run (keep it one Undo away). */
  beforeOpen(): void;
  /** The geodesy the controller's world is built with (the map's). */
  geodesy(): Geodesy | undefined;
  notify(message: string, kind?: 'info' | 'error'): void;
}

/** What the Replay panel (ui/replayTimeline.ts) can ask for. */
export interface ReplayHandlers {
  open(): void;
  playPause(): void;
  speed(scale: number): void;
  /** A jump to simulated time `tS`, s. */
  seek(tS: number): void;
  close(): void;
}

/** What the Replay panel shows. */
export interface ReplayView {
  readonly open: boolean;
  readonly tS: number;
  readonly endS: number;
  readonly playing: boolean;
  readonly scale: number;
  /** Fraction of the timeline indexed (checkpoints ready), 0…1. */
  readonly indexed: number;
}

/** What the last jump cost (for the e2e test and the curious). */
export interface ReplayStats {
  readonly open: boolean;
  readonly lastJumpMs: number;
  readonly lastJumpSteps: number;
  readonly indexedFraction: number;
  readonly indexMs: number;
  readonly checkpoints: number;
}

export interface Replay {
  readonly handlers: ReplayHandlers;
  /** Call a few times a second: pauses at the end, notices a replaced run; returns what to show. */
  tick(): ReplayView;
  stats(): ReplayStats;
}

export function createReplay(deps: ReplayDeps): Replay {
  const c = deps.controller;
  let index: ReplayIndex | null = null;
  /** The run the replay is (0: none): a Reset, a Start or a trial starts another and ends the replay. */
  let runId = 0;
  /** Where the replay's run is now (the latest frame record's step). */
  const stepNow = () => c.currentSnapshot?.stepCount ?? 0;
  let lastJumpMs = 0;
  let lastJumpSteps = 0;
  let indexMs = 0;
  let timer = 0;

  const close = () => {
    if (index && c.runId === runId) c.setReplayHold(false);
    index = null;
    runId = 0;
    window.clearTimeout(timer);
  };

  const indexSlice = () => {
    const ix = index;
    if (!ix || ix.done) return;
    const t0 = performance.now();
    let steps = 500;
    while (!ix.done && performance.now() - t0 < SLICE_MS) {
      ix.indexSome(steps);
      steps = Math.min(steps * 2, 20_000);
    }
    indexMs += performance.now() - t0;
    timer = window.setTimeout(indexSlice, 0);
  };

  const seek = (tS: number) => {
    const ix = index;
    if (!ix || c.runId !== runId) return;
    const t0 = performance.now();
    c.rewind((w) => (lastJumpSteps = ix.seek(w, tS / ix.scenario.dtS)));
    lastJumpMs = performance.now() - t0;
  };

  const handlers: ReplayHandlers = {
    open: () => {
      const src = deps.source();
      if (!src) {
        deps.notify('Nothing to replay yet: run the ship or load a scenario file first.', 'error');
        return;
      }
      close();
      try {
        deps.beforeOpen();
        c.startScenario(src.scenario, 0, true);
        runId = c.runId;
        index = new ReplayIndex(src.scenario, src.endS, { geodesy: deps.geodesy() });
      } catch (e) {
        close();
        deps.notify(`The replay could not start: ${(e as Error).message}`, 'error');
        return;
      }
      c.setReplayHold(true);
      indexMs = 0;
      indexSlice();
      deps.notify(`Replaying ${src.endS.toFixed(1)} s: press Play, or drag the timeline to any time.`);
    },
    playPause: () => {
      const ix = index;
      if (!ix || runId === 0) return;
      // Play at the end starts again from the beginning.
      if (c.state !== 'running' && stepNow() >= ix.endStep) seek(0);
      c.togglePause();
    },
    speed: (scale) => c.setTimeScale(scale),
    seek,
    close,
  };

  const tick = (): ReplayView => {
    const ix = index;
    // A Reset, a Start or a trial replaced the replay's run: the replay is over.
    if (ix && c.runId !== runId) close();
    if (index && stepNow() >= index.endStep && c.state === 'running') {
      c.togglePause();
      if (stepNow() > index.endStep) seek(index.endStep * index.scenario.dtS);
    }
    return {
      open: index !== null,
      tS: index ? (c.currentSnapshot?.tS ?? 0) : 0,
      endS: index ? index.endStep * index.scenario.dtS : 0,
      playing: c.state === 'running',
      scale: c.timeScale,
      indexed: index ? (index.endStep === 0 ? 1 : index.indexedStep / index.endStep) : 0,
    };
  };

  return {
    handlers,
    tick,
    stats: () => ({
      open: index !== null,
      lastJumpMs,
      lastJumpSteps,
      indexedFraction: index ? (index.endStep === 0 ? 1 : index.indexedStep / index.endStep) : 0,
      indexMs,
      checkpoints: index?.checkpointCount ?? 0,
    }),
  };
}

/** What "Replay run" replays: the run so far (its recorded commands), else the loaded file. */
export function replaySource(
  c: Pick<Controller, 'recorded'>,
  loaded: Scenario | null,
): { scenario: Scenario; endS: number } | null {
  const rec = c.recorded();
  if (rec && rec.stepCount > 0) return { scenario: rec.scenario, endS: rec.stepCount * rec.scenario.dtS };
  if (!loaded) return null;
  // A file without a duration: to ten minutes after its last command.
  return { scenario: loaded, endS: loaded.durationS ?? lastCommandS(loaded) + 600 };
}

/**
 * The time of a scenario's last scheduled command, rudder or engine (a stopping trial's last order
 * is an engine command), s; 0 without any. A loop, not Math.max(...spread): a big fleet's
 * commands would overflow the call's argument list.
 */
export function lastCommandS(scenario: Scenario): number {
  let last = 0;
  for (const s of scenario.ships) {
    for (const c of s.rudderCommands) if (c.atS > last) last = c.atS;
    for (const c of s.engineCommands ?? []) if (c.atS > last) last = c.atS;
  }
  return last;
}
