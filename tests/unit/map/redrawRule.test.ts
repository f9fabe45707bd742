import { describe, expect, it } from 'vitest';
import {
  REDRAW_MIN_PX,
  REDRAW_NOW_PX,
  SUBPIXEL_REDRAW_MS,
  redrawMinPx,
  screenMovePx,
} from '../../../src/map/redrawRule';
import { metresPerPixel } from '../../../src/map/hull';

describe('redrawRule', () => {
  it('draws a pixel at once, a quarter pixel only after SUBPIXEL_REDRAW_MS, and a never-drawn thing at any quarter pixel', () => {
    expect(redrawMinPx(0)).toBe(REDRAW_NOW_PX);
    expect(redrawMinPx(SUBPIXEL_REDRAW_MS - 1)).toBe(REDRAW_NOW_PX);
    expect(redrawMinPx(SUBPIXEL_REDRAW_MS)).toBe(REDRAW_MIN_PX);
    expect(redrawMinPx(Infinity)).toBe(REDRAW_MIN_PX);
  });

  it('measures a move in screen pixels at the zoom: the same metres are twice the pixels one zoom in', () => {
    const a = { lat: 20, lng: 89.5 };
    const mpp = metresPerPixel(20, 11);
    const cos = Math.cos((20 * Math.PI) / 180);
    // 3 px north and 2 px east at zoom 11 (a metre of latitude ≈ 1/111 320°; of longitude 1/(111 320 cos φ)).
    const north3 = { lat: 20 + (3 * mpp) / 111_320, lng: 89.5 };
    const east2 = { lat: 20, lng: 89.5 + (2 * mpp) / (111_320 * cos) };
    expect(screenMovePx(a, north3, 11)).toBeCloseTo(3, 2);
    expect(screenMovePx(a, east2, 11)).toBeCloseTo(2, 2);
    expect(screenMovePx(a, east2, 12)).toBeCloseTo(4, 2);
    expect(screenMovePx(a, { lat: north3.lat, lng: east2.lng }, 11)).toBeCloseTo(3, 2); // the larger of x and y
    expect(screenMovePx(a, a, 15)).toBe(0);
  });
});
