/**
 * One ship's recorded track-CSV rows, compact (a 24-hour run's 86 400 own-ship rows
 * must not grow the heap, and no object or string per ship per row while recording).
 *
 * A row is kept as the integers its CSV cells print — each value at the CSV's own number of
 * decimals (lat/lng 8, north/east 3, heading/ROT 6, rudder/speed 4; SOG 4, COG 6), the integer
 * `n` for which the cell is `n · 10^−d` written out — plus its step number (t_s = step·dt, as the
 * world's own clock). Consecutive rows of a ship change smoothly, so each integer is stored as
 * its second difference to the ship's previous two rows, zigzag-varint coded into byte chunks:
 * a 1 s row of a ship under way takes ~10–20 bytes instead of a ~110-character string.
 *
 * Exactness: the integer is what `toFixed` rounds to (the nearest, computed in floating point and
 * checked: a product too close to a half, a cell that wraps (heading 360 → 0, longitude −180 →
 * 180) or an oversized value takes the CSV's own formatter and reads its digits back); a row
 * whose cell is not a plain decimal (NaN, ±Infinity) is kept whole as its CSV text. So a row
 * written back is byte for byte the row trackCsvRow gives for the same ship at the same step
 * (tests/unit/app/record/trackRowStore.test.ts, trackRecorder.test.ts).
 */
import { fixed, fixedWrapped } from '../../io/trackCsv';
import { Bytes, BytesReader } from './byteChunks';

/** A cell: decimals, and the range it is wrapped into (fixedWrapped's), if any. */
interface CellFormat {
  readonly digits: number;
  readonly wrap?: { readonly lo: number; readonly hi: number; readonly includeHi: boolean };
}

/** The numeric cells of a track CSV row after t_s and ship, in order (io/trackCsv.ts trackCsvRow). */
export const TRACK_CELLS: readonly CellFormat[] = [
  { digits: 8 }, // lat_deg
  { digits: 8, wrap: { lo: -180, hi: 180, includeHi: true } }, // lng_deg (−180, 180]
  { digits: 3 }, // north_m
  { digits: 3 }, // east_m
  { digits: 6, wrap: { lo: 0, hi: 360, includeHi: false } }, // heading_deg [0, 360)
  { digits: 6 }, // rot_deg_s
  { digits: 4 }, // rudder_deg
  { digits: 4 }, // speed_kn
  { digits: 4 }, // sog_kn
  { digits: 6, wrap: { lo: 0, hi: 360, includeHi: false } }, // cog_deg [0, 360)
];
/** Cells without the over-ground columns, and with them. */
export const BASE_CELLS = 8;
export const GROUND_CELLS = 10;

const POW10 = [1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8];
/** Integers kept below this, so second differences stay exact in a double (< 2^52). */
const MAX_INT = 2 ** 49;

/** The cell as the CSV writes it (io/trackCsv.ts: fixed, or fixedWrapped). */
export function cellText(x: number, f: CellFormat): string {
  return f.wrap ? fixedWrapped(x, f.digits, f.wrap.lo, f.wrap.hi, f.wrap.includeHi) : fixed(x, f.digits);
}

/** The text of integer `n` with `digits` decimals ("-0.500" for −500, 3). */
export function intText(n: number, digits: number): string {
  const neg = n < 0;
  let s = String(neg ? -n : n);
  if (s.length <= digits) s = '0'.repeat(digits + 1 - s.length) + s;
  return (neg ? '-' : '') + s.slice(0, s.length - digits) + '.' + s.slice(s.length - digits);
}

/**
 * The integer the cell prints (cellText(x, f) === intText(n, f.digits)), or NaN when the cell is
 * not a plain decimal of safe size (then the row is kept as text).
 */
export function cellInt(x: number, f: CellFormat): number {
  const y = x * POW10[f.digits];
  if (Math.abs(y) < MAX_INT) {
    const fl = Math.floor(y);
    const frac = y - fl;
    // The product is within |y|·2^−53 of x·10^d: far enough from a half, it rounds as toFixed does.
    if (Math.abs(frac - 0.5) > Math.abs(y) * 2 ** -48 + 2 ** -40) {
      const n = frac < 0.5 ? fl : fl + 1;
      const w = f.wrap;
      const p = POW10[f.digits];
      if (!w || (w.includeHi ? n > w.lo * p : n < w.hi * p)) return n === 0 ? 0 : n;
    }
  }
  // Near a half, wrapped or large: the CSV's own formatter, read back.
  const s = cellText(x, f);
  if (!/^-?\d+\.\d+$/.test(s)) return Number.NaN;
  const n = Number(s.replace('.', ''));
  return Math.abs(n) < MAX_INT && intText(n, f.digits) === s ? (n === 0 ? 0 : n) : Number.NaN;
}

const zigzag = (v: number) => (v >= 0 ? 2 * v : -2 * v - 1);
const unzigzag = (z: number) => (z % 2 === 0 ? z / 2 : -(z + 1) / 2);

/**
 * A second-difference coder over `width` integer columns: each row's values predicted from the
 * two rows before (2·a − b), the residual zigzag-varint coded.
 */
class DeltaCoder {
  /** [prev1 × width, prev2 × width] */
  private readonly prev: Float64Array;
  constructor(private readonly width: number) {
    this.prev = new Float64Array(2 * width);
  }

  encode(out: Bytes, row: ArrayLike<number>): void {
    const w = this.width;
    const p = this.prev;
    for (let j = 0; j < w; j++) {
      const v = row[j];
      out.writeVarint(zigzag(v - 2 * p[j] + p[w + j]));
      p[w + j] = p[j];
      p[j] = v;
    }
  }

  decode(input: BytesReader, row: Float64Array): void {
    const w = this.width;
    const p = this.prev;
    for (let j = 0; j < w; j++) {
      const v = unzigzag(input.readVarint()) + 2 * p[j] - p[w + j];
      row[j] = v;
      p[w + j] = p[j];
      p[j] = v;
    }
  }
}

/** One ship's rows: [step, cell 0, cell 1, …] per row, coded as above. */
export class TrackRowStore {
  private bytes = new Bytes();
  private coder: DeltaCoder;
  private rowCount = 0;
  /** Rows kept as their CSV text (a cell that is no plain decimal), by step. */
  private text: Map<number, string> | null = null;
  /** The row being written: step, then the cells' integers. */
  private readonly row: Float64Array;

  constructor(readonly cells: number) {
    this.coder = new DeltaCoder(cells + 1);
    this.row = new Float64Array(cells + 1);
  }

  get count(): number {
    return this.rowCount;
  }

  /** Bytes the rows take (chunks incl. free space, and any rows kept as text). */
  get byteSize(): number {
    let n = this.bytes.capacity;
    if (this.text) for (const t of this.text.values()) n += t.length;
    return n;
  }

  /**
   * Appends the row at `step` with cells `values` (trackCsvRow's numbers, in TRACK_CELLS order).
   * False when a cell has no plain decimal: then give the row's CSV text with keepText().
   */
  push(step: number, values: ArrayLike<number>): boolean {
    const r = this.row;
    r[0] = step;
    let plain = true;
    for (let j = 0; j < this.cells; j++) {
      const n = cellInt(values[j], TRACK_CELLS[j]);
      if (Number.isNaN(n)) {
        plain = false;
        r[j + 1] = 0;
      } else r[j + 1] = n;
    }
    this.coder.encode(this.bytes, r);
    this.rowCount++;
    return plain;
  }

  /** The CSV text of the row at `step` (one push() refused), kept whole. */
  keepText(step: number, text: string): void {
    (this.text ??= new Map()).set(step, text);
  }

  /** Calls `each(step, row)` for every row in order; `row` (step, then cells) is reused. */
  forEach(each: (step: number, row: Float64Array, text: string | undefined) => void): void {
    const reader = new BytesReader(this.bytes.view());
    const coder = new DeltaCoder(this.cells + 1);
    const row = new Float64Array(this.cells + 1);
    for (let k = 0; k < this.rowCount; k++) {
      coder.decode(reader, row);
      each(row[0], row, this.text?.get(row[0]));
    }
  }

  /** A reader that hands out the rows one at a time, in order (for a merge of many ships). */
  cursor(): { next(): Float64Array } {
    const reader = new BytesReader(this.bytes.view());
    const coder = new DeltaCoder(this.cells + 1);
    const row = new Float64Array(this.cells + 1);
    return {
      next: () => {
        coder.decode(reader, row);
        return row;
      },
    };
  }

  /** The text of a row kept whole, by step. */
  textAt(step: number): string | undefined {
    return this.text?.get(step);
  }

  /** Keeps rows 0, 2, 4, … (recoded; a row kept as text stays text). */
  dropEveryOther(): void {
    const kept = new Bytes();
    const coder = new DeltaCoder(this.cells + 1);
    const text = this.text;
    let keptText: Map<number, string> | null = null;
    let k = 0;
    let n = 0;
    this.forEach((step, row) => {
      if (k++ % 2 !== 0) return;
      coder.encode(kept, row);
      n++;
      const t = text?.get(step);
      if (t !== undefined) (keptText ??= new Map()).set(step, t);
    });
    this.bytes = kept;
    this.coder = coder;
    this.rowCount = n;
    this.text = keptText;
  }
}
