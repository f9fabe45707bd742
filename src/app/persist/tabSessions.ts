/**
 * One session per tab: each tab keeps its own run, and no tab's save overwrites another's. A tab
 * is known by an id in sessionStorage (kept across reloads of that tab, not shared with others);
 * its session (session.ts) is under its own localStorage key, and its checkpoint under its own
 * IndexedDB key (runStore.ts). A fresh tab restores no other tab's run by itself: it lists the
 * stored runs (newest first) for the user to resume, and starts from the inputs last saved.
 *
 * Upgrade: the single session of earlier builds (LEGACY_SESSION_KEY) is taken over by the first
 * tab that opens, as a reload did before — a stored run is never lost to the new layout.
 */
import { LEGACY_SESSION_KEY, TAB_SESSION_PREFIX, loadSession, type SavedSession } from './session';

const TAB_ID_KEY = 'mts.tab.v1';

/** An idle tab's session (inputs only) of another tab is dropped after this long. */
const IDLE_SESSION_MAX_AGE_MS = 24 * 3600 * 1000;

/** A run stored by another tab (or by an earlier build): what a fresh tab offers to resume. */
export interface StoredRunEntry {
  /** Its session's localStorage key. */
  readonly localKey: string;
  readonly session: SavedSession;
  /** How far it had run, s, when last saved (null when unknown). */
  readonly tS: number | null;
  readonly ships: number | null;
  /** Its first ship's name. */
  readonly name: string | null;
  readonly savedAtMs: number | null;
}

export interface ThisTab {
  readonly id: string;
  /** This tab's session key in localStorage. */
  readonly localKey: string;
  /** This tab's session (its own from before a reload, or the one of earlier builds), or null. */
  readonly saved: SavedSession | null;
  /** The inputs to start from when the tab has no session of its own (the newest saved), or null. */
  readonly texts: Record<string, string> | null;
  /** Other tabs' runs to offer (none when this tab has its own run back). */
  readonly others: readonly StoredRunEntry[];
}

const keyOf = (id: string) => `${TAB_SESSION_PREFIX}${id}`;

function newTabId(): string {
  const c = globalThis.crypto;
  return typeof c?.randomUUID === 'function'
    ? c.randomUUID()
    : `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
}

/** The page's sessionStorage, or null where it cannot be used (a sandboxed frame throws on reading it). */
export function tabStorage(): Storage | null {
  try {
    return window.sessionStorage;
  } catch {
    return null;
  }
}

/** The localStorage keys of every tab's session (and of earlier builds' one). */
export function sessionKeys(storage: Storage): string[] {
  const keys: string[] = [];
  for (let i = 0; i < storage.length; i++) {
    const k = storage.key(i);
    if (k && (k === LEGACY_SESSION_KEY || k.startsWith(TAB_SESSION_PREFIX))) keys.push(k);
  }
  return keys;
}

/** Every IndexedDB key a stored session points at (what the store's clean-up must keep). */
export function pointedKeys(storage: Storage): Set<string> {
  const keys = new Set<string>();
  for (const k of sessionKeys(storage)) {
    const s = loadSession(storage, k);
    for (const key of [s?.stored?.key, s?.kept?.key]) if (key) keys.add(key);
  }
  return keys;
}

const hasRun = (s: SavedSession) => !!(s.stored || s.run);

function entryOf(localKey: string, s: SavedSession): StoredRunEntry {
  const local = s.run && { tS: s.run.stepCount * s.run.scenario.dtS, ships: s.run.scenario.ships.length };
  const about = s.about ?? local;
  return {
    localKey,
    session: s,
    tS: about?.tS ?? null,
    ships: about?.ships ?? null,
    name: s.about?.name ?? s.run?.scenario.ships[0]?.name ?? null,
    savedAtMs: s.savedAtMs ?? null,
  };
}

/**
 * This tab's id and session, read at page load (`tabStore`: sessionStorage; `storage`:
 * localStorage; `nowMs`: the wall clock, for dropping old idle sessions of closed tabs).
 */
export function openThisTab(tabStore: Storage | null, storage: Storage, nowMs: number): ThisTab {
  let id: string | null = null;
  try {
    id = tabStore?.getItem(TAB_ID_KEY) ?? null;
  } catch {
    // sessionStorage refused: a new id per load (the run is then offered, not restored, on reload)
  }
  if (!id) {
    id = newTabId();
    try {
      tabStore?.setItem(TAB_ID_KEY, id);
    } catch {
      // as above
    }
  }
  const localKey = keyOf(id);
  let saved = loadSession(storage, localKey);
  if (!saved) {
    // The one session of an earlier build: this tab takes it over (moved, so no other tab does).
    const legacy = loadSession(storage, LEGACY_SESSION_KEY);
    if (legacy) {
      try {
        const text = storage.getItem(LEGACY_SESSION_KEY);
        if (text) storage.setItem(localKey, text);
        storage.removeItem(LEGACY_SESSION_KEY);
        saved = legacy;
      } catch {
        saved = legacy; // storage full: restored from the old key; saves then go to this tab's
      }
    }
  }
  const others: StoredRunEntry[] = [];
  let newest: SavedSession | null = null;
  for (const k of sessionKeys(storage)) {
    if (k === localKey) continue;
    const s = loadSession(storage, k);
    if (!s) continue;
    if (!newest || (s.savedAtMs ?? 0) > (newest.savedAtMs ?? 0)) newest = s;
    if (hasRun(s) && !s.movedTo) others.push(entryOf(k, s));
    else if (!hasRun(s) && nowMs - (s.savedAtMs ?? 0) > IDLE_SESSION_MAX_AGE_MS) {
      try {
        storage.removeItem(k); // a closed tab's inputs alone, long ago: nothing to resume
      } catch {
        // nothing to do
      }
    }
  }
  others.sort((a, b) => (b.savedAtMs ?? 0) - (a.savedAtMs ?? 0));
  return {
    id,
    localKey,
    saved,
    texts: saved ? null : (newest?.texts ?? null),
    others: saved && hasRun(saved) ? [] : others,
  };
}

/**
 * Marks another tab's run as resumed in tab `byTab`: no longer offered to fresh tabs. Its
 * records stay (that tab may still be open: its next save writes its session again, unmarked).
 */
export function markResumed(storage: Storage, entry: StoredRunEntry, byTab: string): void {
  try {
    storage.setItem(
      entry.localKey,
      JSON.stringify({ ...rawSession(storage, entry.localKey), movedTo: byTab }),
    );
  } catch {
    // storage full: it stays on offer
  }
}

function rawSession(storage: Storage, key: string): object {
  try {
    const v: unknown = JSON.parse(storage.getItem(key) ?? '{}');
    return typeof v === 'object' && v !== null ? v : {};
  } catch {
    return {};
  }
}
