/** The one headway definition (src/sim/trials/track.ts headwayMps): u = U·cos β. */
import { describe, expect, it } from 'vitest';
import { headwayMps } from '../../../../src/sim/trials/index';

describe('headway', () => {
  it('is the speed along the heading: all of it with no drift, half at β = 60°, none at 90°, negative astern', () => {
    expect(headwayMps(7.5, 0)).toBe(7.5);
    expect(headwayMps(8, Math.PI / 3)).toBeCloseTo(4, 12);
    expect(headwayMps(8, Math.PI / 2)).toBeCloseTo(0, 12);
    expect(headwayMps(3, Math.PI)).toBeCloseTo(-3, 12);
    expect(headwayMps(5, -0.2)).toBe(headwayMps(5, 0.2));
  });
});
