/**
 * Nomoto world stepping: ship-steps per second with the spherical position update, 1 000 ships,
 * and World.step against the plain structure-of-arrays reference loop (bench/nomotoReference.ts)
 * doing the same maths on the same ships in the same process (issue 10.4: ratio ≥ 1.0).
 */
import { World } from '../src/sim/world/world';
import { NomotoModel } from '../src/sim/models/nomoto';
import type { ShipSpec } from '../src/sim/ship';
import { clampCommand } from '../src/sim/models/rudder';
import { degToRad, knToMps } from '../src/units/units';
import { bestCpuSecondsPerCall, type BenchRow } from './harness';
import { NomotoSoaReference } from './nomotoReference';

const DT_S = 0.05;
/** Alternating timed rounds of World and reference (1 000 ships), steps per round. */
const ROUNDS = 40;
const STEPS_PER_ROUND = 50;

function ship(i: number): ShipSpec {
  return {
    name: `ship ${i}`,
    model: new NomotoModel({
      kPrime: 1.4 + (i % 5) * 0.1,
      tPrime: 2.9,
      lengthM: 320,
      speedMps: knToMps(15.5),
    }),
    lengthM: 320,
    breadthM: 58,
    start: { latRad: degToRad(-60 + (i % 120)), lngRad: degToRad(-179 + ((i * 7) % 358)), headingRad: i },
    rudder: { rateRadPerS: degToRad(1.76), maxRad: degToRad(35) },
    rudderCommands: [
      { atS: 0, rad: degToRad(((i % 15) - 7) * 5) },
      // A few commands inside the timed window too, so ships keep ramping and turning.
      { atS: 12 + (i % 20), rad: degToRad(-10) },
      { atS: 40 + (i % 30), rad: degToRad(((i % 9) - 4) * 5) },
      { atS: 300, rad: degToRad(-10) },
    ],
  };
}

function world(n: number): World {
  const w = new World({ dtS: DT_S });
  for (let i = 0; i < n; i++) w.addShip(ship(i));
  return w;
}

function reference(n: number): NomotoSoaReference {
  const ships = [];
  for (let i = 0; i < n; i++) {
    const s = ship(i);
    const m = s.model as NomotoModel;
    ships.push({
      kPerS: m.kPerS,
      tS: m.tS,
      speedMps: m.speed,
      latRad: s.start.latRad,
      lngRad: s.start.lngRad,
      headingRad: s.start.headingRad,
      rateRadPerS: s.rudder.rateRadPerS,
      maxRad: s.rudder.maxRad,
      commands: (s.rudderCommands ?? []).map((c) => ({
        atS: c.atS,
        rad: clampCommand(c.rad, s.rudder.maxRad),
      })),
    });
  }
  return new NomotoSoaReference(ships, DT_S);
}

/** 1 when World and the reference end in identical bits (state, position, rudder), else 0. */
function sameBits(w: World, r: NomotoSoaReference): number {
  for (let i = 0; i < r.n; i++) {
    const y = w.state(i);
    const p = w.positionRad(i);
    const same =
      Object.is(y[0], r.north[i]) &&
      Object.is(y[1], r.east[i]) &&
      Object.is(y[2], r.psi[i]) &&
      Object.is(y[3], r.r[i]) &&
      Object.is(p.latRad, r.lat[i]) &&
      Object.is(p.lngRad, r.lng[i]) &&
      Object.is(w.rudderRad(i), r.rudder[i]);
    if (!same) return 0;
  }
  return 1;
}

export function benchNomoto(): BenchRow[] {
  const single = world(1);
  const perSingle = bestCpuSecondsPerCall(() => single.steps(1000), 200);

  // World and reference, 1 000 ships, timed in alternation (same warm-up, same moment of the
  // shared machine), best of many short rounds each, in CPU time (see harness.ts).
  const thousand = world(1000);
  const ref = reference(1000);
  thousand.steps(20);
  for (let k = 0; k < 20; k++) ref.step();
  let perWorld = Infinity;
  let perRef = Infinity;
  for (let round = 0; round < ROUNDS; round++) {
    perRef = Math.min(
      perRef,
      bestCpuSecondsPerCall(() => ref.step(), STEPS_PER_ROUND, 1),
    );
    perWorld = Math.min(
      perWorld,
      bestCpuSecondsPerCall(() => thousand.step(), STEPS_PER_ROUND, 1),
    );
  }
  // Both have run the same number of steps of the same ships: they must agree bit for bit.
  const agree = thousand.stepCount === 20 + ROUNDS * STEPS_PER_ROUND ? sameBits(thousand, ref) : 0;

  // Needs --expose-gc (the bench script passes it) so garbage from the runs above is not counted.
  const gc = (globalThis as { gc?: () => void }).gc;
  gc?.();
  const before = process.memoryUsage().heapUsed;
  const big = world(1000);
  big.steps(1);
  gc?.();
  const after = process.memoryUsage().heapUsed;
  if (big.shipCount !== 1000) throw new Error('bench world lost ships'); // keeps `big` alive past the reading
  const frame = world(1000);
  // One animation frame at ×10 on a 60 Hz display: 10/60 s of sim = 3.33 steps of 0.05 s, ~3 world steps.
  const perFrame = bestCpuSecondsPerCall(() => frame.steps(3), 50);
  // The page's per-frame read: object snapshots vs the columnar snapshot, 1 000 ships.
  const perSnapshot = bestCpuSecondsPerCall(() => frame.snapshot(), 200);
  const perColumns = bestCpuSecondsPerCall(() => frame.columns(), 200);
  return [
    { name: 'nomoto ship-steps/s (1 ship, RK4 + sphere, CPU)', value: 1000 / perSingle, unit: 'steps/s' },
    { name: 'nomoto ship-steps/s (1000 ships, CPU)', value: 1000 / perWorld, unit: 'steps/s' },
    { name: 'world step, 1000 nomoto ships (CPU)', value: perWorld * 1e3, unit: 'ms' },
    { name: 'SoA reference loop step, 1000 nomoto ships (CPU)', value: perRef * 1e3, unit: 'ms' },
    { name: 'world step speed ÷ SoA reference (1000 nomoto ships)', value: perRef / perWorld, unit: '×' },
    { name: 'world and SoA reference agree bit for bit (1 = yes)', value: agree, unit: '' },
    { name: 'frame cost ×10, 1000 ships (3 steps, CPU)', value: perFrame * 1e3, unit: 'ms' },
    { name: 'snapshot() of 1000 ships (objects, CPU)', value: perSnapshot * 1e3, unit: 'ms' },
    { name: 'columns() of 1000 ships (typed arrays, in place, CPU)', value: perColumns * 1e3, unit: 'ms' },
    { name: 'heap per ship (1000 ships, approx.)', value: Math.max(0, after - before) / 1000, unit: 'bytes' },
  ];
}
