import { afterEach, beforeEach, describe, expect, it } from 'vitest';

import { NextFrame } from '../../../src/frame/nextFrame';

/** A requestAnimationFrame stand-in that keeps every request, so one asked twice shows. */
const frames = new Map<number, () => void>();
let nextId = 1;
const g = globalThis as unknown as { requestAnimationFrame: unknown; cancelAnimationFrame: unknown };
beforeEach(() => {
  g.requestAnimationFrame = (cb: () => void) => (frames.set(nextId, cb), nextId++);
  g.cancelAnimationFrame = (id: number) => frames.delete(id);
});
afterEach(() => {
  delete g.requestAnimationFrame;
  delete g.cancelAnimationFrame;
  frames.clear();
});
const runFrame = () => {
  const due = [...frames.values()];
  frames.clear();
  for (const cb of due) cb();
};

describe('NextFrame', () => {
  it('runs its job once in the next frame however often asked, and can be asked again after', () => {
    let runs = 0;
    const f = new NextFrame(() => runs++);
    f.request();
    f.request();
    f.request();
    expect(f.pending).toBe(true);
    expect(frames.size).toBe(1);
    runFrame();
    expect(runs).toBe(1);
    expect(f.pending).toBe(false);
    f.request();
    runFrame();
    expect(runs).toBe(2);
  });

  it('cancel drops a waiting request (the job was done another way)', () => {
    let runs = 0;
    const f = new NextFrame(() => runs++);
    f.request();
    f.cancel();
    expect(f.pending).toBe(false);
    runFrame();
    expect(runs).toBe(0);
    f.cancel(); // nothing waiting: harmless
    f.request();
    runFrame();
    expect(runs).toBe(1);
  });
});
