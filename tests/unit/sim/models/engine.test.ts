import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { DEFAULT_SPEED_T_PRIME, ENGINE_RAMP_S } from '../../../../src/sim/models/engine';
import { createMmgModel } from '../../../../src/sim/presets/index';
import type { ShipSpec } from '../../../../src/sim/ship';
import { degToRad, knToMps, mpsToKn } from '../../../../src/units/units';
import { buildWorld, loadScenario, recordedScenario } from '../../../../src/io/scenario';
import { vlccSpec } from '../../helpers';

const U = knToMps(15.5);

function mmg(): ShipSpec {
  return { ...vlccSpec({ commands: [] }), model: createMmgModel({ preset: 'KVLCC2', speedMps: U }) };
}

describe('engine telegraph', () => {
  it('Nomoto: the speed follows a first-order response to the ordered speed', () => {
    const w = new World();
    w.addShip({ ...vlccSpec({ commands: [] }), engineCommands: [{ atS: 0, order: 'half_ahead' }] });
    const Uc = 0.75 * U;
    const tau = (DEFAULT_SPEED_T_PRIME * 320) / U;
    for (const t of [50, 200, 600, 1500]) {
      w.steps(Math.round(t / 0.05) - w.stepCount);
      const expected = Uc + (U - Uc) * Math.exp(-t / tau);
      expect(w.shipSnapshot(0).speedKn).toBeCloseTo(mpsToKn(expected), 6);
    }
    expect(w.shipSnapshot(0).engineOrder).toBe('half_ahead');
  });

  it('Nomoto: K and T follow the actual speed, so the steady rate of turn is K′·U·δ/L at the new speed', () => {
    const w = new World();
    w.addShip({
      ...vlccSpec({ commands: [{ atS: 0, deg: 10 }] }),
      engineCommands: [{ atS: 0, order: 'slow_ahead' }],
    });
    w.steps(Math.round(20000 / 0.05));
    const Us = 0.55 * U;
    expect(w.shipSnapshot(0).speedKn).toBeCloseTo(mpsToKn(Us), 9);
    expect(w.state(0)[3]).toBeCloseTo((1.4 * Us * degToRad(10)) / 320, 9);
  });

  it('MMG: revolutions ramp to the order at their rate limit; the ship slows toward the ordered fraction', () => {
    const w = new World();
    const spec = mmg();
    w.addShip(spec);
    const model = spec.model as ReturnType<typeof createMmgModel>;
    const full = model.fullRevPerS;
    w.setEngineOrder(0, 'stop');
    w.steps(Math.round(ENGINE_RAMP_S / 2 / 0.05));
    expect(w.propRevPerS(0)).toBeCloseTo(full / 2, 9); // half way from full to stop
    w.setEngineOrder(0, 'half_ahead');
    w.steps(Math.round(4000 / 0.05));
    const v = w.shipSnapshot(0).speedKn;
    // Thrust ∝ n², resistance ∝ U²: steady speed ≈ 0.75 × 15.5 kn (wake and K_T(J) make it inexact).
    expect(v).toBeGreaterThan(0.7 * 15.5);
    expect(v).toBeLessThan(0.8 * 15.5);
    expect(w.propRevPerS(0)).toBeCloseTo(0.75 * full, 12);
    expect(model.propRevPerS).toBeCloseTo(0.75 * full, 12);
  });

  it('refuses astern and unknown orders with a message naming the field', () => {
    const w = new World();
    w.addShip(vlccSpec());
    expect(() => w.setEngineOrder(0, 'full_astern')).toThrow('order: astern is not modelled');
    expect(() =>
      w.addShip({ ...vlccSpec(), engineCommands: [{ atS: 0, order: 'flank' as 'stop' }] }),
    ).toThrow('engineCommands.order: must be one of full_ahead');
  });

  it('a driven run with rudder and engine orders replays exactly from its recorded scenario', () => {
    const scenario =
      loadScenario(`{ "version": 1, "durationS": 10, "environment": { "current": { "setDeg": 45, "driftKn": 1.5 } },
      "ships": [
        { "name": "A", "model": { "type": "nomoto", "kPrime": 1.4, "tPrime": 2.9 }, "lengthM": 320, "breadthM": 58, "speedKn": 15.5,
          "rudder": { "rateDegPerS": 1.76 }, "start": { "latDeg": 22, "lngDeg": 91, "headingDeg": 0 } },
        { "name": "B", "model": { "type": "mmg", "preset": "KVLCC2" }, "lengthM": 320, "breadthM": 58, "speedKn": 15.5,
          "rudder": { "rateDegPerS": 1.76 }, "start": { "latDeg": 22.1, "lngDeg": 91, "headingDeg": 0 } }] }`);
    const live = buildWorld(scenario);
    live.steps(200);
    live.setRudderCommand(0, degToRad(20));
    live.setEngineOrder(0, 'half_ahead');
    live.setEngineOrder(1, 'slow_ahead');
    live.steps(1234);
    live.setRudderCommand(1, degToRad(-15));
    live.setEngineOrder(0, 'full_ahead');
    live.steps(777);
    const replay = buildWorld(recordedScenario(scenario, live));
    replay.steps(live.stepCount);
    for (const i of [0, 1]) {
      expect(Array.from(replay.state(i))).toEqual(Array.from(live.state(i)));
      expect(replay.positionRad(i)).toEqual(live.positionRad(i));
      expect(replay.shipSnapshot(i).speedKn).toBe(live.shipSnapshot(i).speedKn);
    }
  });
});
