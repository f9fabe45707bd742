/** The LandIndex-backed coastline the search uses, and the picture filled from the kinematics columns. */
import { describe, expect, it } from 'vitest';

import { LookoutPicture, landIndexCoastline } from '../../../../src/sim/avoidance';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { LandIndex } from '../../../../src/sim/traffic/landIndex';
import { degToRad } from '../../../../src/units/units';

describe('landIndexCoastline', () => {
  // an island 0.1° square (about 11 km) centred at 0.2° N, 0° E
  const island = new LandIndex([
    [
      [
        [-0.05, 0.15],
        [0.05, 0.15],
        [0.05, 0.25],
        [-0.05, 0.25],
        [-0.05, 0.15],
      ],
    ],
  ]);
  const coast = landIndexCoastline(island, 100);
  const r = degToRad;

  it('a run into the island meets land; one beside it, or stopping short, does not', () => {
    expect(coast.segmentMeetsLand(0, 0, r(0.2), 0)).toBe(true);
    expect(coast.segmentMeetsLand(0, r(0.1), r(0.3), r(0.1))).toBe(false);
    expect(coast.segmentMeetsLand(0, 0, r(0.14), 0)).toBe(false);
    // across a corner: both ends at sea, the middle on land
    expect(coast.segmentMeetsLand(r(0.1), r(-0.1), r(0.3), r(0.1))).toBe(true);
  });

  it('refuses a probe step that cannot work', () => {
    expect(() => landIndexCoastline(island, 0)).toThrow(RangeError);
  });
});

describe('LookoutPicture.fill', () => {
  it('relative positions (north/east, m) and velocities of the listed targets; the own ship skipped', () => {
    const k = new ShipKinematics();
    k.resize(3);
    k.set(0, { latRad: 0, lngRad: 0, vNorth: 5, vEast: 0, headingRad: 0, lengthM: 100, breadthM: 20 });
    k.set(1, {
      latRad: 1000 / 6378137,
      lngRad: 0,
      vNorth: -5,
      vEast: 0,
      headingRad: Math.PI,
      lengthM: 100,
      breadthM: 20,
    });
    k.set(2, {
      latRad: 0,
      lngRad: 500 / 6378137,
      vNorth: 0,
      vEast: 3,
      headingRad: Math.PI / 2,
      lengthM: 100,
      breadthM: 20,
    });
    const pic = new LookoutPicture();
    pic.fill(0, k, Int32Array.of(0, 2, 1), 3);
    expect(pic.count).toBe(2);
    expect(Array.from(pic.ship.subarray(0, 2))).toEqual([2, 1]);
    expect(pic.relNorth[0]).toBeCloseTo(0, 9);
    expect(pic.relEast[0]).toBeCloseTo(500, 6);
    expect(pic.relNorth[1]).toBeCloseTo(1000, 6);
    expect(pic.vNorth[1]).toBe(-5);
    expect(pic.ownVNorth).toBe(5);
    expect(pic.indexOf(1)).toBe(1);
    expect(pic.indexOf(7)).toBe(-1);
  });
});
