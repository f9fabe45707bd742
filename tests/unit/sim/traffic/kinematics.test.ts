import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { UniformCurrent } from '../../../../src/sim/environment/current';
import { EncounterMonitor } from '../../../../src/sim/traffic/encounters';
import { ShipKinematics } from '../../../../src/sim/traffic/kinematics';
import { relativeNE } from '../../../../src/sim/traffic/cpa';
import { degToRad, knToMps, mpsToKn, radToDeg } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

const U = knToMps(15.5); // vlccSpec's speed
const SET_DEG = 135;
const DRIFT_KN = 2.5;

/** Own ship northbound at (10° N, 0°), a crossing ship 5 NM north and 6 NM east, westbound. */
function crossing(current: boolean): World {
  const w = new World({
    dtS: 0.05,
    ...(current
      ? { environment: { current: new UniformCurrent(degToRad(SET_DEG), knToMps(DRIFT_KN)) } }
      : {}),
  });
  w.addShip(vlccSpec({ latDeg: 10, lngDeg: 0, headingDeg: 0, commands: [] }));
  w.addShip({
    ...vlccSpec({
      latDeg: 10 + 5 / 60,
      lngDeg: 6 / 60 / Math.cos(degToRad(10)),
      headingDeg: 270,
      commands: [],
    }),
    role: 'traffic',
  });
  return w;
}

/** Still-water closed form: relative velocity (vB − vA) = U·(0 − 1, −1 − 0). */
function closedForm(w: World): { cpaM: number; tcpaS: number } {
  const p = new Float64Array(2);
  relativeNE(w.latRad(0), w.lngRad(0), w.latRad(1), w.lngRad(1), p);
  const vN = -U;
  const vE = -U;
  const tcpaS = -(p[0] * vN + p[1] * vE) / (vN * vN + vE * vE);
  return { cpaM: Math.hypot(p[0] + vN * tcpaS, p[1] + vE * tcpaS), tcpaS };
}

describe('encounter kinematics over ground', () => {
  it('CPA/TCPA in a uniform current equal the still-water closed form (the current cancels)', () => {
    const w = crossing(true);
    const mon = new EncounterMonitor({ cpaAlarmM: 1852, tcpaAlarmS: 1800 });
    mon.update(w);
    const want = closedForm(w);
    expect(want.tcpaS).toBeGreaterThan(60);
    expect(mon.nearestCpaM[0]).toBeCloseTo(want.cpaM, 6);
    expect(mon.nearestTcpaS[0]).toBeCloseTo(want.tcpaS, 6);
    expect(mon.nearestOther[0]).toBe(1);
  });

  it('the velocities themselves are over ground: through the water plus the current', () => {
    const w = crossing(true);
    const k = new ShipKinematics();
    k.readWorld(w);
    const cN = knToMps(DRIFT_KN) * Math.cos(degToRad(SET_DEG));
    const cE = knToMps(DRIFT_KN) * Math.sin(degToRad(SET_DEG));
    expect(k.vNorth[0]).toBeCloseTo(U + cN, 12);
    expect(k.vEast[0]).toBeCloseTo(cE, 12);
    expect(k.vNorth[1]).toBeCloseTo(cN, 12);
    expect(k.vEast[1]).toBeCloseTo(-U + cE, 12);
    // What the page shows as SOG/COG (World.columns) includes the current too.
    const c = w.columns();
    expect(c.sogKn[0]).toBeCloseTo(mpsToKn(Math.hypot(U + cN, cE)), 9);
    expect(c.cogDeg[0]).toBeCloseTo(radToDeg(Math.atan2(cE, U + cN)), 9);
    expect(c.speedKn[0]).toBeCloseTo(15.5, 12);
  });

  it('a Nomoto ship after an engine order moves at its ordered speed, not its approach speed', () => {
    const w = crossing(false);
    w.setEngineOrder(0, 'stop');
    w.steps(6000); // 300 s
    const k = new ShipKinematics();
    k.readWorld(w);
    const sogMps = knToMps(w.columns().sogKn[0]);
    expect(sogMps).toBeLessThan(U - 1);
    expect(Math.hypot(k.vNorth[0], k.vEast[0])).toBeCloseTo(sogMps, 9);
  });
});
