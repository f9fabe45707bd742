import { describe, expect, it } from 'vitest';
import { scenarioIssues } from '../helpers';
import { readFileSync } from 'node:fs';
import { buildWorld, loadScenario, validateScenario } from '../../../src/io/scenario';
import { MAX_ISSUES_SHOWN, MAX_JSON_DEPTH, MAX_NAME_LENGTH, MAX_SHIPS } from '../../../src/io/scenarioLimits';

const example = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

const issuesOf = scenarioIssues;
const withShip = (patch: Record<string, unknown>) => {
  const s = structuredClone(example);
  Object.assign(s.ships[0], patch);
  return s;
};
const withTop = (patch: Record<string, unknown>) => ({ ...structuredClone(example), ...patch });

describe('scenario rules: no absurd ship, no endless or unstable run', () => {
  it('breadth against length, with the bound named', () => {
    expect(issuesOf(withShip({ lengthM: 90, breadthM: 100 }))).toEqual([
      'ships[0].breadthM: must be ≤ 0.6 × lengthM = 54 m for a ship 90 m long (got 100)',
    ]);
    expect(issuesOf(withShip({ lengthM: 90, breadthM: 54 }))).toEqual([]);
  });

  it('a step far above the Nomoto time constant is refused, naming T′ and what would do', () => {
    const [msg] = issuesOf(withShip({ model: { type: 'nomoto', kPrime: 1.4, tPrime: 1e-6 } }));
    expect(msg).toMatch(
      /^ships\[0\]\.model\.tPrime: gives a time constant T = T′·L\/U = 0\.0000401 s, shorter than the step dtS = 0\.05 s/,
    );
    expect(msg).toMatch(/need tPrime ≥ 0\.00125 for L = 320 m and U = 15\.5 kn/);
    expect(issuesOf(withShip({ lengthM: 0.01, breadthM: 0.005 }))[0]).toMatch(
      /^ships\[0\]\.lengthM: must be ≥ 1 m/,
    );
    // the same ship with a step it can take runs
    expect(
      issuesOf({ ...withShip({ model: { type: 'nomoto', kPrime: 1.4, tPrime: 0.002 } }), dtS: 0.05 }),
    ).toEqual([]);
  });

  it("a route whose only waypoint is the ship's start is refused (no leg to follow); one away from it is taken", () => {
    const start = example.ships[0].start;
    const route = (waypoints: unknown[]) => withShip({ autopilot: { mode: 'route', waypoints } });
    expect(issuesOf(route([{ latDeg: start.latDeg, lngDeg: start.lngDeg }]))).toEqual([
      `ships[0].autopilot.waypoints[0]: is the ship's start, so the route has no leg to follow: give a waypoint away from the start, or { "mode": "heading", "headingDeg": … } to hold a course (got ${start.latDeg}, ${start.lngDeg})`,
    ]);
    expect(issuesOf(route([{ latDeg: start.latDeg + 0.01, lngDeg: start.lngDeg }]))).toEqual([]);
    // the start as the first of several waypoints: the next leg gives the course
    expect(
      issuesOf(
        route([
          { latDeg: start.latDeg, lngDeg: start.lngDeg },
          { latDeg: start.latDeg + 0.01, lngDeg: start.lngDeg },
        ]),
      ),
    ).toEqual([]);
  });

  it('dtS, heading, names and rudder commands have sane bounds', () => {
    expect(issuesOf(withTop({ dtS: 1e-9 }))).toEqual([
      'dtS: must be ≥ 0.001 s (a finer step only costs time) (got 1e-9)',
    ]);
    expect(issuesOf(withTop({ dtS: 5e-324 }))[0]).toMatch(/^dtS: must be ≥ 0\.001 s/);
    expect(issuesOf(withShip({ start: { latDeg: 0, lngDeg: 0, headingDeg: 1e308 } }))).toEqual([
      'ships[0].start.headingDeg: must be ≤ 360° (got 1e+308)',
    ]);
    expect(issuesOf(withShip({ start: { latDeg: 0, lngDeg: 0, headingDeg: -90 } }))).toEqual([]);
    expect(issuesOf(withShip({ name: 'x'.repeat(MAX_NAME_LENGTH + 1) }))[0]).toMatch(
      /^ships\[0\]\.name: must be at most 200 characters \(got "xxx/,
    );
    expect(issuesOf(withTop({ name: 'y'.repeat(50e6) }))[0]).toMatch(/^name: must be at most 200 characters/);
    expect(issuesOf(withShip({ rudderCommands: [{ atS: 0, deg: 40 }] }))).toEqual([
      "ships[0].rudderCommands[0].deg: must be within ±35° (this ship's rudder.maxDeg) (got 40)",
    ]);
  });

  it('a preset named __proto__ gets a plain message', () => {
    expect(issuesOf(withShip({ model: { type: 'mmg', preset: '__proto__' } }))).toEqual([
      'ships[0].model.preset: must be a built-in MMG preset: "KVLCC2" (got "__proto__")',
    ]);
  });

  it("the sim's internal names never reach a message: the file's own names and units do", () => {
    const s = validateScenario(structuredClone(example));
    const bad = { ...s, ships: [{ ...s.ships[0], rudder: { rateDegPerS: 0, maxDeg: 35 } }] };
    expect(() => buildWorld(bad)).toThrow('ships[0].rudder.rateDegPerS: must be > 0 (got 0)');
    const noSpeed = { ...s, ships: [{ ...s.ships[0], speedKn: 0 }] };
    expect(() => buildWorld(noSpeed)).toThrow('ships[0].speedKn: must be > 0 (got 0)');
  });

  it('deep nesting and millions of problems end in a short message, not a stack overflow', () => {
    const deep = '{"version":1,"ships":' + '['.repeat(1e6) + ']'.repeat(1e6) + '}';
    let msg = '';
    try {
      loadScenario(deep);
    } catch (e) {
      msg = (e as Error).message;
    }
    expect(msg).toMatch(new RegExp(`^ships\\[0\\].*: nested deeper than ${MAX_JSON_DEPTH} levels`));

    const manyShips = withTop({ ships: Array.from({ length: MAX_SHIPS + 1 }, () => ({})) });
    expect(issuesOf(manyShips)).toEqual([
      `ships: lists ${MAX_SHIPS + 1} ships, more than the limit of ${MAX_SHIPS} per file`,
    ]);

    const badShips = issuesOf(withTop({ ships: Array.from({ length: MAX_SHIPS }, () => ({})) }));
    expect(badShips.length).toBe(MAX_ISSUES_SHOWN + 1);
    expect(badShips.at(-1)).toBe(`… and more problems (only the first ${MAX_ISSUES_SHOWN} are listed)`);

    const badCommands = issuesOf(withShip({ rudderCommands: Array.from({ length: 1e6 }, () => ({})) }));
    expect(badCommands.length).toBe(MAX_ISSUES_SHOWN + 1);
    expect(badCommands[0]).toBe('ships[0].rudderCommands[0].atS: must be a finite number (got nothing)');
  });
});

describe('scenario rules: astern engine orders', () => {
  it('an astern order to a Nomoto ship is refused naming the field; an MMG ship takes it', () => {
    const astern = {
      engineCommands: [
        { atS: 0, order: 'stop' },
        { atS: 60, order: 'half_astern' },
      ],
    };
    expect(issuesOf(withShip(astern))).toEqual([
      'ships[0].engineCommands[1].order: astern is not modelled for Nomoto ships (K′ and T′ describe a ship with headway; use an MMG ship, or "stop") (got half_astern)',
    ]);
    expect(issuesOf(withShip({ ...astern, model: { type: 'mmg', preset: 'KVLCC2' } }))).toEqual([]);
  });
});
