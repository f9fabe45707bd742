/**
 * Heading hold (src/sim/autopilot/headingController.ts through HeadingPilot and World.setAutopilot):
 * a 90° change settles within ±0.5° with an overshoot of at most 1°, for a slow VLCC, a quick ship
 * (Nomoto) and the KVLCC2 MMG preset; both ways, across north; the anti-windup after a rudder
 * failure; the gains from K and T.
 */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { headingGains, headingPilotFor, steeringProfile } from '../../../../src/sim/autopilot/index';
import type { ShipSpec } from '../../../../src/sim/ship';
import { RAD, SHIPS, runHeadings } from './fixtures';

/** Overshoot bound for a 90° change, degrees. */
const OVERSHOOT_BOUND_DEG = 1;
const SETTLE_BAND_DEG = 0.5;

function headingRun(spec: ShipSpec, targetDeg: number, seconds: number) {
  const w = new World({ dtS: 0.05 });
  w.addShip(spec);
  w.setAutopilot(0, headingPilotFor(w, 0, targetDeg * RAD));
  const psi = runHeadings(w, seconds);
  const start = spec.start.headingRad / RAD;
  const side = Math.sign(targetDeg - start);
  let overshoot = 0;
  let settledAtS = 0;
  psi.forEach((h, k) => {
    overshoot = Math.max(overshoot, side * (h - targetDeg));
    if (Math.abs(h - targetDeg) > SETTLE_BAND_DEG) settledAtS = (k + 1) * w.dtS;
  });
  return { overshoot, settledAtS, final: psi[psi.length - 1], world: w };
}

describe('heading hold, 90° change', () => {
  // Settling times measured: VLCC ≈ 400 s, quick ship ≈ 160 s, KVLCC2 ≈ 770 s; bounds leave margin.
  const cases = [
    ['VLCC (Nomoto K′ 1.4, T′ 2.9)', SHIPS.vlcc, 900],
    ['quick ship (Nomoto K′ 2, T′ 1.2)', SHIPS.quickShip, 400],
    ['KVLCC2 (MMG)', SHIPS.kvlcc2, 1200],
  ] as const;
  for (const [name, make, settleBoundS] of cases) {
    it(`${name}: settles within ±0.5° in ${settleBoundS} s, overshoot ≤ ${OVERSHOOT_BOUND_DEG}°`, () => {
      for (const target of [90, -90]) {
        const r = headingRun(make(), target, settleBoundS + 600);
        expect(r.overshoot, `overshoot to ${target}°`).toBeLessThanOrEqual(OVERSHOOT_BOUND_DEG);
        expect(r.settledAtS, `settling to ${target}°`).toBeLessThan(settleBoundS);
        expect(Math.abs(r.final - target)).toBeLessThan(SETTLE_BAND_DEG);
      }
    }, 120_000);
  }

  it('takes the short way round across north (350° → 080°) and holds a heading given as 440°', () => {
    const r = headingRun(SHIPS.quickShip({ headingDeg: 350 }), 440, 600);
    expect(r.overshoot).toBeLessThanOrEqual(OVERSHOOT_BOUND_DEG);
    expect(Math.abs(r.final - 440)).toBeLessThan(SETTLE_BAND_DEG);
  });
});

describe('integral anti-windup', () => {
  // The steering gear fails (rudder held amidships) for 300 s while the pilot stays engaged on a
  // 30° change; when it answers again the ship must not swing far past. Measured with the
  // anti-windup: 2–4° past; with an unlimited integral: 17–128°.
  for (const [name, make] of Object.entries(SHIPS)) {
    it(`${name}: overshoot ≤ 5° after a 300 s rudder failure`, () => {
      const w = new World({ dtS: 0.05 });
      w.addShip(make());
      const pilot = headingPilotFor(w, 0, 30 * RAD);
      w.setAutopilot(0, {
        beforeStep(world, i) {
          pilot.beforeStep(world, i);
          if (world.tS < 300) world.setRudderCommand(i, 0);
        },
      });
      const psi = runHeadings(w, 2500);
      expect(Math.max(...psi) - 30).toBeLessThanOrEqual(5);
      expect(Math.abs(psi[psi.length - 1] - 30)).toBeLessThan(SETTLE_BAND_DEG);
    }, 120_000);
  }
});

describe('gains from the ship', () => {
  it('pole placement on K and T: Kp = Tωn²/K, Kd = (2ωnT − 1)/K ≥ 0, ωn within the rudder rate', () => {
    for (const make of Object.values(SHIPS)) {
      const spec = make();
      const p = steeringProfile(spec);
      const g = headingGains(p, spec.rudder, 0.5);
      expect(g.kp).toBeCloseTo((p.tS * g.omegaN ** 2) / p.kPerS, 9);
      expect(g.kd).toBeCloseTo((2 * g.omegaN * p.tS - 1) / p.kPerS, 9);
      expect(g.kd).toBeGreaterThanOrEqual(0);
      expect(g.omegaN).toBeLessThanOrEqual(spec.rudder.rateRadPerS / (0.5 * spec.rudder.maxRad) + 1e-12);
      expect(g.rMax).toBe(p.turnRateRadPerS);
    }
  });

  it('a slower ship gets a lower bandwidth (VLCC: T 116 s, quick ship: T 16 s)', () => {
    const gs = [SHIPS.vlcc(), SHIPS.quickShip()].map((s) => headingGains(steeringProfile(s), s.rudder, 0.5));
    // ωn = 3/T for the VLCC (0.026 rad/s); the quick ship is held to its rudder rate (0.13 rad/s).
    expect(gs[1].omegaN / gs[0].omegaN).toBeGreaterThan(3);
  });
});
