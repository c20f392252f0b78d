// Where progress is kept (src/kit/progress/storage.ts): an unreadable text is set aside under a
// key of its own, never deleted; storage refused or full leaves the page working, nothing lost.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { emptyProgress, parseProgress, recordOutcome, serialiseProgress } from '../../../../src/kit/progress/progress';
import { lessonCount } from '../../../../src/kit/progress/merge';
import { ASIDE_PREFIX, PROGRESS_KEY, forgetProgress, loadProgress, saveProgress, updateProgress, type StorageLike } from '../../../../src/kit/progress/storage';
import type { OutcomeDetail } from '../../../../src/kit/exercises';

/** A Map-backed storage; `full` makes every setItem throw as a full localStorage does. */
function memory(initial: Record<string, string> = {}, full = false): StorageLike & { map: Map<string, string> } {
  const map = new Map(Object.entries(initial));
  return {
    map,
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => {
      if (full) throw new DOMException('full', 'QuotaExceededError');
      map.set(k, String(v));
    },
    removeItem: (k) => void map.delete(k),
    key: (i) => [...map.keys()][i] ?? null,
    get length() {
      return map.size;
    },
  };
}
const refusing: StorageLike = {
  getItem: () => { throw new DOMException('no', 'SecurityError'); },
  setItem: () => { throw new DOMException('no', 'SecurityError'); },
  removeItem: () => { throw new DOMException('no', 'SecurityError'); },
  key: () => { throw new DOMException('no', 'SecurityError'); },
  get length(): number { throw new DOMException('no', 'SecurityError'); },
};
const told: OutcomeDetail = { lesson: 'camera', exercises: ['a', 'flip'], exercise: 'flip', kind: 'choice', right: true, response: 'Mu' };
const NOON = Date.UTC(2026, 11, 24, 12);

describe('progress storage', () => {
  it('starts empty, records, and reads back what it wrote', () => {
    const s = memory();
    expect(loadProgress(s, NOON)).toEqual({ progress: emptyProgress(), setAside: null, keeps: true });
    const r = updateProgress(s, (p) => recordOutcome(p, told, NOON), NOON);
    expect(r.saved).toBe(true);
    expect(lessonCount(loadProgress(s, NOON).progress, 'camera', ['a', 'flip'])).toEqual({ done: 1, total: 2 });
  });

  it('sets any unreadable text aside, untouched, under a key of its own, and starts afresh', () => {
    fc.assert(fc.property(fc.string(), (text) => {
      if (parseProgress(text).ok) return;
      const s = memory({ [PROGRESS_KEY]: text, other: 'x' });
      const r = loadProgress(s, NOON);
      expect(r.setAside?.key).toBe(`${ASIDE_PREFIX}2026-12-24T12:00:00.000Z`);
      expect(s.map.get(r.setAside!.key!)).toBe(text);
      expect(s.map.get(PROGRESS_KEY)).toBe(serialiseProgress(emptyProgress()));
      expect(s.map.get('other')).toBe('x');
      expect(r.progress).toEqual(emptyProgress());
      // the next read finds a good record: no notice again
      expect(loadProgress(s, NOON).setAside).toBeNull();
    }), { numRuns: 100 });
  });

  it('keeps a second set-aside beside the first, of another version too', () => {
    const s = memory({ [PROGRESS_KEY]: '{', [`${ASIDE_PREFIX}2026-12-24T12:00:00.000Z`]: 'older' });
    const r = loadProgress(s, NOON);
    expect(r.setAside).toEqual({ why: 'json', key: `${ASIDE_PREFIX}2026-12-24T12:00:00.000Z-2` });
    expect(s.map.get(`${ASIDE_PREFIX}2026-12-24T12:00:00.000Z`)).toBe('older');
    const v2 = JSON.stringify({ schema: 'transformations-progress', version: 2, lessons: {} });
    const t = memory({ [PROGRESS_KEY]: v2 });
    expect(loadProgress(t, NOON).setAside?.why).toBe('version');
    expect(t.map.get(`${ASIDE_PREFIX}2026-12-24T12:00:00.000Z`)).toBe(v2);
  });

  it('storage full: the unreadable text stays where it was, nothing is written over it', () => {
    const s = memory({ [PROGRESS_KEY]: 'broken' }, true);
    const r = updateProgress(s, (p) => recordOutcome(p, told, NOON), NOON);
    expect(r.setAside).toEqual({ why: 'json', key: null });
    expect(r.keeps).toBe(false);
    expect(r.saved).toBe(false);
    expect(s.map.get(PROGRESS_KEY)).toBe('broken');
  });

  it('storage full or refused: nothing kept, nothing thrown', () => {
    const full = memory({}, true);
    expect(updateProgress(full, (p) => recordOutcome(p, told, NOON), NOON).saved).toBe(false);
    expect(loadProgress(refusing, NOON)).toEqual({ progress: emptyProgress(), setAside: null, keeps: false });
    expect(updateProgress(refusing, (p) => recordOutcome(p, told, NOON), NOON).saved).toBe(false);
    expect(updateProgress(null, (p) => recordOutcome(p, told, NOON), NOON).saved).toBe(false);
    expect(saveProgress(refusing, emptyProgress())).toBe(false);
    expect(forgetProgress(refusing)).toBe(false);
  });

  it('two tabs add to each other’s record (each write reads again first)', () => {
    const s = memory();
    updateProgress(s, (p) => recordOutcome(p, told, 1), 1);
    updateProgress(s, (p) => recordOutcome(p, { ...told, lesson: 'ffd', exercises: ['x'], exercise: 'x' }, 2), 2);
    const p = loadProgress(s, 3).progress;
    expect(Object.keys(p.lessons).sort()).toEqual(['camera', 'ffd']);
  });

  it('forget removes the record and the texts set aside, and nothing else', () => {
    const s = memory({ [PROGRESS_KEY]: '{}', [`${ASIDE_PREFIX}x`]: 'a', [`${ASIDE_PREFIX}y`]: 'b', 'transformations:seed': 'abc', lang: 'fr' });
    expect(forgetProgress(s)).toBe(true);
    expect([...s.map.keys()].sort()).toEqual(['lang', 'transformations:seed']);
  });
});

describe('the lesson page’s listener', () => {
  it('looks for progress under the key storage writes', async () => {
    const { KEPT_KEY } = await import('../../../../src/kit/progress/listen');
    expect(KEPT_KEY).toBe(PROGRESS_KEY);
  });
});
