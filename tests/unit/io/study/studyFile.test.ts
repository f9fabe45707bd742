/** Study files: every problem named by its field; variants and seeds as the study gives them. */
import { describe, expect, it } from 'vitest';
import { loadStudy, runScenario, StudyError } from '../../../../src/io/study/studyFile';
import { STUDY_OWN_SHIP } from './studyFixtures';

const scenario = {
  version: 1,
  dtS: 0.5,
  traffic: { seed: 1, count: 12, area: { south: 6.0, west: 109.0, north: 6.06, east: 109.06 } },
  ships: [STUDY_OWN_SHIP],
};
const study = {
  version: 1,
  name: 'Small test study',
  scenario,
  runs: 3,
  firstSeed: 5,
  durationS: 600,
  variants: [
    { name: 'today' },
    { name: 'more', traffic: { count: 18 }, environment: { wind: { fromDeg: 90, speedKn: 20 } } },
  ],
  nearMissM: [926, 1852],
  gridM: 1000,
};

const bytes = (data: unknown) =>
  new TextEncoder().encode(typeof data === 'string' ? data : JSON.stringify(data));
const files: Record<string, unknown> = { 'strait.json': scenario, 'broken.json': '{"version": 1,' };
const read = (path: string) => {
  if (!(path in files)) throw new StudyError([`scenario: cannot read ${path}`]);
  return bytes(files[path]);
};
function issues(data: unknown): string[] {
  try {
    loadStudy(bytes(data), read);
  } catch (e) {
    if (e instanceof StudyError) return [...e.issues];
    throw e;
  }
  return [];
}

describe('study file', () => {
  it('loads: one checked scenario per variant, run i with traffic seed firstSeed + i', () => {
    const s = loadStudy(bytes(study), read);
    expect(s.variants.map((v) => v.name)).toEqual(['today', 'more']);
    expect(s.variants[0].scenario.traffic!.count).toBe(12);
    expect(s.variants[1].scenario.traffic!.count).toBe(18);
    expect(s.variants[1].scenario.traffic!.area).toEqual(scenario.traffic.area); // the rest kept
    expect(s.variants[0].scenario.environment).toBeUndefined();
    expect(s.variants[1].scenario.environment!.wind!.speedKn).toBe(20);
    expect(runScenario(s, 1, 2).traffic!.seed).toBe(7);
    expect(runScenario(s, 0, 0).traffic!.seed).toBe(5);
    // a path, relative to the study file
    expect(loadStudy(bytes({ ...study, scenario: 'strait.json' }), read).variants[0].scenario.dtS).toBe(0.5);
  });

  it('names the field of every problem', () => {
    const cases: [unknown, string][] = [
      [{ ...study, runs: 0 }, 'runs: must be ≥ 1 (got 0)'],
      [{ ...study, runs: 2.5 }, 'runs: must be a whole number'],
      [{ ...study, version: 2 }, 'version: must be 1'],
      [{ ...study, extra: 1 }, '(top level): unknown field "extra"'],
      [{ ...study, name: undefined }, 'name: must be text'],
      [{ ...study, durationS: -5 }, 'durationS: must be > 0'],
      [{ ...study, firstSeed: 1.5 }, 'firstSeed: must be a whole number'],
      [{ ...study, nearMissM: [926, 926] }, 'nearMissM: must not list a distance twice'],
      [{ ...study, nearMissM: [] }, 'nearMissM: must list at least one distance'],
      [{ ...study, nearMissM: [926, -1] }, 'nearMissM[1]: must be > 0'],
      [{ ...study, gridM: 1 }, 'gridM: must be ≥ 10 m (got 1)'],
      [{ ...study, variants: [] }, 'variants: must list at least one variant'],
      [
        { ...study, variants: [{ name: 'a' }, { name: 'a' }] },
        'variants[1].name: must differ from every other variant',
      ],
      [{ ...study, variants: [{ name: 'a', colour: 1 }] }, 'variants[0]: unknown field "colour"'],
      [{ ...study, variants: [{ name: 'a', traffic: 3 }] }, 'variants[0].traffic: must be an object'],
      [
        { ...study, variants: [{ name: 'a' }, { name: 'big', traffic: { count: 0 } }] },
        'variants[1] ("big"): traffic.count: must be ≥ 1 (got 0)',
      ],
      [
        { ...study, variants: [{ name: 'a', traffic: { colour: 1 } }] },
        'variants[0] ("a"): traffic: unknown field "colour"',
      ],
      [
        { ...study, variants: [{ name: 'a', environment: { wind: { fromDeg: 'N' } } }] },
        'variants[0] ("a"): environment.wind.fromDeg',
      ],
      [
        { ...study, scenario: 5 },
        'scenario: must be a path relative to the study file or an inline scenario',
      ],
      [{ ...study, scenario: { ...scenario, traffic: undefined } }, 'scenario.traffic: must be given'],
      [{ ...study, scenario: { ...scenario, dtS: -1 } }, 'scenario.dtS: must be ≥'],
      [{ ...study, scenario: 'missing.json' }, 'scenario: cannot read missing.json'],
      [{ ...study, scenario: 'broken.json' }, 'scenario (broken.json): not valid JSON'],
      [{ ...study, durationS: 0.1 }, 'durationS: must be at least one step, dtS = 0.5 s (got 0.1)'],
      ['{"version": 1, "version": 1}', 'given twice'],
      ['', '(file): is empty'],
    ];
    for (const [data, message] of cases) {
      const found = issues(data);
      expect(found.length, message).toBeGreaterThan(0);
      expect(found.join('\n'), message).toContain(message);
    }
  });
});
