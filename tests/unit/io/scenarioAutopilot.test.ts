/**
 * The scenario's per-ship `autopilot` field (src/io/scenarioSchema.ts, scenario.ts): validated with
 * messages that name the field, expanded into a pilot at buildWorld, kept by recordedScenario.
 */
import { describe, expect, it } from 'vitest';
import { scenarioIssues } from '../helpers';
import { readFileSync } from 'node:fs';
import { buildWorld, loadScenario, recordedScenario, validateScenario } from '../../../src/io/scenario';
import { HeadingPilot, RoutePilot } from '../../../src/sim/autopilot/index';

const base = JSON.parse(readFileSync('examples/vlcc-35-turn.json', 'utf8'));

function scenarioWith(...autopilots: unknown[]) {
  const s = structuredClone(base);
  s.ships = autopilots.map((a, i) => ({
    ...structuredClone(base.ships[0]),
    name: `ship ${i}`,
    rudderCommands: [],
    ...(a === undefined ? {} : { autopilot: a }),
  }));
  return s;
}

const issuesOf = scenarioIssues;

const route = {
  mode: 'route',
  waypoints: [
    { latDeg: 22.25, lngDeg: 91.8 },
    { latDeg: 22.25, lngDeg: 91.9 },
  ],
};

describe('scenario autopilot field', () => {
  it('accepts heading and route pilots and builds them into the world', () => {
    const s = validateScenario(scenarioWith(undefined, { mode: 'heading', headingDeg: 90 }, route));
    const w = buildWorld(s);
    expect(w.autopilot(0)).toBeNull();
    expect(w.autopilot(1)).toBeInstanceOf(HeadingPilot);
    expect((w.autopilot(1) as HeadingPilot).headingRad).toBeCloseTo(Math.PI / 2, 15);
    expect(w.autopilot(2)).toBeInstanceOf(RoutePilot);
    w.steps(Math.round(600 / w.dtS));
    expect(w.shipSnapshot(1).headingDeg).toBeGreaterThan(60);
    expect(w.commandHistory(2).length).toBeGreaterThan(0);
    // A recorded run keeps the pilot (and the commands it gave).
    expect(recordedScenario(s, w).ships[2].autopilot).toEqual(route);
  });

  it('names the bad field', () => {
    const bad = scenarioWith(
      { mode: 'heading' },
      {
        mode: 'route',
        waypoints: [
          { latDeg: 1.2, lngDeg: 103.8 },
          { latDeg: 95, lngDeg: 103.9 },
        ],
      },
      { mode: 'route', waypoints: [] },
      { mode: 'track', headingDeg: 3 },
      { mode: 'heading', headingDeg: 10, speedKn: 3 },
      { mode: 'route', waypoints: [{ latDeg: 1.2, lngDeg: 190 }] },
    );
    const issues = issuesOf(bad);
    const has = (prefix: string) =>
      expect(
        issues.some((i) => i.startsWith(prefix)),
        `${prefix} in\n${issues.join('\n')}`,
      ).toBe(true);
    has('ships[0].autopilot.headingDeg: must be a finite number');
    has('ships[1].autopilot.waypoints[1].latDeg: must be ≤ 89 (got 95)');
    has('ships[2].autopilot.waypoints: must list at least one waypoint');
    has('ships[3].autopilot.mode: must be { "mode": "heading"');
    has('ships[4].autopilot: unknown field "speedKn"');
    has('ships[5].autopilot.waypoints[0].lngDeg: must be ≤ 180 (got 190)');
    expect(issues).toHaveLength(6);
  });

  it('a recorded run of an autopiloted ship (pilot and its commands both kept) replays bit for bit', () => {
    const s = validateScenario(scenarioWith(route));
    const w = buildWorld(s);
    w.steps(Math.round(900 / w.dtS));
    const again = buildWorld(validateScenario(JSON.parse(JSON.stringify(recordedScenario(s, w)))));
    again.steps(Math.round(900 / again.dtS));
    expect(Array.from(again.state(0))).toEqual(Array.from(w.state(0)));
  });

  it('the example route-mmg.json loads with a route pilot', () => {
    const s = loadScenario(readFileSync('examples/route-mmg.json', 'utf8'));
    expect(s.ships[0].autopilot?.mode).toBe('route');
    expect(buildWorld(s).autopilot(0)).toBeInstanceOf(RoutePilot);
  }, 60_000);
});
