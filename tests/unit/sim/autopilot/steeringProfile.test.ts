/**
 * Steering profiles (src/sim/autopilot/steeringProfile.ts): a Nomoto ship's own K and T and its
 * closed-form design turn; the identification used for MMG ships, checked on a Nomoto ship whose
 * K and T are known; the KVLCC2 preset's identified profile; the cache.
 */
import { describe, expect, it } from 'vitest';
import { identifiedProfile, steeringProfile } from '../../../../src/sim/autopilot/steeringProfile';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import { SHIPS } from './fixtures';

describe('steering profile', () => {
  it('Nomoto: K = K′U/L, T = T′L/U exactly; design turn r = K·δmax/2, R = U/r', () => {
    const spec = SHIPS.vlcc();
    const m = spec.model as NomotoModel;
    const p = steeringProfile(spec);
    expect(p.source).toBe('nomoto');
    expect(p.kPerS).toBe((1.4 * m.speed) / 320);
    expect(p.tS).toBe((2.9 * 320) / m.speed);
    expect(p.designRudderRad).toBe(spec.rudder.maxRad / 2);
    expect(p.turnRateRadPerS).toBeCloseTo(p.kPerS * p.designRudderRad, 15);
    expect(p.turnRadiusM).toBeCloseTo(m.speed / p.turnRateRadPerS, 9);
    // Reach: the first-order lag alone runs a ship on by about U·T before the turn bites.
    expect(p.reachM).toBeGreaterThan(0.5 * m.speed * p.tS);
    expect(p.reachM).toBeLessThan(1.5 * m.speed * p.tS);
  });

  it('identification (the MMG path) recovers a Nomoto ship’s K and T within 1 %, and its design turn', () => {
    for (const spec of [SHIPS.vlcc(), SHIPS.quickShip()]) {
      const exact = steeringProfile(spec);
      const id = identifiedProfile(spec);
      expect(id.source).toBe('identified');
      expect(Math.abs(id.kPerS / exact.kPerS - 1)).toBeLessThan(0.01);
      expect(Math.abs(id.tS / exact.tS - 1)).toBeLessThan(0.01);
      expect(Math.abs(id.turnRateRadPerS / exact.turnRateRadPerS - 1)).toBeLessThan(0.01);
      expect(Math.abs(id.turnRadiusM / exact.turnRadiusM - 1)).toBeLessThan(0.01);
      expect(Math.abs(id.reachM - exact.reachM)).toBeLessThan(0.02 * exact.turnRadiusM);
    }
  });

  it('KVLCC2 (MMG): identified K, T; its turn is slower than the linear K predicts, and it loses speed', () => {
    const spec = SHIPS.kvlcc2();
    const p = steeringProfile(spec);
    expect(p.source).toBe('identified');
    const kPrime = (p.kPerS * 320) / p.speedMps;
    const tPrime = (p.tS * p.speedMps) / 320;
    // A full-form tanker: K′ about 1, T′ a few (measured K′ 0.96, T′ 2.54).
    expect(kPrime).toBeGreaterThan(0.5);
    expect(kPrime).toBeLessThan(2);
    expect(tPrime).toBeGreaterThan(1);
    expect(tPrime).toBeLessThan(5);
    expect(p.turnRateRadPerS).toBeLessThan(p.kPerS * p.designRudderRad);
    expect(p.turnSpeedMps).toBeLessThan(0.8 * p.speedMps);
    // One identification for every ship of the preset.
    expect(steeringProfile(SHIPS.kvlcc2())).toBe(p);
  }, 60_000);

  it('MMG: identified at the approach speed, whatever the ship’s engine schedule (an early Stop)', () => {
    const spec = SHIPS.kvlcc2();
    const stopping = { ...spec, engineCommands: [{ atS: 0, order: 'stop' as const }] };
    expect(identifiedProfile(stopping)).toEqual(identifiedProfile(spec));
  }, 120_000);
});
