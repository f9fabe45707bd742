/**
 * Web worker: a World stepped off the main thread (issue 10.5's trial). The handler is
 * worldWorkerHost.ts; this file only gives it the worker's clock and message port.
 *
 * SimLoop (app/run/loop.ts) schedules its frames with requestAnimationFrame. A worker has no display
 * frames of its own to follow, so it gets a steady 60 Hz timer on an absolute schedule (a late
 * tick does not push the next ones back; after a long stall the schedule restarts from now) — the
 * loop turns each tick's wall time × time scale into whole steps exactly as on the page.
 */
import { WorldWorkerHost } from './worldWorkerHost';
import type { FromWorldWorker, ToWorldWorker } from './worldWorkerProtocol';

const TICK_MS = 1000 / 60;
let nextMs = performance.now();

(
  self as unknown as { requestAnimationFrame: (cb: (nowMs: number) => void) => number }
).requestAnimationFrame = (cb) => {
  const now = performance.now();
  nextMs += TICK_MS;
  if (nextMs < now) nextMs = now;
  return setTimeout(() => cb(performance.now()), nextMs - now) as unknown as number;
};

const host = new WorldWorkerHost({
  post: (msg: FromWorldWorker, transfer: Transferable[] = []) => self.postMessage(msg, { transfer }),
  clockMs: () => performance.timeOrigin + performance.now(),
});

self.onmessage = (ev: MessageEvent<ToWorldWorker>) => host.handle(ev.data);
