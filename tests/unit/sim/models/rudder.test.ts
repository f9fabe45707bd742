/**
 * The rudder as the world moves it (sim/models/rudder.ts's clampCommand and rudderAfter, inside
 * World.step): ramps at the rudder velocity, stops at the command, the command clamped to the
 * ship's own limit, never beyond it, and reverses mid-swing at the same rate.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { rudderAfter } from '../../../../src/sim/models/rudder';
import { degToRad, radToDeg } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world/world';
import { vlccSpec } from '../../helpers';

const rate = degToRad(1.76);
const max = degToRad(35);

/** A VLCC (rudder 1.76 °/s, ±35°) with an empty schedule, in a world of 0.05 s steps. */
function ship(maxDeg = 35): World {
  const w = new World({ dtS: 0.05 });
  const spec = vlccSpec({ commands: [] });
  w.addShip({ ...spec, rudder: { ...spec.rudder, maxRad: degToRad(maxDeg) } });
  return w;
}

describe('the world’s rudder', () => {
  it('ramps at the rudder velocity and stops at the command', () => {
    const w = ship();
    w.setRudderCommand(0, degToRad(35));
    w.steps(200); // 10 s
    expect(radToDeg(w.rudderRad(0))).toBeCloseTo(17.6, 9);
    w.steps(400);
    expect(w.rudderRad(0)).toBe(max);
  });

  it('clamps the command to the ship’s own limit and never goes beyond it (property)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(20, 35, 70 - 1e-9),
        fc.array(fc.tuple(fc.double({ min: -120, max: 120, noNaN: true }), fc.integer({ min: 1, max: 80 })), {
          maxLength: 30,
        }),
        (maxDeg, cmds) => {
          const w = ship(maxDeg);
          const lim = degToRad(maxDeg);
          for (const [deg, n] of cmds) {
            w.setRudderCommand(0, degToRad(deg));
            const ordered = degToRad(w.shipSnapshot(0).rudderCommandDeg);
            if (Math.abs(ordered) > lim + 1e-12) return false;
            if (Math.abs(deg) > maxDeg && Math.abs(Math.abs(ordered) - lim) > 1e-12) return false;
            for (let k = 0; k < n; k++) {
              const before = w.rudderRad(0);
              w.step();
              const after = w.rudderRad(0);
              if (Math.abs(after) > lim + 1e-12) return false;
              if (Math.abs(after - before) > rate * w.dtS + 1e-12) return false;
            }
          }
          return true;
        },
      ),
      { numRuns: 60 },
    );
  });

  it('reverses mid-swing at the same rate', () => {
    const w = ship();
    w.setRudderCommand(0, max);
    w.steps(100); // 5 s: +8.8°
    w.setRudderCommand(0, -max);
    w.steps(40); // 2 s: 8.8 − 3.52 = 5.28°
    expect(radToDeg(w.rudderRad(0))).toBeCloseTo(5.28, 9);
    w.steps(2000);
    expect(w.rudderRad(0)).toBe(-max);
  });

  it('is exact when the command is reached inside a step', () => {
    // From 0 toward 1°: reached after 1/1.76 s; any later τ gives exactly the command.
    expect(rudderAfter(0, degToRad(1), rate, 0.3)).toBeCloseTo(rate * 0.3, 15);
    expect(rudderAfter(0, degToRad(1), rate, 0.6)).toBe(degToRad(1));
    expect(rudderAfter(0, degToRad(1), Infinity, 0)).toBe(degToRad(1));
    const w = ship();
    w.setRudderCommand(0, degToRad(1));
    w.steps(12); // 0.6 s > 1/1.76 s
    expect(w.rudderRad(0)).toBe(degToRad(1));
  });
});
