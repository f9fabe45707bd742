import { describe, expect, it } from 'vitest';
import { MAX_RECORD_SAMPLES, RunRecording } from '../../../../src/app/record/recording';
import { buildWorld } from '../../../../src/io/scenario';
import { appendSample, emptyTrack, type MutableTrack } from '../../../../src/sim/trials/index';
import { recordingScenario } from './recordingScenario';

/** The trial track's own columns (not a copy of the recording's list). */
const COLUMNS = Object.keys(emptyTrack()) as (keyof MutableTrack)[];
const bits = (t: MutableTrack) =>
  COLUMNS.map((k) => Buffer.from(new Float64Array(t[k]).buffer).toString('hex'));

describe('RunRecording', () => {
  it("keeps ship 0's record at every step exactly, compact, until a trial takes it live; then it grows in place", () => {
    const world = buildWorld(recordingScenario(1));
    const rec = new RunRecording();
    const plain = emptyTrack();
    rec.start(world, true);
    appendSample(plain, world, 0);
    const step = () => {
      world.step();
      rec.afterStep(world);
      appendSample(plain, world, 0);
    };
    for (let k = 0; k < 3000; k++) step();
    // a fit's copy, the record staying compact
    expect(bits(rec.ownTrackCopy())).toEqual(bits(plain));
    // a trial's live record: the same values, and the very arrays grow as the run goes on
    const live = rec.ownTrack;
    expect(bits(live)).toEqual(bits(plain));
    for (let k = 0; k < 500; k++) step();
    expect(live.tS.length).toBe(3501);
    expect(rec.ownTrack).toBe(live);
    expect(bits(live)).toEqual(bits(plain));
    // a new run starts a new (compact) record at its step
    rec.start(world, true);
    expect(rec.ownTrack).not.toBe(live);
    expect(rec.ownTrackCopy().tS).toEqual([world.tS]);
  });

  it('stops the record at MAX_RECORD_SAMPLES and says so; the CSV rows go on', () => {
    const world = buildWorld(recordingScenario(0));
    const rec = new RunRecording();
    rec.start(world);
    for (let k = 0; k < MAX_RECORD_SAMPLES + 40; k++) {
      world.step();
      rec.afterStep(world);
    }
    const copy = rec.ownTrackCopy();
    expect(copy.tS.length).toBe(MAX_RECORD_SAMPLES);
    expect(copy.tS.at(-1)).toBe((MAX_RECORD_SAMPLES - 1) * world.dtS);
    expect(rec.ownTruncated).toBe(true);
    expect(rec.trackRowCount).toBe(2 * (Math.floor(world.tS) + 1));
  });
});
