import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ScenarioError, buildWorld, validateScenario, type Scenario } from '../../../../src/io/scenario';
import { attachAutopilot } from '../../../../src/sim/autopilot/index';
import { ENGINE_ORDERS, ENGINE_ORDER_FRACTION, type EngineOrder } from '../../../../src/sim/models/engine';
import { SHIP_COLUMN_NAMES, ShipColumns } from '../../../../src/sim/shipColumns';
import type { World } from '../../../../src/sim/world/world';
import { degToRad } from '../../../../src/units/units';
import {
  CheckpointError,
  decodePackedCheckpoint,
  encodePackedCheckpoint,
  packCheckpoint,
  restoreCheckpoint,
  unpackCheckpoint,
  type PackedCheckpoint,
} from '../../../../src/sim/packed/index';

type ArbValue<A> = A extends fc.Arbitrary<infer T> ? T : never;

const AHEAD = ENGINE_ORDERS.filter((o) => ENGINE_ORDER_FRACTION[o] >= 0) as EngineOrder[];

/** Every bit of the run state that matters: each state vector, column and pilot, as exact text. */
const bits = (w: World, history = true) => encodePackedCheckpoint(packCheckpoint(w, { history }));

/** Same Float64 bits, element by element (NaN equal to NaN, 0 and −0 told apart). */
function expectSameBits(a: World, b: World, history = true): void {
  expect(b.stepCount).toBe(a.stepCount);
  for (let i = 0; i < a.shipCount; i++) {
    const x = new BigInt64Array(Float64Array.from(a.state(i)).buffer);
    const y = new BigInt64Array(Float64Array.from(b.state(i)).buffer);
    expect(Array.from(y)).toEqual(Array.from(x));
    const pa = a.positionRad(i);
    const pb = b.positionRad(i);
    expect(Object.is(pa.latRad, pb.latRad) && Object.is(pa.lngRad, pb.lngRad)).toBe(true);
    expect(Object.is(a.rudderRad(i), b.rudderRad(i))).toBe(true);
  }
  expect(bits(b, history)).toBe(bits(a, history));
}

/** A live action at a step: a rudder command, an engine order, or the page's autopilot engaging. */
type Live =
  | { step: number; ship: number; kind: 'rudder'; deg: number }
  | { step: number; ship: number; kind: 'engine'; order: EngineOrder }
  | { step: number; ship: number; kind: 'heading'; deg: number }
  | { step: number; ship: number; kind: 'off' };

function applyLive(w: World, live: readonly Live[], step: number): void {
  for (const a of live) {
    if (a.step !== step || a.ship >= w.shipCount) continue;
    if (a.kind === 'rudder') w.setRudderCommand(a.ship, degToRad(a.deg));
    else if (a.kind === 'engine') w.setEngineOrder(a.ship, a.order);
    else if (a.kind === 'heading') {
      // Refused (RangeError) where the ship cannot be identified, e.g. MMG at Stop: alike in both runs.
      try {
        attachAutopilot(w, a.ship, { mode: 'heading', headingRad: degToRad(a.deg) });
      } catch (e) {
        if (!(e instanceof RangeError)) throw e;
      }
    } else w.setAutopilot(a.ship, null);
  }
}

/** Runs `steps` steps from the world's step count, applying the live actions due before each. */
function runOn(w: World, live: readonly Live[], steps: number): void {
  for (let k = 0; k < steps; k++) {
    applyLive(w, live, w.stepCount);
    w.step();
  }
}

const shipArb = fc.record({
  mmg: fc.boolean(),
  kPrime: fc.double({ min: 0.8, max: 3, noNaN: true }),
  tPrime: fc.double({ min: 0.8, max: 6, noNaN: true }),
  headingDeg: fc.double({ min: 0, max: 359, noNaN: true }),
  rudder: fc.array(
    fc.record({ atS: fc.double({ min: 0, max: 120, noNaN: true }), deg: fc.integer({ min: -35, max: 35 }) }),
    {
      maxLength: 4,
    },
  ),
  engine: fc.array(
    fc.record({ atS: fc.double({ min: 0, max: 120, noNaN: true }), order: fc.constantFrom(...AHEAD) }),
    {
      maxLength: 2,
    },
  ),
  pilot: fc.constantFrom('none', 'heading', 'route'),
  pilotDeg: fc.integer({ min: 0, max: 359 }),
  // Route waypoints a few hundred metres ahead, so legs are passed inside the run (none at the
  // start: a route whose only waypoint is the start is refused, scenarioRules.ts).
  legs: fc.array(
    fc
      .record({
        dN: fc.double({ min: -0.006, max: 0.006, noNaN: true }),
        dE: fc.double({ min: -0.006, max: 0.006, noNaN: true }),
      })
      .filter((l) => Math.hypot(l.dN, l.dE) > 1e-4),
    {
      minLength: 1,
      maxLength: 3,
    },
  ),
});

const scenarioArb = fc.record({
  dtS: fc.constantFrom(0.05, 0.1, 0.2),
  ships: fc.array(shipArb, { minLength: 1, maxLength: 3 }),
  wind: fc.option(
    fc.record({
      fromDeg: fc.integer({ min: 0, max: 359 }),
      speedKn: fc.integer({ min: 0, max: 40 }),
      gustKn: fc.integer({ min: 0, max: 10 }),
      seed: fc.integer({ min: 0, max: 1000 }),
    }),
  ),
  current: fc.option(
    fc.record({
      setDeg: fc.integer({ min: 0, max: 359 }),
      driftKn: fc.double({ min: 0, max: 3, noNaN: true }),
    }),
  ),
});

function toScenario(g: ArbValue<typeof scenarioArb>): Scenario {
  return validateScenario({
    version: 1,
    name: 'checkpoint property',
    dtS: g.dtS,
    environment: { ...(g.wind ? { wind: g.wind } : {}), ...(g.current ? { current: g.current } : {}) },
    ships: g.ships.map((s, i) => {
      const lat = 1.2 + 0.05 * i;
      const lng = 103.7;
      return {
        name: `Ship ${i}`,
        model: s.mmg
          ? { type: 'mmg', preset: 'KVLCC2' }
          : { type: 'nomoto', kPrime: s.kPrime, tPrime: s.tPrime },
        lengthM: 320,
        breadthM: 58,
        speedKn: 15.5,
        rudder: { rateDegPerS: 2.32, maxDeg: 35 },
        start: { latDeg: lat, lngDeg: lng, headingDeg: s.headingDeg },
        rudderCommands: s.rudder,
        ...(s.engine.length ? { engineCommands: s.engine } : {}),
        ...(s.pilot === 'heading' ? { autopilot: { mode: 'heading', headingDeg: s.pilotDeg } } : {}),
        ...(s.pilot === 'route'
          ? {
              autopilot: {
                mode: 'route',
                waypoints: s.legs.map((l, k) => ({
                  latDeg: lat + l.dN * (k + 1),
                  lngDeg: lng + l.dE * (k + 1),
                })),
              },
            }
          : {}),
      };
    }),
  });
}

const liveArb = (maxStep: number): fc.Arbitrary<Live[]> =>
  fc.array(
    fc.oneof(
      fc.record({
        step: fc.integer({ min: 0, max: maxStep }),
        ship: fc.integer({ min: 0, max: 2 }),
        kind: fc.constant('rudder' as const),
        deg: fc.integer({ min: -40, max: 40 }),
      }),
      fc.record({
        step: fc.integer({ min: 0, max: maxStep }),
        ship: fc.integer({ min: 0, max: 2 }),
        kind: fc.constant('engine' as const),
        order: fc.constantFrom(...AHEAD),
      }),
      fc.record({
        step: fc.integer({ min: 0, max: maxStep }),
        ship: fc.integer({ min: 0, max: 2 }),
        kind: fc.constant('heading' as const),
        deg: fc.integer({ min: 0, max: 359 }),
      }),
      fc.record({
        step: fc.integer({ min: 0, max: maxStep }),
        ship: fc.integer({ min: 0, max: 2 }),
        kind: fc.constant('off' as const),
      }),
    ),
    { maxLength: 8 },
  );

describe('restoring a packed checkpoint', () => {
  it('every ShipColumns column is in the checkpoint', () => {
    const c = new ShipColumns();
    c.add();
    const columns = Object.entries(c)
      .filter(([, v]) => v instanceof Float64Array)
      .map(([k]) => k)
      .sort();
    expect([...SHIP_COLUMN_NAMES].sort()).toEqual(columns);
  });

  it('restored (through its JSON) and stepped on, a world gives the bits of the run it came from', () => {
    fc.assert(
      fc.property(
        scenarioArb,
        fc.integer({ min: 0, max: 900 }),
        fc.integer({ min: 1, max: 900 }),
        liveArb(1800),
        (g, before, after, live) => {
          const scenario = toScenario(g);
          let a: World;
          try {
            a = buildWorld(scenario);
          } catch (e) {
            // An autopilot on a ship at Stop from t = 0 cannot be identified: refused, not a case here.
            if (e instanceof ScenarioError) return fc.pre(false);
            throw e;
          }
          runOn(a, live, before);
          // As the page stores it: as IndexedDB keeps it (a structured clone), and as JSON.
          const packed = structuredClone(packCheckpoint(a));
          const packedText = encodePackedCheckpoint(packCheckpoint(a));
          runOn(a, live, after);
          const b = buildWorld(scenario);
          restoreCheckpoint(b, packed);
          const c = buildWorld(scenario);
          restoreCheckpoint(c, decodePackedCheckpoint(packedText));
          for (const w of [b, c]) {
            expect(w.stepCount).toBe(before);
            runOn(w, live, after);
            expectSameBits(a, w);
            // The histories too: the rest of the run records the same commands.
            for (let i = 0; i < a.shipCount; i++) {
              expect(w.commandHistory(i)).toEqual(a.commandHistory(i));
              expect(w.engineHistory(i)).toEqual(a.engineHistory(i));
            }
          }
        },
      ),
      { numRuns: 100 },
    );
  });

  it('a long MMG route run: restored after waypoints are passed, it follows the rest of the route exactly', () => {
    const scenario = validateScenario({
      version: 1,
      name: 'route',
      dtS: 0.05,
      environment: {
        wind: { fromDeg: 30, speedKn: 25, gustKn: 6, seed: 7 },
        current: { setDeg: 180, driftKn: 1.5 },
      },
      ships: [
        {
          name: 'KVLCC2',
          model: { type: 'mmg', preset: 'KVLCC2' },
          lengthM: 320,
          breadthM: 58,
          speedKn: 15.5,
          rudder: { rateDegPerS: 1.76, maxDeg: 35 },
          start: { latDeg: 1.2, lngDeg: 103.7, headingDeg: 87 },
          engineCommands: [{ atS: 300, order: 'half_ahead' }],
          autopilot: {
            mode: 'route',
            waypoints: [
              { latDeg: 1.205, lngDeg: 103.73 },
              { latDeg: 1.225, lngDeg: 103.76 },
              { latDeg: 1.24, lngDeg: 103.8 },
            ],
          },
        },
      ],
    });
    const a = buildWorld(scenario);
    a.steps(Math.round(900 / 0.05));
    const cp = decodePackedCheckpoint(encodePackedCheckpoint(packCheckpoint(a)));
    const pilot = unpackCheckpoint(cp).pilots[0];
    expect(pilot?.kind).toBe('route');
    const passed = (pilot?.fields.guidance as { passed: number[] }).passed;
    expect(passed.length).toBeGreaterThan(0);
    a.steps(Math.round(900 / 0.05));
    const b = buildWorld(scenario);
    restoreCheckpoint(b, cp);
    b.steps(Math.round(900 / 0.05));
    expectSameBits(a, b);
  });

  it('an autopilot engaged right after a restore, mid engine ramp, steers as it would have', () => {
    // The pilot's profile is identified at the revolutions the model was last set to.
    const ship = { ...shipOf(true), engine: [{ atS: 0, order: 'half_ahead' as const }] };
    const scenario = toScenario({ dtS: 0.05, wind: null, current: null, ships: [ship] });
    const live: Live[] = [{ step: 200, ship: 0, kind: 'heading', deg: 30 }];
    const a = buildWorld(scenario);
    runOn(a, live, 200);
    const cp = encodePackedCheckpoint(packCheckpoint(a));
    runOn(a, live, 600);
    const b = buildWorld(scenario);
    restoreCheckpoint(b, decodePackedCheckpoint(cp));
    runOn(b, live, 600);
    expect(a.autopilot(0)).not.toBeNull();
    expectSameBits(a, b);
  });

  it('a world rebuilt from a checkpoint without histories lists its schedule as received', () => {
    const scenario = toScenario({
      dtS: 0.05,
      wind: null,
      current: null,
      ships: [
        {
          mmg: false,
          kPrime: 1.4,
          tPrime: 2.9,
          headingDeg: 0,
          rudder: [
            { atS: 10, deg: 20 },
            { atS: 50, deg: -5 },
          ],
          engine: [],
          pilot: 'none',
          pilotDeg: 0,
          legs: [{ dN: 0, dE: 0 }],
        },
      ],
    });
    const a = buildWorld(scenario);
    a.steps(600);
    const b = buildWorld(scenario);
    restoreCheckpoint(b, packCheckpoint(a, { history: false }));
    expect(b.commandHistory(0)).toEqual([{ atS: 10, rad: degToRad(20) }]);
    a.steps(600);
    b.steps(600);
    expectSameBits(a, b, false);
  });

  it('refuses a checkpoint of another world, and bad text, naming what is wrong', () => {
    const one = buildWorld(toScenario({ dtS: 0.05, wind: null, current: null, ships: [shipOf(false)] }));
    const two = buildWorld(
      toScenario({ dtS: 0.05, wind: null, current: null, ships: [shipOf(false), shipOf(true)] }),
    );
    expect(() => restoreCheckpoint(two, packCheckpoint(one))).toThrow(/1 ships, the world 2/);
    const mmg = buildWorld(toScenario({ dtS: 0.05, wind: null, current: null, ships: [shipOf(true)] }));
    expect(() => restoreCheckpoint(mmg, packCheckpoint(one))).toThrow(CheckpointError);
    expect(() => decodePackedCheckpoint('{')).toThrow(/not a checkpoint/);
    expect(() => decodePackedCheckpoint('{"version":2}')).toThrow(/checkpoint dtS: must be a number/);
    const text = encodePackedCheckpoint(packCheckpoint(one)).replace(
      '"columns":{"$f64":"',
      '"columns":{"$f64":"!',
    );
    expect(text).toContain('"columns":{"$f64":"!');
    expect(() => decodePackedCheckpoint(text)).toThrow(/base64/);
  });

  it('restores only a pilot’s own known fields: a crafted __proto__ or constructor key reaches no prototype', () => {
    const ship = { ...shipOf(false), pilot: 'heading' as const, pilotDeg: 40 };
    const scenario = toScenario({ dtS: 0.05, wind: null, current: null, ships: [ship] });
    const a = buildWorld(scenario);
    a.steps(300);
    const p = packCheckpoint(a);
    const tokens = [...p.pilots.shapes[0]];
    const at = tokens.indexOf('fields') + 2; // after "fields", "{"
    // Strings live in the shape, so no number moves. Three __proto__ deep from a HeadingPilot is
    // Object.prototype: {"__proto__": {"__proto__": {"__proto__": {"polluted": "1"}}, "beforeStep": "2"},
    // "constructor": {"prototype": {"polluted": "3"}}, "prototype": {"polluted": "4"}, "notAField": "5"}.
    // prettier-ignore
    tokens.splice(at, 0,
      '__proto__', '{', '__proto__', '{', '__proto__', '{', 'polluted', 's', '1', '}', '}', 'beforeStep', 's', '2', '}',
      'constructor', '{', 'prototype', '{', 'polluted', 's', '3', '}', '}',
      'prototype', '{', 'polluted', 's', '4', '}',
      'notAField', 's', '5',
    );
    const crafted = encodePackedCheckpoint({ ...p, pilots: { ...p.pilots, shapes: [tokens] } });
    expect(crafted).toContain('"__proto__"');
    const b = buildWorld(scenario);
    restoreCheckpoint(b, decodePackedCheckpoint(crafted));
    const pilot = b.autopilot(0)!;
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(pilot)).toBe(Object.getPrototypeOf(a.autopilot(0)));
    expect(typeof pilot.beforeStep).toBe('function');
    expect(Object.hasOwn(pilot, 'constructor') || Object.hasOwn(pilot, 'notAField')).toBe(false);
    // The real fields came back: the run goes on exactly.
    a.steps(300);
    b.steps(300);
    expectSameBits(a, b);
  });

  it('the packed form too: a crafted __proto__ in a stored shape is left out', () => {
    const ship = { ...shipOf(false), pilot: 'heading' as const, pilotDeg: 40 };
    const scenario = toScenario({ dtS: 0.05, wind: null, current: null, ships: [ship] });
    const a = buildWorld(scenario);
    a.steps(300);
    const p = packCheckpoint(a);
    const tokens = [...p.pilots.shapes[0]];
    const at = tokens.indexOf('fields') + 2; // after "fields", "{"
    // Strings live in the shape, so no number moves: {"__proto__": {"__proto__": … "polluted": "yes"}}.
    tokens.splice(
      at,
      0,
      '__proto__',
      '{',
      '__proto__',
      '{',
      '__proto__',
      '{',
      'polluted',
      's',
      'yes',
      '}',
      '}',
      '}',
    );
    const crafted = { ...p, pilots: { ...p.pilots, shapes: [tokens] } };
    const stored = decodePackedCheckpoint(encodePackedCheckpoint(crafted));
    const back = unpackCheckpoint(stored);
    // Not assigned (that would set the record's prototype): left out.
    expect(Object.getPrototypeOf(back.pilots[0]!.fields)).toBe(Object.prototype);
    expect(Object.hasOwn(back.pilots[0]!.fields, '__proto__')).toBe(false);
    const b = buildWorld(scenario);
    restoreCheckpoint(b, stored);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(b.autopilot(0))).toBe(Object.getPrototypeOf(a.autopilot(0)));
    a.steps(300);
    b.steps(300);
    expectSameBits(a, b);
  });

  it('keeps the numbers JSON cannot hold: NaN, ±Infinity and −0', () => {
    const w = buildWorld(toScenario({ dtS: 0.05, wind: null, current: null, ships: [shipOf(false)] }));
    const cp: PackedCheckpoint = { ...packCheckpoint(w), dtS: -0 };
    cp.states[3] = -0;
    const back = decodePackedCheckpoint(encodePackedCheckpoint(cp));
    expect(Object.is(back.dtS, -0)).toBe(true);
    expect(Object.is(back.states[3], -0)).toBe(true);
    expect(back.columns[SHIP_COLUMN_NAMES.indexOf('nextCommandAtS')]).toBe(Infinity);
    expect(back.modelRevPerS[0]).toBeNaN();
  });
});

function shipOf(mmg: boolean): ArbValue<typeof shipArb> {
  return {
    mmg,
    kPrime: 1.4,
    tPrime: 2.9,
    headingDeg: 0,
    rudder: [],
    engine: [],
    pilot: 'none',
    pilotDeg: 0,
    legs: [{ dN: 0, dE: 0 }],
  };
}
