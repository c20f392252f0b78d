/**
 * Undo and redo of a lesson's parameters: a bounded stack of snapshots of the parameters, one
 * entry a settled state. Rapid changes of the same parameter — a slider dragged, a number typed,
 * a point dragged in the view — coalesce into one entry when each comes within `coalesceMs` of
 * the one before (500 ms by default) and changes the same parameters; a change of another
 * parameter, or one after a pause, starts a new entry (the previous one is then settled).
 * `undo` and `redo` return the snapshot to apply; applying it is the caller's (store.setParams),
 * and the state the store settles on is given back with `adopt`.
 *
 * Entries are numbered from 0 (the state the page opened on) in the order they were made:
 * `position` is the present one's number, the same number the page's browser history entries
 * carry (src/kit/dom/history.ts), so Back and Forward can go to an entry by its number (`goTo`).
 * Beyond `limit` entries the oldest are forgotten (their numbers are not reused).
 *
 * Pure: no DOM, no clock (the caller gives each change its time).
 */

export interface UndoHistoryOptions<P> {
  /** At most this many states to go back to; default 100. */
  readonly limit?: number;
  /** Changes of the same parameters this close (ms) make one entry; default 500. */
  readonly coalesceMs?: number;
  /** Whether two snapshots are the same state; default a structural comparison of plain data. */
  readonly equals?: (a: P, b: P) => boolean;
}

/** What `record` did with a change: nothing (no change of state), merged it into the present entry, or made a new one. */
export type RecordResult = 'same' | 'merged' | 'new';

export interface UndoHistory<P> {
  /** The present entry's number (0: the state the history started with). */
  readonly position: number;
  /** The number of the oldest entry undo can reach (later than 0 once `limit` made it forget some). */
  readonly oldest: number;
  /** The number of the newest entry redo can reach (`position` when there is nothing to redo). */
  readonly newest: number;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** The present entry's snapshot. */
  present(): P;
  /**
   * A change of the parameters: `params` is the whole new state, `changed` the names that
   * changed, `time` when (ms, any clock that only moves forward). A new entry clears what redo had.
   */
  record(params: P, changed: ReadonlySet<string>, time: number): RecordResult;
  /** Go back one entry: the snapshot to apply, or null when there is none. */
  undo(): P | null;
  /** Go forward one entry (after an undo): the snapshot to apply, or null when there is none. */
  redo(): P | null;
  /** Go to the entry numbered `index` (Back or Forward, perhaps several at once): its snapshot, or null (forgotten, or never made) and nothing moves. */
  goTo(index: number): P | null;
  /**
   * The state the store settled on after a snapshot was applied (clamped, derived): it replaces
   * the present entry's snapshot, and the entry takes no more changes (the next one is new).
   */
  adopt(params: P): void;
  /** Settle the present entry now: the next change makes a new one, however soon it comes. */
  seal(): void;
}

interface Entry<P> {
  params: P;
  /** The parameters its changes touched (a later change merges only if it touches the same ones). */
  names: ReadonlySet<string>;
  /** When its last change came. */
  time: number;
  /** Takes no more changes. */
  sealed: boolean;
}

/** Structural equality of plain data: numbers (NaN equal to NaN, 0 to −0), strings, booleans, null, arrays, typed arrays, plain objects. */
export function samePlain(a: unknown, b: unknown): boolean {
  if (a === b || (typeof a === 'number' && typeof b === 'number' && Number.isNaN(a) && Number.isNaN(b))) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (ArrayBuffer.isView(a) || ArrayBuffer.isView(b) || Array.isArray(a) || Array.isArray(b)) {
    const x = a as ArrayLike<unknown>, y = b as ArrayLike<unknown>;
    if (Array.isArray(a) !== Array.isArray(b) || ArrayBuffer.isView(a) !== ArrayBuffer.isView(b) || x.length !== y.length) return false;
    for (let k = 0; k < x.length; k++) if (!samePlain(x[k], y[k])) return false;
    return true;
  }
  const ka = Object.keys(a), kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  for (const k of ka) if (!Object.hasOwn(b, k) || !samePlain((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k])) return false;
  return true;
}

const sameNames = (a: ReadonlySet<string>, b: ReadonlySet<string>) => a.size === b.size && [...a].every((n) => b.has(n));

/** A history that starts at `initial` (entry 0). */
export function createUndoHistory<P>(initial: P, options: UndoHistoryOptions<P> = {}): UndoHistory<P> {
  const limit = Math.max(1, Math.floor(options.limit ?? 100));
  const coalesceMs = options.coalesceMs ?? 500;
  const equals = options.equals ?? samePlain;
  const past: Entry<P>[] = [];
  const future: Entry<P>[] = [];
  let present: Entry<P> = { params: initial, names: new Set(), time: -Infinity, sealed: true };
  /** The number of past[0] (grows as the oldest are forgotten). */
  let base = 0;

  const back = (): P => {
    future.push(present);
    present = past.pop()!;
    present.sealed = true;
    return present.params;
  };
  const forward = (): P => {
    past.push(present);
    present = future.pop()!;
    present.sealed = true;
    return present.params;
  };

  return {
    get position() {
      return base + past.length;
    },
    get oldest() {
      return base;
    },
    get newest() {
      return base + past.length + future.length;
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
    present: () => present.params,
    record(params, changed, time) {
      if (equals(params, present.params)) return 'same';
      if (!present.sealed && time - present.time <= coalesceMs && sameNames(changed, present.names)) {
        present.params = params;
        present.time = time;
        return 'merged';
      }
      past.push(present);
      if (past.length > limit) {
        past.shift();
        base++;
      }
      future.length = 0;
      present = { params, names: new Set(changed), time, sealed: false };
      return 'new';
    },
    undo: () => (past.length ? back() : null),
    redo: () => (future.length ? forward() : null),
    goTo(index) {
      const at = base + past.length;
      if (!Number.isInteger(index) || index < base || index > at + future.length) return null;
      for (let k = at; k > index; k--) back();
      for (let k = at; k < index; k++) forward();
      present.sealed = true;
      return present.params;
    },
    adopt(params) {
      present.params = params;
      present.sealed = true;
    },
    seal() {
      present.sealed = true;
    },
  };
}

/** What a key press asks of the history, from the keydown's fields. */
export interface HistoryKey {
  /** KeyboardEvent.key. */
  readonly key: string;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly shiftKey: boolean;
  readonly altKey: boolean;
  /** Focus is in a text field: its own Ctrl+Z undoes the typing, not the page's. */
  readonly typing: boolean;
  /** Someone handled the key already (defaultPrevented). */
  readonly handled: boolean;
}

/**
 * Ctrl+Z (⌘Z on a Mac) undoes; Ctrl+Shift+Z, ⌘⇧Z and Ctrl+Y redo; nothing while typing in a
 * text field, with Alt, or for a key already handled.
 */
export function historyKey(e: HistoryKey): 'undo' | 'redo' | null {
  if (e.typing || e.handled || e.altKey || !(e.ctrlKey || e.metaKey)) return null;
  const key = e.key.toLowerCase();
  if (key === 'z') return e.shiftKey ? 'redo' : 'undo';
  if (key === 'y' && !e.shiftKey) return 'redo';
  return null;
}
