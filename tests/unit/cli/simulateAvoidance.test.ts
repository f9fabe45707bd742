/** `simulate --events` with collision avoidance: the decisions are rows of the one events CSV, same header. */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const SLOW = 120_000; // spawns tsx and loads land-10m
const dir = mkdtempSync(join(tmpdir(), 'mts-avoid-'));

describe('simulate --events with avoidance', () => {
  it(
    'writes avoid_crossing (ship, the ship she acts for, CPA and TCPA when she decided) and resume',
    () => {
      const track = join(dir, 'track.csv');
      const events = join(dir, 'events.csv');
      const r = spawnSync(
        process.execPath,
        [
          '--import',
          'tsx',
          'src/cli/simulate.ts',
          'examples/avoidance-crossing.json',
          '--out',
          track,
          '--events',
          events,
        ],
        { encoding: 'utf8' },
      );
      expect(r.status, r.stderr).toBe(0);
      const lines = readFileSync(events, 'utf8').trim().split('\n');
      expect(lines[0]).toBe('t_s,event,ship,other,cpa_m,tcpa_s,lat_deg,lng_deg');
      const rows = lines.slice(1).map((l) => l.split(','));
      expect(rows.map((c) => c.slice(1, 4).join(','))).toEqual([
        'avoid_crossing,Own,Crosser',
        'resume,Own,Crosser',
      ]);
      const [decided] = rows;
      expect(Number(decided[4])).toBeLessThan(1852);
      expect(Number(decided[5])).toBeGreaterThan(0);
      expect(Number(decided[5])).toBeLessThanOrEqual(1200);
      expect(readFileSync(events, 'utf8')).toBe(
        readFileSync('tests/golden/avoidance-crossing.events.csv', 'utf8'),
      );
      expect(readFileSync(track, 'utf8')).toBe(readFileSync('tests/golden/avoidance-crossing.csv', 'utf8'));
    },
    SLOW,
  );
});
