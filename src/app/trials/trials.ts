/**
 * Trials on the page: one LiveTrial at a time, its events, and its hold on the helm. While a trial
 * runs, its automatic helmsman holds the helm (app/run/helm.ts): the manual sources are switched off
 * and say so, and the helmsman's commands go through the same command path as any other.
 */
import type { ScenarioShip } from '../../io/scenario';
import type { MutableTrack } from '../../sim/trials/index';
import type { World } from '../../sim/world/world';
import type { EngineOrder } from '../../sim/models/engine';
import type { Helm } from '../run/helm';
import { LiveTrial, planFor, type LiveTrialResult, type TrialRequest } from './liveTrial';

export type TrialEvent =
  | { readonly type: 'started'; readonly request: TrialRequest }
  | { readonly type: 'finished'; readonly result: LiveTrialResult }
  | { readonly type: 'cancelled'; readonly request: TrialRequest; readonly reason: string };

export class TrialRunner {
  private trial: LiveTrial | null = null;
  private ship: ScenarioShip | null = null;
  private readonly listeners = new Set<(e: TrialEvent) => void>();

  /** @param finished the trial has just ended (called before the "finished" event goes out) */
  /** @param engine gives an engine order to the own ships (the stopping trial's Full Astern) */
  constructor(
    private readonly helm: Helm,
    private readonly finished: (result: LiveTrialResult) => void,
    private readonly engine: (order: EngineOrder) => void = () => {},
  ) {}

  /** Subscribes to trial events; returns the unsubscribe function. */
  onEvent(handler: (e: TrialEvent) => void): () => void {
    this.listeners.add(handler);
    return () => this.listeners.delete(handler);
  }

  /** The trial now running (null if none, or once it has finished). */
  get active(): TrialRequest | null {
    return this.trial && !this.trial.done ? this.trial.request : null;
  }

  /** Heading change so far, degrees, or null when no trial runs. */
  headingChangeDeg(): number | null {
    return this.active ? this.trial!.headingChangeDeg() : null;
  }

  /**
   * Begins `request` on `world`'s ship 0 (just built at t = 0 from `ship`, `track` its record with
   * the t = 0 sample). Throws RangeError when the plan refuses the request (e.g. beyond the rudder limit).
   */
  begin(world: World, ship: ScenarioShip, request: TrialRequest, track: MutableTrack): void {
    const plan = planFor(world.spec(0), request);
    this.trial = new LiveTrial(
      world,
      request,
      plan,
      (rad) => this.helm.command('helmsman', rad),
      track,
      undefined,
      (order) => this.engine(order),
    );
    this.ship = ship;
    this.helm.hold('helmsman');
    this.emit({ type: 'started', request });
    this.observe(world);
  }

  /** Call after every step (begin() calls it at t = 0). */
  observe(world: World): void {
    const t = this.trial;
    if (t && t.observe()) this.finish(t, world);
  }

  /** Stops the running trial; the ship sails on and the rudder is the user's again. */
  stop(reason: string): void {
    const t = this.trial;
    if (!t || t.done) return;
    this.end();
    this.emit({ type: 'cancelled', request: t.request, reason });
  }

  private finish(t: LiveTrial, world: World): void {
    const own = this.ship!;
    this.end();
    let result: LiveTrialResult;
    try {
      result = {
        request: t.request,
        metrics: t.metrics(),
        track: t.finishedTrack(),
        commands: t.commands,
        start: { ...own.start },
        lengthM: own.lengthM,
        ship: own,
        dtS: world.dtS,
      };
    } catch (e) {
      this.emit({ type: 'cancelled', request: t.request, reason: (e as Error).message });
      return;
    }
    this.finished(result);
    this.emit({ type: 'finished', result });
  }

  private end(): void {
    this.trial = null;
    this.ship = null;
    this.helm.release();
  }

  private emit(e: TrialEvent): void {
    for (const h of this.listeners) h(e);
  }
}
