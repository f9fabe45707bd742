import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { World } from '../../../../src/sim/world/world';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import { sphericalGeodesy } from '../../../../src/geo/spherical';
import type { ShipModel, ShipSpec } from '../../../../src/sim/ship';
import { degToRad } from '../../../../src/units/units';

/**
 * The same Nomoto model behind a plain object: World does not recognise it as a NomotoModel, so
 * it takes the generic path (Rk4 over `derivatives`, rudder ramp per derivative call) — the
 * path every result was computed with before the batch kernel existed.
 */
function generic(m: NomotoModel): ShipModel {
  return {
    type: m.type,
    stateSize: m.stateSize,
    lengthM: m.lengthM,
    initState: (out, h) => m.initState(out, h),
    derivatives: (y, d, dy) => m.derivatives(y, d, dy),
    speedMps: () => m.speedMps(),
    driftRad: () => m.driftRad(),
  };
}

interface Case {
  kPrime: number;
  tPrime: number;
  lengthM: number;
  speedMps: number;
  latDeg: number;
  lngDeg: number;
  headingRad: number;
  rateDegPerS: number;
  commands: { atS: number; deg: number }[];
}

function spec(c: Case, wrap: boolean): ShipSpec {
  const model = new NomotoModel({
    kPrime: c.kPrime,
    tPrime: c.tPrime,
    lengthM: c.lengthM,
    speedMps: c.speedMps,
  });
  return {
    name: 'x',
    model: wrap ? generic(model) : model,
    lengthM: c.lengthM,
    breadthM: 20,
    start: { latRad: degToRad(c.latDeg), lngRad: degToRad(c.lngDeg), headingRad: c.headingRad },
    rudder: { rateRadPerS: degToRad(c.rateDegPerS), maxRad: degToRad(35) },
    rudderCommands: c.commands.map((k) => ({ atS: k.atS, rad: degToRad(k.deg) })),
  };
}

const caseArb: fc.Arbitrary<Case> = fc.record({
  kPrime: fc.double({ min: 0.2, max: 3, noNaN: true }),
  tPrime: fc.double({ min: 0.3, max: 6, noNaN: true }),
  lengthM: fc.double({ min: 20, max: 400, noNaN: true }),
  speedMps: fc.double({ min: 0.5, max: 15, noNaN: true }),
  latDeg: fc.double({ min: -89, max: 89, noNaN: true }),
  lngDeg: fc.double({ min: -180, max: 180, noNaN: true }),
  headingRad: fc.double({ min: -20, max: 20, noNaN: true }),
  rateDegPerS: fc.oneof(
    fc.constantFrom(1.76, 2.32, Infinity, 1000),
    fc.double({ min: 0.05, max: 20, noNaN: true }),
  ),
  commands: fc.array(
    fc.record({
      atS: fc.double({ min: 0, max: 30, noNaN: true }),
      deg: fc.double({ min: -50, max: 50, noNaN: true }),
    }),
    { maxLength: 6 },
  ),
});

function sameBits(a: World, b: World): boolean {
  for (let i = 0; i < a.shipCount; i++) {
    const ya = a.state(i);
    const yb = b.state(i);
    for (let j = 0; j < ya.length; j++) if (!Object.is(ya[j], yb[j])) return false;
    const pa = a.positionRad(i);
    const pb = b.positionRad(i);
    if (!Object.is(pa.latRad, pb.latRad) || !Object.is(pa.lngRad, pb.lngRad)) return false;
    if (!Object.is(a.rudderRad(i), b.rudderRad(i))) return false;
    if (!Object.is(a.shipSnapshot(i).distanceRunM, b.shipSnapshot(i).distanceRunM)) return false;
  }
  return true;
}

describe('Nomoto batch kernel', () => {
  it('gives bit-for-bit the results of the generic RK4 path (property: ships, rudders, commands, dt)', () => {
    fc.assert(
      fc.property(
        fc.array(caseArb, { minLength: 1, maxLength: 4 }),
        fc.constantFrom(0.05, 0.1, 0.02, 0.0333),
        fc.boolean(),
        fc.array(
          fc.record({
            step: fc.nat(600),
            ship: fc.nat(3),
            deg: fc.double({ min: -40, max: 40, noNaN: true }),
          }),
          {
            maxLength: 5,
          },
        ),
        (cases, dtS, injected, live) => {
          const geodesy = injected ? sphericalGeodesy : undefined;
          const fast = new World({ dtS, geodesy });
          const slow = new World({ dtS, geodesy });
          for (const c of cases) {
            fast.addShip(spec(c, false));
            slow.addShip(spec(c, true));
          }
          for (let k = 0; k < 600; k++) {
            for (const l of live)
              if (l.step === k && l.ship < cases.length) {
                fast.setRudderCommand(l.ship, degToRad(l.deg));
                slow.setRudderCommand(l.ship, degToRad(l.deg));
              }
            fast.step();
            slow.step();
            if (k % 50 === 0 && !sameBits(fast, slow)) return false;
          }
          return sameBits(fast, slow);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('steps Nomoto and other ships side by side, each as if alone', () => {
    const c: Case = {
      kPrime: 1.4,
      tPrime: 2.9,
      lengthM: 320,
      speedMps: 7.97,
      latDeg: 22.2,
      lngDeg: 91.8,
      headingRad: 0.3,
      rateDegPerS: 1.76,
      commands: [{ atS: 0, deg: 35 }],
    };
    const mixed = new World();
    for (let i = 0; i < 6; i++) mixed.addShip(spec({ ...c, headingRad: i }, i % 2 === 1));
    mixed.steps(400);
    for (let i = 0; i < 6; i++) {
      const alone = new World();
      alone.addShip(spec({ ...c, headingRad: i }, false));
      alone.steps(400);
      expect(Array.from(mixed.state(i))).toEqual(Array.from(alone.state(0)));
      expect(mixed.positionRad(i)).toEqual(alone.positionRad(0));
    }
  });
});
