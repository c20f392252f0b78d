/**
 * Where progress is kept: the browser's localStorage, under `PROGRESS_KEY`. A kept text this
 * schema cannot read (broken, or written by another version of the site) is set aside under a
 * key of its own (`ASIDE_PREFIX` + the time), never deleted, and a new record starts; the page
 * says so. Storage refused (a privacy setting) or full: the page works, with nothing kept. The
 * storage is handed in (tests give a Map-backed one); every access may throw and is caught.
 * Each write reads the kept text again first, so two tabs add to each other's record.
 */
import { emptyProgress, parseProgress, serialiseProgress, type Progress, type Unreadable } from './progress';

export const PROGRESS_KEY = 'transformations:progress';
export const ASIDE_PREFIX = 'transformations:progress:aside:';

export type StorageLike = Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'>;

export interface Loaded {
  readonly progress: Progress;
  /** The unreadable text found, and the key it is now kept under (null: it could not be moved, it stays where it was). */
  readonly setAside: { readonly why: Unreadable; readonly key: string | null } | null;
  /** Whether what is recorded now will be kept. */
  readonly keeps: boolean;
}

/** The page's localStorage, or null where reading it is refused. */
export function browserStorage(): StorageLike | null {
  try {
    const s = globalThis.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

/** A key to set `text` aside under, free in `storage`. */
function asideKey(storage: StorageLike, now: number): string {
  const base = ASIDE_PREFIX + new Date(Number.isFinite(now) ? now : 0).toISOString();
  let key = base;
  for (let n = 2; storage.getItem(key) !== null; n++) key = `${base}-${n}`;
  return key;
}

/**
 * The kept progress, an unreadable text set aside first.
 * @param now the time (ms), which names the set-aside key
 */
export function loadProgress(storage: StorageLike | null, now: number): Loaded {
  if (!storage) return { progress: emptyProgress(), setAside: null, keeps: false };
  let text: string | null;
  try {
    text = storage.getItem(PROGRESS_KEY);
  } catch {
    return { progress: emptyProgress(), setAside: null, keeps: false };
  }
  if (text === null) return { progress: emptyProgress(), setAside: null, keeps: true };
  const parsed = parseProgress(text);
  if (parsed.ok) return { progress: parsed.progress, setAside: null, keeps: true };
  try {
    const key = asideKey(storage, now);
    storage.setItem(key, text);
    // only once the copy is made is the main key given a new record
    storage.setItem(PROGRESS_KEY, serialiseProgress(emptyProgress()));
    return { progress: emptyProgress(), setAside: { why: parsed.why, key }, keeps: true };
  } catch {
    // full: the text stays under PROGRESS_KEY, untouched, and nothing new is written over it
    return { progress: emptyProgress(), setAside: { why: parsed.why, key: null }, keeps: false };
  }
}

/** Writes the progress; false when storage refuses (full, or refused). */
export function saveProgress(storage: StorageLike | null, p: Progress): boolean {
  if (!storage) return false;
  try {
    storage.setItem(PROGRESS_KEY, serialiseProgress(p));
    return true;
  } catch {
    return false;
  }
}

/**
 * Reads the kept progress, changes it and writes it back.
 * @returns what was read (with any set-aside), the new progress, and whether it was kept
 */
export function updateProgress(storage: StorageLike | null, change: (p: Progress) => Progress, now: number): Loaded & { readonly saved: boolean } {
  const loaded = loadProgress(storage, now);
  const progress = change(loaded.progress);
  const saved = loaded.keeps && saveProgress(storage, progress);
  return { ...loaded, progress, saved };
}

/** Forgets every progress kept here, the set-aside texts included; false when storage refused. */
export function forgetProgress(storage: StorageLike | null): boolean {
  if (!storage) return false;
  try {
    const keys: string[] = [];
    for (let i = 0; i < storage.length; i++) {
      const k = storage.key(i);
      if (k !== null && (k === PROGRESS_KEY || k.startsWith(ASIDE_PREFIX))) keys.push(k);
    }
    for (const k of keys) storage.removeItem(k);
    return true;
  } catch {
    return false;
  }
}
