import { describe, expect, it } from 'vitest';
import {
  EMPTY_ENVIRONMENT_TEXTS,
  EnvironmentSettings,
  environmentFromTexts,
  keepEnvironmentAcrossReload,
  textsFromEnvironment,
} from '../../../../src/app/form/environmentSettings';
import { ScenarioError, validateScenario } from '../../../../src/io/scenario';
import { memoryStorage } from '../../helpers';

const texts = (t: Partial<typeof EMPTY_ENVIRONMENT_TEXTS>) => ({ ...EMPTY_ENVIRONMENT_TEXTS, ...t });

/** The file schema's message for the same environment in a scenario file. */
function fileIssues(environment: unknown): string[] {
  try {
    validateScenario({
      version: 1,
      environment,
      ships: [
        {
          name: 'A',
          model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
          lengthM: 320,
          breadthM: 58,
          speedKn: 15.5,
          rudder: { rateDegPerS: 1.76 },
          start: { latDeg: 22, lngDeg: 91, headingDeg: 0 },
        },
      ],
    });
  } catch (e) {
    if (e instanceof ScenarioError) return [...e.issues];
    throw e;
  }
  return [];
}

describe('environment settings (the page panel) = the file schema', () => {
  it('empty fields: still water and air', () => {
    expect(environmentFromTexts(EMPTY_ENVIRONMENT_TEXTS)).toEqual({ env: undefined });
  });

  it('a current and a wind, typed as the file has them ("1,5" reads 1.5)', () => {
    expect(
      environmentFromTexts(
        texts({ currentSetDeg: '90', currentDriftKn: '1,5', windFromDeg: '270', windSpeedKn: '25' }),
      ),
    ).toEqual({
      env: { current: { setDeg: 90, driftKn: 1.5 }, wind: { fromDeg: 270, speedKn: 25, gustKn: 0, seed: 1 } },
    });
  });

  it("refuses what a file would, with the file's reason, naming the field by the panel's label", () => {
    // The panel's labels (ui/environmentPanel.ts shows them) for the file's paths.
    const label: Record<string, string> = {
      'environment.current.setDeg': 'Current set (° to)',
      'environment.current.driftKn': 'Current drift (kn)',
      'environment.wind.fromDeg': 'Wind from (°)',
      'environment.wind.speedKn': 'Wind speed (kn)',
      'environment.wind.seed': 'Gust seed',
    };
    for (const [t, env] of [
      [texts({ currentSetDeg: '90', currentDriftKn: '11' }), { current: { setDeg: 90, driftKn: 11 } }],
      [texts({ windFromDeg: '0', windSpeedKn: '120' }), { wind: { fromDeg: 0, speedKn: 120 } }],
      [texts({ currentSetDeg: '90' }), { current: { setDeg: 90 } }],
      [
        texts({ windFromDeg: '0', windSpeedKn: '10', windSeed: '1.5' }),
        { wind: { fromDeg: 0, speedKn: 10, seed: 1.5 } },
      ],
    ] as const) {
      const file = fileIssues(env);
      expect(file.length).toBeGreaterThan(0);
      const r = environmentFromTexts(t);
      // "environment.current.driftKn: must be ≤ 10 kn (…) (got 11)" → "Current drift (kn): must be ≤ 10 kn (…)."
      const want = file.map((i) => {
        const [, path, reason] = /^([\w.]+): (.*?)(?: \(got [^)]*\))?$/.exec(i)!;
        return `${label[path]}: ${reason}.`;
      });
      expect('issues' in r && r.issues).toEqual(want);
    }
    expect(environmentFromTexts(texts({ currentSetDeg: '90', currentDriftKn: '11' }))).toEqual({
      issues: ['Current drift (kn): must be ≤ 10 kn (no sea current runs faster).'],
    });
    expect(environmentFromTexts(texts({ windSpeedKn: '10' }))).toEqual({
      issues: ['Wind from (°): enter a number.'],
    });
    expect(environmentFromTexts(texts({ currentSetDeg: 'east', currentDriftKn: '1' }))).toEqual({
      issues: ['Current set (° to): "east" is not a number.'],
    });
  });

  it('reads numbers as the ship form does: "1,000" is refused, not read as 1 kn; "1,5" is 1.5', () => {
    expect(environmentFromTexts(texts({ windFromDeg: '0', windSpeedKn: '1,000' }))).toEqual({
      issues: [
        'Wind speed (kn): "1,000" looks like a number with a thousands separator: type it without the comma (1000), or use a point for decimals.',
      ],
    });
    expect(environmentFromTexts(texts({ currentSetDeg: '1,000', currentDriftKn: '1' }))).toHaveProperty(
      'issues',
    );
    expect(environmentFromTexts(texts({ currentSetDeg: '0', currentDriftKn: '1,5' }))).toEqual({
      env: { current: { setDeg: 0, driftKn: 1.5 } },
    });
  });

  it('a refused entry changes nothing; a loaded point field is kept unless a uniform current is typed', () => {
    const s = new EnvironmentSettings();
    const seen: unknown[] = [];
    s.onChange((e) => seen.push(e));
    expect(s.apply(texts({ currentSetDeg: '90', currentDriftKn: '1' }))).toEqual([]);
    const before = s.value;
    expect(s.apply(texts({ currentSetDeg: '90', currentDriftKn: '12' }))[0]).toMatch(
      /^Current drift \(kn\): must be ≤ 10 kn/,
    );
    expect(s.value).toBe(before);
    expect(seen).toHaveLength(1);
    const points = { points: [{ latDeg: 1, lngDeg: 2, setDeg: 0, driftKn: 1 }] };
    s.set({ current: points });
    expect(textsFromEnvironment(s.value)).toEqual(EMPTY_ENVIRONMENT_TEXTS);
    s.apply(texts({ windFromDeg: '10', windSpeedKn: '5' }));
    expect(s.value).toEqual({ current: points, wind: { fromDeg: 10, speedKn: 5, gustKn: 0, seed: 1 } });
    s.apply(texts({ currentSetDeg: '45', currentDriftKn: '2' }));
    expect(s.value).toEqual({ current: { setDeg: 45, driftKn: 2 } });
  });
});

describe('the environment across a reload', () => {
  it('an environment applied with no run comes back on the next page; cleared, it stays cleared', () => {
    const storage = memoryStorage();
    const before = new EnvironmentSettings();
    keepEnvironmentAcrossReload(before, storage);
    expect(
      before.apply(
        texts({ currentSetDeg: '45', currentDriftKn: '1.5', windFromDeg: '300', windSpeedKn: '20' }),
      ),
    ).toEqual([]);
    const after = new EnvironmentSettings();
    keepEnvironmentAcrossReload(after, storage);
    expect(after.value).toEqual(before.value);
    expect(after.value).toEqual({
      current: { setDeg: 45, driftKn: 1.5 },
      wind: { fromDeg: 300, speedKn: 20, gustKn: 0, seed: 1 },
    });
    after.apply(EMPTY_ENVIRONMENT_TEXTS);
    const third = new EnvironmentSettings();
    keepEnvironmentAcrossReload(third, storage);
    expect(third.value).toBeUndefined();
  });

  it('a stored value the file schema refuses, or unreadable text, is dropped: still water and air', () => {
    for (const stored of ['{not json', JSON.stringify({ current: { setDeg: 0, driftKn: 50 } }), '[]']) {
      const storage = memoryStorage();
      storage.setItem('mts.environment.v1', stored);
      const s = new EnvironmentSettings();
      keepEnvironmentAcrossReload(s, storage);
      expect(s.value).toBeUndefined();
    }
  });
});
