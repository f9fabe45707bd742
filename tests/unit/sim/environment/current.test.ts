import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { World } from '../../../../src/sim/world/world';
import { PointCurrent, UniformCurrent } from '../../../../src/sim/environment/current';
import { createMmgModel } from '../../../../src/sim/presets/index';
import { IDX_EAST, IDX_NORTH, IDX_PSI, type ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

function mmgSpec(commands: { atS: number; deg: number }[]): ShipSpec {
  return {
    ...vlccSpec({ commands }),
    model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5), lengthM: 320, breadthM: 58 }),
  };
}

const turn = [
  { atS: 0, deg: 35 },
  { atS: 200, deg: -20 },
];

describe('sea current', () => {
  for (const [name, spec] of [
    ['Nomoto', () => vlccSpec({ commands: turn })],
    ['MMG', () => mmgSpec(turn)],
  ] as const) {
    it(`${name}: the ground track is the still-water track plus current × t (any set and drift)`, () => {
      fc.assert(
        fc.property(
          fc.double({ min: 0, max: 360, noNaN: true }),
          fc.double({ min: 0, max: 10, noNaN: true }),
          (setDeg, kn) => {
            const still = new World();
            const drifted = new World({
              environment: { current: new UniformCurrent(degToRad(setDeg), knToMps(kn)) },
            });
            still.addShip(spec());
            drifted.addShip(spec());
            const cN = knToMps(kn) * Math.cos(degToRad(setDeg));
            const cE = knToMps(kn) * Math.sin(degToRad(setDeg));
            for (let k = 1; k <= 6000; k++) {
              still.step();
              drifted.step();
              if (k % 1000 !== 0) continue;
              const a = still.state(0);
              const b = drifted.state(0);
              const t = drifted.tS;
              // Same motion through the water (heading, rate, model state) exactly; ground = water + c·t.
              for (let j = IDX_PSI; j < a.length; j++) if (a[j] !== b[j]) return false;
              if (Math.abs(b[IDX_NORTH] - (a[IDX_NORTH] + cN * t)) > 1e-6) return false;
              if (Math.abs(b[IDX_EAST] - (a[IDX_EAST] + cE * t)) > 1e-6) return false;
            }
            return true;
          },
        ),
        { numRuns: 8 },
      );
    });
  }

  it('speed over ground and course over ground add the current to the motion through the water', () => {
    const w = new World({ environment: { current: new UniformCurrent(degToRad(90), knToMps(2)) } });
    w.addShip(vlccSpec({ headingDeg: 0, commands: [] }));
    w.steps(10);
    const s = w.shipSnapshot(0);
    expect(s.speedKn).toBeCloseTo(15.5, 12); // through the water
    expect(s.sogKn).toBeCloseTo(Math.hypot(15.5, 2), 10);
    expect(s.cogDeg).toBeCloseTo((Math.atan2(2, 15.5) * 180) / Math.PI, 10);
    const cols = w.columns();
    expect(cols.sogKn[0]).toBe(s.sogKn);
    expect(cols.cogDeg[0]).toBe(s.cogDeg);
  });

  it('a point field equals each measured current at its point and blends between points', () => {
    const f = new PointCurrent([
      { latRad: 0, lngRad: 0, setRad: 0, driftMps: 1 },
      { latRad: 0, lngRad: degToRad(0.1), setRad: Math.PI, driftMps: 1 },
    ]);
    const out = new Float64Array(2);
    f.velocityAt(0, 0, out);
    expect([out[0], out[1]]).toEqual([1, 0]);
    f.velocityAt(0, degToRad(0.05), out); // half way: opposing currents cancel
    expect(Math.abs(out[0])).toBeLessThan(1e-9);
    f.velocityAt(0, degToRad(0.025), out); // nearer the first: weights 1/d² = 9 : 1 → (9 − 1)/10
    expect(out[0]).toBeCloseTo(0.8, 6);
  });

  it('a ship drifts with a point field as the field says where it is', () => {
    const field = new PointCurrent([
      { latRad: degToRad(22.2), lngRad: degToRad(91.8), setRad: degToRad(90), driftMps: knToMps(2) },
    ]);
    const w = new World({ environment: { current: field } });
    w.addShip(vlccSpec({ commands: [] }));
    w.steps(2000);
    // One point: the same current everywhere, 2 kn east for 100 s.
    expect(w.state(0)[IDX_EAST]).toBeCloseTo(knToMps(2) * 100, 6);
  });

  it('refuses a negative drift with a message naming the field', () => {
    expect(() => new UniformCurrent(0, -1)).toThrow('driftMps: must be ≥ 0');
  });
});

describe('trials in a current', () => {
  it('a turning circle in a current is the still-water circle drifted by current × t (transfer grows, advance not)', async () => {
    const { runTurningTrial } = await import('../../../../src/sim/trials/run');
    const still = runTurningTrial(vlccSpec(), { rudderDeg: 35, untilHeadingChangeDeg: 360 });
    const east = runTurningTrial(vlccSpec(), {
      rudderDeg: 35,
      untilHeadingChangeDeg: 360,
      environment: { current: new UniformCurrent(degToRad(90), knToMps(2)) },
    });
    const n = still.track.tS.length;
    expect(east.track.tS.length).toBe(n);
    for (const k of [n >> 2, n >> 1, n - 1]) {
      expect(east.track.northM[k]).toBeCloseTo(still.track.northM[k], 6);
      expect(east.track.eastM[k]).toBeCloseTo(still.track.eastM[k] + knToMps(2) * still.track.tS[k], 6);
    }
    expect(east.metrics.advanceM).toBeCloseTo(still.metrics.advanceM as number, 6);
    expect(east.metrics.transferM).toBeGreaterThan(still.metrics.transferM as number);
  });
});
