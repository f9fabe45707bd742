/**
 * The session's run in IndexedDB: its exact checkpoint (runRestore.ts) as a
 * structured clone — the packed typed arrays go in as they are, no JSON text — keyed per page
 * session, so two tabs never write one record. The run's scenario is a record of its own, written
 * once per run (cloning a 5 000-ship scenario every 2 s would cost more than the checkpoint), with
 * an id the checkpoint names, so a checkpoint is never read with another run's scenario.
 * A write replaces the key's record atomically: a write cut short (the tab closed) leaves the last
 * complete one.
 */
import { parseRunCheckpoint, type RunCheckpoint } from './runRestore';

const DB_NAME = 'mts-session';
const DB_VERSION = 1;
const RUNS = 'runs';

export interface RunStore {
  /**
   * Writes `cp` under `key`; with its scenario (id `scenarioId`) when `withScenario` (a new run).
   * Resolves once written; rejects (e.g. QuotaExceededError) if not — the last record stays.
   */
  put(key: string, cp: RunCheckpoint, scenarioId: number, withScenario: boolean): Promise<void>;
  /** The checkpoint stored under `key`; rejects, saying why, if there is none or it is not one. */
  get(key: string): Promise<RunCheckpoint>;
  /** Deletes every record but those of `keep` (runs of earlier page sessions no tab points at). */
  deleteAllBut(keep: ReadonlySet<string>): Promise<void>;
}

interface CheckpointRecord {
  readonly scenarioId: number;
  readonly checkpoint: Omit<RunCheckpoint, 'scenario'>;
}

interface ScenarioRecord {
  readonly scenarioId: number;
  readonly scenario: RunCheckpoint['scenario'];
}

const scenarioKey = (key: string) => `${key}#scenario`;

const failed = (what: string, e: unknown): Error =>
  new Error(
    `${what}: ${e instanceof Error || e instanceof DOMException ? `${e.name} ${e.message}` : String(e)}`,
  );

function request<T>(r: IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error ?? new Error('IndexedDB request failed'));
  });
}

function finished(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error('IndexedDB write failed'));
    tx.onabort = () => reject(tx.error ?? new Error('IndexedDB write aborted'));
  });
}

class IdbRunStore implements RunStore {
  constructor(private readonly db: IDBDatabase) {
    // Another tab of a newer build upgrading the database: let it.
    db.onversionchange = () => db.close();
  }

  async put(key: string, cp: RunCheckpoint, scenarioId: number, withScenario: boolean): Promise<void> {
    let tx: IDBTransaction;
    try {
      tx = this.db.transaction(RUNS, 'readwrite');
      const runs = tx.objectStore(RUNS);
      const { scenario, ...rest } = cp;
      if (withScenario) runs.put({ scenarioId, scenario } satisfies ScenarioRecord, scenarioKey(key));
      runs.put({ scenarioId, checkpoint: rest } satisfies CheckpointRecord, key);
    } catch (e) {
      // DataCloneError, QuotaExceededError thrown at once, a closed database …
      throw failed('the checkpoint could not be written', e);
    }
    try {
      await finished(tx);
    } catch (e) {
      throw failed('the checkpoint could not be written', e);
    }
  }

  async get(key: string): Promise<RunCheckpoint> {
    let run: unknown;
    let sc: unknown;
    try {
      const runs = this.db.transaction(RUNS, 'readonly').objectStore(RUNS);
      [run, sc] = await Promise.all([request(runs.get(key)), request(runs.get(scenarioKey(key)))]);
    } catch (e) {
      throw failed('its checkpoint could not be read', e);
    }
    if (run === undefined) throw new Error('its checkpoint is no longer stored');
    const r = run as Partial<CheckpointRecord>;
    const s = sc as Partial<ScenarioRecord> | undefined;
    if (!s || s.scenarioId !== r.scenarioId) throw new Error('its stored checkpoint has no scenario');
    const cp = parseRunCheckpoint({ ...r.checkpoint, scenario: s.scenario });
    if (!cp) throw new Error('its stored checkpoint is not one this build reads');
    return cp;
  }

  async deleteAllBut(keep: ReadonlySet<string>): Promise<void> {
    const tx = this.db.transaction(RUNS, 'readwrite');
    const runs = tx.objectStore(RUNS);
    const keys = await request(runs.getAllKeys());
    const kept = new Set([...keep].flatMap((k) => [k, scenarioKey(k)]));
    for (const k of keys) if (typeof k !== 'string' || !kept.has(k)) runs.delete(k);
    await finished(tx);
  }
}

/** Opens the store; rejects, saying why, where IndexedDB cannot be used (absent, disabled, refused). */
export function openRunStore(factory: IDBFactory | undefined = globalThis.indexedDB): Promise<RunStore> {
  return new Promise((resolve, reject) => {
    if (!factory) return reject(new Error('IndexedDB is not available in this browser'));
    let req: IDBOpenDBRequest;
    try {
      req = factory.open(DB_NAME, DB_VERSION);
    } catch (e) {
      return reject(failed('IndexedDB could not be opened', e));
    }
    req.onupgradeneeded = () => req.result.createObjectStore(RUNS);
    req.onsuccess = () => resolve(new IdbRunStore(req.result));
    req.onerror = () => reject(failed('IndexedDB could not be opened', req.error));
    req.onblocked = () => reject(new Error('IndexedDB is held by another tab of an older build'));
  });
}
