import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { vlccFileShip } from '../../scenarioFiles';

const dir = mkdtempSync(join(tmpdir(), 'mts-trial-'));
let files = 0;
/** Spawning tsx takes a few seconds on a loaded machine. */
const SLOW = 60000;

function scenario(model: object, over: Record<string, unknown> = {}): string {
  const file = join(dir, `scenario${files++}.json`);
  writeFileSync(
    file,
    JSON.stringify({
      version: 1,
      name: 'trial test',
      dtS: 0.1,
      ships: [vlccFileShip({ name: 'KVLCC2', model, ...over })],
    }),
  );
  return file;
}

function trial(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/trial.ts', ...args], {
    encoding: 'utf8',
    timeout: 60000,
  });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

describe('trial CLI end to end', () => {
  it(
    'prints KVLCC2 35° turning metrics with IMO pass/fail as JSON',
    () => {
      const r = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--turning', '35');
      expect(r.err).toBe('');
      expect(r.code).toBe(0);
      const j = JSON.parse(r.out);
      expect(j.trial).toBe('turning');
      expect(j.side).toBe('starboard');
      expect(j.advanceM / 320).toBeGreaterThan(2.8);
      expect(j.advanceM / 320).toBeLessThan(3.4);
      expect(j.tacticalDiameterM / 320).toBeGreaterThan(2.8);
      expect(j.tacticalDiameterM / 320).toBeLessThan(3.5);
      expect(j.speedLossPct).toBeGreaterThan(30);
      expect(j.timeTo90DegS).toBeGreaterThan(0);
      expect(j.imo).toHaveLength(2);
      for (const c of j.imo)
        expect(Object.keys(c).sort()).toEqual(['criterion', 'limit', 'pass', 'unit', 'value']);
      expect(j.imo.every((c: { pass: boolean }) => c.pass)).toBe(true);
    },
    SLOW,
  );

  it(
    'prints a port 20°/20° zig-zag with its overshoots and K′/T′ identification',
    () => {
      const r = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--zigzag', '-20/20', '--identify');
      expect(r.code).toBe(0);
      const j = JSON.parse(r.out);
      expect(j.firstSide).toBe('port');
      expect(j.firstOvershootDeg).toBeGreaterThan(5);
      expect(j.secondOvershootDeg).toBeGreaterThan(5);
      expect(j.periodS).toBeGreaterThan(100);
      expect(j.imo).toHaveLength(1);
      expect(j.imo[0].limit).toBe(25);
      expect(j.identify.kPrime).toBeGreaterThan(0);
      expect(j.identify.tPrime).toBeGreaterThan(0);
    },
    SLOW,
  );

  it(
    'runs a Nomoto ship too, and identification gives back its K′ and T′',
    () => {
      const r = trial(
        scenario({ type: 'nomoto', kPrime: 1.4, tPrime: 2.9 }),
        '--zigzag',
        '10/10',
        '--identify',
      );
      expect(r.code).toBe(0);
      const j = JSON.parse(r.out);
      expect(Math.abs(j.identify.kPrime / 1.4 - 1)).toBeLessThan(0.01);
      expect(Math.abs(j.identify.tPrime / 2.9 - 1)).toBeLessThan(0.01);
      expect(j.imo).toHaveLength(3);
    },
    SLOW,
  );

  it(
    'errors go to stderr with exit code 2',
    () => {
      const bad = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }, { lengthM: 300 }), '--turning', '35');
      expect(bad.code).toBe(2);
      expect(bad.out).toBe('');
      expect(bad.err).toMatch(/ships\[0\]\.lengthM: must be 320 m/);
      const usage = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--zigzag', 'ten');
      expect(usage.code).toBe(2);
      expect(usage.err).toMatch(/--zigzag/);
      const none = trial('/nonexistent.json', '--turning', '35');
      expect(none.code).toBe(2);
      expect(none.err).toMatch(/cannot read/);
      // A rudder angle the ship cannot give is refused, not silently clamped.
      const tooMuch = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--turning', '50');
      expect(tooMuch.code).toBe(2);
      expect(tooMuch.err).toMatch(/beyond this ship's maximum rudder angle of 35°/);
      const zzTooMuch = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--zigzag', '40/10');
      expect(zzTooMuch.code).toBe(2);
      expect(zzTooMuch.err).toMatch(/exceeds the ship's maximum of 35°/);
    },
    SLOW,
  );

  it(
    '--stopping: MMG crash stop with track reach and time to dead in water; a Nomoto ship is refused by name',
    () => {
      const r = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--stopping');
      expect(r.code).toBe(0);
      const out = JSON.parse(r.out);
      expect(out.trial).toBe('stopping');
      expect(out.trackReachM).toBeGreaterThan(1000);
      expect(out.timeToDeadInWaterS).toBeGreaterThan(300);
      expect(out.imo[0].criterion).toMatch(/track reach/);
      const nomoto = trial(scenario({ type: 'nomoto', kPrime: 1.4, tPrime: 2.9 }), '--stopping');
      expect(nomoto.code).toBe(2);
      expect(nomoto.err).toMatch(
        /--stopping: stopping trial: astern is not modelled for Nomoto ships.*\(ship KVLCC2\)/,
      );
      const both = trial(scenario({ type: 'mmg', preset: 'KVLCC2' }), '--stopping', '--turning', '35');
      expect(both.code).toBe(2);
      expect(both.err).toMatch(/exactly one of --turning, --zigzag or --stopping/);
    },
    SLOW,
  );
});
