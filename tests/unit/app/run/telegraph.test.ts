import { describe, expect, it } from 'vitest';
import { Telegraph, TELEGRAPH_NOTCHES, orderForThrottle } from '../../../../src/app/run/telegraph';
import { World } from '../../../../src/sim/world/world';
import { createMmgModel } from '../../../../src/sim/presets/index';
import { knToMps } from '../../../../src/units/units';
import { vlccSpec } from '../../helpers';

const mmgSpec = () => ({
  ...vlccSpec({ commands: [] }),
  model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5) }),
});

describe('telegraph: the one engine-order path', () => {
  it('orders every own ship through the world, which records them (replayable)', () => {
    const w = new World();
    w.addShip(mmgSpec());
    w.addShip(mmgSpec());
    const t = new Telegraph();
    t.attach(w, [0, 1]);
    w.steps(10);
    expect(t.order('control', 'half_ahead')).toBeNull();
    expect(w.engineOrder(0)).toBe('half_ahead');
    expect(w.engineOrder(1)).toBe('half_ahead');
    expect(w.engineHistory(0)).toEqual([{ atS: w.tS, order: 'half_ahead' }]);
    expect(t.view().order).toBe('half_ahead');
    expect(t.view().revPerMin).toBeCloseTo(w.propRevPerS(0) * 60, 12);
  });

  it('steps one notch, not past the end stops; astern only where the steered ship has it', () => {
    const w = new World();
    w.addShip(vlccSpec({ commands: [] })); // Nomoto
    const t = new Telegraph();
    t.attach(w, [0]);
    expect(t.step('keyboard', 1)).toBeNull(); // Full Ahead already: nothing
    expect(w.engineHistory(0)).toEqual([]);
    for (const o of ['half_ahead', 'slow_ahead', 'dead_slow_ahead', 'stop', 'stop'])
      expect((t.step('keyboard', -1), w.engineOrder(0))).toBe(o);
    expect(t.order('control', 'full_astern')).toMatch(
      /^engine order Full Astern: astern is not modelled for Nomoto ships/,
    );
    expect(w.engineOrder(0)).toBe('stop');
    const m = new World();
    m.addShip(mmgSpec());
    const tm = new Telegraph();
    tm.attach(m, [0]);
    for (let k = 0; k < 12; k++) tm.step('keyboard', -1);
    expect(m.engineOrder(0)).toBe('full_astern');
  });

  it('a ghost without astern gets Stop under an astern order', () => {
    const w = new World();
    w.addShip(mmgSpec());
    w.addShip({ ...vlccSpec({ commands: [] }), ghostOf: 0 });
    const t = new Telegraph();
    t.attach(w, [0, 1]);
    expect(t.order('control', 'slow_astern')).toBeNull();
    expect([w.engineOrder(0), w.engineOrder(1)]).toEqual(['slow_astern', 'stop']);
  });

  it('refuses an unknown order by name, changing nothing', () => {
    const w = new World();
    w.addShip(mmgSpec());
    const t = new Telegraph();
    t.attach(w, [0]);
    expect(t.order('control', 'flank')).toMatch(
      /^engine order: must be one of full_ahead, .* \(got flank\)$/,
    );
    expect(w.engineHistory(0)).toEqual([]);
  });

  it('before a run: the pending order is what Start gives at t = 0 (none for Full Ahead)', () => {
    const t = new Telegraph();
    expect(t.startCommands()).toEqual([]);
    expect(t.order('control', 'half_astern')).toMatch(/astern is not modelled/);
    t.setIdleAstern(true);
    expect(t.order('control', 'half_astern')).toBeNull();
    expect(t.startCommands()).toEqual([{ atS: 0, order: 'half_astern' }]);
    t.setIdleAstern(false); // the form switched to Nomoto
    expect(t.startCommands()).toEqual([{ atS: 0, order: 'stop' }]);
  });

  it('throttle: nine equal bands, ordered only when the notch changes', () => {
    expect(orderForThrottle(1, true)).toBe('full_ahead');
    expect(orderForThrottle(0, true)).toBe('stop');
    expect(orderForThrottle(-1, true)).toBe('full_astern');
    expect(orderForThrottle(-1, false)).toBe('stop');
    expect(orderForThrottle(NaN, true)).toBe('stop');
    expect(orderForThrottle(0.74, true)).toBe('half_ahead');
    expect([-1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1].map((v) => orderForThrottle(v, true))).toEqual(
      TELEGRAPH_NOTCHES,
    );
    const w = new World();
    w.addShip(mmgSpec());
    const t = new Telegraph();
    t.attach(w, [0]);
    t.throttle('gamepad', 0.5);
    t.throttle('gamepad', 0.52);
    t.throttle('gamepad', 0.49);
    expect(w.engineHistory(0).map((c) => c.order)).toEqual(['slow_ahead']);
    t.step('keyboard', 1); // the keyboard is not fought by a resting lever
    t.throttle('gamepad', 0.5);
    expect(w.engineOrder(0)).toBe('half_ahead');
  });
});

describe('telegraph orders in a replay', () => {
  it('a run driven by the telegraph in wind and current, saved, replays on the timeline to the same bits', async () => {
    const { buildWorld, recordedScenario, validateScenario } = await import('../../../../src/io/scenario');
    const { ReplayIndex } = await import('../../../../src/app/replay/replayIndex');
    const scenario = validateScenario({
      version: 1,
      environment: {
        current: { setDeg: 45, driftKn: 1 },
        wind: { fromDeg: 300, speedKn: 20, gustKn: 4, seed: 3 },
      },
      ships: [
        {
          name: 'K',
          model: { type: 'mmg', preset: 'KVLCC2' },
          lengthM: 320,
          breadthM: 58,
          speedKn: 15.5,
          rudder: { rateDegPerS: 1.76 },
          start: { latDeg: 22, lngDeg: 91, headingDeg: 0 },
        },
      ],
    });
    const live = buildWorld(scenario);
    const t = new Telegraph();
    t.attach(live, [0]);
    live.steps(400);
    t.step('keyboard', -1);
    live.steps(600);
    t.order('control', 'half_astern');
    live.steps(1000);
    const saved = recordedScenario(scenario, live);
    expect(saved.ships[0].engineCommands?.map((c) => c.order)).toEqual(['half_ahead', 'half_astern']);
    const ix = new ReplayIndex(saved, live.tS, {}, 30);
    const shown = buildWorld(saved);
    ix.seek(shown, 1500); // forward past the astern order
    ix.seek(shown, 2000);
    expect([...shown.state(0)]).toEqual([...live.state(0)]);
    expect(shown.engineOrder(0)).toBe('half_astern');
    expect(shown.propRevPerS(0)).toBe(live.propRevPerS(0));
    ix.seek(shown, 700); // back, between the two orders
    expect(shown.engineOrder(0)).toBe('half_ahead');
  });
});
