/**
 * What a reload replays after the run's stored checkpoint. The checkpoint goes to IndexedDB
 * (sessionSaver.ts) every few seconds and asynchronously — the write on leaving may not finish —
 * so every save also keeps, beside the pointer in localStorage (synchronous), how far the run had
 * got and the commands received since the oldest checkpoint the store may hold. A reload restores
 * that checkpoint and replays the tail: the run comes back where it was, not seconds earlier.
 *
 * Ships steered by a pilot are left out of the rudder commands: the pilot, restored with the
 * checkpoint, gives them again step for step (as it did when a run was replayed from its whole
 * recorded scenario). The commands are in the recorded scenario's form (recordedScenario).
 */
import { recordedRudderCommand, recordedTimeS, type Scenario } from '../../io/scenario';
import { isEngineOrder, type EngineOrder } from '../../sim/models/engine';
import type { World } from '../../sim/world/world';
import { recordedAtCheckpoint, type RunCheckpoint } from './runRestore';

export interface RunTail {
  /** The commands after this step are kept (the oldest checkpoint the store may hold). */
  readonly fromStep: number;
  /** How far the run had got. */
  readonly stepCount: number;
  /** Rudder commands as [ship index, atS, deg]. */
  readonly rudder: readonly (readonly [number, number, number])[];
  /** Engine orders as [ship index, atS, order]. */
  readonly engine: readonly (readonly [number, number, EngineOrder])[];
}

/**
 * Just before the time of step `n`: the commands at exactly that time are kept too. A scheduled
 * command at that time is in the checkpoint of step n (applied as the step ended), but a live one
 * may not be: the save's timer and an input event can both come between two frames, the checkpoint
 * taken first. The restore gives again only those the checkpoint has not (restoredWorld).
 */
const fromStepS = (n: number, dtS: number) => n * dtS - dtS * 1e-6;

/** The tail of `world`'s run from step `fromStep` (its commands at that step's time included). */
export function runTail(world: World, fromStep: number): RunTail {
  const afterS = fromStepS(fromStep, world.dtS);
  const rudder: [number, number, number][] = [];
  const engine: [number, number, EngineOrder][] = [];
  for (let i = 0; i < world.shipCount; i++) {
    if (!world.autopilot(i)) {
      const h = world.commandHistory(i);
      let k = h.length;
      while (k > 0 && h[k - 1].atS > afterS) k--;
      for (; k < h.length; k++) {
        const c = recordedRudderCommand(h[k]);
        rudder.push([i, c.atS, c.deg]);
      }
    }
    const e = world.engineHistory(i);
    let k = e.length;
    while (k > 0 && e[k - 1].atS > afterS) k--;
    for (; k < e.length; k++) engine.push([i, recordedTimeS(e[k].atS), e[k].order]);
  }
  return { fromStep, stepCount: world.stepCount, rudder, engine };
}

/**
 * The run to restore from checkpoint `cp` read back from the store: up to the tail's step with
 * its commands from the checkpoint's time on when the tail covers `cp` (it starts at or before the
 * checkpoint and ends at or after it — at it: a command given after the checkpoint at its step),
 * else the checkpoint's own step. (A tail of an earlier build has no command at its first step's
 * time: it is read alike.)
 */
export function runToRestore(
  cp: RunCheckpoint,
  tail: RunTail | undefined,
): { scenario: Scenario; stepCount: number } {
  const base = recordedAtCheckpoint(cp);
  if (!tail || tail.fromStep > cp.stepCount || tail.stepCount < cp.stepCount)
    return { scenario: base, stepCount: cp.stepCount };
  const afterS = fromStepS(cp.stepCount, base.dtS);
  const rudder = new Map<number, { atS: number; deg: number }[]>();
  for (const [i, atS, deg] of tail.rudder)
    if (atS > afterS) (rudder.get(i) ?? rudder.set(i, []).get(i)!).push({ atS, deg });
  const engine = new Map<number, { atS: number; order: EngineOrder }[]>();
  for (const [i, atS, order] of tail.engine)
    if (atS > afterS) (engine.get(i) ?? engine.set(i, []).get(i)!).push({ atS, order });
  return {
    stepCount: tail.stepCount,
    scenario: {
      ...base,
      ships: base.ships.map((s, i) => {
        const r = rudder.get(i);
        const e = engine.get(i);
        if (!r && !e) return s;
        return {
          ...s,
          rudderCommands: r ? [...s.rudderCommands, ...r] : s.rudderCommands,
          ...(e || s.engineCommands ? { engineCommands: [...(s.engineCommands ?? []), ...(e ?? [])] } : {}),
        };
      }),
    },
  };
}

/** A tail read back from localStorage, or undefined if it is not one (then it is not used). */
export function parseRunTail(raw: unknown): RunTail | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const t = raw as Partial<Record<keyof RunTail, unknown>>;
  const step = (x: unknown): x is number => typeof x === 'number' && Number.isInteger(x) && x >= 0;
  const finite = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
  if (!step(t.fromStep) || !step(t.stepCount) || !Array.isArray(t.rudder) || !Array.isArray(t.engine))
    return undefined;
  const rudder = t.rudder as unknown[];
  const engine = t.engine as unknown[];
  const ok =
    rudder.every((c) => Array.isArray(c) && c.length === 3 && step(c[0]) && finite(c[1]) && finite(c[2])) &&
    engine.every(
      (c) =>
        Array.isArray(c) &&
        c.length === 3 &&
        step(c[0]) &&
        finite(c[1]) &&
        typeof c[2] === 'string' &&
        isEngineOrder(c[2]),
    );
  return ok ? (t as RunTail) : undefined;
}
