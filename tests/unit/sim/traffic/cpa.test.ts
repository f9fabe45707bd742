/** CPA/TCPA against closed forms (head-on with a lateral offset, 90° crossing, overtaking) and COLREG classes. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';

import { classifyEncounter } from '../../../../src/sim/traffic/colregs';
import { cpaTcpa, relativeNE } from '../../../../src/sim/traffic/cpa';
import { EncounterMonitor } from '../../../../src/sim/traffic/encounters';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { EARTH_RADIUS_M } from '../../../../src/geo/spherical';
import { degToRad, knToMps } from '../../../../src/units/units';

const out = new Float64Array(2);
const cpa = (pN: number, pE: number, vN: number, vE: number) => {
  cpaTcpa(pN, pE, vN, vE, out);
  return { cpaM: out[0], tcpaS: out[1] };
};

describe('CPA/TCPA closed forms', () => {
  const U1 = knToMps(12);
  const U2 = knToMps(15);

  it('head-on with a lateral offset: TCPA = D/(U1+U2), CPA = offset', () => {
    // A at the origin heading north, B 10 km ahead and 400 m to starboard, heading south
    const r = cpa(10000, 400, -U2 - U1, 0);
    expect(r.tcpaS).toBeCloseTo(10000 / (U1 + U2), 9);
    expect(r.cpaM).toBeCloseTo(400, 9);
  });

  it('90° crossing: TCPA = (a·U1 + b·U2)/(U1² + U2²), CPA = |a·U2 − b·U1|/√(U1² + U2²)', () => {
    // A heading north at U1; B at (a north, b east) heading west at U2
    const a = 3000;
    const b = 5000;
    const r = cpa(a, b, -U1, -U2);
    expect(r.tcpaS).toBeCloseTo((a * U1 + b * U2) / (U1 * U1 + U2 * U2), 9);
    expect(r.cpaM).toBeCloseTo(Math.abs(a * U2 - b * U1) / Math.hypot(U1, U2), 9);
  });

  it('overtaking: TCPA = D/(U1 − U2), CPA = offset; no relative motion: TCPA 0, CPA = range', () => {
    const r = cpa(2000, -150, U2 - (U2 + 2), 0); // B 2 km ahead, 2 m/s slower, 150 m to port
    expect(r.tcpaS).toBeCloseTo(1000, 9);
    expect(r.cpaM).toBeCloseTo(150, 9);
    expect(cpa(300, 400, 0, 0)).toEqual({ cpaM: 500, tcpaS: 0 });
  });

  it('CPA is the minimum over time of the range and is reached at TCPA (property)', () => {
    const m = fc.double({ min: -2e4, max: 2e4, noNaN: true });
    const v = fc.double({ min: -20, max: 20, noNaN: true });
    fc.assert(
      fc.property(m, m, v, v, (pN, pE, vN, vE) => {
        fc.pre(vN * vN + vE * vE > 1e-3);
        const r = cpa(pN, pE, vN, vE);
        const at = (t: number) => Math.hypot(pN + vN * t, pE + vE * t);
        expect(Math.abs(at(r.tcpaS) - r.cpaM)).toBeLessThan(1e-6 * (1 + Math.hypot(pN, pE)));
        for (const dt of [-10, -1, 1, 10]) expect(at(r.tcpaS + dt)).toBeGreaterThanOrEqual(r.cpaM - 1e-6);
      }),
    );
  });

  it('relative position on the sphere: exact along a meridian, and the monitor gives the closed form', () => {
    relativeNE(0.1, 1, 0.1 + 1000 / EARTH_RADIUS_M, 1, out);
    expect(out[0]).toBeCloseTo(1000, 9);
    expect(out[1]).toBe(0);
    // head-on on the sphere: A at 1.2°N 103.9°E heading north, B 12 km north and 300 m east, heading south
    const kin = new ShipKinematics();
    kin.resize(2);
    const lat0 = degToRad(1.2);
    const lng0 = degToRad(103.9);
    const latB = lat0 + 12000 / EARTH_RADIUS_M;
    kin.set(0, {
      latRad: lat0,
      lngRad: lng0,
      vNorth: U1,
      vEast: 0,
      headingRad: 0,
      lengthM: 200,
      breadthM: 30,
    });
    kin.set(1, {
      latRad: latB,
      lngRad: lng0 + 300 / (EARTH_RADIUS_M * Math.cos(0.5 * (lat0 + latB))),
      vNorth: -U2,
      vEast: 0,
      headingRad: Math.PI,
      lengthM: 200,
      breadthM: 30,
      own: false,
    });
    const mon = new EncounterMonitor();
    mon.check(kin, 0);
    const p = mon.pairs();
    expect(p.count).toBe(1);
    expect(p.tcpaS[0]).toBeCloseTo(12000 / (U1 + U2), 6);
    expect(p.cpaM[0]).toBeCloseTo(300, 6);
    expect(mon.nearestCpaM[0]).toBeCloseTo(300, 6);
    expect(mon.nearestOther[0]).toBe(1);
    expect(mon.nearestOther[1]).toBe(0);
  });
});

describe('COLREG classification from ship A', () => {
  const D = (deg: number) => degToRad(deg);
  it('head-on, crossing give-way / stand-on, overtaking, overtaken', () => {
    // B dead ahead, reciprocal course
    expect(classifyEncounter(5000, 100, 0, D(180))).toBe('head-on');
    // B on the starboard bow, crossing from starboard to port: A gives way (Rule 15)
    expect(classifyEncounter(3000, 3000, 0, D(270))).toBe('crossing-give-way');
    // B on the port bow crossing to starboard: A stands on
    expect(classifyEncounter(3000, -3000, 0, D(90))).toBe('crossing-stand-on');
    // A comes up from right astern of B (same course): A overtaking (Rule 13)
    expect(classifyEncounter(2000, 50, 0, D(2))).toBe('overtaking');
    // B comes up from astern of A: A is overtaken (stands on)
    expect(classifyEncounter(-2000, 50, 0, D(0))).toBe('overtaken');
    // B ahead on a reciprocal course but 20° off A's bow: crossing, not head-on
    expect(classifyEncounter(3000, 1100, 0, D(180))).toBe('crossing-give-way');
  });
});
