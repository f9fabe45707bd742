/**
 * The own ship's record at every step (recording.ts: for the K′/T′ fit and a trial's metrics),
 * kept compact and exact (a 6-hour run's heap flat — this record fills its one-hour
 * cap of 72 001 samples in the first hour; as eight arrays of doubles it was ~4.4 MB, the
 * largest structure of a one-ship page after the coastline).
 *
 * Each of the eight values of a sample (sim/trials appendSample's: t, north, east, heading,
 * speed, rudder, ROT, drift) is predicted from the same value's three samples before it
 * (quadratic extrapolation 3a − 3b + c: a state integrated at a fixed small step changes
 * smoothly), and only the bits where the value differs from its prediction are kept: the XOR of
 * the two doubles, whose high bytes are zero when the prediction is close. A sample takes one
 * header byte per two values (each value's count of kept bytes, 0…8) and the kept bytes — ~12–20
 * bytes instead of 64. Decoding does the same arithmetic on the same doubles, so every value
 * comes back bit for bit (−0, NaN and all: tests/unit/app/record/ownSamples.test.ts).
 */
import { IDX_EAST, IDX_NORTH, IDX_PSI, IDX_R } from '../../sim/ship';
import { emptyTrack, type MutableTrack } from '../../sim/trials/index';
import type { World } from '../../sim/world/world';
import { Bytes, BytesReader } from './byteChunks';

/** The sample's values, in the order of MutableTrack's columns. */
const COLUMNS = [
  'tS',
  'northM',
  'eastM',
  'headingRad',
  'speedMps',
  'rudderRad',
  'rotRadPerS',
  'driftRad',
] as const;
const WIDTH = COLUMNS.length;

const f64 = new Float64Array(2);
const u32 = new Uint32Array(f64.buffer);

/** Bytes needed for a non-zero 32-bit word's low bytes. */
const wordBytes = (v: number) => (v >>> 24 ? 4 : v >>> 16 ? 3 : v >>> 8 ? 2 : 1);

/** The last three values of each column, newest first, and how many samples there were. */
class Predictor {
  readonly past = new Float64Array(3 * WIDTH);
  n = 0;

  predict(j: number): number {
    const p = this.past;
    const a = p[j];
    const b = p[WIDTH + j];
    const c = p[2 * WIDTH + j];
    if (this.n >= 3) return 3 * a - 3 * b + c;
    if (this.n === 2) return 2 * a - b;
    return this.n === 1 ? a : 0;
  }

  /** Shifts the sample in `v` into the past. */
  shift(v: Float64Array): void {
    const p = this.past;
    p.copyWithin(WIDTH, 0, 2 * WIDTH);
    p.set(v, 0);
    this.n++;
  }
}

export class OwnSampleStore {
  private readonly bytes = new Bytes();
  private readonly predictor = new Predictor();
  private readonly sample = new Float64Array(WIDTH);
  private readonly kept = new Uint8Array(WIDTH);
  /** Per value, the low and high words of its XOR with its prediction. */
  private readonly xor = new Uint32Array(2 * WIDTH);
  private samples = 0;

  get count(): number {
    return this.samples;
  }

  /** Bytes held (chunks incl. free space). */
  get byteSize(): number {
    return this.bytes.capacity;
  }

  /** Ship 0's sample now: the values sim/trials appendSample records, read the same way. */
  push(world: World): void {
    const y = world.state(0);
    const v = this.sample;
    v[0] = world.tS;
    v[1] = y[IDX_NORTH];
    v[2] = y[IDX_EAST];
    v[3] = y[IDX_PSI];
    v[4] = world.speedThroughWaterMps(0);
    v[5] = world.rudderRad(0);
    v[6] = y[IDX_R];
    v[7] = world.spec(0).model.driftRad(y as Float64Array);
    this.pushValues(v);
  }

  /** A sample of WIDTH values in COLUMNS order. */
  pushValues(v: Float64Array): void {
    const pr = this.predictor;
    const kept = this.kept;
    const xor = this.xor;
    for (let j = 0; j < WIDTH; j++) {
      f64[0] = v[j];
      f64[1] = pr.predict(j);
      const lo = (u32[0] ^ u32[2]) >>> 0;
      const hi = (u32[1] ^ u32[3]) >>> 0;
      xor[2 * j] = lo;
      xor[2 * j + 1] = hi;
      kept[j] = hi ? 4 + wordBytes(hi) : lo ? wordBytes(lo) : 0;
    }
    const out = this.bytes;
    for (let j = 0; j < WIDTH; j += 2) out.byte(kept[j] | (kept[j + 1] << 4));
    for (let j = 0; j < WIDTH; j++) {
      let lo = xor[2 * j];
      let hi = xor[2 * j + 1];
      for (let b = 0; b < kept[j]; b++) {
        if (b < 4) {
          out.byte(lo & 255);
          lo >>>= 8;
        } else {
          out.byte(hi & 255);
          hi >>>= 8;
        }
      }
    }
    pr.shift(v);
    this.samples++;
  }

  /** The record as plain arrays (a copy, for a fit or a trial that reads it as it grows). */
  toTrack(): MutableTrack {
    const track = emptyTrack();
    const cols = COLUMNS.map((k) => track[k]);
    this.forEach((v) => {
      for (let j = 0; j < WIDTH; j++) cols[j].push(v[j]);
    });
    return track;
  }

  /** Calls `each` with every sample in order (`v` reused: COLUMNS order). */
  forEach(each: (v: Float64Array) => void): void {
    const input = new BytesReader(this.bytes.view());
    const pr = new Predictor();
    const v = new Float64Array(WIDTH);
    const kept = new Uint8Array(WIDTH);
    for (let s = 0; s < this.samples; s++) {
      for (let j = 0; j < WIDTH; j += 2) {
        const h = input.readByte();
        kept[j] = h & 15;
        kept[j + 1] = h >>> 4;
      }
      for (let j = 0; j < WIDTH; j++) {
        let lo = 0;
        let hi = 0;
        for (let b = 0; b < kept[j]; b++) {
          const x = input.readByte();
          if (b < 4) lo = (lo | (x << (8 * b))) >>> 0;
          else hi = (hi | (x << (8 * (b - 4)))) >>> 0;
        }
        f64[1] = pr.predict(j);
        u32[0] = (u32[2] ^ lo) >>> 0;
        u32[1] = (u32[3] ^ hi) >>> 0;
        v[j] = f64[0];
      }
      pr.shift(v);
      each(v);
    }
  }
}
