import { describe, expect, it } from 'vitest';
import { frameOfShips } from '../../../src/sim/frame/frameRecord';
import {
  EnvironmentArrows,
  currentLengthPx,
  environmentArrowPaths,
  windLengthPx,
  type ArrowKind,
} from '../../../src/map/environmentArrows';
import { metresPerPixel } from '../../../src/map/hull';
import { sphericalGeodesy } from '../../../src/geo/spherical';
import type { LatLngDeg } from '../../../src/geo/geodesy';
import type { ShipSnapshot } from '../../../src/sim/ship';

const ship = (over: Partial<ShipSnapshot> = {}): ShipSnapshot =>
  ({ index: 0, latDeg: 52, lngDeg: 4, ...over }) as ShipSnapshot;
const computeDistanceBetween = (a: LatLngDeg, b: LatLngDeg) => sphericalGeodesy.computeDistanceBetween(a, b);
const computeHeading = (a: LatLngDeg, b: LatLngDeg) => sphericalGeodesy.computeHeading(a, b);
const angle = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

describe('wind and current arrows', () => {
  it('none without an environment in the snapshot, or in still water and air', () => {
    expect(environmentArrowPaths(ship(), 12)).toEqual({ wind: null, current: null });
    expect(
      environmentArrowPaths(ship({ windKn: 0, windFromDeg: 0, currentKn: 0, currentToDeg: 0 }), 12),
    ).toEqual({ wind: null, current: null });
  });

  it('current: from the ship toward the set, its length in pixels at this zoom', () => {
    const s = ship({ currentKn: 1.5, currentToDeg: 120, windKn: 0, windFromDeg: 0 });
    const p = environmentArrowPaths(s, 13).current!;
    expect(p).toHaveLength(5);
    expect(p[0]).toEqual({ lat: 52, lng: 4 });
    expect(angle(computeHeading(p[0], p[1]), 120)).toBeLessThan(1e-6);
    const mpp = metresPerPixel(52, 13);
    expect(computeDistanceBetween(p[0], p[1]) / mpp).toBeCloseTo(currentLengthPx(1.5), 6);
    // The head's barbs lie behind the tip, one each side.
    const back = computeHeading(p[1], p[2]);
    const back2 = computeHeading(p[3], p[4]);
    expect(angle(back, 300) + angle(back2, 300)).toBeCloseTo(56, 4);
    // Zoomed in one level: half the metres, the same pixels.
    const q = environmentArrowPaths(s, 14).current!;
    expect(computeDistanceBetween(q[0], q[1])).toBeCloseTo(computeDistanceBetween(p[0], p[1]) / 2, 6);
  });

  it('wind: points downwind, its head upwind of the ship, longer for a stronger wind', () => {
    const s = ship({ windKn: 25, windFromDeg: 270, currentKn: 0, currentToDeg: 0 });
    const w = environmentArrowPaths(s, 13).wind!;
    expect(angle(computeHeading(w[0], w[1]), 90)).toBeLessThan(1e-3);
    // The tip is west of the ship (upwind), the tail further west.
    expect(w[1].lng).toBeLessThan(4);
    expect(w[0].lng).toBeLessThan(w[1].lng);
    expect(windLengthPx(30)).toBeGreaterThan(windLengthPx(10));
    expect(windLengthPx(80)).toBe(windLengthPx(50));
  });

  it('the provider is told each frame and on zoom; clear hides both', () => {
    const drawn: Record<ArrowKind, readonly LatLngDeg[] | null> = { wind: null, current: null };
    let zoom = 12;
    const a = new EnvironmentArrows({ zoom: () => zoom, setArrow: (k, p) => (drawn[k] = p) });
    a.update(frameOfShips([ship({ windKn: 10, windFromDeg: 0, currentKn: 1, currentToDeg: 0 })]));
    const first = drawn.current!;
    zoom = 13;
    a.redraw();
    expect(computeDistanceBetween(drawn.current![0], drawn.current![1])).toBeCloseTo(
      computeDistanceBetween(first[0], first[1]) / 2,
      6,
    );
    a.clear();
    expect(drawn).toEqual({ wind: null, current: null });
  });
});
