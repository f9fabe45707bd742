/**
 * The trial recorder (src/sim/trials/run.ts: appendSample, headwayMps) records the speed the ship
 * makes through the water — for a Nomoto ship after an engine order, not its approach speed.
 */
import { describe, expect, it } from 'vitest';
import { World } from '../../../../src/sim/world/world';
import { appendSample, emptyTrack, headwayMps } from '../../../../src/sim/trials/index';
import { DEFAULT_SPEED_T_PRIME } from '../../../../src/sim/models/engine';
import { knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';
import { IDX_U } from '../../../../src/sim/models/mmg';
import { buildWorld, validateScenario } from '../../../../src/io/scenario';
import { shipFromForm } from '../../../../src/app/form/formScenario';
import { FIELD_DEFS } from '../../../../src/ui/form/fieldDefs';
import type { FieldValues } from '../../../../src/ui/form/fieldDefs';

describe('recorded speed after an engine order', () => {
  it('Nomoto VLCC ordered Stop: the track and the headway follow the speed decay, not 15.5 kn', () => {
    const w = new World({ dtS: 0.5 });
    w.addShip(vlccSpec({ commands: [] }));
    const track = emptyTrack();
    appendSample(track, w, 0);
    w.setEngineOrder(0, 'stop');
    // One speed time constant (T′·L/U = 20 · 320 m / 15.5 kn = 802.6 s): down to about e⁻¹ of the approach speed.
    const tauS = (DEFAULT_SPEED_T_PRIME * 320) / knToMps(15.5);
    w.steps(Math.round(tauS / w.dtS));
    appendSample(track, w, 0);
    expect(track.speedMps[0]).toBeCloseTo(knToMps(15.5), 9);
    const ratio = track.speedMps[1] / knToMps(15.5);
    expect(ratio).toBeGreaterThan(0.2);
    expect(ratio).toBeLessThan(0.5);
    expect(track.speedMps[1]).toBe(w.speedThroughWaterMps(0));
    expect(w.shipSnapshot(0).speedKn).toBeCloseTo(track.speedMps[1] / knToMps(1), 9);
  });
});

describe('headway of a recorded sample', () => {
  it('MMG KVLCC2 in a hard turn (drift well off zero): U·cos β is the surge velocity u (closed form)', () => {
    const defaults = Object.fromEntries(
      FIELD_DEFS.map((d) => [d.id, d.defaultValue]),
    ) as unknown as FieldValues;
    const own = shipFromForm({ ...defaults, model: { type: 'mmg', preset: 'KVLCC2' } }, []);
    const w = buildWorld(validateScenario({ version: 1, dtS: 0.05, ships: [own] }));
    w.setRudderCommand(0, (35 * Math.PI) / 180);
    w.steps(Math.round(120 / w.dtS));
    const track = emptyTrack();
    appendSample(track, w, 0);
    // U = hypot(u, v), β = atan2(−v, u): U·cos β = u, and visibly less than U in the turn
    expect(Math.abs(track.driftRad[0])).toBeGreaterThan(0.05);
    expect(headwayMps(track.speedMps[0], track.driftRad[0])).toBeCloseTo(w.state(0)[IDX_U], 9);
    expect(headwayMps(track.speedMps[0], track.driftRad[0])).toBeLessThan(track.speedMps[0] - 0.01);
  });
});
