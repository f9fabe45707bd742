/**
 * Nothing lost on reload: the form's texts and settings are kept in localStorage; the run, as an
 * exact checkpoint (runRestore.ts), in IndexedDB (runStore.ts, written by sessionSaver.ts), with
 * only a pointer to it here — so a reload restores the run in constant time however long it ran
 * and however big the fleet. Where IndexedDB cannot be used, the run goes here as before: its
 * scenario with the commands received and how many steps it ran, with the checkpoint when it fits
 * (a big fleet's does not) — without one the recorded commands are replayed from t = 0
 * (deterministic, so exact too, but slower the longer the run).
 */
import { validateScenario, type Scenario } from '../../io/scenario';
import { encodePackedCheckpoint, packedByteLength } from '../../sim/packed/index';
import { parseRunCheckpoint, type RunCheckpoint } from './runRestore';
import { parseRunTail, type RunTail } from './runTail';

/** The one session of earlier builds (tabSessions.ts takes it over). */
export const LEGACY_SESSION_KEY = 'mts.session.v1';
/** Each tab's session is under this prefix and the tab's id (tabSessions.ts). */
export const TAB_SESSION_PREFIX = 'mts.session.v1.tab.';

/** A checkpoint longer than this (characters) is not put in localStorage: it would not fit. */
export const MAX_SESSION_CHECKPOINT_CHARS = 4_000_000;

/** Where the run's checkpoint is in IndexedDB (runStore.ts), and how far it had run then. */
export interface StoredRunPointer {
  readonly key: string;
  readonly stepCount: number;
  /** How far the run had got since, and the commands to replay after the checkpoint (runTail.ts). */
  readonly tail?: RunTail;
}

export interface SavedSession {
  texts: Record<string, string>;
  /** The run itself (localStorage only: IndexedDB not available). */
  run?: { scenario: Scenario; stepCount: number; checkpoint?: RunCheckpoint };
  /** The run is in IndexedDB under this key. */
  stored?: StoredRunPointer;
  timeScale?: number;
  /** When it was saved (wall clock, ms): the newest inputs for a fresh tab, the list's order. */
  savedAtMs?: number;
  /** What a fresh tab says of the run, to offer it (its checkpoint is read only when resumed). */
  about?: RunAbout;
  /** Set when a fresh tab resumed this run: it is not offered again (tabSessions.ts). */
  movedTo?: string;
  /** The run kept one Undo away (Reset, a load over a run…), offered again after a reload. */
  kept?: KeptPointer;
}

/**
 * The run kept one Undo away: its checkpoint in IndexedDB under `key` (written when it was
 * kept), or — localStorage alone — its recorded run (replayed from t = 0, exact too).
 */
export interface KeptPointer {
  /** What kept it ("Reset", "Load scenario"…), as the Undo bar says. */
  readonly what: string;
  readonly stepCount: number;
  readonly key?: string;
  readonly run?: { scenario: Scenario; stepCount: number };
}

/** A stored run in a few words: how far it ran, how many ships, its first ship's name. */
export interface RunAbout {
  readonly tS: number;
  readonly ships: number;
  readonly name?: string;
}

/** What saveSession kept: all, the run without its checkpoint (and why), or nothing. */
export type SaveResult = 'all' | 'without checkpoint: too big' | 'without checkpoint: full' | 'nothing';

/** The checkpoint's text, or null if it would be longer than `maxChars` (judged before encoding). */
function checkpointText(cp: RunCheckpoint, maxChars: number): string | null {
  // base64: 4 characters per 3 bytes.
  if ((packedByteLength(cp.data) * 4) / 3 > maxChars) return null;
  const text = encodePackedCheckpoint(cp.data);
  return text.length <= maxChars ? text : null;
}

/** Saves `s`; if it does not fit, saves it without the checkpoint. Returns what was kept. */
export function saveSession(
  storage: Storage,
  session: SavedSession,
  maxCheckpointChars = MAX_SESSION_CHECKPOINT_CHARS,
  key = LEGACY_SESSION_KEY,
): SaveResult {
  const s = session.savedAtMs === undefined ? { ...session, savedAtMs: Date.now() } : session;
  const cp = s.run?.checkpoint;
  const text = cp ? checkpointText(cp, maxCheckpointChars) : null;
  const bare = s.run ? { ...s, run: { scenario: s.run.scenario, stepCount: s.run.stepCount } } : s;
  if (!cp || text !== null) {
    try {
      const run = s.run && cp ? { ...bare.run, checkpoint: { ...cp, data: text } } : bare.run;
      storage.setItem(key, JSON.stringify({ ...bare, ...(run ? { run } : {}) }));
      return 'all';
    } catch {
      // Storage full (a big fleet's checkpoint) or disabled.
    }
  }
  if (!cp) return 'nothing';
  try {
    storage.setItem(key, JSON.stringify(bare));
    return text === null ? 'without checkpoint: too big' : 'without checkpoint: full';
  } catch {
    return 'nothing'; // the run goes on; nothing else to do
  }
}

/** The saved session, or null if none or unreadable (a bad saved run is dropped, texts kept). */
export function loadSession(storage: Storage, key = LEGACY_SESSION_KEY): SavedSession | null {
  let raw: unknown;
  try {
    const text = storage.getItem(key);
    if (!text) return null;
    raw = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof raw !== 'object' || raw === null) return null;
  const r = raw as Partial<SavedSession>;
  const texts: Record<string, string> = {};
  if (r.texts && typeof r.texts === 'object')
    for (const [k, v] of Object.entries(r.texts)) if (typeof v === 'string') texts[k] = v;
  const out: SavedSession = { texts };
  if (typeof r.timeScale === 'number') out.timeScale = r.timeScale;
  if (typeof r.savedAtMs === 'number') out.savedAtMs = r.savedAtMs;
  if (typeof r.movedTo === 'string') out.movedTo = r.movedTo;
  const a = r.about;
  if (a && typeof a.tS === 'number' && typeof a.ships === 'number')
    out.about = { tS: a.tS, ships: a.ships, ...(typeof a.name === 'string' ? { name: a.name } : {}) };
  const p = r.stored;
  if (p && typeof p.key === 'string' && typeof p.stepCount === 'number' && p.stepCount >= 0) {
    const tail = parseRunTail(p.tail);
    out.stored = { key: p.key, stepCount: Math.floor(p.stepCount), ...(tail ? { tail } : {}) };
  }
  const kept = parseKept(r.kept);
  if (kept) out.kept = kept;
  if (r.run && typeof r.run.stepCount === 'number' && r.run.stepCount >= 0) {
    try {
      const checkpoint = parseRunCheckpoint(r.run.checkpoint);
      out.run = {
        scenario: validateScenario(r.run.scenario),
        stepCount: Math.floor(r.run.stepCount),
        ...(checkpoint ? { checkpoint } : {}),
      };
    } catch {
      // A saved run from an older, incompatible build: drop it, keep the inputs.
    }
  }
  return out;
}

function parseKept(raw: unknown): KeptPointer | null {
  if (typeof raw !== 'object' || raw === null) return null;
  const k = raw as Partial<Record<keyof KeptPointer, unknown>>;
  if (typeof k.what !== 'string' || typeof k.stepCount !== 'number' || !(k.stepCount > 0)) return null;
  if (typeof k.key === 'string') return { what: k.what, stepCount: k.stepCount, key: k.key };
  const run = k.run as { scenario?: unknown; stepCount?: unknown } | undefined;
  if (!run || typeof run.stepCount !== 'number') return null;
  try {
    return {
      what: k.what,
      stepCount: k.stepCount,
      run: { scenario: validateScenario(run.scenario), stepCount: run.stepCount },
    };
  } catch {
    return null; // from an older, incompatible build
  }
}

/** Forgets the saved run (its pointer too: the IndexedDB record is then no one's, and cleared later). */
export function clearSavedRun(storage: Storage, key: string): void {
  const s = loadSession(storage, key);
  if (s)
    saveSession(
      storage,
      { texts: s.texts, timeScale: s.timeScale, ...(s.kept ? { kept: s.kept } : {}) },
      MAX_SESSION_CHECKPOINT_CHARS,
      key,
    );
}
