import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { OwnSampleStore } from '../../../../src/app/record/ownSamples';
import { buildWorld } from '../../../../src/io/scenario';
import { appendSample, emptyTrack, type MutableTrack } from '../../../../src/sim/trials/index';
import { recordingScenario } from './recordingScenario';

/** Every column of a trial track (from the track itself, not from the store under test). */
const COLUMNS = Object.keys(emptyTrack()) as (keyof MutableTrack)[];

/** Every value's bits, column by column (so −0 ≠ 0 and NaN = NaN). */
function bits(t: MutableTrack): string[] {
  return COLUMNS.map((k) => Buffer.from(new Float64Array(t[k]).buffer).toString('hex'));
}

describe('OwnSampleStore', () => {
  it('gives back every sample of a run bit for bit (Nomoto and MMG own ships, wind, current, rudder and engine orders)', () => {
    for (const own of [0, 1] as const) {
      const world = buildWorld(recordingScenario(own));
      const store = new OwnSampleStore();
      const plain = emptyTrack();
      for (let k = 0; k <= 12_000; k++) {
        if (k > 0) world.step();
        store.push(world);
        appendSample(plain, world, 0);
      }
      expect(store.count).toBe(12_001);
      expect(bits(store.toTrack())).toEqual(bits(plain));
    }
  });

  it('gives back any doubles bit for bit (−0, NaN, ±Infinity, subnormals, jumps)', () => {
    const value = fc.oneof(
      fc.double(),
      fc.constantFrom(0, -0, Number.NaN, Infinity, -Infinity, Number.MIN_VALUE, -Number.MAX_VALUE),
    );
    fc.assert(
      fc.property(fc.array(fc.array(value, { minLength: 8, maxLength: 8 }), { maxLength: 40 }), (samples) => {
        const store = new OwnSampleStore();
        for (const s of samples) store.pushValues(new Float64Array(s));
        const back: string[] = [];
        store.forEach((v) => back.push(Buffer.from(new Float64Array(v).buffer).toString('hex')));
        expect(back).toEqual(samples.map((s) => Buffer.from(new Float64Array(s).buffer).toString('hex')));
      }),
      { numRuns: 500 },
    );
  });

  it('keeps an hour of a turning ship at every step in ~1 MB, not 8 doubles a sample', () => {
    const world = buildWorld(recordingScenario(0));
    const store = new OwnSampleStore();
    store.push(world);
    for (let k = 0; k < 72_000; k++) {
      world.step();
      store.push(world);
    }
    const perSample = store.byteSize / store.count;
    expect(perSample).toBeLessThan(24);
  });
});
