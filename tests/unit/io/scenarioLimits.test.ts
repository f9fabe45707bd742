/**
 * The environment and position limits are io/scenarioLimits.ts's named constants, read by the file
 * schema and by the page's Environment panel alike: at the limit accepted, just past it refused,
 * naming the limit — in every place a file carries such a value.
 */
import { describe, expect, it } from 'vitest';
import { ScenarioError, loadScenario } from '../../../src/io/scenario';
import * as L from '../../../src/io/scenarioLimits';
import { EMPTY_ENVIRONMENT_TEXTS, environmentFromTexts } from '../../../src/app/form/environmentSettings';

const ship = (over: object = {}) => ({
  name: 'A',
  model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
  lengthM: 100,
  breadthM: 16,
  speedKn: 10,
  rudder: { rateDegPerS: 2 },
  start: { latDeg: 22, lngDeg: 91, headingDeg: 0 },
  ...over,
});

function issues(s: object): string[] {
  try {
    loadScenario(JSON.stringify({ version: 1, durationS: 1, ships: [ship()], ...s }));
  } catch (e) {
    if (e instanceof ScenarioError) return [...e.issues];
    throw e;
  }
  return [];
}

const next = (x: number) => x + Math.max(Math.abs(x), 1) * 1e-12;

describe('scenario limits', () => {
  it('current drift, wind speed and gusts: up to the named limits, not past them', () => {
    const env = (environment: object) => issues({ environment });
    expect(env({ current: { setDeg: 0, driftKn: L.MAX_CURRENT_DRIFT_KN } })).toEqual([]);
    expect(env({ current: { setDeg: 0, driftKn: next(L.MAX_CURRENT_DRIFT_KN) } })[0]).toContain(
      `environment.current.driftKn: must be ≤ ${L.MAX_CURRENT_DRIFT_KN} kn`,
    );
    const point = (driftKn: number) => ({
      current: { points: [{ latDeg: 0, lngDeg: 0, setDeg: 0, driftKn }] },
    });
    expect(env(point(L.MAX_CURRENT_DRIFT_KN))).toEqual([]);
    expect(env(point(next(L.MAX_CURRENT_DRIFT_KN)))[0]).toContain(`must be ≤ ${L.MAX_CURRENT_DRIFT_KN} kn`);
    expect(env({ wind: { fromDeg: 0, speedKn: L.MAX_WIND_KN, gustKn: L.MAX_WIND_KN } })).toEqual([]);
    expect(env({ wind: { fromDeg: 0, speedKn: next(L.MAX_WIND_KN) } })[0]).toContain(
      `environment.wind.speedKn: must be ≤ ${L.MAX_WIND_KN} kn`,
    );
    expect(env({ wind: { fromDeg: 0, speedKn: 1, gustKn: next(L.MAX_WIND_KN) } })[0]).toContain(
      `environment.wind.gustKn: must be ≤ ${L.MAX_WIND_KN} kn`,
    );
  });

  it('latitudes and longitudes of starts, waypoints, current points and recorded tracks', () => {
    const lat = L.MAX_ABS_LAT_DEG;
    const lng = L.MAX_ABS_LNG_DEG;
    const where = (latDeg: number, lngDeg: number) => [
      issues({ ships: [ship({ start: { latDeg, lngDeg, headingDeg: 0 } })] }),
      issues({ ships: [ship({ autopilot: { mode: 'route', waypoints: [{ latDeg, lngDeg }] } })] }),
      issues({ environment: { current: { points: [{ latDeg, lngDeg, setDeg: 0, driftKn: 1 }] } } }),
      issues({
        ships: [
          ship({
            model: { type: 'recorded', track: [{ atS: 0, latDeg, lngDeg }] },
            start: { latDeg, lngDeg, headingDeg: 0 },
          }),
        ],
      }),
    ];
    expect(where(-lat, lng)).toEqual([[], [], [], []]);
    expect(where(lat, -lng)).toEqual([[], [], [], []]);
    for (const found of where(next(lat), 0))
      expect(found[0]).toMatch(new RegExp(`latDeg: must be ≤ ${lat} `));
    for (const found of where(0, -next(lng)))
      expect(found[0]).toMatch(new RegExp(`lngDeg: must be ≥ −${lng} `));
  });

  it("the Environment panel refuses what the file does, by the same limit, naming the panel's field", () => {
    const panel = (t: Partial<typeof EMPTY_ENVIRONMENT_TEXTS>) =>
      environmentFromTexts({ ...EMPTY_ENVIRONMENT_TEXTS, ...t });
    expect(panel({ currentSetDeg: '0', currentDriftKn: String(L.MAX_CURRENT_DRIFT_KN) })).not.toHaveProperty(
      'issues',
    );
    expect(panel({ currentSetDeg: '0', currentDriftKn: String(L.MAX_CURRENT_DRIFT_KN + 0.1) })).toEqual({
      issues: [`Current drift (kn): must be ≤ ${L.MAX_CURRENT_DRIFT_KN} kn (no sea current runs faster).`],
    });
    expect(panel({ windFromDeg: '0', windSpeedKn: String(L.MAX_WIND_KN) })).not.toHaveProperty('issues');
    expect(panel({ windFromDeg: '0', windSpeedKn: String(L.MAX_WIND_KN + 1) })).toEqual({
      issues: [`Wind speed (kn): must be ≤ ${L.MAX_WIND_KN} kn (beyond any wind a ship sails in).`],
    });
  });
});
