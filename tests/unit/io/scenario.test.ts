import { describe, expect, it } from 'vitest';
import { scenarioIssues } from '../helpers';
import { readFileSync } from 'node:fs';
import {
  buildWorld,
  loadScenario,
  recordedScenario,
  scenarioToJson,
  validateScenario,
} from '../../../src/io/scenario';
import { degToRad } from '../../../src/units/units';

const example = readFileSync('examples/vlcc-35-turn.json', 'utf8');

const issuesOf = scenarioIssues;

function withShip(patch: Record<string, unknown>) {
  const s = JSON.parse(example);
  Object.assign(s.ships[0], patch);
  return s;
}

describe('scenario file', () => {
  it('loads the example with defaults filled in', () => {
    const s = loadScenario(example);
    expect(s.version).toBe(1);
    expect(s.dtS).toBe(0.05);
    expect(s.ships[0].rudder.maxDeg).toBe(35);
    const w = buildWorld(s);
    expect(w.shipCount).toBe(1);
    expect(w.dtS).toBe(0.05);
  });

  it('names the field path and the value of every error', () => {
    expect(issuesOf(withShip({ speedKn: 0 }))).toEqual([
      'ships[0].speedKn: must be ≥ 0.1 kn (a ship slower than that does not answer its rudder) (got 0)',
    ]);
    expect(issuesOf(withShip({ lengthM: -3 }))).toEqual(['ships[0].lengthM: must be ≥ 1 m (got -3)']);
    expect(issuesOf(withShip({ speedKn: 'fast' }))[0]).toMatch(
      /^ships\[0\]\.speedKn: must be a finite number \(got "fast"\)/,
    );
    expect(issuesOf(withShip({ speedKn: 900 }))[0]).toMatch(/^ships\[0\]\.speedKn: must be ≤ 60 kn/);
    expect(issuesOf(withShip({ start: { latDeg: 95, lngDeg: 0, headingDeg: 0 } }))).toEqual([
      'ships[0].start.latDeg: must be ≤ 89 (got 95)',
    ]);
    expect(issuesOf(withShip({ model: { type: 'nomoto', kPrime: 1.4 } }))[0]).toMatch(
      /^ships\[0\]\.model\.tPrime: /,
    );
    expect(issuesOf(withShip({ model: { type: 'bogus' } }))[0]).toMatch(/^ships\[0\]\.model(\.type)?: /);
    expect(issuesOf(withShip({ rudderCommands: [{ atS: -1, deg: 5 }] }))).toEqual([
      'ships[0].rudderCommands[0].atS: must be ≥ 0 (got -1)',
    ]);
    expect(issuesOf(withShip({ colour: 'red' }))).toEqual(['ships[0]: unknown field "colour"']);
    expect(issuesOf({ ...JSON.parse(example), version: 2 })[0]).toMatch(/^version: must be 1/);
    expect(issuesOf({ ...JSON.parse(example), ships: [] })[0]).toMatch(/^ships: must list at least one ship/);
  });

  it('gives every ship a role ("own" by default, as old files meant) and an optional ghostOf', () => {
    const s = loadScenario(example);
    expect(s.ships[0].role).toBe('own');
    expect(s.ships[0].ghostOf).toBeUndefined();
    expect(JSON.parse(scenarioToJson(s)).ships[0].role).toBe('own'); // saved files say it
    const two = JSON.parse(example);
    two.ships.push({ ...two.ships[0], name: 'Compare', role: 'own', ghostOf: 0 });
    two.ships.push({ ...two.ships[0], name: 'Tanker', role: 'traffic' });
    const v = validateScenario(two);
    expect(v.ships.map((x) => [x.role, x.ghostOf])).toEqual([
      ['own', undefined],
      ['own', 0],
      ['traffic', undefined],
    ]);
    expect(buildWorld(v).spec(2).role).toBe('traffic');
    expect(buildWorld(v).spec(1).ghostOf).toBe(0);
    expect(issuesOf(withShip({ role: 'captain' }))).toEqual([
      'ships[0].role: must be "own" or "traffic" (got "captain")',
    ]);
    expect(issuesOf({ ...two, ships: [two.ships[0], { ...two.ships[1], ghostOf: 5 }] })).toEqual([
      'ships[1].ghostOf: must be the index of another ship, 0 to 1 (got 5)',
    ]);
    expect(issuesOf(withShip({ ghostOf: 0 }))[0]).toMatch(
      /^ships\[0\]\.ghostOf: must be the index of another ship/,
    );
    expect(issuesOf(withShip({ ghostOf: 0.5 }))[0]).toMatch(
      /^ships\[0\]\.ghostOf: must be a whole ship index/,
    );
  });

  it('reports invalid JSON clearly', () => {
    expect(() => loadScenario('{ "version": 1, ')).toThrow(/^not valid JSON/);
  });

  it('writes back a scenario that replays the commands a run received', () => {
    const s = loadScenario(example);
    const w = buildWorld(s);
    w.steps(100);
    w.setRudderCommand(0, degToRad(-15));
    w.steps(100);
    const rec = recordedScenario(s, w);
    expect(rec.durationS).toBe(10); // the time run so far: `npm run simulate` replays it as it is
    expect(rec.ships[0].rudderCommands).toEqual([
      { atS: 0, deg: 35 },
      { atS: 5, deg: -15 },
    ]);
    const again = buildWorld(loadScenario(scenarioToJson(rec)));
    again.steps(200);
    expect(again.shipSnapshot(0).headingDeg).toBeCloseTo(w.shipSnapshot(0).headingDeg, 9);
  });
});
