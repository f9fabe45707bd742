import { describe, expect, it } from 'vitest';

import { sphericalGeodesy as geo } from '../../../src/geo/spherical';
import { angleDiffDeg, Trail, unwrapLngDeg, type TrailChange } from '../../../src/map/trail';

const KN = 1852 / 3600;

describe('angle helpers', () => {
  it('angleDiffDeg is the signed smallest difference', () => {
    expect(angleDiffDeg(10, 350)).toBeCloseTo(20);
    expect(angleDiffDeg(350, 10)).toBeCloseTo(-20);
    expect(angleDiffDeg(180, 0)).toBeCloseTo(180);
    expect(angleDiffDeg(725, 0)).toBeCloseTo(5);
  });
  it('unwrapLngDeg puts a longitude within 180° of the reference', () => {
    expect(unwrapLngDeg(-179.9, 179.9)).toBeCloseTo(180.1);
    expect(unwrapLngDeg(179.9, -179.9)).toBeCloseTo(-180.1);
    expect(unwrapLngDeg(10, 370)).toBeCloseTo(370);
  });
});

describe('Trail decimation', () => {
  it('reports how the path changed: first point, new tail, moving tail, committed vertex, nothing', () => {
    const t = new Trail({ angleTolDeg: 1.5 });
    const changes: TrailChange[] = [];
    let p = { lat: 10, lng: 20 };
    changes.push(t.push(p.lat, p.lng, 0)); // start
    p = geo.computeOffset(p, 10, 0);
    changes.push(t.push(p.lat, p.lng, 0)); // tail appears
    p = geo.computeOffset(p, 10, 0);
    changes.push(t.push(p.lat, p.lng, 0)); // tail moves
    p = geo.computeOffset(p, 10, 5);
    changes.push(t.push(p.lat, p.lng, 5)); // course changed 5° > 1.5°: the tail becomes a vertex
    changes.push(t.push(p.lat, p.lng, 5)); // same place: nothing
    p = geo.computeOffset(p, 10, 5);
    changes.push(t.push(p.lat, p.lng, 5)); // a new tail
    expect(changes).toEqual(['append', 'append', 'tail', 'tail', 'none', 'append']);
    expect(t.length).toBe(3);
    expect(t.pointAt(2).lat).toBeCloseTo(p.lat, 12);
  });

  it('a straight run of ten hours stays small and the tail is the latest position', () => {
    const t = new Trail();
    let p = { lat: 22.2, lng: 91.8 };
    const v = 15.5 * KN;
    for (let s = 1; s <= 10 * 3600; s++) {
      p = geo.computeOffset(p, v, 45);
      t.push(p.lat, p.lng, 45);
    }
    // 287 km at a vertex per 2 km at most
    expect(t.length).toBeLessThanOrEqual(150);
    expect(t.length).toBeGreaterThan(100);
    const last = t.pointAt(t.length - 1);
    expect(geo.computeDistanceBetween(last, p)).toBeLessThan(1e-6);
  });

  function circle(radiusM: number, laps: number, stepDeg: number, t: Trail, onPush?: () => void) {
    const c = { lat: -33.9, lng: 151.3 };
    for (let a = 0; a <= 360 * laps; a += stepDeg) {
      const p = geo.computeOffset(c, radiusM, a);
      t.push(p.lat, p.lng, (a + 90) % 360);
      onPush?.();
    }
    return c;
  }

  it('a turning circle keeps its shape: vertices on the circle, chords within a few cm of it', () => {
    const t = new Trail({ angleTolDeg: 1.5 });
    const R = 1000;
    const c = circle(R, 1, 0.1, t);
    // ~1.5° per vertex
    expect(t.length).toBeGreaterThan(200);
    expect(t.length).toBeLessThan(260);
    let worst = 0;
    for (let i = 1; i < t.length; i++) {
      const a = t.pointAt(i - 1);
      const b = t.pointAt(i);
      expect(Math.abs(geo.computeDistanceBetween(c, b) - R)).toBeLessThan(1e-6);
      const mid = geo.computeOffset(a, geo.computeDistanceBetween(a, b) / 2, geo.computeHeading(a, b));
      worst = Math.max(worst, R - geo.computeDistanceBetween(c, mid));
    }
    // sagitta of a 1.6° chord on R = 1 km: R(1 − cos 0.8°) ≈ 0.1 m
    expect(worst).toBeLessThan(0.15);
  });

  it('stays bounded over hours of turning (older half thinned), keeps the start and the latest lap fine', () => {
    const cap = 1000;
    const t = new Trail({ maxVertices: cap });
    let max = 0;
    let rebuilds = 0;
    const c = { lat: 0, lng: 0 };
    let last: TrailChange = 'none';
    for (let a = 0; a <= 360 * 40; a += 0.2) {
      const p = geo.computeOffset(c, 800, a);
      last = t.push(p.lat, p.lng, (a + 90) % 360);
      if (last === 'rebuild') rebuilds++;
      max = Math.max(max, t.length);
    }
    expect(max).toBeLessThanOrEqual(cap + 1);
    expect(rebuilds).toBeGreaterThan(2);
    const first = t.pointAt(0);
    expect(geo.computeDistanceBetween(first, geo.computeOffset(c, 800, 0))).toBeLessThan(1e-6);
    // the newest 200 points are still 1.5°-spaced: every one on the circle, steps ≤ ~1.7° of arc
    for (let i = t.length - 200; i < t.length; i++) {
      const d = geo.computeDistanceBetween(t.pointAt(i - 1), t.pointAt(i));
      expect(d).toBeLessThan(800 * 1.7 * (Math.PI / 180));
    }
  });

  it('a track across the antimeridian has continuous longitudes', () => {
    const t = new Trail();
    let p = { lat: -16.5, lng: 179.95 };
    for (let i = 0; i < 200; i++) {
      p = geo.computeOffset(p, 50, 80 + i * 0.05);
      t.push(p.lat, p.lng, 80 + i * 0.05);
    }
    for (let i = 1; i < t.length; i++)
      expect(Math.abs(t.pointAt(i).lng - t.pointAt(i - 1).lng)).toBeLessThan(1);
    expect(t.pointAt(t.length - 1).lng).toBeGreaterThan(180);
  });

  it('moveNear: after the view jumps more than 180°, the trail moves by 360° to the view, shape kept', () => {
    const t = new Trail();
    let p = { lat: -16.5, lng: 179.95 };
    for (let i = 0; i < 200; i++) {
      p = geo.computeOffset(p, 50, 80 + i * 0.05);
      t.push(p.lat, p.lng, 80 + i * 0.05);
    }
    const before = t.toArray().map((q) => ({ lat: q.lat, lng: q.lng }));
    expect(before.at(-1)!.lng).toBeGreaterThan(180); // continuous east of the antimeridian
    // The view fitted to the ships in (−180, 180]: centred at −179.9, a 360° jump from the trail.
    expect(t.moveNear(-179.9)).toBe(true);
    t.toArray().forEach((q, i) => {
      expect(q.lat).toBe(before[i].lat);
      expect(q.lng).toBeCloseTo(before[i].lng - 360, 9);
    });
    expect(Math.abs(t.toArray().at(-1)!.lng - -179.9)).toBeLessThan(180);
    // Within 180° already: nothing moves (a pan of less than half the world).
    expect(t.moveNear(-100)).toBe(false);
    expect(t.toArray().at(-1)!.lng).toBeCloseTo(before.at(-1)!.lng - 360, 9);
    // Several turns of the world at once, and back: whole multiples of 360° (to rounding).
    expect(t.moveNear(900)).toBe(true);
    expect(t.pointAt(0).lng - before[0].lng).toBeCloseTo(720, 9);
    expect(t.moveNear(before.at(-1)!.lng)).toBe(true);
    t.toArray().forEach((q, i) => expect(q.lng).toBeCloseTo(before[i].lng, 9));
    // New points go on from the moved trail, continuously.
    t.moveNear(-179.9);
    const last = t.toArray().at(-1)!;
    p = geo.computeOffset(p, 3000, 90);
    t.push(p.lat, p.lng, 90);
    expect(Math.abs(t.toArray().at(-1)!.lng - last.lng)).toBeLessThan(0.1);
    expect(new Trail().moveNear(0)).toBe(false);
  });

  it('places the first point near a given longitude (the map centre)', () => {
    const t = new Trail({ nearLngDeg: 180 });
    t.push(10, -179.5, 0);
    expect(t.pointAt(0).lng).toBeCloseTo(180.5);
  });

  it('derives the course from the motion when none is given', () => {
    const t = new Trail({ angleTolDeg: 2 });
    let p = { lat: 0, lng: 0 };
    for (let i = 0; i < 20; i++) {
      p = geo.computeOffset(p, 5, 0);
      t.push(p.lat, p.lng);
    }
    expect(t.length).toBe(2);
    for (let i = 0; i < 20; i++) {
      p = geo.computeOffset(p, 5, 90);
      t.push(p.lat, p.lng);
    }
    expect(t.length).toBeGreaterThanOrEqual(3);
    expect(t.length).toBeLessThanOrEqual(4);
  });

  it('clear() empties the trail', () => {
    const t = new Trail();
    t.push(1, 2, 0);
    t.clear();
    expect(t.length).toBe(0);
    expect(t.push(1, 2, 0)).toBe('append');
  });
});
