/**
 * A recorded ship in a real World: at every fix time it is at the fix (within centimetres to a
 * metre, from the knots inside steps), on the reported heading, with the track's speed; it waits
 * before its first fix and stops after its last; a current does not move it off its track.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { sphericalGeodesy } from '../../../../src/geo/spherical';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { RecordedTrackModel, type TrackFix } from '../../../../src/sim/models/recordedTrack';
import { degToRad, radToDeg, wrapDeg180 } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world/world';

function worldWith(fixes: TrackFix[], env?: ConstructorParameters<typeof World>[0]) {
  const w = new World({ dtS: 0.05, ...env });
  w.addShip({
    name: 'REC',
    role: 'traffic',
    model: new RecordedTrackModel(fixes, 100),
    lengthM: 100,
    breadthM: 16,
    start: { latRad: fixes[0].latRad, lngRad: fixes[0].lngRad, headingRad: 0 },
    rudder: { rateRadPerS: 0.05, maxRad: 0.6 },
  });
  return w;
}

const fixAt = (tS: number, latDeg: number, lngDeg: number, headingDeg = NaN): TrackFix => ({
  tS,
  latRad: degToRad(latDeg),
  lngRad: degToRad(lngDeg),
  headingRad: degToRad(headingDeg),
});

/** Steps the world to `tS` (a whole number of steps) and returns ship 0's snapshot. */
function at(w: World, tS: number) {
  while (w.tS < tS - 1e-9) w.step();
  return w.shipSnapshot(0);
}

const errM = (s: { latDeg: number; lngDeg: number }, f: TrackFix) =>
  sphericalGeodesy.computeDistanceBetween(
    { lat: s.latDeg, lng: s.lngDeg },
    { lat: radToDeg(f.latRad), lng: radToDeg(f.lngRad) },
  );

describe('RecordedTrackModel in the World', () => {
  it('passes through every fix of a random track at its time (within |Δv|·dt/6; errors do not add up)', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.record({
            dt: fc.integer({ min: 10, max: 120 }), // s between reports
            // Up to 30 kn (15 m/s) over the shortest leg, turning up to 180° in it (≤ 18°/s).
            dN: fc.double({ min: -100, max: 100, noNaN: true }), // m
            dE: fc.double({ min: -100, max: 100, noNaN: true }),
            hdg: fc.double({ min: 0, max: 359.9, noNaN: true }),
          }),
          { minLength: 1, maxLength: 12 },
        ),
        fc.double({ min: -70, max: 70, noNaN: true }),
        fc.double({ min: -179, max: 179, noNaN: true }),
        (legs, lat0, lng0) => {
          const fixes = [fixAt(5, lat0, lng0, 10)];
          for (const l of legs) {
            const prev = fixes.at(-1)!;
            const p = sphericalGeodesy.computeOffset(
              { lat: radToDeg(prev.latRad), lng: radToDeg(prev.lngRad) },
              Math.hypot(l.dN, l.dE),
              radToDeg(Math.atan2(l.dE, l.dN)),
            );
            fixes.push(fixAt(prev.tS + l.dt, p.lat, p.lng, l.hdg));
          }
          const w = worldWith(fixes);
          // Waits at the first fix until its time.
          const before = at(w, 4);
          expect(errM(before, fixes[0])).toBeLessThan(1e-6);
          expect(before.speedKn).toBe(0);
          for (const f of fixes) {
            const s = at(w, f.tS);
            // ≤ |Δv|·dt/6 at each fix: |Δv| ≤ 2·15 m/s → 0.25 m; heading ≤ 2·18°/s·dt/6 = 0.3°.
            expect(errM(s, f)).toBeLessThan(0.25);
            expect(Math.abs(wrapDeg180(s.headingDeg - radToDeg(f.headingRad)))).toBeLessThan(0.3);
          }
          const last = fixes.at(-1)!;
          expect(errM(at(w, last.tS + 30), last)).toBeLessThan(0.01); // stopped there (the pull settles)
        },
      ),
      { numRuns: 40 },
    );
  });

  it('fixes between step boundaries: within |Δv|·dt per fix; speed and course of the leg in between', () => {
    // 10 kn east for 60.03 s, then 10 kn north: the knot falls inside a step.
    const v = (10 * 1852) / 3600;
    const a = fixAt(0, 50, 0, 90);
    const bPos = sphericalGeodesy.computeOffset({ lat: 50, lng: 0 }, v * 60.03, 90);
    const b = fixAt(60.03, bPos.lat, bPos.lng, 0);
    const cPos = sphericalGeodesy.computeOffset(bPos, v * 60, 0);
    const c = fixAt(120.03, cPos.lat, cPos.lng, 0);
    const w = worldWith([a, b, c]);
    const mid = at(w, 30);
    expect(mid.speedKn).toBeCloseTo(10, 3);
    expect(mid.courseDeg).toBeCloseTo(90, 1);
    const end = at(w, 120.05);
    expect(errM(end, c)).toBeLessThan(v * 0.05 * 2);
  });

  it('a current does not move it off its track', () => {
    const a = fixAt(0, 10, 10, 0);
    const bPos = sphericalGeodesy.computeOffset({ lat: 10, lng: 10 }, 600, 0);
    const b = fixAt(100, bPos.lat, bPos.lng, 0);
    const w = worldWith([a, b], {
      environment: { current: new UniformCurrent(degToRad(90), 1.5) },
    });
    const s = at(w, 100);
    expect(errM(s, b)).toBeLessThan(0.05);
    // Over the ground: 6 m/s north, whatever the current.
    expect(w.shipSnapshot(0).sogKn).toBeCloseTo((6 * 3600) / 1852, 3);
  });
});
