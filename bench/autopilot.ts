/**
 * World step of 1 000 autopiloted ships (route following, LOS + heading controller at the pilot
 * rate of 0.5 s) against the same 1 000 ships without pilots, measured in the same run; Nomoto and
 * MMG. Per step, averaged over whole pilot periods (10 steps of 0.05 s: one pilot update per ship).
 * Call `benchAutopilot()` from bench/run.ts.
 */
import { World } from '../src/sim/world/world';
import { NomotoModel } from '../src/sim/models/nomoto';
import { createMmgModel } from '../src/sim/presets/index';
import type { ShipModel, ShipSpec } from '../src/sim/ship';
import { degToRad, knToMps } from '../src/units/units';
import { offsetRad } from '../src/geo/spherical';
import { routePilotFor, type Waypoint } from '../src/sim/autopilot/index';
import { bestSecondsPerCall, type BenchRow } from './harness';

const N = 1000;
const DT_S = 0.05;
/** Steps per call: one pilot period, so every ship's pilot runs once per call. */
const STEPS = 10;

function ship(i: number, model: (i: number) => ShipModel): ShipSpec {
  return {
    name: `ship ${i}`,
    model: model(i),
    lengthM: 320,
    breadthM: 58,
    start: { latRad: degToRad(-60 + (i % 120)), lngRad: degToRad(-179 + ((i * 7) % 358)), headingRad: i },
    rudder: { rateRadPerS: degToRad(1.76), maxRad: degToRad(35) },
    rudderCommands: [{ atS: 0, rad: degToRad(((i % 15) - 7) * 2) }],
  };
}

/** Four legs of 6–12 km from the ship's start, courses spread by the index (deterministic). */
function route(spec: ShipSpec, i: number): Waypoint[] {
  const out: Waypoint[] = [];
  let lat = spec.start.latRad;
  let lng = spec.start.lngRad;
  const p = [0, 0];
  for (let k = 0; k < 4; k++) {
    const course = spec.start.headingRad + ((i * 37 + k * 71) % 180) * (Math.PI / 180) - Math.PI / 2;
    offsetRad(lat, lng, 6000 + ((i * 13 + k * 29) % 6000), Math.cos(course), Math.sin(course), p);
    lat = p[0];
    lng = p[1];
    out.push({ latRad: lat, lngRad: lng });
  }
  return out;
}

function world(model: (i: number) => ShipModel, piloted: boolean): World {
  const w = new World({ dtS: DT_S });
  for (let i = 0; i < N; i++) {
    const spec = ship(i, model);
    w.addShip(spec);
    if (piloted) w.setAutopilot(i, routePilotFor(w, i, route(spec, i)));
  }
  w.steps(200); // warm up; pilots are into their first turns
  return w;
}

function pair(label: string, model: (i: number) => ShipModel, iterations: number): BenchRow[] {
  const plain = world(model, false);
  const piloted = world(model, true);
  const perPlain = bestSecondsPerCall(() => plain.steps(STEPS), iterations) / STEPS;
  const perPiloted = bestSecondsPerCall(() => piloted.steps(STEPS), iterations) / STEPS;
  // The pilots alone (no ship moves): what the guidance and controller cost per world step; the
  // rest of the difference is physics — a piloted rudder moves, and a moving rudder's step is
  // split at the ramp's end (two RK4 steps instead of one).
  const pilots = Array.from({ length: N }, (_, i) => piloted.autopilot(i));
  const perPilots =
    bestSecondsPerCall(() => {
      for (let k = 0; k < STEPS; k++) for (let i = 0; i < N; i++) pilots[i]?.beforeStep(piloted, i);
    }, iterations) / STEPS;
  return [
    {
      name: `world step of 1 000 autopiloted ships (${label}, route pilots)`,
      value: perPiloted * 1e3,
      unit: 'ms',
    },
    { name: `world step of 1 000 ships without pilots (${label})`, value: perPlain * 1e3, unit: 'ms' },
    { name: `autopiloted ÷ without pilots (${label}, same run)`, value: perPiloted / perPlain, unit: '×' },
    { name: `of which the 1 000 pilots alone, per step (${label})`, value: perPilots * 1e3, unit: 'ms' },
  ];
}

export function benchAutopilot(): BenchRow[] {
  const nomoto = (i: number) =>
    new NomotoModel({ kPrime: 1.4 + (i % 5) * 0.1, tPrime: 2.9, lengthM: 320, speedMps: knToMps(15.5) });
  const mmg = () => createMmgModel({ preset: 'KVLCC2', speedMps: knToMps(15.5) });
  return [...pair('nomoto', nomoto, 20), ...pair('mmg KVLCC2', mmg, 5)];
}
