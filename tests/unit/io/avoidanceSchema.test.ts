/**
 * The scenario's "avoidance" field: per ship ("none" by default, so every file replays as it did)
 * and in "traffic" ({ "rules": "colreg" } by default), its defaults from sim/avoidance/settings.ts,
 * and refusals that name the field.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildWorld, loadScenario, ScenarioError } from '../../../src/io/scenario';
import { DEFAULT_AVOIDANCE } from '../../../src/sim/avoidance/settings';

const base = () => JSON.parse(readFileSync('examples/encounter-head-on.json', 'utf8'));
const problems = (data: unknown): string[] => {
  try {
    loadScenario(JSON.stringify(data));
  } catch (e) {
    if (e instanceof ScenarioError) return [...e.issues];
    throw e;
  }
  return [];
};

describe('the "avoidance" field', () => {
  it('is "none" for a ship written in the file unless given', () => {
    const w = buildWorld(loadScenario(JSON.stringify(base())));
    expect(w.avoidance(0)).toBeNull();
    expect(w.avoidance(1)).toBeNull();
  });

  it('takes the defaults for the numbers left out, the file’s own where given', () => {
    const s = base();
    s.ships[0].avoidance = { rules: 'colreg' };
    s.ships[1].avoidance = { rules: 'colreg', safeCpaM: 1000, standOnActS: 300 };
    const w = buildWorld(loadScenario(JSON.stringify(s)));
    expect(w.avoidance(0)).toEqual(DEFAULT_AVOIDANCE);
    expect(w.avoidance(1)).toEqual({ ...DEFAULT_AVOIDANCE, safeCpaM: 1000, standOnActS: 300 });
    s.ships[1].avoidance = 'none';
    expect(buildWorld(loadScenario(JSON.stringify(s))).avoidance(1)).toBeNull();
  });

  it('is "none" for generated traffic (for now) unless the traffic asks for { "rules": "colreg" }', () => {
    const s = base();
    s.traffic = { seed: 3, count: 4, area: { south: 5.8, west: 108.8, north: 6.2, east: 109.4 } };
    let w = buildWorld(loadScenario(JSON.stringify(s)));
    expect(w.avoidance(0)).toBeNull();
    for (let i = 2; i < 6; i++) expect(w.avoidance(i)).toBeNull();
    s.traffic.avoidance = { rules: 'colreg' };
    w = buildWorld(loadScenario(JSON.stringify(s)));
    for (let i = 2; i < 6; i++) expect(w.avoidance(i)).toEqual(DEFAULT_AVOIDANCE);
    s.traffic.avoidance = 'none';
    w = buildWorld(loadScenario(JSON.stringify(s)));
    for (let i = 2; i < 6; i++) expect(w.avoidance(i)).toBeNull();
    s.traffic.avoidance = { rules: 'colreg', horizonS: 900 };
    w = buildWorld(loadScenario(JSON.stringify(s)));
    expect(w.avoidance(5)).toEqual({ ...DEFAULT_AVOIDANCE, horizonS: 900 });
  });

  it('refuses what it cannot use, naming the field', () => {
    const s = base();
    s.ships[0].avoidance = 'colreg';
    expect(problems(s).join('\n')).toMatch(
      /^ships\[0\]\.avoidance: must be "none" or \{ "rules": "colreg", … \}/,
    );
    s.ships[0].avoidance = { rules: 'imo' };
    expect(problems(s).join('\n')).toMatch(/ships\[0\]\.avoidance/);
    s.ships[0].avoidance = { rules: 'colreg', safeCpaM: 0 };
    expect(problems(s).join('\n')).toMatch(/ships\[0\]\.avoidance/);
    s.ships[0].avoidance = { rules: 'colreg', horizonS: 300, standOnActS: 600 };
    expect(problems(s)).toContain('ships[0].avoidance.standOnActS: must be ≤ horizonS (300 s) (got 600)');
    s.ships[0].avoidance = { rules: 'colreg', horizonSeconds: 300 };
    expect(problems(s).join('\n')).toMatch(/ships\[0\]\.avoidance/);
    const t = base();
    t.traffic = {
      seed: 3,
      count: 4,
      area: { south: 5.8, west: 108.8, north: 6.2, east: 109.4 },
      avoidance: 1,
    };
    expect(problems(t).join('\n')).toMatch(/^traffic\.avoidance: /);
  });
});
