/**
 * The run's one event stream (DESIGN.md, "The shape, in one sentence"): what the loop and the
 * controller announce, and the payload each event carries. The controller owns the emitter and is
 * the only one that fires; the map, charts, readouts, panels, the NMEA link and the input layer
 * subscribe (`controller.events.on(...)`) and only read what they are handed.
 *
 * Order within one animation frame: beforeFrame → (steps) → frame (when there is a new frame
 * record) → afterFrame. A Start: runEnded (of the run it replaces) → runStarted → frame → state.
 * A Reset: runEnded → state. No frame of a run comes after its runEnded.
 */
import type { HelmView } from './commands';
import type { RunState } from './runState';
import type { TelegraphView } from './telegraph';
import type { AlarmEvent } from '../traffic/alarms';
import type { WorldSnapshot } from '../../sim/ship';
import { Evented } from './evented';

/** The own ship's figures the readouts show beside the frame record (display units). */
export interface OwnReadout {
  /** Great-circle distance from the own ship's start, m (with the map's geodesy). */
  readonly fromStartM: number;
  readonly rudderMaxDeg: number;
}

export interface FrameEvent {
  readonly runId: number;
  /**
   * The frame record: valid until the world steps again (its columns are reused buffers, filled
   * in place each frame): read it in the listener, do not keep it past the next frame.
   */
  readonly frame: WorldSnapshot;
  /** The picture's history starts here (a run's first frame, a replay's jump): trails and graphs start again. */
  readonly restarted: boolean;
  /**
   * A restore's fast-forward frame (1 s of simulated time each, before the run is live): views of
   * the history (the trail, the graphs) take it; live views (table, NMEA, monitor) wait for the next.
   */
  readonly catchUp: boolean;
  readonly own: OwnReadout;
}

export interface RunEventMap {
  /** Each animation frame, before the steps: the input layer polls gamepads here. */
  beforeFrame: { readonly nowMs: number };
  /** A new run (Start, a restored run, a replay): a new id, counted by the controller. */
  runStarted: { readonly runId: number };
  /** A new frame record (after the frame's steps, or at a start, restore or jump). */
  frame: FrameEvent;
  /** Each animation frame, after the steps and any frame event, with or without a run. */
  afterFrame: { readonly nowMs: number };
  /** The run ended (Reset, or a new run replacing it). */
  runEnded: { readonly runId: number };
  state: { readonly state: RunState };
  /** The helm as published changed (command, limit, who holds it). */
  helm: { readonly helm: HelmView };
  /** The engine telegraph's view changed. */
  telegraph: { readonly telegraph: TelegraphView };
  /** New encounter events of run `runId` (the encounter monitor's answer, named for the page). */
  alarms: { readonly runId: number; readonly events: readonly AlarmEvent[]; readonly notListed: number };
}

export class RunEvents extends Evented<RunEventMap> {}
