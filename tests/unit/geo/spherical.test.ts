import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  EARTH_RADIUS_M,
  offsetAllRad,
  offsetRad,
  sphericalGeodesy as g,
  wrapLngDeg,
} from '../../../src/geo/spherical';

const latLng = fc.record({
  lat: fc.double({ min: -85, max: 85, noNaN: true }),
  lng: fc.double({ min: -180, max: 180, noNaN: true }),
});

describe('spherical geodesy (Google geometry formulas, R = 6 378 137 m)', () => {
  it('uses Google’s radius', () => expect(EARTH_RADIUS_M).toBe(6378137));

  it('known values: a quarter of the equator, a degree of meridian', () => {
    const q = g.computeDistanceBetween({ lat: 0, lng: 0 }, { lat: 0, lng: 90 });
    expect(q).toBeCloseTo((Math.PI / 2) * 6378137, 6);
    const m = g.computeDistanceBetween({ lat: 10, lng: 20 }, { lat: 11, lng: 20 });
    expect(m).toBeCloseTo((Math.PI / 180) * 6378137, 6);
    expect(g.computeHeading({ lat: 0, lng: 0 }, { lat: 0, lng: 1 })).toBeCloseTo(90, 12);
    expect(g.computeHeading({ lat: 0, lng: 0 }, { lat: -1, lng: 0 })).toBe(-180); // [−180, 180) as Google
    const o = g.computeOffset({ lat: 0, lng: 0 }, (Math.PI / 180) * 6378137, 0);
    expect(o.lat).toBeCloseTo(1, 12);
    expect(o.lng).toBeCloseTo(0, 12);
  });

  it('crosses the antimeridian and keeps longitude in (−180, 180]', () => {
    const p = g.computeOffset({ lat: 10, lng: 179.999 }, 1000, 90);
    expect(p.lng).toBeLessThan(-179.99);
    expect(p.lng).toBeGreaterThan(-180);
    const q = g.computeOffset({ lat: -10, lng: -179.999 }, 1000, 270);
    expect(q.lng).toBeGreaterThan(179.99);
    expect(q.lng).toBeLessThanOrEqual(180);
    expect(wrapLngDeg(-180)).toBe(180);
    expect(wrapLngDeg(540)).toBe(180);
    expect(wrapLngDeg(-190)).toBeCloseTo(170, 12);
  });

  it('offset then distance returns the distance, and heading returns the heading (property)', () => {
    fc.assert(
      fc.property(
        latLng,
        fc.double({ min: 1, max: 500_000, noNaN: true }),
        fc.double({ min: -180, max: 179.99, noNaN: true }),
        (p, d, h) => {
          const q = g.computeOffset(p, d, h);
          const dd = g.computeDistanceBetween(p, q);
          if (Math.abs(dd - d) > 1e-6 * Math.max(1, d)) return false;
          if (q.lng <= -180 || q.lng > 180) return false;
          const hh = g.computeHeading(p, q);
          const diff = Math.abs(((hh - h + 540) % 360) - 180);
          return diff < 1e-5; // heading of a 1 m offset is good to ~1e-6°
        },
      ),
      { numRuns: 500 },
    );
  });

  it('offsetAllRad moves every point exactly as offsetRad does, bit for bit (property)', () => {
    const step = fc.record({
      lat: fc.double({ min: -Math.PI / 2, max: Math.PI / 2, noNaN: true }),
      lng: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      dN: fc.oneof(
        fc.double({ min: -50, max: 50, noNaN: true }),
        fc.constant(0),
        fc.double({ min: -3e6, max: 3e6, noNaN: true }),
      ),
      dE: fc.oneof(
        fc.double({ min: -50, max: 50, noNaN: true }),
        fc.constant(0),
        fc.double({ min: -3e6, max: 3e6, noNaN: true }),
      ),
    });
    fc.assert(
      fc.property(fc.array(step, { minLength: 1, maxLength: 20 }), (pts) => {
        const n = pts.length;
        const lat = Float64Array.from(pts, (p) => p.lat);
        const lng = Float64Array.from(pts, (p) => p.lng);
        const run = new Float64Array(n).fill(7);
        offsetAllRad(
          n,
          lat,
          lng,
          Float64Array.from(pts, (p) => p.dN),
          Float64Array.from(pts, (p) => p.dE),
          run,
          new Float64Array(n),
        );
        const out = [0, 0];
        return pts.every((p, i) => {
          const d = Math.sqrt(p.dN * p.dN + p.dE * p.dE);
          if (d > 0) offsetRad(p.lat, p.lng, d, p.dN / d, p.dE / d, out);
          else [out[0], out[1]] = [p.lat, p.lng];
          return Object.is(lat[i], out[0]) && Object.is(lng[i], out[1]) && Object.is(run[i], 7 + d);
        });
      }),
      { numRuns: 300 },
    );
  });
});
