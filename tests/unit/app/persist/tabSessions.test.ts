import { describe, expect, it } from 'vitest';
import {
  LEGACY_SESSION_KEY,
  loadSession,
  saveSession,
  type SavedSession,
} from '../../../../src/app/persist/session';
import { markResumed, openThisTab, pointedKeys } from '../../../../src/app/persist/tabSessions';
import { memoryStorage } from '../../helpers';

const stored = (key: string, stepCount: number): SavedSession => ({
  texts: { latDeg: key },
  stored: { key, stepCount },
  about: { tS: stepCount * 0.05, ships: 2, name: `ship of ${key}` },
});
const save = (storage: Storage, key: string, s: SavedSession, savedAtMs: number) =>
  saveSession(storage, { ...s, savedAtMs }, undefined, key);

describe('one session per tab', () => {
  it('a reloaded tab gets its own session back, whatever other tabs saved since', () => {
    const storage = memoryStorage();
    const tabA = memoryStorage();
    const a = openThisTab(tabA, storage, 0);
    const b = openThisTab(memoryStorage(), storage, 0);
    expect(a.localKey).not.toBe(b.localKey);
    save(storage, a.localKey, stored('idb-a', 100), 1);
    save(storage, b.localKey, stored('idb-b', 200), 2);
    const again = openThisTab(tabA, storage, 3);
    expect(again.id).toBe(a.id);
    expect(again.saved?.stored?.key).toBe('idb-a');
    expect(again.others).toEqual([]); // its own run is back: nothing offered
    expect(pointedKeys(storage)).toEqual(new Set(['idb-a', 'idb-b']));
  });

  it('a fresh tab restores no run, lists the others newest first, and starts from the newest inputs', () => {
    const storage = memoryStorage();
    save(storage, 'mts.session.v1.tab.x', stored('idb-x', 100), 1);
    save(storage, 'mts.session.v1.tab.y', stored('idb-y', 200), 5);
    save(storage, 'mts.session.v1.tab.idle', { texts: { latDeg: 'idle' } }, 3);
    const c = openThisTab(memoryStorage(), storage, 10);
    expect(c.saved).toBeNull();
    expect(c.others.map((e) => [e.name, e.tS, e.ships])).toEqual([
      ['ship of idb-y', 10, 2],
      ['ship of idb-x', 5, 2],
    ]);
    expect(c.texts).toEqual({ latDeg: 'idb-y' });
    // resumed by c: not offered to the next fresh tab, its records still pointed at
    markResumed(storage, c.others[0], c.id);
    expect(openThisTab(memoryStorage(), storage, 11).others.map((e) => e.name)).toEqual(['ship of idb-x']);
    expect(pointedKeys(storage).has('idb-y')).toBe(true);
  });

  it("an earlier build's one session is taken over by the first tab, and by no other", () => {
    const storage = memoryStorage();
    save(storage, LEGACY_SESSION_KEY, stored('idb-old', 300), 1);
    const first = openThisTab(memoryStorage(), storage, 2);
    expect(first.saved?.stored).toEqual({ key: 'idb-old', stepCount: 300 });
    expect(storage.getItem(LEGACY_SESSION_KEY)).toBeNull();
    const second = openThisTab(memoryStorage(), storage, 3);
    expect(second.saved).toBeNull();
    expect(second.others.map((e) => e.localKey)).toEqual([first.localKey]);
  });

  it('an idle session of a closed tab is dropped after a day; a stored run never is', () => {
    const storage = memoryStorage();
    save(storage, 'mts.session.v1.tab.idle', { texts: {} }, 0);
    save(storage, 'mts.session.v1.tab.run', stored('idb', 10), 0);
    openThisTab(memoryStorage(), storage, 2 * 24 * 3600 * 1000);
    expect(storage.getItem('mts.session.v1.tab.idle')).toBeNull();
    expect(storage.getItem('mts.session.v1.tab.run')).not.toBeNull();
  });

  it('the run kept one Undo away is read back with its session, and its record is kept by the clean-up', () => {
    const storage = memoryStorage();
    const kept = { what: 'Reset', stepCount: 80, key: 'idb-a.kept' };
    save(storage, 'mts.session.v1.tab.a', { texts: {}, kept }, 1);
    expect(loadSession(storage, 'mts.session.v1.tab.a')?.kept).toEqual(kept);
    expect(pointedKeys(storage)).toEqual(new Set(['idb-a.kept']));
  });
});
