/**
 * The Trail's typed storage against the object-per-point Trail it replaced (referenceTrail.ts):
 * for any track — random courses and step lengths (below the 0.5 m floor, beyond the 2 km
 * segment), across the antimeridian, small bounds so thinning happens often, moves by 360° — the
 * same change is reported at every push and the same points are held, bit for bit.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';

import { sphericalGeodesy as geo } from '../../../src/geo/spherical';
import { Trail } from '../../../src/map/trail';
import { ReferenceTrail } from './referenceTrail';

const step = fc.record({
  distM: fc.oneof(
    fc.double({ min: 0, max: 0.6, noNaN: true }),
    fc.double({ min: 0, max: 3000, noNaN: true }),
  ),
  turnDeg: fc.oneof(fc.constant(0), fc.double({ min: -4, max: 4, noNaN: true })),
  /** Course given to push, or derived by the trail from the motion. */
  giveCourse: fc.boolean(),
  /** Now and then (one step in 20) the view jumps: moveNear to this longitude. */
  jumpLngDeg: fc.oneof(
    { arbitrary: fc.constant(null), weight: 19 },
    { arbitrary: fc.double({ min: -720, max: 720, noNaN: true }), weight: 1 },
  ),
});

describe('Trail storage (Float64Array) vs the object-per-point Trail', () => {
  it('same changes and the same points, bit for bit, for any track', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -70, max: 70, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.integer({ min: 8, max: 60 }),
        fc.option(fc.double({ min: -360, max: 360, noNaN: true })),
        fc.array(step, { minLength: 100, maxLength: 400, size: 'max' }),
        (lat0, lng0, maxVertices, nearLngDeg, steps) => {
          const opts = { maxVertices, ...(nearLngDeg === null ? {} : { nearLngDeg }) };
          const t = new Trail(opts);
          const ref = new ReferenceTrail(opts);
          let p = { lat: lat0, lng: lng0 };
          let course = 90;
          for (const s of steps) {
            course = (course + s.turnDeg + 360) % 360;
            p = geo.computeOffset(p, s.distM, course);
            const c = s.giveCourse ? course : undefined;
            expect(t.push(p.lat, p.lng, c)).toBe(ref.push(p.lat, p.lng, c));
            if (s.jumpLngDeg !== null) expect(t.moveNear(s.jumpLngDeg)).toBe(ref.moveNear(s.jumpLngDeg));
            expect(t.length).toBe(ref.length);
          }
          expect(t.toArray()).toEqual(ref.points.map((q) => ({ lat: q.lat, lng: q.lng })));
          const last = t.lastPoint();
          expect(last && { lat: last.lat, lng: last.lng }).toEqual(ref.points.at(-1) ?? null);
        },
      ),
      { numRuns: 100, endOnFailure: true },
    );
  });

  it('a circle turned for hours: the same path at every thinning, storage never past the bound', () => {
    const t = new Trail({ maxVertices: 500 });
    const ref = new ReferenceTrail({ maxVertices: 500 });
    const c = { lat: 10, lng: 179.99 };
    let rebuilds = 0;
    for (let a = 0; a <= 360 * 12; a += 0.2) {
      const p = geo.computeOffset(c, 800, a);
      const change = t.push(p.lat, p.lng, (a + 90) % 360);
      expect(change).toBe(ref.push(p.lat, p.lng, (a + 90) % 360));
      if (change === 'rebuild') {
        rebuilds++;
        for (let i = 0; i < t.length; i++) {
          expect(t.latDegAt(i)).toBe(ref.points[i].lat);
          expect(t.lngDegAt(i)).toBe(ref.points[i].lng);
        }
      }
      expect(t.capacity).toBeLessThanOrEqual(501);
    }
    expect(rebuilds).toBeGreaterThan(3);
    expect(t.capacity).toBe(501);
  });
});
