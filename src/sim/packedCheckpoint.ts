/**
 * A world checkpoint packed into a few typed arrays (issue 13.2/13.3): the same content as
 * worldCheckpoint.ts's WorldCheckpoint (which it unpacks to, so restoring goes through the one
 * restoreCheckpoint), but with no object or string per ship — so taking one of a 5 000-ship world
 * is a handful of copies, and handing it to IndexedDB (a structured clone of typed arrays) or
 * encoding it as JSON (one base64 text per array) costs little more than its bytes.
 *
 * Layout, n ships:
 *   - columns: every ShipColumns column, n numbers each, in SHIP_COLUMN_NAMES order;
 *   - states: each ship's state vector one after the other (stateOffsets: n + 1 starts);
 *   - engineOrders: index into ENGINE_ORDERS; modelRevPerS as in WorldState;
 *   - history (optional): the rudder commands received as (atS, rad) pairs and the engine orders
 *     as atS + order index, each list by ship (offsets: n + 1 starts);
 *   - pilots: each pilot as its config and every own data field, walked generically as
 *     worldCheckpoint.ts does (a field added to a pilot later is kept too): the numbers go to
 *     `values` (booleans as 0/1), the structure — keys, kinds, strings — is a token list shared by
 *     every pilot of the same shape (`shapes`; ships of one kind share one), `shapeOf` says which
 *     (−1: no pilot).
 */
import { ENGINE_ORDERS, type EngineOrder } from './engine';
import { SHIP_COLUMN_NAMES, type ShipColumnName } from './shipColumns';
import type { RudderCommand } from './ship';
import type { EngineCommand } from './engine';
import type { World, WorldState } from './world';
import { HeadingPilot, RoutePilot } from './autopilot/index';
import {
  CHECKPOINT_VERSION,
  CheckpointError,
  UNSAFE_KEYS,
  decodeData,
  encodeData,
  type PilotCheckpoint,
  type PlainData,
  type PlainRecord,
  type WorldCheckpoint,
} from './worldCheckpoint';

export const PACKED_CHECKPOINT_VERSION = 2;

/** One token of a pilot's shape: a key, a kind tag, a string's value or a Float64Array's length. */
export type ShapeToken = string | number;

export interface PackedPilots {
  readonly shapes: readonly (readonly ShapeToken[])[];
  /** Per ship: its shape, or −1 (no pilot). */
  readonly shapeOf: Int32Array;
  /** n + 1 starts into `values`. */
  readonly offsets: Int32Array;
  readonly values: Float64Array;
}

export interface PackedHistory {
  readonly rudderOffsets: Int32Array;
  /** atS, rad, atS, rad, … */
  readonly rudder: Float64Array;
  readonly engineOffsets: Int32Array;
  readonly engineAtS: Float64Array;
  readonly engineOrders: Uint8Array;
}

export interface PackedCheckpoint {
  readonly version: typeof PACKED_CHECKPOINT_VERSION;
  readonly dtS: number;
  readonly stepCount: number;
  readonly shipCount: number;
  /** SHIP_COLUMN_NAMES when taken (a build with other columns refuses it). */
  readonly columnNames: readonly string[];
  readonly columns: Float64Array;
  readonly stateOffsets: Int32Array;
  readonly states: Float64Array;
  readonly engineOrders: Uint8Array;
  readonly modelRevPerS: Float64Array;
  readonly history?: PackedHistory;
  readonly pilots: PackedPilots;
}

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

const orderIndex = new Map<string, number>(ENGINE_ORDERS.map((o, i) => [o, i]));

function orderCode(o: EngineOrder): number {
  const k = orderIndex.get(o);
  if (k === undefined) throw new CheckpointError(`engine order ${String(o)} is not one checkpoints know`);
  return k;
}

/** The world's state now, packed (with the command histories unless told not to). */
export function packCheckpoint(world: World, options: { readonly history?: boolean } = {}): PackedCheckpoint {
  const s = world.exportState(false);
  const n = s.shipCount;
  const columns = new Float64Array(n * SHIP_COLUMN_NAMES.length);
  SHIP_COLUMN_NAMES.forEach((name, k) => columns.set(s.columns[name], k * n));
  const stateOffsets = new Int32Array(n + 1);
  let len = 0;
  for (let i = 0; i < n; i++) {
    stateOffsets[i] = len;
    len += s.states[i].length;
  }
  stateOffsets[n] = len;
  const states = new Float64Array(len);
  for (let i = 0; i < n; i++) states.set(s.states[i], stateOffsets[i]);
  const engineOrders = new Uint8Array(n);
  for (let i = 0; i < n; i++) engineOrders[i] = orderCode(s.engineOrders[i]);
  return {
    version: PACKED_CHECKPOINT_VERSION,
    dtS: s.dtS,
    stepCount: s.stepCount,
    shipCount: n,
    columnNames: SHIP_COLUMN_NAMES,
    columns,
    stateOffsets,
    states,
    engineOrders,
    modelRevPerS: s.modelRevPerS,
    ...((options.history ?? true) ? { history: packHistory(world) } : {}),
    pilots: packPilots(world),
  };
}

function packHistory(world: World): PackedHistory {
  const n = world.shipCount;
  const rudderOffsets = new Int32Array(n + 1);
  const engineOffsets = new Int32Array(n + 1);
  let r = 0;
  let e = 0;
  for (let i = 0; i < n; i++) {
    rudderOffsets[i] = r;
    engineOffsets[i] = e;
    r += world.commandHistory(i).length;
    e += world.engineHistory(i).length;
  }
  rudderOffsets[n] = r;
  engineOffsets[n] = e;
  const rudder = new Float64Array(2 * r);
  const engineAtS = new Float64Array(e);
  const engineOrders = new Uint8Array(e);
  for (let i = 0; i < n; i++) {
    let k = 2 * rudderOffsets[i];
    for (const c of world.commandHistory(i)) {
      rudder[k++] = c.atS;
      rudder[k++] = c.rad;
    }
    k = engineOffsets[i];
    for (const c of world.engineHistory(i)) {
      engineAtS[k] = c.atS;
      engineOrders[k++] = orderCode(c.order);
    }
  }
  return { rudderOffsets, rudder, engineOffsets, engineAtS, engineOrders };
}

// ---- pilots: a generic walk into numbers and a shared shape ------------------------------------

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

function packPilots(world: World): PackedPilots {
  const n = world.shipCount;
  const packer = new PilotPacker();
  const shapeOf = new Int32Array(n).fill(-1);
  const offsets = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) {
    offsets[i] = packer.values.n;
    const p = world.autopilot(i);
    if (p === null) continue;
    // The same config as capturePilot's (worldCheckpoint.ts); every field, not a diff: no pilot is
    // built to compare with (that costs a trial-free but real construction per ship).
    let config: Record<string, unknown>;
    if (p instanceof HeadingPilot)
      config = { kind: 'heading', headingRad: p.headingRad, profile: p.profile, fields: p };
    else if (p instanceof RoutePilot)
      config = {
        kind: 'route',
        waypoints: p.guidance.waypoints,
        options: p.guidance.options,
        profile: p.profile,
        fields: p,
      };
    else throw new CheckpointError(`ship ${i}: its pilot is of a kind checkpoints do not know`);
    shapeOf[i] = packer.add(config);
  }
  offsets[n] = packer.values.n;
  return { shapes: packer.shapes, shapeOf, offsets, values: packer.values.done() };
}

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

function unpackPilot(p: PackedPilots, i: number): PilotCheckpoint | null {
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

const isPlain = (v: unknown): v is PlainRecord =>
  v !== null && typeof v === 'object' && !Array.isArray(v) && !(v instanceof Float64Array);

// ---- unpack -------------------------------------------------------------------------------------

/**
 * The WorldCheckpoint a packed one holds (for restoreCheckpoint), after checking every array's
 * kind and length — it may come from storage; throws CheckpointError naming what is wrong.
 */
export function unpackCheckpoint(raw: unknown): WorldCheckpoint {
  const p = checkPacked(raw);
  const n = p.shipCount;
  const columns = {} as Record<ShipColumnName, Float64Array>;
  SHIP_COLUMN_NAMES.forEach((name, k) => (columns[name] = p.columns.slice(k * n, (k + 1) * n)));
  const states: Float64Array[] = [];
  for (let i = 0; i < n; i++) states.push(p.states.slice(p.stateOffsets[i], p.stateOffsets[i + 1]));
  const engineOrders: EngineOrder[] = [];
  for (let i = 0; i < n; i++) engineOrders.push(ENGINE_ORDERS[p.engineOrders[i]]);
  let history: WorldState['history'];
  if (p.history) {
    const h = p.history;
    const rudder: RudderCommand[][] = [];
    const engine: EngineCommand[][] = [];
    for (let i = 0; i < n; i++) {
      const r: RudderCommand[] = [];
      for (let k = h.rudderOffsets[i]; k < h.rudderOffsets[i + 1]; k++)
        r.push({ atS: h.rudder[2 * k], rad: h.rudder[2 * k + 1] });
      rudder.push(r);
      const e: EngineCommand[] = [];
      for (let k = h.engineOffsets[i]; k < h.engineOffsets[i + 1]; k++)
        e.push({ atS: h.engineAtS[k], order: ENGINE_ORDERS[h.engineOrders[k]] });
      engine.push(e);
    }
    history = { rudder, engine };
  }
  const pilots: (PilotCheckpoint | null)[] = [];
  for (let i = 0; i < n; i++) pilots.push(unpackPilot(p.pilots, i));
  const world: WorldState = {
    dtS: p.dtS,
    stepCount: p.stepCount,
    shipCount: n,
    columns,
    states,
    engineOrders,
    modelRevPerS: p.modelRevPerS.slice(),
    ...(history ? { history } : {}),
  };
  return { version: CHECKPOINT_VERSION, world, pilots };
}

/** Its size in bytes (the typed arrays'; what storage holds, give or take the shapes). */
export function packedByteLength(p: PackedCheckpoint): number {
  const h = p.history;
  let b =
    p.columns.byteLength +
    p.stateOffsets.byteLength +
    p.states.byteLength +
    p.engineOrders.byteLength +
    p.modelRevPerS.byteLength +
    p.pilots.shapeOf.byteLength +
    p.pilots.offsets.byteLength +
    p.pilots.values.byteLength;
  if (h)
    b +=
      h.rudderOffsets.byteLength +
      h.rudder.byteLength +
      h.engineOffsets.byteLength +
      h.engineAtS.byteLength +
      h.engineOrders.byteLength;
  return b;
}

function checkPacked(raw: unknown): PackedCheckpoint {
  const fail = (field: string, why: string): never => {
    throw new CheckpointError(`checkpoint ${field}: ${why}`);
  };
  if (!isPlain(raw)) return fail('', 'must be an object');
  const r = raw as Record<string, unknown>;
  if (r.version !== PACKED_CHECKPOINT_VERSION) fail('version', `must be ${PACKED_CHECKPOINT_VERSION}`);
  for (const k of ['dtS', 'stepCount', 'shipCount'] as const)
    if (typeof r[k] !== 'number' || !Number.isFinite(r[k])) fail(k, 'must be a number');
  const n = r.shipCount as number;
  if (!Number.isInteger(n) || n < 0) fail('shipCount', 'must be a whole number ≥ 0');
  const names = r.columnNames;
  if (
    !Array.isArray(names) ||
    names.length !== SHIP_COLUMN_NAMES.length ||
    !SHIP_COLUMN_NAMES.every((c, k) => names[k] === c)
  )
    fail('columnNames', 'must be this build’s ship columns');
  const f64 = (v: unknown, field: string, len?: number): Float64Array => {
    if (!(v instanceof Float64Array) || (len !== undefined && v.length !== len))
      return fail(field, len === undefined ? 'must be a list of numbers' : `must hold ${len} numbers`);
    return v;
  };
  const offsets = (v: unknown, field: string, count: number, total: number, per = 1): Int32Array => {
    if (!(v instanceof Int32Array) || v.length !== count + 1)
      return fail(field, `must hold ${count + 1} offsets`);
    if (v[0] !== 0 || v[count] * per !== total) fail(field, 'must start at 0 and end at the data’s length');
    for (let i = 0; i < count; i++) if (!(v[i + 1] >= v[i])) fail(field, 'must not decrease');
    return v;
  };
  const orders = (v: unknown, field: string, len: number): Uint8Array => {
    if (!(v instanceof Uint8Array) || v.length !== len) return fail(field, `must hold ${len} engine orders`);
    for (let i = 0; i < len; i++)
      if (v[i] >= ENGINE_ORDERS.length) fail(field, 'holds an unknown engine order');
    return v;
  };
  f64(r.columns, 'columns', n * SHIP_COLUMN_NAMES.length);
  const states = f64(r.states, 'states');
  offsets(r.stateOffsets, 'stateOffsets', n, states.length);
  orders(r.engineOrders, 'engineOrders', n);
  f64(r.modelRevPerS, 'modelRevPerS', n);
  if (r.history !== undefined) {
    const h = r.history;
    if (!isPlain(h)) return fail('history', 'must be an object');
    const hr = h as Record<string, unknown>;
    const rudder = f64(hr.rudder, 'history.rudder');
    offsets(hr.rudderOffsets, 'history.rudderOffsets', n, rudder.length, 2);
    const at = f64(hr.engineAtS, 'history.engineAtS');
    offsets(hr.engineOffsets, 'history.engineOffsets', n, at.length);
    orders(hr.engineOrders, 'history.engineOrders', at.length);
  }
  const pl = r.pilots;
  if (!isPlain(pl)) return fail('pilots', 'must be an object');
  const pr = pl as Record<string, unknown>;
  if (!Array.isArray(pr.shapes) || !pr.shapes.every((s) => Array.isArray(s)))
    fail('pilots.shapes', 'must be a list of token lists');
  if (!(pr.shapeOf instanceof Int32Array) || pr.shapeOf.length !== n)
    fail('pilots.shapeOf', `must hold ${n} entries`);
  const shapeCount = (pr.shapes as unknown[]).length;
  for (const s of pr.shapeOf as Int32Array)
    if (s < -1 || s >= shapeCount) fail('pilots.shapeOf', 'names a shape that is not there');
  const values = f64(pr.values, 'pilots.values');
  offsets(pr.offsets, 'pilots.offsets', n, values.length);
  return raw as unknown as PackedCheckpoint;
}

/** The packed checkpoint as JSON text (for a text-only store: the page's fallback), exact. */
export function encodePackedCheckpoint(p: PackedCheckpoint): string {
  return encodeData(p);
}

/** A packed checkpoint from encodePackedCheckpoint's text; throws CheckpointError naming what is wrong. */
export function decodePackedCheckpoint(text: string): PackedCheckpoint {
  return checkPacked(decodeData(text));
}
