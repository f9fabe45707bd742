/** Scenario `traffic` / `encounters` sections: messages naming the field, expansion, land refusal, events CSV. */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { scenarioIssues } from '../helpers';

import {
  ScenarioError,
  buildWorld,
  loadScenario,
  recordedScenario,
  validateScenario,
} from '../../../src/io/scenario';
import { generatedShips } from '../../../src/io/trafficScenario';
import { EVENTS_CSV_HEADER, eventsCsv } from '../../../src/io/eventsCsv';
import { landIndex10m } from '../../../src/cli/landIndexNode';
import type { TrafficEvent } from '../../../src/sim/traffic/encounters';

const strait = readFileSync('examples/singapore-strait-traffic.json', 'utf8');

const issuesOf = scenarioIssues;

function withTraffic(patch: Record<string, unknown>, drop: string[] = []) {
  const s = JSON.parse(strait);
  Object.assign(s.traffic, patch);
  for (const k of drop) delete s.traffic[k];
  return s;
}

describe('traffic and encounters sections', () => {
  it('bad values get a message naming the field', () => {
    expect(issuesOf(withTraffic({ count: 0 }))[0]).toMatch(/^traffic\.count: must be ≥ 1/);
    expect(issuesOf(withTraffic({ seed: 1.5 }))[0]).toMatch(/^traffic\.seed: must be a whole number/);
    expect(issuesOf(withTraffic({ speedKn: { min: 12, max: 8 } }))[0]).toMatch(
      /^traffic\.speedKn\.min: min must be ≤ max/,
    );
    expect(
      issuesOf(
        withTraffic({ lane: { from: { latDeg: 1, lngDeg: 2 }, to: { latDeg: 1, lngDeg: 2 }, widthM: 10 } }),
      )[0],
    ).toMatch(/^traffic\.lane\.to: must differ from lane\.from/);
    expect(issuesOf(withTraffic({ area: { south: 1.4, west: 103.6, north: 1.1, east: 104.2 } }))[0]).toMatch(
      /^traffic: give exactly one of "area" or "lane"|^traffic\.area\.north: must be north of south/,
    );
    expect(issuesOf(withTraffic({}, ['lane']))[0]).toMatch(/^traffic: give exactly one of "area" or "lane"/);
    expect(issuesOf(withTraffic({ model: 'kt' }))[0]).toMatch(/^traffic\.model: must be "nomoto" or "mmg"/);
    expect(issuesOf(withTraffic({ colour: 'red' }))[0]).toMatch(/^traffic: unknown field "colour"/);
    const s = JSON.parse(strait);
    s.encounters.cpaAlarmM = -1;
    expect(issuesOf(s)[0]).toMatch(/^encounters\.cpaAlarmM: must be ≥ 1/);
  });

  it('expands into the file ships then the generated ones (role traffic, route autopilot); never written back', () => {
    const scenario = loadScenario(strait);
    const world = buildWorld(scenario);
    expect(world.shipCount).toBe(1 + 200);
    expect(world.spec(0).name).toBe('Own');
    const gen = generatedShips(scenario);
    expect(gen).toHaveLength(200);
    expect(gen[0].role).toBe('traffic');
    expect(gen[0].autopilot.mode).toBe('route');
    expect(gen[0].autopilot.waypoints.length).toBeGreaterThan(0);
    expect(world.spec(1).name).toBe(gen[0].name);
    const saved = recordedScenario(scenario, world);
    expect(saved.ships).toHaveLength(1);
    expect(saved.traffic).toEqual(scenario.traffic);
  });

  it('a ship starting on land is refused at load with a message naming it', () => {
    const s = JSON.parse(strait);
    s.ships.push({
      ...s.ships[0],
      name: 'Sentosa Express',
      start: { latDeg: 1.35, lngDeg: 103.82, headingDeg: 0 },
    });
    const scenario = validateScenario(s);
    expect(() => buildWorld(scenario, { land: landIndex10m() })).toThrow(ScenarioError);
    try {
      buildWorld(scenario, { land: landIndex10m() });
    } catch (e) {
      expect((e as ScenarioError).issues).toEqual([
        'ships[1] ("Sentosa Express"): starts on land at 1.35000°, 103.82000° (its hull outline meets the coastline)',
      ]);
    }
    // without the coastline nothing is checked (the page before land has loaded)
    expect(buildWorld(scenario).shipCount).toBe(202);
  });
});

describe('events CSV', () => {
  it('has the contract header and leaves the cells that do not apply empty', () => {
    const events: TrafficEvent[] = [
      {
        tS: 12,
        kind: 'cpa_alarm',
        ship: 0,
        other: 1,
        cpaM: 512.345,
        tcpaS: 700.04,
        latDeg: 1.2,
        lngDeg: 103.9,
        encounter: 'head-on',
      },
      { tS: 40.5, kind: 'collision', ship: 1, other: 0, cpaM: null, tcpaS: null, latDeg: -0.5, lngDeg: -180 },
      { tS: 41, kind: 'grounding', ship: 1, other: null, cpaM: null, tcpaS: null, latDeg: 1, lngDeg: 2 },
    ];
    const names = ['Own', 'Ship, "B"'];
    expect(EVENTS_CSV_HEADER).toBe('t_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg');
    expect(eventsCsv(events, (i) => names[i]).split('\n')).toEqual([
      EVENTS_CSV_HEADER,
      '12.000,cpa_alarm,Own,"Ship, ""B""",512.3,700.0,1.20000000,103.90000000',
      '40.500,collision,"Ship, ""B""",Own,,,-0.50000000,180.00000000',
      '41.000,grounding,"Ship, ""B""",,,,1.00000000,2.00000000',
      '',
    ]);
  });
});
