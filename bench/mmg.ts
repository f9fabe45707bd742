/**
 * MMG KVLCC2 35° starboard turning circle over 1 000 s: position error of the chosen step against
 * a 10× finer step (and the error at a few coarser steps), and ship-steps per second.
 * Call `benchMmg()` from bench/run.ts.
 */
import { World } from '../src/sim/world/world';
import { createMmgModel } from '../src/sim/presets/index';
import { IDX_EAST, IDX_NORTH, type ShipSpec } from '../src/sim/ship';
import { degToRad, knToMps } from '../src/units/units';
import { bestCpuSecondsPerCall, bestSecondsPerCall, type BenchRow } from './harness';

const DURATION_S = 1000;
/** The step this bench reports speed at (the scenario default). */
export const MMG_BENCH_DT_S = 0.05;

function spec(): ShipSpec {
  return {
    name: 'KVLCC2',
    model: createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5), lengthM: 320, breadthM: 58 }),
    lengthM: 320,
    breadthM: 58,
    start: { latRad: degToRad(22.2), lngRad: degToRad(91.8), headingRad: 0 },
    rudder: { rateRadPerS: degToRad(1.76), maxRad: degToRad(35) },
    rudderCommands: [{ atS: 0, rad: degToRad(35) }],
  };
}

/** North/east after DURATION_S at step dtS. */
function endPosition(dtS: number): [number, number] {
  const w = new World({ dtS });
  w.addShip(spec());
  w.steps(Math.round(DURATION_S / dtS));
  const y = w.state(0);
  return [y[IDX_NORTH], y[IDX_EAST]];
}

export function benchMmg(): BenchRow[] {
  const rows: BenchRow[] = [];
  const fine = endPosition(MMG_BENCH_DT_S / 10);
  for (const dt of [1, 0.5, 0.2, MMG_BENCH_DT_S]) {
    const p = endPosition(dt);
    rows.push({
      name: `mmg KVLCC2 35° turn 1000 s: position error dt ${dt} s vs ${MMG_BENCH_DT_S / 10} s`,
      value: Math.hypot(p[0] - fine[0], p[1] - fine[1]),
      unit: 'm',
    });
  }
  const w = new World({ dtS: MMG_BENCH_DT_S });
  w.addShip(spec());
  const perCall = bestSecondsPerCall(() => w.steps(1000), 50);
  rows.push({ name: 'mmg ship-steps/s (1 ship, RK4 + sphere)', value: 1000 / perCall, unit: 'steps/s' });
  // 1 000 MMG ships, each turning with its own rudder (per ship-step cost, CPU time).
  const many = new World({ dtS: MMG_BENCH_DT_S });
  for (let i = 0; i < 1000; i++) {
    const s = spec();
    many.addShip({
      ...s,
      start: { latRad: degToRad(-60 + (i % 120)), lngRad: degToRad(-179 + ((i * 7) % 358)), headingRad: i },
      rudderCommands: [{ atS: 0, rad: degToRad(((i % 15) - 7) * 5) }],
    });
  }
  many.steps(20);
  const perMany = bestCpuSecondsPerCall(() => many.step(), 20, 10);
  rows.push({ name: 'mmg ship-steps/s (1000 ships, CPU)', value: 1000 / perMany, unit: 'steps/s' });
  rows.push({ name: 'mmg time per ship-step (1000 ships, CPU)', value: (perMany / 1000) * 1e6, unit: 'µs' });
  const steps = Math.round(DURATION_S / MMG_BENCH_DT_S);
  rows.push({
    name: `mmg KVLCC2 1000 s turn at dt ${MMG_BENCH_DT_S} s, wall time`,
    value: (steps * perCall * 1e3) / 1000,
    unit: 'ms',
  });
  return rows;
}
