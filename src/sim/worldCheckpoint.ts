/**
 * Exact checkpoints of a running world: everything World.step reads and carries from one step to
 * the next, as plain data — so restoring a checkpoint into a world built from the same scenario
 * and stepping on gives bit for bit the run that was checkpointed (tests/unit/sim/worldCheckpoint
 * checks it for Nomoto and MMG ships, schedules, live commands, engine orders, autopilots, wind
 * gusts and current). Used to restore a reloaded page in constant time and to jump on a replay's
 * timeline (src/app/runCheckpoints.ts, src/app/replay/replay.ts).
 *
 * What is in it:
 *   - World.exportState: step count (simulated time is stepCount·dtS), every ship column (position,
 *     rudder angle and command, the ramp's rate and limit, Nomoto K/T/U and speed order, propeller
 *     revolutions in use and ordered, current at the ship, next schedule times …), each state
 *     vector, the engine orders, each model's propeller revolutions (an autopilot engaging later
 *     reads them), optionally the command histories;
 *   - each ship's pilot (sim/autopilot): its kind and every own data field, recursively (PID
 *     integrator and reference model, update countdown, route guidance: active waypoint, leg, turn
 *     flag, plans …) — captured generically, so a field added to a pilot later is kept too.
 * What is not, because it is not state: specs, models, schedules (the scenario rebuilds them; a
 * schedule's cursor follows from the time), the wind (a pure function of time and its seed: no
 * PRNG state survives construction), the current field (steady), solver scratch.
 *
 * Encoded as JSON (encodeCheckpoint): Float64Arrays as base64 of their bytes, and the numbers JSON
 * cannot hold exactly (NaN, ±Infinity, −0) tagged, so a decoded checkpoint has the same bits.
 */
import {
  HeadingPilot,
  RoutePilot,
  type RouteOptions,
  type SteeringProfile,
  type Waypoint,
} from './autopilot/index';
import { SHIP_COLUMN_NAMES } from './shipColumns';
import type { StepPilot, World, WorldState } from './world/world';

export const CHECKPOINT_VERSION = 1;

/** A pilot's own data fields, recursively (numbers, booleans, strings, arrays, plain objects). */
export type PlainData = number | boolean | string | null | Float64Array | PlainData[] | PlainRecord;
export interface PlainRecord {
  [key: string]: PlainData;
}

/**
 * A pilot: what builds it again (kind, configuration, the steering profile it was built on), and
 * its data fields that differ from those of a pilot just built so (the rest are as built).
 */
export type PilotCheckpoint =
  | {
      readonly kind: 'heading';
      readonly headingRad: number;
      readonly profile: SteeringProfile;
      readonly fields: PlainRecord;
    }
  | {
      readonly kind: 'route';
      readonly waypoints: readonly Waypoint[];
      readonly options: RouteOptions;
      readonly profile: SteeringProfile;
      readonly fields: PlainRecord;
    };

export interface WorldCheckpoint {
  readonly version: typeof CHECKPOINT_VERSION;
  readonly world: WorldState;
  /** Per ship: its pilot, or null. */
  readonly pilots: readonly (PilotCheckpoint | null)[];
}

/** A checkpoint that cannot be taken, decoded or restored; says why. */
export class CheckpointError extends Error {
  override name = 'CheckpointError';
}

/**
 * The world's state now. `history: false` leaves the command histories out (they then grow with
 * the run in the scenario instead; see World.importState).
 */
export function captureCheckpoint(
  world: World,
  options: { readonly history?: boolean } = {},
): WorldCheckpoint {
  const pilots: (PilotCheckpoint | null)[] = [];
  for (let i = 0; i < world.shipCount; i++) pilots.push(capturePilot(world, i));
  return { version: CHECKPOINT_VERSION, world: world.exportState(options.history ?? true), pilots };
}

/**
 * Puts `world` (built from the scenario the checkpoint's world was built from, or from its recorded
 * form) into the checkpoint's state, pilots included: each ship gets the pilot it had then (a new
 * one of the same kind with every field restored), or none.
 */
export function restoreCheckpoint(world: World, cp: WorldCheckpoint): void {
  if (cp.pilots.length !== world.shipCount)
    throw new CheckpointError(`the checkpoint has ${cp.pilots.length} ships, the world ${world.shipCount}`);
  try {
    world.importState(cp.world);
  } catch (e) {
    throw new CheckpointError((e as Error).message);
  }
  cp.pilots.forEach((p, i) => {
    if (!p) {
      world.setAutopilot(i, null);
      return;
    }
    const pilot = buildPilot(world, i, p);
    restoreFields(pilot as unknown as Record<string, unknown>, p.fields);
    world.setAutopilot(i, pilot);
  });
}

/** What a pilot was built from (its kind and construction arguments; the ship gives the rest). */
export type PilotConfig =
  | { readonly kind: 'heading'; readonly headingRad: number; readonly profile: SteeringProfile }
  | {
      readonly kind: 'route';
      readonly waypoints: readonly Waypoint[];
      readonly options: RouteOptions;
      readonly profile: SteeringProfile;
    };

/**
 * A pilot as first built, on the profile it had (not identified again: the ship may be at other
 * revolutions now, and identification costs a trial run).
 */
function buildPilot(world: World, i: number, c: PilotConfig): HeadingPilot | RoutePilot {
  if (!isRecord(c.profile)) throw new CheckpointError(`pilots[${i}]: no steering profile`);
  const spec = world.spec(i);
  return c.kind === 'heading'
    ? new HeadingPilot(c.headingRad, c.profile, spec.rudder, world.dtS)
    : new RoutePilot(c.waypoints, c.profile, spec.lengthM, spec.rudder, world.dtS, c.options);
}

/** A pilot's fields as first built, per pilot (its configuration never changes). */
const builtFields = new WeakMap<object, PlainRecord>();

/** Ship `i`'s pilot `p` as the config it was built from; throws for a kind checkpoints do not know. */
export function pilotConfig(p: StepPilot, i: number): PilotConfig {
  if (p instanceof HeadingPilot) return { kind: 'heading', headingRad: p.headingRad, profile: p.profile };
  if (p instanceof RoutePilot)
    return {
      kind: 'route',
      waypoints: p.guidance.waypoints,
      options: p.guidance.options,
      profile: p.profile,
    };
  throw new CheckpointError(`ship ${i}: its pilot is of a kind checkpoints do not know`);
}

function capturePilot(world: World, i: number): PilotCheckpoint | null {
  const p = world.autopilot(i);
  if (p === null) return null;
  const config = pilotConfig(p, i);
  // Only what differs from a pilot just built: a checkpoint of a big fleet stays small.
  let built = builtFields.get(p);
  if (!built) builtFields.set(p, (built = captureFields(buildPilot(world, i, config)) as PlainRecord));
  const fields = diffFields(p as unknown as Record<string, unknown>, built);
  return { ...config, fields };
}

/**
 * The data fields of `now` (a live object) whose value differs bit for bit from `built`'s, copied;
 * nested objects field by field (so a field added to a pilot later is kept too).
 */
function diffFields(now: Record<string, unknown>, built: PlainRecord): PlainRecord {
  const out: PlainRecord = {};
  for (const k of Object.keys(now)) {
    const v = now[k];
    const b = built[k];
    if (isRecord(v) && isRecord(b)) {
      const d = diffFields(v, b as PlainRecord);
      for (const _ in d) {
        out[k] = d;
        break;
      }
    } else if (!sameData(v as PlainData, b)) {
      const c = captureFields(v);
      if (c !== undefined) out[k] = c;
    }
  }
  return out;
}

function sameData(a: PlainData | undefined, b: PlainData | undefined): boolean {
  if (a instanceof Float64Array || b instanceof Float64Array) {
    if (!(a instanceof Float64Array && b instanceof Float64Array) || a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
    return true;
  }
  if (Array.isArray(a) || Array.isArray(b)) {
    if (!(Array.isArray(a) && Array.isArray(b)) || a.length !== b.length) return false;
    return a.every((x, i) => sameData(x, b[i]));
  }
  if (isRecord(a) || isRecord(b)) {
    if (!(isRecord(a) && isRecord(b))) return false;
    const ka = Object.keys(a);
    return (
      ka.length === Object.keys(b).length && ka.every((k) => sameData(a[k] as PlainData, b[k] as PlainData))
    );
  }
  return Object.is(a, b);
}

function captureFields(v: unknown): PlainData | undefined {
  if (v === null || typeof v === 'number' || typeof v === 'boolean' || typeof v === 'string') return v;
  if (v instanceof Float64Array) return v.slice();
  if (Array.isArray(v)) return v.map((x) => captureFields(x) ?? null);
  if (typeof v === 'object') {
    const out: PlainRecord = {};
    for (const [k, x] of Object.entries(v)) {
      const c = captureFields(x);
      if (c !== undefined) out[k] = c;
    }
    return out;
  }
  return undefined; // functions, undefined: not data
}

/** Keys never restored from stored data: they would reach a prototype, not a field. */
export const UNSAFE_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);

function cloneData(d: PlainData): PlainData {
  if (d instanceof Float64Array) return d.slice();
  if (Array.isArray(d)) return d.map(cloneData);
  if (d !== null && typeof d === 'object') {
    const out: PlainRecord = {};
    for (const [k, x] of Object.entries(d)) if (!UNSAFE_KEYS.has(k)) out[k] = cloneData(x);
    return out;
  }
  return d;
}

const isRecord = (v: unknown): v is Record<string, unknown> =>
  v !== null && typeof v === 'object' && !Array.isArray(v) && !(v instanceof Float64Array);

/**
 * Writes `data` into `target` field by field: nested objects in place, everything else replaced;
 * a field already equal is left alone. Only the target's own data fields, as a pilot just built
 * has them: a stored key that is not one of them (`__proto__`, `constructor`, a name no pilot
 * has) is ignored — it would reach a prototype, or add what the pilot does not read.
 */
function restoreFields(target: Record<string, unknown>, data: PlainRecord): void {
  for (const k of Object.keys(data)) {
    if (UNSAFE_KEYS.has(k) || !Object.hasOwn(target, k)) continue;
    const d = data[k];
    const cur = target[k];
    if (typeof cur === 'function') continue;
    if (cur instanceof Float64Array && d instanceof Float64Array && cur.length === d.length) cur.set(d);
    else if (isRecord(cur) && isRecord(d)) restoreFields(cur, d as PlainRecord);
    else if (!sameData(cur as PlainData, d)) target[k] = cloneData(d);
  }
}

// ---- encoding ----------------------------------------------------------------------------------

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

function toBase64(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const a = bytes[i];
    const b = i + 1 < bytes.length ? bytes[i + 1] : 0;
    const c = i + 2 < bytes.length ? bytes[i + 2] : 0;
    const n = (a << 16) | (b << 8) | c;
    out += B64[(n >> 18) & 63] + B64[(n >> 12) & 63];
    out += i + 1 < bytes.length ? B64[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.length ? B64[n & 63] : '=';
  }
  return out;
}

function fromBase64(s: string): Uint8Array {
  if (s.length % 4 !== 0 || !/^[A-Za-z0-9+/]*={0,2}$/.test(s)) throw new CheckpointError('bad base64 data');
  const pad = s.endsWith('==') ? 2 : s.endsWith('=') ? 1 : 0;
  const out = new Uint8Array((s.length / 4) * 3 - pad);
  let o = 0;
  for (let i = 0; i < s.length; i += 4) {
    const n =
      (B64.indexOf(s[i]) << 18) |
      (B64.indexOf(s[i + 1]) << 12) |
      ((s[i + 2] === '=' ? 0 : B64.indexOf(s[i + 2])) << 6) |
      (s[i + 3] === '=' ? 0 : B64.indexOf(s[i + 3]));
    if (o < out.length) out[o++] = (n >> 16) & 255;
    if (o < out.length) out[o++] = (n >> 8) & 255;
    if (o < out.length) out[o++] = n & 255;
  }
  return out;
}

function tagNumber(x: number): { $num: string } | number {
  if (Number.isNaN(x)) return { $num: 'NaN' };
  if (x === Infinity) return { $num: 'Infinity' };
  if (x === -Infinity) return { $num: '-Infinity' };
  if (Object.is(x, -0)) return { $num: '-0' };
  return x;
}

const TAGGED: Record<string, number> = { NaN: NaN, Infinity: Infinity, '-Infinity': -Infinity, '-0': -0 };

const bytesOf = (v: ArrayBufferView): string =>
  toBase64(new Uint8Array(v.buffer, v.byteOffset, v.byteLength));

/**
 * Plain data (a checkpoint, packed or not) as JSON text, exact: Float64Array, Int32Array and
 * Uint8Array as base64 of their bytes, the numbers JSON cannot hold tagged.
 */
export function encodeData(data: unknown): string {
  return JSON.stringify(data, (_key, value: unknown) => {
    if (value instanceof Float64Array) return { $f64: bytesOf(value) };
    if (value instanceof Int32Array) return { $i32: bytesOf(value) };
    if (value instanceof Uint8Array) return { $u8: bytesOf(value) };
    if (typeof value === 'number') return tagNumber(value);
    return value;
  });
}

/** encodeData's text read back; throws CheckpointError naming what is wrong. */
export function decodeData(text: string): unknown {
  try {
    return JSON.parse(text, (_key, value: unknown) => {
      if (!isRecord(value)) return value;
      if (typeof value.$f64 === 'string') {
        const bytes = fromBase64(value.$f64);
        if (bytes.length % 8 !== 0) throw new CheckpointError('bad Float64Array data');
        return new Float64Array(bytes.buffer, bytes.byteOffset, bytes.length / 8);
      }
      if (typeof value.$i32 === 'string') {
        const bytes = fromBase64(value.$i32);
        if (bytes.length % 4 !== 0) throw new CheckpointError('bad Int32Array data');
        return new Int32Array(bytes.buffer, bytes.byteOffset, bytes.length / 4);
      }
      if (typeof value.$u8 === 'string') return fromBase64(value.$u8);
      if (typeof value.$num === 'string' && value.$num in TAGGED) return TAGGED[value.$num];
      return value;
    });
  } catch (e) {
    throw e instanceof CheckpointError ? e : new CheckpointError(`not a checkpoint: ${(e as Error).message}`);
  }
}

/** The checkpoint as JSON text, exact (see the header). */
export function encodeCheckpoint(cp: WorldCheckpoint): string {
  return encodeData(cp);
}

/** A checkpoint from encodeCheckpoint's text; throws CheckpointError naming what is wrong. */
export function decodeCheckpoint(text: string): WorldCheckpoint {
  return checkShape(decodeData(text));
}

function checkShape(raw: unknown): WorldCheckpoint {
  const fail = (field: string, why: string): never => {
    throw new CheckpointError(`checkpoint ${field}: ${why}`);
  };
  if (!isRecord(raw)) return fail('', 'must be an object');
  if (raw.version !== CHECKPOINT_VERSION) fail('version', `must be ${CHECKPOINT_VERSION}`);
  const w = raw.world;
  if (!isRecord(w)) return fail('world', 'must be an object');
  for (const k of ['dtS', 'stepCount', 'shipCount'] as const)
    if (typeof w[k] !== 'number' || !Number.isFinite(w[k] as number)) fail(`world.${k}`, 'must be a number');
  const n = w.shipCount as number;
  const cols = w.columns;
  if (!isRecord(cols)) return fail('world.columns', 'must be an object');
  for (const name of SHIP_COLUMN_NAMES) {
    const c = cols[name];
    if (!(c instanceof Float64Array) || c.length !== n)
      fail(`world.columns.${name}`, `must hold ${n} numbers`);
  }
  if (!Array.isArray(w.states) || w.states.length !== n || !w.states.every((y) => y instanceof Float64Array))
    fail('world.states', `must hold ${n} state vectors`);
  if (!(w.modelRevPerS instanceof Float64Array) || w.modelRevPerS.length !== n)
    fail('world.modelRevPerS', `must hold ${n} numbers`);
  if (!Array.isArray(w.engineOrders) || w.engineOrders.length !== n)
    fail('world.engineOrders', `must hold ${n} orders`);
  if (w.history !== undefined) {
    const h = w.history;
    if (!isRecord(h) || !Array.isArray(h.rudder) || !Array.isArray(h.engine))
      fail('world.history', 'must hold rudder and engine lists');
  }
  if (!Array.isArray(raw.pilots) || raw.pilots.length !== n) fail('pilots', `must hold ${n} entries`);
  for (const [i, p] of (raw.pilots as unknown[]).entries()) {
    if (p === null) continue;
    if (!isRecord(p) || (p.kind !== 'heading' && p.kind !== 'route') || !isRecord(p.fields))
      fail(`pilots[${i}]`, 'must be null or a heading or route pilot');
  }
  return raw as unknown as WorldCheckpoint;
}
