import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { FrameSlot, GAP_MS, MAX_WAIT_MS } from '../../../src/frame/frameSlot';

describe('FrameSlot', () => {
  it('gives one heavy job per frame: a second ask in the same frame is refused, the next frame may', () => {
    let now = 1000;
    const slot = new FrameSlot(() => now);
    expect(slot.take('traffic')).toBe(true);
    now += 2; // same rAF turn
    expect(slot.take('charts')).toBe(false);
    expect(slot.take('table')).toBe(false);
    now += 16.7 - 2; // the next frame
    expect(slot.take('charts')).toBe(true);
    expect(slot.refused).toBe(2);
  });

  it(`lets a job refused for ${MAX_WAIT_MS} ms go at its next ask, so none starves`, () => {
    let now = 0;
    const slot = new FrameSlot(() => now);
    let chartDraws = 0;
    // The traffic layer asks first in every frame (60 Hz) for 1 s; the charts ask after it.
    for (let f = 0; f < 60; f++, now += 16.7) {
      slot.take('traffic');
      now += 0.5;
      if (slot.take('charts')) chartDraws++;
      now -= 0.5;
    }
    // Refused at most MAX_WAIT_MS at a time: at least one chart redraw per ~4 frames.
    expect(chartDraws).toBeGreaterThanOrEqual(Math.floor(1000 / (MAX_WAIT_MS + 16.7)) - 1);
  });

  it('never lets two jobs through closer than GAP_MS unless one had waited MAX_WAIT_MS', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.record({ dt: fc.double({ min: 0, max: 30, noNaN: true }), job: fc.constantFrom('a', 'b', 'c') }),
          {
            maxLength: 200,
          },
        ),
        (asks) => {
          let now = 0;
          const slot = new FrameSlot(() => now);
          const refusedAt = new Map<string, number>();
          let lastOk = -Infinity;
          for (const { dt, job } of asks) {
            now += dt;
            const ok = slot.take(job);
            const waited = refusedAt.has(job) && now - refusedAt.get(job)! >= MAX_WAIT_MS;
            if (ok) {
              expect(now - lastOk >= GAP_MS || waited).toBe(true);
              lastOk = now;
              refusedAt.delete(job);
            } else {
              expect(now - lastOk).toBeLessThan(GAP_MS);
              if (!refusedAt.has(job)) refusedAt.set(job, now);
            }
          }
        },
      ),
    );
  });
});
