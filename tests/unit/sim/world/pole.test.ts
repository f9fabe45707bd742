import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EARTH_RADIUS_M, sphericalGeodesy } from '../../../../src/geo/spherical';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import type { Geodesy } from '../../../../src/geo/geodesy';
import type { ShipSpec } from '../../../../src/sim/ship';
import { World } from '../../../../src/sim/world/world';
import { degToRad, knToMps, radToDeg, wrapDeg180 } from '../../../../src/units/units';

const R = EARTH_RADIUS_M;

/** A fast ship going straight (no rudder) from (latDeg, lngDeg) on headingDeg. */
function straightShip(latDeg: number, lngDeg: number, headingDeg: number, speedKn: number): ShipSpec {
  return {
    name: 'Fast',
    model: new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: 100, speedMps: knToMps(speedKn) }),
    lengthM: 100,
    breadthM: 20,
    start: { latRad: degToRad(latDeg), lngRad: degToRad(lngDeg), headingRad: degToRad(headingDeg) },
    rudder: { rateRadPerS: degToRad(2.3), maxRad: degToRad(35) },
    rudderCommands: [],
  };
}

function sail(spec: ShipSpec, durationS: number, dtS = 0.05, geodesy?: Geodesy) {
  const w = new World({ dtS, geodesy });
  w.addShip(spec);
  w.steps(Math.round(durationS / dtS));
  return w.shipSnapshot(0);
}

describe('ships pass over the poles', () => {
  it('north from 88.99° at 60 kn: over the pole after ≈ 4 000 s, back down the far meridian', () => {
    const U = knToMps(60);
    for (const t of [4000, 6000, 12000]) {
      const s = sail(straightShip(88.99, 10, 0, 60), t);
      const travelledDeg = radToDeg((U * t) / R);
      expect(s.latDeg).toBeCloseTo(180 - (88.99 + travelledDeg), 6);
      expect(s.lngDeg).toBeCloseTo(-170, 9);
      expect(s.headingDeg).toBeCloseTo(180, 9);
      expect(s.speedKn).toBeCloseTo(60, 9);
      expect(s.distanceRunM).toBeCloseTo(U * t, 3);
      // north_m is the sum of the local north moves: R·(lat − lat0) along a meridian, past the pole
      // too, but for the step that crossed (all its move counted north: at most two moves off)
      expect(Math.abs(s.northM - R * degToRad(s.latDeg - 88.99))).toBeLessThan(2 * U * 0.05);
    }
  });

  it('with a geodesy handed in (as Google’s is) she passes the pole the same way', () => {
    // Google's computeOffset has the closed form's trouble at the pole: a copy of ours stands in
    const handed: Geodesy = { ...sphericalGeodesy };
    const U = knToMps(60);
    const s = sail(straightShip(88.99, 10, 0, 60), 6000, 0.05, handed);
    expect(s.latDeg).toBeCloseTo(180 - (88.99 + radToDeg((U * 6000) / R)), 6);
    expect(s.lngDeg).toBeCloseTo(-170, 9);
    expect(s.headingDeg).toBeCloseTo(180, 9);
  });

  it('south from −89.5° at 30 kn: over the south pole, longitude + 180°, heading 000°', () => {
    const U = knToMps(30);
    const t = 6000;
    const s = sail(straightShip(-89.5, -100, 180, 30), t);
    const travelledDeg = radToDeg((U * t) / R);
    expect(s.latDeg).toBeCloseTo(-180 - (-89.5 - travelledDeg), 6);
    expect(s.lngDeg).toBeCloseTo(80, 9);
    expect(wrapDeg180(s.headingDeg)).toBeCloseTo(0, 9);
    expect(s.distanceRunM).toBeCloseTo(U * t, 3);
  });

  it('past a pole she is at the great-circle point at the distance sailed (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 89, max: 89.999, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.boolean(),
        fc.double({ min: 20, max: 60, noNaN: true }),
        fc.constantFrom(0.05, 0.2, 1),
        fc.double({ min: 1.05, max: 2.5, noNaN: true }),
        (colatFrom, lngDeg, south, speedKn, dtS, beyond) => {
          const lat0 = south ? -colatFrom : colatFrom;
          const heading = south ? 180 : 0;
          const U = knToMps(speedKn);
          const toPoleM = R * degToRad(90 - colatFrom);
          // whole steps, and at least `beyond` times the way to the pole (rounded, a ship 100 m
          // from the pole on 1 s steps of 16 m could stop short of it)
          const t = Math.ceil((beyond * toPoleM) / U / dtS) * dtS;
          const s = sail(straightShip(lat0, lngDeg, heading, speedKn), t, dtS);
          const want = sphericalGeodesy.computeOffset({ lat: lat0, lng: lngDeg }, U * t, heading);
          const offM = sphericalGeodesy.computeDistanceBetween({ lat: s.latDeg, lng: s.lngDeg }, want);
          const flipped = Math.abs(wrapDeg180(s.headingDeg - heading - 180)) < 1e-6;
          // the closed-form steps before the pole round by up to an ulp of sin(lat) a step, which is
          // 2.2e-16·R / cos(lat) metres of latitude: centimetres over 10⁵ steps at 89.8°
          const roundingM = (t / dtS) * ((4.4e-16 * R) / Math.cos(degToRad(colatFrom)));
          return offM < roundingM + 1e-3 && flipped && Math.abs(s.distanceRunM - U * t) < 1e-6 * U * t;
        },
      ),
      { numRuns: 40 },
    );
  });

  it('the counterexample of a stop short of the pole (113 m from it, 1 s steps) is past it', () => {
    const colat = 89.9989852924649;
    const U = knToMps(30.739843391187684);
    const t = Math.ceil((1.05 * R * degToRad(90 - colat)) / U);
    const s = sail(straightShip(colat, 0, 0, 30.739843391187684), t, 1);
    expect(wrapDeg180(s.headingDeg)).toBeCloseTo(180, 9);
  });

  it('a ship on any steady heading within 70° of the pole passes it and sails away (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 100, max: 20_000, noNaN: true }),
        fc.double({ min: -70, max: 70, noNaN: true }),
        fc.boolean(),
        (fromPoleM, offDeg, south) => {
          const lat0 = (south ? -1 : 1) * (90 - radToDeg(fromPoleM / R));
          const heading = (south ? 180 : 0) + offDeg;
          const U = knToMps(60);
          // a rhumb line at offDeg from the meridian reaches the pole after fromPoleM / cos(offDeg)
          const t = (2.2 * fromPoleM) / Math.cos(degToRad(offDeg)) / U;
          const s = sail(straightShip(lat0, 30, heading, 60), Math.ceil(t), 0.5);
          return Math.abs(s.latDeg) < Math.abs(lat0);
        },
      ),
      { numRuns: 40 },
    );
  });
});
