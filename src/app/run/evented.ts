/**
 * A small typed event emitter, after Leaflet's `Evented` (on/off/fire) and matter.js `Events`:
 * one owner fires, subscribers only listen. `M` maps each event name to its payload type, so a
 * subscriber gets the payload its event carries and nothing else.
 *
 * Listeners run in the order they subscribed. One that throws does not keep the others from the
 * event: the first error is thrown again once all have run (the loop then says so and goes on).
 */
export type Listener<P> = (payload: P) => void;

export class Evented<M extends object> {
  private readonly listeners = new Map<keyof M, Listener<never>[]>();

  /** Subscribes `fn` to `type`; returns the function that unsubscribes it. */
  on<K extends keyof M>(type: K, fn: Listener<M[K]>): () => void {
    // A new array: a fire in progress keeps going over the list it started with.
    this.listeners.set(type, [...(this.listeners.get(type) ?? []), fn as Listener<never>]);
    return () => this.off(type, fn);
  }

  off<K extends keyof M>(type: K, fn: Listener<M[K]>): void {
    const list = this.listeners.get(type);
    if (!list) return;
    const at = list.indexOf(fn as Listener<never>);
    if (at >= 0) this.listeners.set(type, [...list.slice(0, at), ...list.slice(at + 1)]);
  }

  /** Tells every listener of `type`, in subscription order. Only the stream's owner fires. */
  fire<K extends keyof M>(type: K, payload: M[K]): void {
    const list = this.listeners.get(type);
    if (!list) return;
    let failure: { error: unknown } | null = null;
    for (const fn of list) {
      try {
        (fn as Listener<M[K]>)(payload);
      } catch (error) {
        failure ??= { error };
      }
    }
    if (failure) throw failure.error;
  }

  /** Listeners of `type` now (for tests). */
  listenerCount(type: keyof M): number {
    return this.listeners.get(type)?.length ?? 0;
  }
}
