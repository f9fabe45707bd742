import { describe, expect, it } from 'vitest';

import { NomotoModel } from '../../../src/sim/models/nomoto';
import { World } from '../../../src/sim/world/world';
import { poleGapAfter, Trail, type TrailChange, type TrailPath } from '../../../src/map/trail';
import { degToRad, knToMps } from '../../../src/units/units';

/** A world with one fast ship going straight from (latDeg, lngDeg) on headingDeg. */
function world(latDeg: number, lngDeg: number, headingDeg: number): World {
  const w = new World({ dtS: 0.5 });
  w.addShip({
    name: 'Fast',
    model: new NomotoModel({ kPrime: 1.4, tPrime: 2.9, lengthM: 100, speedMps: knToMps(60) }),
    lengthM: 100,
    breadthM: 20,
    start: { latRad: degToRad(latDeg), lngRad: degToRad(lngDeg), headingRad: degToRad(headingDeg) },
    rudder: { rateRadPerS: degToRad(2.3), maxRad: degToRad(35) },
    rudderCommands: [],
  });
  return w;
}

/** The trail of a run, one push every `everyS` (as the map's frames would), and what the pushes returned. */
function trailOf(w: World, durationS: number, everyS: number, trail = new Trail()) {
  const changes: TrailChange[] = [];
  for (let t = 0; t <= durationS; t += everyS) {
    const s = w.shipSnapshot(0);
    changes.push(trail.push(s.latDeg, s.lngDeg, s.courseDeg));
    w.steps(Math.round(everyS / 0.5));
  }
  return { trail, changes };
}

/** The segments a drawer draws (gaps left out), as [from, to] indices. */
function drawnSegments(p: TrailPath): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < p.length; i++) if (!poleGapAfter(p, i)) out.push([i, i + 1]);
  return out;
}

describe('a trail over a pole', () => {
  it('goes up to the north pole on her meridian and down the far one, with no line along the pole', () => {
    const { trail, changes } = trailOf(world(89.5, 10, 0), 6000, 10);
    const onPole = [...Array(trail.length).keys()].filter((i) => trail.latDegAt(i) === 90);
    expect(onPole.length).toBe(2);
    const [a, b] = onPole;
    expect(b).toBe(a + 1);
    expect(poleGapAfter(trail, a)).toBe(true);
    expect(trail.lngDegAt(a)).toBeCloseTo(10, 9);
    expect(Math.abs(trail.lngDegAt(b) - 10)).toBeCloseTo(180, 9);
    expect(changes).toContain('rebuild');
    // every drawn segment stays on one meridian: none runs across the map
    for (const [i, j] of drawnSegments(trail))
      expect(Math.abs(trail.lngDegAt(j) - trail.lngDegAt(i))).toBeLessThan(1e-6);
    // past the pole the trail comes back down
    expect(trail.latDegAt(trail.length - 1)).toBeLessThan(89.5);
  });

  it('over the south pole the same, the pole vertices at −90°', () => {
    const { trail } = trailOf(world(-89.7, -100, 180), 4000, 5);
    const onPole = [...Array(trail.length).keys()].filter((i) => trail.latDegAt(i) === -90);
    expect(onPole.length).toBe(2);
    expect(poleGapAfter(trail, onPole[0])).toBe(true);
    expect(Math.abs(trail.lngDegAt(onPole[1]) - trail.lngDegAt(onPole[0]))).toBeCloseTo(180, 9);
    for (const [i, j] of drawnSegments(trail))
      expect(Math.abs(trail.lngDegAt(j) - trail.lngDegAt(i))).toBeLessThan(1e-6);
  });

  it('thinning keeps both pole vertices (the gap stays a gap)', () => {
    // a short bound and a vertex every push (max segment 1 m): thinning runs many times after the pole
    const trail = new Trail({ maxVertices: 16, maxSegmentM: 1 });
    trailOf(world(89.9, 45, 0), 3000, 10, trail);
    const onPole = [...Array(trail.length).keys()].filter((i) => trail.latDegAt(i) === 90);
    expect(onPole.length).toBe(2);
    expect(onPole[1]).toBe(onPole[0] + 1);
    for (const [i, j] of drawnSegments(trail))
      expect(Math.abs(trail.lngDegAt(j) - trail.lngDegAt(i))).toBeLessThan(1e-6);
  });

  it('a track across the antimeridian is still one line (no gap)', () => {
    const { trail } = trailOf(world(10, 179.9, 90), 2000, 10);
    expect(trail.lngDegAt(trail.length - 1)).toBeGreaterThan(180);
    expect(drawnSegments(trail).length).toBe(trail.length - 1);
  });
});
