/** A packed pilot (pilotPack.ts) back to its plain data, its shape and numbers checked as it goes. */
import { CheckpointError } from './checkpointError';
import type { PilotCheckpoint } from './pilotConfig';
import { UNSAFE_KEYS, isPlain, type PlainData, type PlainRecord } from './plainData';
import type { PackedPilots, ShapeToken } from './layout';

/** Rebuilds one pilot's plain data from its shape and numbers, checking both as it goes. */
class PilotReader {
  t = 0;
  v = 0;
  end = 0;
  constructor(
    private readonly tokens: readonly ShapeToken[],
    private readonly values: Float64Array,
  ) {}

  private bad(why: string): never {
    throw new CheckpointError(`checkpoint pilots: ${why}`);
  }

  private num(): number {
    if (this.v >= this.end) this.bad('fewer numbers than its shape');
    return this.values[this.v++];
  }

  read(): PlainData {
    const tokens = this.tokens;
    if (this.t >= tokens.length) this.bad('its shape ends early');
    const tag = tokens[this.t++];
    switch (tag) {
      case 'n':
        return this.num();
      case 'b':
        return this.num() !== 0;
      case 'z':
        return null;
      case 's': {
        const s = tokens[this.t++];
        return typeof s === 'string' ? s : this.bad('a string that is not one');
      }
      case 'f': {
        const len = tokens[this.t++];
        if (typeof len !== 'number' || !Number.isInteger(len) || len < 0 || this.v + len > this.end)
          this.bad('a bad number list');
        const out = this.values.slice(this.v, this.v + len);
        this.v += len;
        return out;
      }
      case '[': {
        const out: PlainData[] = [];
        while (tokens[this.t] !== ']') out.push(this.read());
        this.t++;
        return out;
      }
      case '{': {
        const out: PlainRecord = {};
        while (tokens[this.t] !== '}') {
          const k = tokens[this.t++];
          if (typeof k !== 'string') this.bad('a record key that is not a name');
          const v = this.read();
          // Left out, not assigned: `out.__proto__ = …` would set the record's prototype.
          if (!UNSAFE_KEYS.has(k)) out[k] = v;
        }
        this.t++;
        return out;
      }
      default:
        return this.bad(`unknown shape token ${String(tag)}`);
    }
  }
}

export function unpackPilot(p: PackedPilots, i: number): PilotCheckpoint | null {
  const s = p.shapeOf[i];
  if (s === -1) return null;
  const tokens = p.shapes[s];
  if (!Array.isArray(tokens)) throw new CheckpointError(`checkpoint pilots[${i}]: no such shape`);
  const at = new PilotReader(tokens as readonly ShapeToken[], p.values);
  at.v = p.offsets[i];
  at.end = p.offsets[i + 1];
  const d = at.read();
  if (at.t !== tokens.length || at.v !== at.end)
    throw new CheckpointError(`checkpoint pilots[${i}]: its shape and numbers do not agree`);
  const r = d as Record<string, unknown>;
  if (
    typeof d !== 'object' ||
    d === null ||
    (r.kind !== 'heading' && r.kind !== 'route') ||
    !isPlain(r.fields)
  )
    throw new CheckpointError(`checkpoint pilots[${i}]: must be null or a heading or route pilot`);
  return d as unknown as PilotCheckpoint;
}
