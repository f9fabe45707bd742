/**
 * A checkpoint as a page's storage holds it (the packed form's JSON text, as localStorage keeps it;
 * IndexedDB keeps the same arrays), written by the build before the world became a pipeline of
 * systems: restored by this build, the run goes on to the very bits that build reached. The fixture
 * (fixtures/stored-run.checkpoint.txt) is that build's encodePackedCheckpoint(packCheckpoint(w))
 * after 3 000 steps of fixtures/stored-run.scenario.json with a live rudder command and engine order
 * at step 500; the hash is of the same text after 3 000 steps more, both taken under Vitest (a
 * pilot's fields are packed in the order its class gives them, which depends on how the class is
 * compiled; restoring reads them by name, whatever the order). Never regenerate them.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildWorld, validateScenario } from '../../../../src/io/scenario';
import {
  decodePackedCheckpoint,
  encodePackedCheckpoint,
  packCheckpoint,
  restoreCheckpoint,
} from '../../../../src/sim/packed/index';
import { degToRad } from '../../../../src/units/units';

const fixture = (name: string) => readFileSync(new URL(`fixtures/${name}`, import.meta.url), 'utf8');
const scenario = validateScenario(JSON.parse(fixture('stored-run.scenario.json')));
const stored = fixture('stored-run.checkpoint.txt');
const AFTER_SHA256 = '9e05b06961338eb7bd2f0424a74ac864a3a1406fb40e9f3cf96ff9f04a620853';
const sha256 = (text: string) => createHash('sha256').update(text).digest('hex');

describe('a stored checkpoint of the previous build', () => {
  it('is what this build packs at the same step of the same run', () => {
    const w = buildWorld(scenario);
    for (let k = 0; k < 3000; k++) {
      if (k === 500) {
        w.setRudderCommand(0, degToRad(-30));
        w.setEngineOrder(0, 'slow_ahead');
      }
      w.step();
    }
    expect(encodePackedCheckpoint(packCheckpoint(w))).toBe(stored);
  });

  it('restores, and the run goes on to the bits the previous build reached', () => {
    const w = buildWorld(scenario);
    restoreCheckpoint(w, decodePackedCheckpoint(stored));
    expect(w.stepCount).toBe(3000);
    expect(w.autopilot(1)).not.toBeNull();
    w.steps(3000);
    expect(sha256(encodePackedCheckpoint(packCheckpoint(w)))).toBe(AFTER_SHA256);
  });
});
