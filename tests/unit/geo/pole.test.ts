import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  EARTH_RADIUS_M,
  headingRad,
  nearPole,
  offsetRad,
  polarOffsetRad,
  distanceRad,
} from '../../../src/geo/spherical';
import { degToRad, radToDeg, wrapRadPi } from '../../../src/units/units';

const R = EARTH_RADIUS_M;

describe('a move over a pole (polarOffsetRad)', () => {
  it('north along a meridian: lat = 180° − (lat0 + travelled angle), lng + 180°, heading + 180°', () => {
    const out = [0, 0, 0];
    const lat0 = 88.99;
    const travelledDeg = 3.5; // 2.49° past the pole
    polarOffsetRad(degToRad(lat0), degToRad(10), degToRad(travelledDeg) * R, 1, 0, out);
    expect(radToDeg(out[0])).toBeCloseTo(180 - (lat0 + travelledDeg), 10);
    expect(radToDeg(out[1])).toBeCloseTo(-170, 10);
    expect(radToDeg(out[2])).toBeCloseTo(180, 10);
  });

  it('south along a meridian: lat = −180° − (lat0 − travelled angle), lng + 180°, heading + 180°', () => {
    const out = [0, 0, 0];
    const lat0 = -89.5;
    const travelledDeg = 1.25;
    polarOffsetRad(degToRad(lat0), degToRad(-100), degToRad(travelledDeg) * R, -1, 0, out);
    expect(radToDeg(out[0])).toBeCloseTo(-180 - (lat0 - travelledDeg), 10);
    expect(radToDeg(out[1])).toBeCloseTo(80, 10);
    expect(Math.abs(radToDeg(out[2]))).toBeCloseTo(180, 10);
  });

  it('agrees with the closed-form offset, and its turn is the great circle’s (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -89.999, max: 89.999, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.double({ min: 1, max: 2e6, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        (latDeg, lngDeg, d, hDeg) => {
          const lat = degToRad(latDeg);
          const lng = degToRad(lngDeg);
          const h = degToRad(hDeg);
          const p = [0, 0, 0];
          polarOffsetRad(lat, lng, d, Math.cos(h), Math.sin(h), p);
          // the distance is the one asked for, and the start lies straight behind the end
          if (Math.abs(distanceRad(lat, lng, p[0], p[1]) - d) > 1e-6 * Math.max(1, d)) return false;
          const back = headingRad(p[0], p[1], lat, lng);
          if (Math.abs(wrapRadPi(back + Math.PI - (h + p[2]))) > 1e-6) return false;
          if (nearPole(lat, d)) return true; // there the closed form is the one that fails
          const q = [0, 0];
          offsetRad(lat, lng, d, Math.cos(h), Math.sin(h), q);
          // within a millimetre (the closed form's asin loses digits near ±90°)
          return Math.abs(p[0] - q[0]) < 1e-10 && Math.abs(wrapRadPi(p[1] - q[1])) * Math.cos(lat) < 1e-10;
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('offsetRad goes on over the pole from a point on it (a step that landed there)', () => {
    // A step that ends within a few centimetres of the pole rounds onto it; the next one must
    // carry on down the far meridian, not bounce back down the near one.
    const out = [0, 0];
    offsetRad(Math.PI / 2, degToRad(45), 30, 1, 0, out);
    expect(radToDeg(out[1])).toBeCloseTo(-135, 9);
    expect(radToDeg(out[0])).toBeCloseTo(90 - radToDeg(30 / R), 9);
  });
});
