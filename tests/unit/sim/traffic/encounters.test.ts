/**
 * The encounter monitor on real worlds: alarm timing from the thresholds (the check at which it
 * fires vs the closed form), once per pair with hysteresis, collision time on a reciprocal course
 * vs the closed form, and the search range.
 */
import { describe, expect, it } from 'vitest';

import { EARTH_RADIUS_M } from '../../../../src/geo/spherical';
import { NomotoModel } from '../../../../src/sim/models/nomoto';
import type { ShipSpec } from '../../../../src/sim/ship';
import { EncounterMonitor, CLEAR_FACTOR } from '../../../../src/sim/traffic/encounters';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { degToRad, knToMps } from '../../../../src/units/units';
import { World } from '../../../../src/sim/world/world';

const LAT0 = degToRad(6);
const LNG0 = degToRad(109);

function straight(
  name: string,
  latRad: number,
  lngRad: number,
  headingDeg: number,
  kn: number,
  L: number,
  B: number,
): ShipSpec {
  return {
    name,
    model: new NomotoModel({ kPrime: 2, tPrime: 2, lengthM: L, speedMps: knToMps(kn) }),
    lengthM: L,
    breadthM: B,
    start: { latRad, lngRad, headingRad: degToRad(headingDeg) },
    rudder: { rateRadPerS: degToRad(2.5), maxRad: degToRad(35) },
    rudderCommands: [],
  };
}

/** Two ships on reciprocal north/south courses along meridians, `gapM` apart, B `offsetM` east. */
function reciprocal(gapM: number, offsetM: number, dtS = 0.05) {
  const U1 = knToMps(12);
  const U2 = knToMps(14);
  const world = new World({ dtS });
  const latB = LAT0 + gapM / EARTH_RADIUS_M;
  world.addShip(straight('A', LAT0, LNG0, 0, 12, 200, 32));
  world.addShip(straight('B', latB, LNG0 + offsetM / (EARTH_RADIUS_M * Math.cos(LAT0)), 180, 14, 160, 26));
  return { world, U1, U2 };
}

function run(world: World, mon: EncounterMonitor, untilS: number) {
  mon.afterStep(world);
  const n = Math.round(untilS / world.dtS);
  for (let k = 0; k < n; k++) {
    world.step();
    mon.afterStep(world);
  }
  return mon.log;
}

describe('cpa_alarm timing and hysteresis', () => {
  it('fires at the first check after TCPA falls to tcpaAlarmS (closed form), once', () => {
    const gap = 20000;
    const { world, U1, U2 } = reciprocal(gap, 500);
    const mon = new EncounterMonitor({ cpaAlarmM: 1852, tcpaAlarmS: 720 });
    // TCPA(t) = gap/(U1+U2) − t along the meridians: ≤ 720 s from t* on; checks every 1 s
    const tStar = gap / (U1 + U2) - 720;
    expect(tStar % 1).toBeGreaterThan(0.05); // not on a check boundary
    expect(tStar % 1).toBeLessThan(0.95);
    const log = run(world, mon, 2 * (gap / (U1 + U2)));
    const alarms = log.filter((e) => e.kind === 'cpa_alarm');
    expect(alarms).toHaveLength(1);
    expect(alarms[0].tS).toBeCloseTo(Math.ceil(tStar), 9);
    expect(alarms[0].tcpaS).toBeLessThanOrEqual(720);
    expect(alarms[0].tcpaS).toBeGreaterThan(719);
    expect(alarms[0].cpaM).toBeCloseTo(500, 0);
    expect(alarms[0].encounter).toBe('head-on');
    expect([alarms[0].ship, alarms[0].other]).toEqual([0, 1]);
    expect(log.filter((e) => e.kind === 'collision')).toHaveLength(0);
  });

  it('no alarm when the CPA stays above the threshold', () => {
    const { world } = reciprocal(20000, 2000);
    const mon = new EncounterMonitor();
    expect(run(world, mon, 2000).filter((e) => e.kind === 'cpa_alarm')).toHaveLength(0);
  });

  it('an alarm clears only beyond the 10 % band, then may fire again', () => {
    const kin = new ShipKinematics();
    kin.resize(2);
    const U = 6;
    const at = (cpaM: number) => {
      // A still; B 4 km north, `cpaM` east, closing south at U: TCPA 666.7 s, CPA = cpaM
      kin.set(0, {
        latRad: LAT0,
        lngRad: LNG0,
        vNorth: 0,
        vEast: 0,
        headingRad: 0,
        lengthM: 100,
        breadthM: 16,
      });
      kin.set(1, {
        latRad: LAT0 + 4000 / EARTH_RADIUS_M,
        lngRad: LNG0 + cpaM / (EARTH_RADIUS_M * Math.cos(LAT0 + 2000 / EARTH_RADIUS_M)),
        vNorth: -U,
        vEast: 0,
        headingRad: Math.PI,
        lengthM: 100,
        breadthM: 16,
        own: false,
      });
    };
    const mon = new EncounterMonitor({ cpaAlarmM: 1852, tcpaAlarmS: 720 });
    const alarmsAt = (cpaM: number, t: number) => {
      at(cpaM);
      return mon.check(kin, t).filter((e) => e.kind === 'cpa_alarm').length;
    };
    expect(alarmsAt(1800, 0)).toBe(1);
    expect(alarmsAt(1800, 1)).toBe(0); // still active
    expect(alarmsAt(1852 * CLEAR_FACTOR - 10, 2)).toBe(0); // inside the band: not cleared
    expect(alarmsAt(1800, 3)).toBe(0);
    expect(alarmsAt(1852 * CLEAR_FACTOR + 10, 4)).toBe(0); // cleared
    expect(alarmsAt(1800, 5)).toBe(1); // fires again
  });
});

describe('collision', () => {
  it('two ships on a reciprocal course collide when the stems meet: t = (D − L1/2 − L2/2)/(U1 + U2)', () => {
    for (const dtS of [0.05, 0.1]) {
      const gap = 3000;
      const { world, U1, U2 } = reciprocal(gap, 0, dtS);
      const mon = new EncounterMonitor({ checkEveryS: dtS });
      const tc = (gap - 100 - 80) / (U1 + U2);
      const frac = (tc / dtS) % 1;
      expect(frac > 0.05 && frac < 0.95).toBe(true); // contact not on a step boundary
      const log = run(world, mon, 400);
      const hits = log.filter((e) => e.kind === 'collision');
      expect(hits).toHaveLength(1); // once per pair while they overlap
      // the first check at or after contact
      const expected = Math.ceil(tc / dtS - 1e-9) * dtS;
      expect(hits[0].tS).toBeCloseTo(expected, 9);
      expect([hits[0].ship, hits[0].other]).toEqual([0, 1]);
      expect(hits[0].cpaM).toBeNull();
    }
  });

  it('a pass at a lateral offset wider than the half-breadths is not a collision', () => {
    const { world } = reciprocal(3000, 32 / 2 + 26 / 2 + 1);
    const mon = new EncounterMonitor({ checkEveryS: 0.05 });
    expect(run(world, mon, 300).filter((e) => e.kind === 'collision')).toHaveLength(0);
  });
});

describe('search range', () => {
  it('is CLEAR_FACTOR·(cpaAlarmM + 2·Umax·tcpaAlarmS): a pair just outside is not considered', () => {
    const kin = new ShipKinematics();
    kin.resize(3);
    const U = knToMps(15);
    kin.set(0, {
      latRad: LAT0,
      lngRad: LNG0,
      vNorth: U,
      vEast: 0,
      headingRad: 0,
      lengthM: 100,
      breadthM: 16,
    });
    const range = CLEAR_FACTOR * (1852 + 2 * U * 720);
    kin.set(1, {
      latRad: LAT0 + (range - 5) / EARTH_RADIUS_M,
      lngRad: LNG0,
      vNorth: 0,
      vEast: 0,
      headingRad: 0,
      lengthM: 100,
      breadthM: 16,
    });
    kin.set(2, {
      latRad: LAT0 - (range + 5) / EARTH_RADIUS_M,
      lngRad: LNG0,
      vNorth: 0,
      vEast: 0,
      headingRad: 0,
      lengthM: 100,
      breadthM: 16,
    });
    const mon = new EncounterMonitor();
    mon.check(kin, 0);
    expect(mon.rangeM).toBeCloseTo(range, 6);
    const p = mon.pairs();
    expect(p.count).toBe(1);
    expect([p.i[0], p.j[0]]).toEqual([0, 1]);
  });
});
