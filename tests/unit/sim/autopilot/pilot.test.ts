/**
 * Pilots as command sources (src/sim/autopilot/pilot.ts, World.setAutopilot): random ships and
 * routes stay finite with the rudder within its limit (fast-check); a run is deterministic and
 * replays exactly from its recorded rudder commands alone; stepping the pilot by hand between
 * steps is the same as the world's hook; the command resolution and rate.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { World } from '../../../../src/sim/world/world';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import {
  COMMAND_QUANTUM_RAD,
  PILOT_PERIOD_S,
  headingPilotFor,
  routePilotFor,
} from '../../../../src/sim/autopilot/index';
import { knToMps } from '../../../../src/units/units';
import { RAD, SHIPS, chainRoute, shipSpec } from './fixtures';

describe('random ships and routes (property)', () => {
  it('state stays finite and the rudder never goes beyond its limit', () => {
    const ship = fc.record({
      kPrime: fc.double({ min: 0.5, max: 3, noNaN: true }),
      tPrime: fc.double({ min: 0.5, max: 5, noNaN: true }),
      lengthM: fc.double({ min: 40, max: 400, noNaN: true }),
      speedKn: fc.double({ min: 4, max: 25, noNaN: true }),
      rateDegPerS: fc.double({ min: 1, max: 6, noNaN: true }),
      maxDeg: fc.double({ min: 15, max: 40, noNaN: true }),
      latDeg: fc.double({ min: -70, max: 70, noNaN: true }),
      lngDeg: fc.double({ min: -180, max: 180, noNaN: true }),
      headingDeg: fc.double({ min: 0, max: 360, noNaN: true, maxExcluded: true }),
    });
    const legs = fc.array(
      fc.tuple(fc.double({ min: 0, max: 360, noNaN: true }), fc.double({ min: 3, max: 30, noNaN: true })),
      { minLength: 1, maxLength: 4 },
    );
    fc.assert(
      fc.property(ship, legs, (s, route) => {
        const spec = {
          ...shipSpec(
            'random',
            new NomotoModel({
              kPrime: s.kPrime,
              tPrime: s.tPrime,
              lengthM: s.lengthM,
              speedMps: knToMps(s.speedKn),
            }),
            s.lengthM,
            s.lengthM / 6,
            s.rateDegPerS,
            { latDeg: s.latDeg, lngDeg: s.lngDeg, headingDeg: s.headingDeg },
          ),
        };
        const max = s.maxDeg * RAD;
        const rudSpec = { ...spec, rudder: { rateRadPerS: spec.rudder.rateRadPerS, maxRad: max } };
        const w = new World({ dtS: 0.1 });
        w.addShip(rudSpec);
        const wps = chainRoute(
          s.latDeg,
          s.lngDeg,
          route.map(([c, n]) => [c, n * s.lengthM] as const),
        );
        w.setAutopilot(0, routePilotFor(w, 0, wps));
        const seconds = Math.min(1500, (40 * s.lengthM) / knToMps(s.speedKn));
        for (let k = 0; k < seconds / w.dtS; k++) {
          w.step();
          const y = w.state(0);
          for (let i = 0; i < y.length; i++) if (!Number.isFinite(y[i])) return false;
          if (Math.abs(w.rudderRad(0)) > max + 1e-12) return false;
          if (Math.abs(w.rudderCommandRad(0)) > max + 1e-12) return false;
          const p = w.positionRad(0);
          if (!Number.isFinite(p.latRad) || !Number.isFinite(p.lngRad)) return false;
        }
        return w.commandHistory(0).every((c) => Math.abs(c.rad) <= max + 1e-12);
      }),
      { numRuns: 25, seed: 9 },
    );
  }, 300_000);

  it('the KVLCC2 MMG ship on random routes: finite, rudder within the limit', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(fc.double({ min: 0, max: 360, noNaN: true }), fc.double({ min: 5, max: 20, noNaN: true })),
          {
            minLength: 1,
            maxLength: 3,
          },
        ),
        (route) => {
          const w = new World({ dtS: 0.1 });
          w.addShip(SHIPS.kvlcc2());
          w.setAutopilot(
            0,
            routePilotFor(
              w,
              0,
              chainRoute(
                1.2,
                103.8,
                route.map(([c, n]) => [c, n * 320] as const),
              ),
            ),
          );
          for (let k = 0; k < 1200 / w.dtS; k++) {
            w.step();
            const y = w.state(0);
            if (!y.every(Number.isFinite) || Math.abs(w.rudderRad(0)) > 35 * RAD + 1e-12) return false;
          }
          return true;
        },
      ),
      { numRuns: 6, seed: 9 },
    );
  }, 300_000);
});

describe('a command source like any other', () => {
  const route = () =>
    chainRoute(1.2, 103.8, [
      [0, 8000],
      [100, 8000],
      [30, 6000],
    ]);

  function piloted(ship: keyof typeof SHIPS) {
    const w = new World({ dtS: 0.05 });
    w.addShip(SHIPS[ship]());
    w.setAutopilot(0, routePilotFor(w, 0, route()));
    w.steps(Math.round(3000 / w.dtS));
    return w;
  }

  for (const ship of ['vlcc', 'kvlcc2'] as const) {
    it(`${ship}: deterministic, and replays bit for bit from its recorded commands without the pilot`, () => {
      const a = piloted(ship);
      const b = piloted(ship);
      expect(Array.from(b.state(0))).toEqual(Array.from(a.state(0)));
      const history = a.commandHistory(0);
      expect(history.length).toBeGreaterThan(10);
      const replay = new World({ dtS: 0.05 });
      replay.addShip({ ...SHIPS[ship](), rudderCommands: history });
      replay.steps(Math.round(3000 / replay.dtS));
      expect(Array.from(replay.state(0))).toEqual(Array.from(a.state(0)));
      expect(replay.positionRad(0)).toEqual(a.positionRad(0));
    }, 120_000);
  }

  it('the world hook is the same as calling the pilot by hand before each step', () => {
    const hook = new World({ dtS: 0.05 });
    hook.addShip(SHIPS.quickShip());
    hook.setAutopilot(0, headingPilotFor(hook, 0, 75 * RAD));
    const hand = new World({ dtS: 0.05 });
    hand.addShip(SHIPS.quickShip());
    const pilot = headingPilotFor(hand, 0, 75 * RAD);
    for (let k = 0; k < 4000; k++) {
      hook.step();
      pilot.beforeStep(hand, 0);
      hand.step();
    }
    expect(Array.from(hand.state(0))).toEqual(Array.from(hook.state(0)));
  });

  it(`commands every ${PILOT_PERIOD_S} s at most, in 0.1° steps, only when they change; null detaches`, () => {
    const w = new World({ dtS: 0.05 });
    w.addShip(SHIPS.vlcc());
    w.setAutopilot(0, headingPilotFor(w, 0, 20 * RAD));
    w.steps(Math.round(1500 / w.dtS));
    const h = w.commandHistory(0);
    for (let i = 1; i < h.length; i++) {
      const k = h[i].atS / PILOT_PERIOD_S;
      expect(Math.abs(k - Math.round(k))).toBeLessThan(1e-6);
      expect(h[i].rad).not.toBe(h[i - 1].rad);
      const q = h[i].rad / COMMAND_QUANTUM_RAD;
      expect(Math.abs(q - Math.round(q))).toBeLessThan(1e-6);
    }
    // Settled on the new heading the pilot goes quiet (an occasional 0.1° blip of the integral):
    // measured 16 commands in the last 500 s against ~210 in the first 1000 s.
    expect(h.filter((c) => c.atS > 1000).length).toBeLessThan(25);
    w.setAutopilot(0, null);
    expect(w.autopilot(0)).toBeNull();
    w.setRudderCommand(0, 10 * RAD);
    w.steps(100);
    expect(w.rudderCommandRad(0)).toBeCloseTo(10 * RAD, 12);
  });

  it('re-asserts itself when another source changed the rudder command', () => {
    // A VLCC on its course: the pilot's own command stays 0 throughout (it would not notice a
    // change of its own output), so only comparing with the command in force brings it back.
    const w = new World({ dtS: 0.05 });
    w.addShip(SHIPS.vlcc());
    w.setAutopilot(0, headingPilotFor(w, 0, 0));
    w.steps(200);
    w.setRudderCommand(0, 30 * RAD); // e.g. a stray keypress
    w.steps(Math.round(PILOT_PERIOD_S / w.dtS) + 1);
    expect(w.rudderCommandRad(0)).toBe(0);
  });
});
