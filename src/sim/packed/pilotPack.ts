/**
 * Pilots packed by a generic walk of each pilot's config and own data fields (a field added to a
 * pilot later is kept too): the numbers go to one
 * list (booleans as 0/1), the structure — keys, kinds, strings — to a token list shared by every
 * pilot of the same shape. pilotUnpack.ts reads them back.
 */
import type { World } from '../world/world';
import { CheckpointError } from './checkpointError';
import { pilotConfig } from './pilotConfig';
import type { PackedPilots, ShapeToken } from './layout';

/** A growable Float64Array. */
class Numbers {
  a = new Float64Array(1024);
  n = 0;
  push(x: number): void {
    if (this.n === this.a.length) this.grow(1);
    this.a[this.n++] = x;
  }
  pushAll(x: ArrayLike<number>): void {
    if (this.n + x.length > this.a.length) this.grow(x.length);
    this.a.set(x, this.n);
    this.n += x.length;
  }
  private grow(more: number): void {
    const b = new Float64Array(Math.max(this.a.length * 2, this.n + more));
    b.set(this.a.subarray(0, this.n));
    this.a = b;
  }
  done(): Float64Array {
    return this.a.slice(0, this.n);
  }
}

/** A node of the shape trie: the tokens so far; pilots ending on the same node share a shape. */
class ShapeNode {
  id = -1;
  /** The child taken last, tried first: pilots of one kind take one path, with no map lookup. */
  hotToken: ShapeToken | undefined = undefined;
  hot: ShapeNode | null = null;
  readonly next = new Map<ShapeToken, ShapeNode>();
  constructor(
    readonly parent: ShapeNode | null,
    readonly token: ShapeToken,
  ) {}
}

/** Deeper than this is not a pilot's data (a cycle, or a reference into the world). */
const MAX_DEPTH = 24;

class PilotPacker {
  private readonly root = new ShapeNode(null, '');
  private node = this.root;
  readonly values = new Numbers();
  readonly shapes: ShapeToken[][] = [];

  private tok(t: ShapeToken): void {
    const m = this.node;
    if (m.hotToken === t && m.hot) {
      this.node = m.hot;
      return;
    }
    let c = m.next.get(t);
    if (!c) m.next.set(t, (c = new ShapeNode(m, t)));
    m.hotToken = t;
    m.hot = c;
    this.node = c;
  }

  /** Packs one value; false if it is not data (a function, undefined: left out, as its key). */
  private value(v: unknown, depth: number): boolean {
    switch (typeof v) {
      case 'number':
        this.tok('n');
        this.values.push(v);
        return true;
      case 'boolean':
        this.tok('b');
        this.values.push(v ? 1 : 0);
        return true;
      case 'string':
        this.tok('s');
        this.tok(v);
        return true;
      case 'object':
        break;
      default:
        return false;
    }
    if (v === null) {
      this.tok('z');
      return true;
    }
    if (depth > MAX_DEPTH) throw new CheckpointError('a pilot nests deeper than checkpoints go');
    if (v instanceof Float64Array) {
      this.tok('f');
      this.tok(v.length);
      this.values.pushAll(v);
      return true;
    }
    if (Array.isArray(v)) {
      this.tok('[');
      for (const x of v as unknown[]) if (!this.value(x, depth + 1)) this.tok('z');
      this.tok(']');
      return true;
    }
    this.tok('{');
    const o = v as Record<string, unknown>;
    for (const k in o) {
      if (!Object.hasOwn(o, k)) continue;
      const x = o[k];
      if (x === undefined || typeof x === 'function' || typeof x === 'symbol' || typeof x === 'bigint')
        continue;
      this.tok(k);
      this.value(x, depth + 1);
    }
    this.tok('}');
    return true;
  }

  /** Packs `p` (a pilot's config and fields); returns its shape's index. */
  add(p: Record<string, unknown>): number {
    this.node = this.root;
    this.value(p, 0);
    const end = this.node;
    if (end.id < 0) {
      const tokens: ShapeToken[] = [];
      for (let m: ShapeNode | null = end; m && m !== this.root; m = m.parent) tokens.push(m.token);
      end.id = this.shapes.push(tokens.reverse()) - 1;
    }
    return end.id;
  }
}

export function packPilots(world: World): PackedPilots {
  const n = world.shipCount;
  const packer = new PilotPacker();
  const shapeOf = new Int32Array(n).fill(-1);
  const offsets = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) {
    offsets[i] = packer.values.n;
    const p = world.autopilot(i);
    if (p === null) continue;
    // Every field, not a diff from a pilot just built: no pilot is built to compare with (that
    // costs a trial-free but real construction per ship).
    shapeOf[i] = packer.add({ ...pilotConfig(p, i), fields: p });
  }
  offsets[n] = packer.values.n;
  return { shapes: packer.shapes, shapeOf, offsets, values: packer.values.done() };
}
