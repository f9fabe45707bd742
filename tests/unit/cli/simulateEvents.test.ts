/** `simulate --events`: the events CSV beside the track, and a ship on land refused (exit 2, nothing written). */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const SLOW = 120_000; // spawns tsx and loads land-10m (a few seconds on a loaded machine)
const dir = mkdtempSync(join(tmpdir(), 'mts-events-'));
const simulate = (...args: string[]) =>
  spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/simulate.ts', ...args], { encoding: 'utf8' });

describe('simulate --events', () => {
  it(
    'writes the crossing example’s events CSV: an alarm, then the collision',
    () => {
      const track = join(dir, 'track.csv');
      const events = join(dir, 'events.csv');
      const r = simulate('examples/encounter-crossing.json', '--out', track, '--events', events);
      expect(r.status, r.stderr).toBe(0);
      const lines = readFileSync(events, 'utf8').trim().split('\n');
      expect(lines[0]).toBe('t_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg');
      expect(lines.slice(1).map((l) => l.split(',').slice(1, 4).join(','))).toEqual([
        'cpa_alarm,Own,Crosser',
        'collision,Own,Crosser',
      ]);
      expect(readFileSync(track, 'utf8')).toBe(readFileSync('tests/golden/encounter-crossing.csv', 'utf8'));
    },
    SLOW,
  );

  it(
    'refuses a ship that starts on land, naming it; writes nothing',
    () => {
      const s = JSON.parse(readFileSync('examples/encounter-head-on.json', 'utf8'));
      s.ships[1].name = 'Eiffel';
      s.ships[1].start = { latDeg: 48.8584, lngDeg: 2.2945, headingDeg: 0 };
      const file = join(dir, 'paris.json');
      writeFileSync(file, JSON.stringify(s));
      const out = join(dir, 'never.csv');
      const ev = join(dir, 'never.events.csv');
      const r = simulate(file, '--out', out, '--events', ev);
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/ships\[1\] \("Eiffel"\): starts on land at 48\.85840°, 2\.29450°/);
      expect(existsSync(out)).toBe(false);
      expect(existsSync(ev)).toBe(false);
    },
    SLOW,
  );
});
