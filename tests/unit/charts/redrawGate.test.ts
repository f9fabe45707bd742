import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { NEXT_FRAME_MS, RedrawGate } from '../../../src/charts/redrawGate';

describe('RedrawGate', () => {
  it('draws each chart at most every 100 ms and at most one chart per frame, whatever the frame rate', () => {
    fc.assert(
      fc.property(
        fc.array(fc.integer({ min: 1, max: 60 }), { minLength: 100, maxLength: 300 }),
        fc.integer({ min: 1, max: 3 }),
        (frameMs, callsPerFrame) => {
          const gate = new RedrawGate(2, 100);
          const draws: number[][] = [[], []];
          let now = 0;
          for (const dt of frameMs) {
            now += dt;
            gate.newFrame();
            let inFrame = 0;
            for (let c = 0; c < callsPerFrame; c++) {
              const { chart } = gate.next(now + c * 0.1, 0b11);
              if (chart >= 0) {
                draws[chart].push(now);
                inFrame++;
              }
            }
            expect(inFrame).toBeLessThanOrEqual(1);
          }
          for (const d of draws)
            for (let i = 1; i < d.length; i++) expect(d[i] - d[i - 1]).toBeGreaterThanOrEqual(100);
          // Neither starves: over the run both are drawn about as often (turns).
          expect(Math.abs(draws[0].length - draws[1].length)).toBeLessThanOrEqual(1);
          if (now > 400) expect(draws[1].length).toBeGreaterThan(0);
        },
      ),
    );
  });

  it('draws only charts that are out of date, and says how long to wait', () => {
    const gate = new RedrawGate(2, 100);
    expect(gate.next(0, 0)).toEqual({ chart: -1, waitMs: Infinity });
    expect(gate.next(0, 0b10).chart).toBe(1);
    gate.newFrame();
    expect(gate.next(40, 0b10)).toEqual({ chart: -1, waitMs: 60 });
    expect(gate.next(40, 0b01).chart).toBe(0);
    gate.newFrame();
    expect(gate.next(100, 0b11).chart).toBe(1);
  });

  it('asks mayDraw only when a chart is due, and a refusal keeps it due for the next frame', () => {
    const gate = new RedrawGate(2, 100);
    let asked = 0;
    let allow = false;
    const mayDraw = () => (asked++, allow);
    expect(gate.next(0, 0, mayDraw).chart).toBe(-1);
    expect(asked).toBe(0); // nothing out of date: the slot is not asked for
    expect(gate.next(0, 0b01, mayDraw)).toEqual({ chart: -1, waitMs: NEXT_FRAME_MS });
    expect(asked).toBe(1);
    gate.newFrame();
    allow = true;
    expect(gate.next(17, 0b01, mayDraw).chart).toBe(0); // the refused chart was not marked drawn
    gate.newFrame();
    expect(gate.next(40, 0b01, mayDraw)).toEqual({ chart: -1, waitMs: 77 });
    expect(asked).toBe(2); // not due yet: not asked
  });
});
