/**
 * A ship that keeps a lookout (a file's "avoidance": { "rules": "colreg" }) steers her route's
 * turns along their planned track, so that she is back on her line within 0.05 L 2.5 km after a
 * 90° turn (every manoeuvre of hers ends in a re-join); a ship written with "none" steers them as
 * files always have (the goldens). The KVLCC2 (MMG) on two legs of 10 km, from the file.
 */
import { describe, expect, it } from 'vitest';
import { buildWorld, loadScenario } from '../../../src/io/scenario';
import { radToDeg } from '../../../src/units/units';
import { chainRoute, legPosition } from '../sim/autopilot/fixtures';

const LEG_M = 10_000;
const wps = chainRoute(1.2, 103.8, [
  [0, LEG_M],
  [90, LEG_M],
]);

function file(avoidance: unknown) {
  return JSON.stringify({
    version: 1,
    name: 'Two legs, one 90° turn',
    dtS: 0.05,
    ships: [
      {
        name: 'KVLCC2',
        model: { type: 'mmg', preset: 'KVLCC2' },
        lengthM: 320,
        breadthM: 58,
        speedKn: 15.5,
        rudder: { rateDegPerS: 1.76, maxDeg: 35 },
        start: { latDeg: 1.2, lngDeg: 103.8, headingDeg: 0 },
        rudderCommands: [],
        autopilot: {
          mode: 'route',
          waypoints: wps.map((w) => ({ latDeg: radToDeg(w.latRad), lngDeg: radToDeg(w.lngRad) })),
        },
        avoidance,
      },
    ],
  });
}

/** |cross-track| of the second leg 2.5 km into it, m. */
function crossTrackAt2500M(avoidance: unknown): number {
  const w = buildWorld(loadScenario(file(avoidance)));
  for (let k = 0; k < 3000 / w.dtS; k++) {
    w.step();
    const { xteM, fraction } = legPosition(wps[0], wps[1], w.positionRad(0));
    if (fraction * LEG_M >= 2500) return Math.abs(xteM);
  }
  return NaN;
}

describe('a ship with a lookout is back on her line after a turn', () => {
  it('KVLCC2 with "avoidance": { "rules": "colreg" }: within 0.05 L 2.5 km into the next leg; with "none" as before', () => {
    const lookout = crossTrackAt2500M({ rules: 'colreg' });
    const none = crossTrackAt2500M('none');
    expect(lookout).toBeLessThan(0.05 * 320);
    // the turn steered open loop, as every file without a lookout has it: 35 m off (0.11 L)
    expect(none).toBeGreaterThan(0.1 * 320);
  }, 120_000);
});
