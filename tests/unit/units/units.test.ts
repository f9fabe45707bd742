import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  degPerSToDegPerMin,
  degToRad,
  knToKmh,
  knToMps,
  metresToNm,
  minToH,
  mpsToKn,
  radToDeg,
  revPerSToRpm,
  sToMin,
  wrapDeg180,
  wrapDeg360,
  wrapRad2Pi,
  wrapRadPi,
} from '../../../src/units/units';

describe('units', () => {
  it('converts knots exactly (1 kn = 1852/3600 m/s)', () => {
    expect(knToMps(15.5)).toBeCloseTo((15.5 * 1852) / 3600, 12);
    expect(mpsToKn(knToMps(7.3))).toBeCloseTo(7.3, 12);
    expect(degToRad(180)).toBe(Math.PI);
    expect(radToDeg(Math.PI / 2)).toBeCloseTo(90, 12);
  });

  it('gives per-second rates per minute: rate of turn in °/min, propeller revs in rpm', () => {
    // A standard-rate turn (3 °/s) is 180 °/min: 360° in two minutes.
    expect(degPerSToDegPerMin(3)).toBe(180);
    expect(degPerSToDegPerMin(-0.25)).toBe(-15);
    // 1 rev/s is 60 rpm; 1.5 rev/s is 90 rpm.
    expect(revPerSToRpm(1)).toBe(60);
    expect(revPerSToRpm(1.5)).toBe(90);
    // the same figure as before the converter, to the bit (goldens and NMEA stay byte-identical)
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(degPerSToDegPerMin(x), x * 60)));
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(revPerSToRpm(x), x * 60)));
  });

  it('gives seconds in minutes and knots in km/h, to the bit as the call sites had them', () => {
    // a TCPA of 90 s is 1.5 min; 6 min is 360 s
    expect(sToMin(90)).toBe(1.5);
    expect(sToMin(360)).toBe(6);
    // 10 kn is 18.52 km/h (1 NM = 1852 m)
    expect(knToKmh(10)).toBe(18.52);
    expect(knToKmh(1)).toBe(1.852);
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(sToMin(x), x / 60)));
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(knToKmh(x), x * 1.852)));
  });

  it('gives minutes in hours, metres in nautical miles and knots in m/s, to the bit as the call sites had them', () => {
    // 6 min is a tenth of an hour; 926 m is half a nautical mile
    expect(minToH(6)).toBe(0.1);
    expect(metresToNm(926)).toBe(0.5);
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(minToH(x), x / 60)));
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(metresToNm(x), x / 1852)));
    fc.assert(fc.property(fc.double({ noNaN: true }), (x) => Object.is(knToMps(x), x * (1852 / 3600))));
  });

  it('wraps degrees into [0,360) and (−180,180]', () => {
    expect(wrapDeg360(360)).toBe(0);
    expect(wrapDeg360(-1)).toBe(359);
    expect(wrapDeg360(-1e-15)).toBeLessThan(360);
    expect(wrapDeg180(180)).toBe(180);
    expect(wrapDeg180(-180)).toBe(180);
    expect(wrapDeg180(190)).toBe(-170);
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (a) => {
        const w = wrapDeg360(a);
        const h = wrapDeg180(a);
        const r = wrapRad2Pi(a);
        const p = wrapRadPi(a);
        return (
          w >= 0 &&
          w < 360 &&
          h > -180 &&
          h <= 180 &&
          r >= 0 &&
          r < 2 * Math.PI &&
          p > -Math.PI &&
          p <= Math.PI
        );
      }),
    );
  });
});
