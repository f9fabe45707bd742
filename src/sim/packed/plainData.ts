/**
 * A pilot's data as plain data (numbers, booleans, strings, number lists, arrays, records), and
 * writing it back into a live pilot field by field — only into the fields the pilot has, never
 * through a key that reaches a prototype (the data may come from storage).
 */

/** A pilot's own data fields, recursively (numbers, booleans, strings, arrays, plain objects). */
export type PlainData = number | boolean | string | null | Float64Array | PlainData[] | PlainRecord;
export interface PlainRecord {
  [key: string]: PlainData;
}

/** Keys never restored from stored data: they would reach a prototype, not a field. */
export const UNSAFE_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);

/** A record (not null, an array or a number list). */
export const isPlain = (v: unknown): v is PlainRecord =>
  v !== null && typeof v === 'object' && !Array.isArray(v) && !(v instanceof Float64Array);

/** The same data, bit for bit (NaN equal to NaN, 0 and −0 told apart). */
export function sameData(a: PlainData | undefined, b: PlainData | undefined): boolean {
  if (a instanceof Float64Array || b instanceof Float64Array) {
    if (!(a instanceof Float64Array && b instanceof Float64Array) || a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
    return true;
  }
  if (Array.isArray(a) || Array.isArray(b)) {
    if (!(Array.isArray(a) && Array.isArray(b)) || a.length !== b.length) return false;
    return a.every((x, i) => sameData(x, b[i]));
  }
  if (isPlain(a) || isPlain(b)) {
    if (!(isPlain(a) && isPlain(b))) return false;
    const ka = Object.keys(a);
    return ka.length === Object.keys(b).length && ka.every((k) => sameData(a[k], b[k]));
  }
  return Object.is(a, b);
}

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

/**
 * Writes `data` into `target` field by field: nested objects in place, everything else replaced;
 * a field already equal is left alone. Only the target's own data fields, as a pilot just built
 * has them: a stored key that is not one of them (`__proto__`, `constructor`, a name no pilot
 * has) is ignored — it would reach a prototype, or add what the pilot does not read.
 */
export function restoreFields(target: Record<string, unknown>, data: PlainRecord): void {
  for (const k of Object.keys(data)) {
    if (UNSAFE_KEYS.has(k) || !Object.hasOwn(target, k)) continue;
    const d = data[k];
    const cur = target[k];
    if (typeof cur === 'function') continue;
    if (cur instanceof Float64Array && d instanceof Float64Array && cur.length === d.length) cur.set(d);
    else if (isPlain(cur) && isPlain(d)) restoreFields(cur as Record<string, unknown>, d);
    else if (!sameData(cur as PlainData, d)) target[k] = cloneData(d);
  }
}
