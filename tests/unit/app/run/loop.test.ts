import { describe, expect, it } from 'vitest';
import { SimLoop, StallGate } from '../../../../src/app/run/loop';
import { World } from '../../../../src/sim/world/world';
import { manualAnimationFrames, vlccSpec } from '../../helpers';

// Drive the loop's requestAnimationFrame by hand: each call of `frame(ms)` is one browser frame.
const { frame } = manualAnimationFrames();

function setup(scale: number) {
  const dropped: number[] = [];
  const order: string[] = [];
  const loop = new SimLoop({
    beforeSteps: () => order.push('poll'),
    afterStep: () => {},
    afterSteps: () => order.push('views'),
    dropped: (d) => dropped.push(d),
  });
  const w = new World();
  w.addShip(vlccSpec());
  loop.setWorld(w);
  loop.timeScale = scale;
  loop.run();
  return { loop, w, dropped, order };
}

describe('animation loop', () => {
  it('turns wall time × time scale into whole steps, polling inputs before and views after', () => {
    const { w, order } = setup(10);
    frame(0);
    for (let i = 1; i <= 60; i++) frame(i * (1000 / 60)); // one second at 60 Hz
    expect(w.tS).toBeCloseTo(10, 6);
    expect(order.slice(0, 4)).toEqual(['poll', 'views', 'poll', 'views']);
  });

  it('a hidden tab (a minute without frames) neither freezes nor explodes: bounded catch-up, the rest dropped and said', () => {
    const { w, dropped } = setup(100);
    frame(0);
    frame(16);
    const t0 = w.tS;
    frame(60_016);
    // Caught up at most 1 s of wall time at ×100 = 100 s simulated; the other 5 900 s dropped.
    expect(w.tS - t0).toBeCloseTo(100, 6);
    expect(dropped.at(-1)).toBeCloseTo(5900, 3);
    frame(60_032);
    expect(w.tS - t0).toBeCloseTo(101.6, 6);
  });

  it('a throttled background window (a frame every 1.2 s) is said once per stall, not every second', () => {
    const { w, dropped } = setup(10);
    frame(0);
    for (let i = 1; i <= 60; i++) frame(i * 16);
    const t0 = w.tS;
    // A minute of frames 1.2 s apart: each drops 0.2 s of wall time × 10 = 2 s simulated.
    let now = 60 * 16;
    for (let i = 0; i < 50; i++) frame((now += 1200));
    expect(dropped).toHaveLength(1);
    expect(dropped[0]).toBeCloseTo(2, 6);
    // The ship still sails on 1 s of wall time per frame.
    expect(w.tS - t0).toBeCloseTo(500, 6);
    // Back in front: frames on time for longer than the quiet time end the stall …
    for (let i = 0; i < 250; i++) frame((now += 16));
    expect(dropped).toHaveLength(1);
    // … so the next one is a new stall, said again.
    frame((now += 5000));
    expect(dropped).toHaveLength(2);
    expect(dropped[1]).toBeCloseTo(40, 6);
  });

  it('StallGate: drops closer than the quiet time are one stall', () => {
    const gate = new StallGate(3000);
    expect([0, 1000, 3999, 6999, 10_001, 10_002].map((t) => gate.dropped(t))).toEqual([
      true,
      false,
      false,
      false,
      true,
      false,
    ]);
  });

  it('pause holds simulated time', () => {
    const { loop, w } = setup(1);
    frame(0);
    frame(1000);
    loop.paused = true;
    const t = w.tS;
    frame(2000);
    frame(3000);
    expect(w.tS).toBe(t);
  });
});
