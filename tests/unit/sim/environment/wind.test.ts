import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { IsherwoodWind, WindField, mulberry32 } from '../../../../src/sim/environment/wind';
import { KVLCC2_WINDAGE, createMmgModel } from '../../../../src/sim/presets/index';
import { IDX_R, type ShipSpec } from '../../../../src/sim/ship';
import { IDX_V } from '../../../../src/sim/models/mmg';
import { degToRad, knToMps } from '../../../../src/units/units';

function kvlcc2(): ShipSpec {
  return {
    name: 'KVLCC2',
    model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5) }),
    lengthM: 320,
    breadthM: 58,
    start: { latRad: degToRad(22.2), lngRad: degToRad(91.8), headingRad: 0 },
    rudder: { rateRadPerS: degToRad(1.76), maxRad: degToRad(35) },
    rudderCommands: [],
  };
}

/** Heading north, rudder midships, a steady wind from the east (starboard beam). */
function beamWind(kn: number, seconds: number): World {
  const w = new World({ environment: { wind: new WindField(degToRad(90), knToMps(kn), 0, 1) } });
  w.addShip(kvlcc2());
  w.steps(Math.round(seconds / 0.05));
  return w;
}

describe('wind on an MMG ship (Isherwood 1972)', () => {
  it('loads have the signs of a beam wind: pushed to leeward; the aft windage turns the bow into the wind', () => {
    const isher = new IsherwoodWind(KVLCC2_WINDAGE);
    isher.loads(0, -20); // air moving to port: the wind comes from starboard
    expect(isher.y).toBeLessThan(0); // to port
    expect(isher.n).toBeGreaterThan(0); // bow to starboard, into the wind (centroid aft of midship)
    isher.loads(0, 20); // mirrored
    expect(isher.y).toBeGreaterThan(0);
    expect(isher.n).toBeLessThan(0);
    isher.loads(-20, 0); // head wind: drag aft, no side force
    expect(isher.x).toBeLessThan(0);
    expect(Math.abs(isher.y)).toBeLessThan(1e-9);
  });

  it('with rudder midships the ship drifts to leeward and turns into the wind, more so in more wind', () => {
    const rot: number[] = [];
    const sway: number[] = [];
    for (const kn of [10, 20, 30, 40]) {
      const y = beamWind(kn, 1000).state(0);
      rot.push(y[IDX_R]);
      sway.push(y[IDX_V]);
    }
    for (let k = 0; k < 4; k++) {
      expect(rot[k]).toBeGreaterThan(0); // to starboard, toward the wind from the east
      expect(sway[k]).toBeLessThan(0); // to port, leeward
      if (k > 0) {
        expect(rot[k]).toBeGreaterThan(rot[k - 1]);
        expect(sway[k]).toBeLessThan(sway[k - 1]);
      }
    }
  });

  it('settles head to wind (the weathervane equilibrium of aft windage), yaw and drift dying out', () => {
    const w = beamWind(20, 5000);
    const s = w.shipSnapshot(0);
    expect(Math.abs(s.headingDeg - 90)).toBeLessThan(5);
    expect(Math.abs(s.rotDegPerS)).toBeLessThan(0.005);
    expect(Math.abs(s.driftDeg)).toBeLessThan(0.2);
    expect(s.speedKn).toBeLessThan(15.5); // the head wind's drag slows it
  });

  it('no wind adds exactly nothing; a Nomoto-free still-air run is unchanged bit for bit', () => {
    const still = new World();
    const calm = new World({ environment: { wind: new WindField(degToRad(90), 0, 0, 1) } });
    still.addShip({ ...kvlcc2(), rudderCommands: [{ atS: 0, rad: degToRad(20) }] });
    calm.addShip({ ...kvlcc2(), rudderCommands: [{ atS: 0, rad: degToRad(20) }] });
    still.steps(4000);
    calm.steps(4000);
    expect(Array.from(calm.state(0))).toEqual(Array.from(still.state(0)));
    expect(calm.positionRad(0)).toEqual(still.positionRad(0));
  });

  it('a wind’s effect starts from zero: a breath of wind barely changes the calm-water speed', () => {
    // Still air on the moving ship is already in R′_0 and the solved revolutions: only the wind adds.
    const calm = new World();
    const breath = new World({ environment: { wind: new WindField(0, knToMps(0.01), 0, 1) } });
    calm.addShip(kvlcc2());
    breath.addShip(kvlcc2());
    calm.steps(12000);
    breath.steps(12000);
    expect(Math.abs(breath.shipSnapshot(0).speedKn - calm.shipSnapshot(0).speedKn)).toBeLessThan(1e-3);
  });

  it('gusts are seeded: the same seed gives the same wind, another seed another, within ±gust', () => {
    const a = new WindField(0, 10, 3, 7);
    const b = new WindField(0, 10, 3, 7);
    const c = new WindField(0, 10, 3, 8);
    let differs = false;
    let min = Infinity;
    let max = -Infinity;
    for (let t = 0; t < 3600; t += 0.5) {
      expect(a.speedAt(t)).toBe(b.speedAt(t));
      if (a.speedAt(t) !== c.speedAt(t)) differs = true;
      min = Math.min(min, a.speedAt(t));
      max = Math.max(max, a.speedAt(t));
    }
    expect(differs).toBe(true);
    expect(min).toBeGreaterThanOrEqual(7);
    expect(max).toBeLessThanOrEqual(13);
    expect(max - min).toBeGreaterThan(2); // it does gust
    expect(mulberry32(1)()).toBe(mulberry32(1)());
  });
});
