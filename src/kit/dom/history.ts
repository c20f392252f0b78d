/**
 * Undo, redo and the browser's history for a lesson's parameters (src/kit/history.ts keeps the
 * states): Ctrl+Z (⌘Z) undoes a change, Ctrl+Shift+Z (⌘⇧Z) and Ctrl+Y redo it — not while typing
 * in a text field, where those keys undo the typing — and the browser's Back and Forward walk
 * through the same settled states. One call, `attachHistory(store, options)`, wires it all.
 *
 * How it meets the kit's URL writer (src/kit/url-sync.ts), which replaces the current entry's
 * query (replaceState, debounced) on every update: each undo entry is one browser entry, marked
 * in `history.state` with its number. When a change begins a new undo entry (after a pause, or
 * on another parameter), the entry being left gets the query of its settled state (replaceState:
 * the writer may not have written it yet) and a new entry is pushed (pushState) with the new
 * state's query; the writer then keeps writing into the new entry while a drag goes on. (Pushing
 * at the settle itself would leave two entries with the same query: the writer has already
 * written the settled state into the current one.) Undo and redo are then Back and Forward
 * (history.back / forward), so the two never disagree; the page's first entry is never left.
 * Back restores the parameters (store.setParams), not the step, the language or the mode; the
 * URL is then rewritten with them as they are.
 *
 * The writer must keep the marker: it should replace with `history.state`, not null.
 * Without the marker (or in a page that cannot tell its entries), undo and redo still work,
 * on the page alone.
 */
import { createUndoHistory, historyKey, type UndoHistory } from '../history';
import { parseParams, sameParamValue, type ParamSpec, type ParamValue } from '../params';
import type { LessonStore } from '../store';

/** The part of `window` used here (tests give a fake one). */
export interface HistoryWindow {
  readonly history: {
    readonly state: unknown;
    pushState(data: unknown, unused: string, url?: string | null): void;
    replaceState(data: unknown, unused: string, url?: string | null): void;
    back(): void;
    forward(): void;
  };
  readonly location: { readonly pathname: string; readonly search: string; readonly hash: string };
  addEventListener(type: 'popstate' | 'keydown', listener: (e: Event) => void): void;
  removeEventListener(type: 'popstate' | 'keydown', listener: (e: Event) => void): void;
}

export interface AttachHistoryOptions<P> {
  /** The lesson's parameters (their kinds compare values and read a query). */
  readonly specs: readonly ParamSpec[];
  /**
   * The page's URL query (without '?') with these parameters and the page's current language,
   * step and mode: the kit's `urlQuery`, as the URL writer makes it.
   */
  readonly query: (params: P) => string;
  /** States to go back to; default 100. */
  readonly limit?: number;
  /** Changes of the same parameters this close (ms) are one undo entry; default 500. */
  readonly coalesceMs?: number;
  /** Default the page's window. */
  readonly window?: HistoryWindow;
  /** The clock, ms; default performance.now. */
  readonly now?: () => number;
  /**
   * Attached after the page opened (page/page-store.ts loads this module at the first change or
   * Back): the parameters it opened with, the changes made since (in order, with their times on
   * the clock) and the popstate events heard since; they are recorded and answered first.
   */
  readonly since?: {
    readonly params: P;
    readonly changes: readonly { readonly params: P; readonly names: ReadonlySet<string>; readonly at: number }[];
    readonly popstates: readonly PopStateEvent[];
  };
}

export interface AttachedHistory {
  /** Undo one change (as Ctrl+Z); false when there is none. */
  undo(): boolean;
  /** Redo one undone change (as Ctrl+Shift+Z); false when there is none. */
  redo(): boolean;
  /** Stop listening (the browser entries made stay). */
  detach(): void;
}

/** Where focus types text: there Ctrl+Z is the field's own undo. */
const TEXT_FIELDS =
  'textarea, [contenteditable]:not([contenteditable="false"]), input:not([type]), input[type="text"], input[type="number"], input[type="search"], input[type="email"], input[type="url"], input[type="tel"], input[type="password"]';

/** Whether a key's target is (in) a text field. */
export function typingIn(target: EventTarget | null): boolean {
  const el = target as { closest?: (selectors: string) => unknown } | null;
  return typeof el?.closest === 'function' && el.closest(TEXT_FIELDS) !== null;
}

/** The key of the marker in `history.state`. */
export const HISTORY_MARK = 'lessonHistory';

interface Mark {
  /** This page load's id: an entry of an earlier load (before a reload) is not one of ours. */
  readonly page: string;
  /** The undo entry's number (UndoHistory.position). */
  readonly index: number;
}

function markOf(state: unknown): Mark | null {
  const m = state && typeof state === 'object' ? (state as Record<string, unknown>)[HISTORY_MARK] : null;
  if (!m || typeof m !== 'object') return null;
  const { page, index } = m as Record<string, unknown>;
  return typeof page === 'string' && typeof index === 'number' ? { page, index } : null;
}

/**
 * Wire undo, redo and the browser's history to the lesson's store: it listens to the store's
 * changes, to keydown and to popstate on the window.
 */
export function attachHistory<P, M>(store: LessonStore<P, M>, options: AttachHistoryOptions<P>): AttachedHistory {
  const win = options.window ?? (window as unknown as HistoryWindow);
  const clock = options.now ?? (() => performance.now());
  const specs = options.specs;
  const equals = (a: P, b: P) => {
    const x = a as Record<string, ParamValue>, y = b as Record<string, ParamValue>;
    return specs.every((s) => sameParamValue(s, x[s.name] as never, y[s.name] as never));
  };
  const h: UndoHistory<P> = createUndoHistory(options.since?.params ?? store.get().params, { limit: options.limit, coalesceMs: options.coalesceMs, equals });
  const page = `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
  const marked = (index: number): Record<string, unknown> => {
    const state = win.history.state;
    return { ...(state && typeof state === 'object' ? state : {}), [HISTORY_MARK]: { page, index } satisfies Mark };
  };
  const url = (query: string) => `${win.location.pathname}?${query}${win.location.hash}`;
  const ours = (index: number) => {
    const m = markOf(win.history.state);
    return m !== null && m.page === page && m.index === index;
  };

  // the page's first entry is entry 0
  win.history.replaceState(marked(0), '', `${win.location.pathname}${win.location.search}${win.location.hash}`);

  /** A snapshot put back into the store, at once: the state it settles on is the present entry's. */
  let applying = false;
  const apply = (params: P) => {
    applying = true;
    try {
      store.setParams(params as Readonly<Record<string, unknown>>);
      store.flush();
    } finally {
      applying = false;
    }
  };

  /** A change of the learner's: a new undo entry (and browser entry) unless it goes on the last one. */
  const recordChange = (params: P, names: ReadonlySet<string>, at: number) => {
    const before = h.present();
    if (h.record(params, names, at) !== 'new') return;
    // the entry left keeps its settled state; the new one takes the writer's updates from now on
    win.history.replaceState(marked(h.position - 1), '', url(options.query(before)));
    win.history.pushState({ [HISTORY_MARK]: { page, index: h.position } satisfies Mark }, '', url(options.query(params)));
  };
  const unsubscribe = store.subscribe((state, change) => {
    if (!change.params.size) return;
    if (applying) {
      h.adopt(state.params);
      return;
    }
    recordChange(state.params, change.params, clock());
  });

  // Back and Forward that this page asked for and the browser has not answered yet, and where they lead.
  let inFlight = 0;
  let target = 0;
  const move = (delta: -1 | 1): boolean => {
    const to = (inFlight ? target : h.position) + delta;
    if (to < h.oldest || to > h.newest) return false; // never past the page's first entry
    if (inFlight || ours(h.position)) {
      inFlight++;
      target = to;
      if (delta < 0) win.history.back();
      else win.history.forward();
      return true;
    }
    // the browser's entry is not ours (the writer dropped the marker): on the page alone
    const params = delta < 0 ? h.undo() : h.redo();
    if (params === null) return false;
    apply(params);
    return true;
  };

  const onPopState = (e: Event) => {
    if (inFlight) inFlight--;
    const mark = markOf((e as PopStateEvent).state);
    let params = mark && mark.page === page ? h.goTo(mark.index) : null;
    if (params === null) {
      // an entry of an earlier load of the page, or one the history has forgotten: its query holds the state
      params = parseParams(specs, win.location.search).values as unknown as P;
    }
    apply(params);
    // the entry's query as the page now is (its language, step and mode are not restored)
    win.history.replaceState(win.history.state, '', url(options.query(store.get().params)));
  };

  const onKey = (e: Event) => {
    const k = e as KeyboardEvent;
    const action = historyKey({ key: k.key, ctrlKey: k.ctrlKey, metaKey: k.metaKey, shiftKey: k.shiftKey, altKey: k.altKey, typing: typingIn(k.target), handled: k.defaultPrevented });
    if (action === null) return;
    k.preventDefault();
    move(action === 'undo' ? -1 : 1);
  };

  win.addEventListener('popstate', onPopState);
  win.addEventListener('keydown', onKey);
  // what happened before this module was attached (options.since)
  for (const c of options.since?.changes ?? []) recordChange(c.params, c.names, c.at);
  for (const e of options.since?.popstates ?? []) onPopState(e);
  return {
    undo: () => move(-1),
    redo: () => move(1),
    detach() {
      unsubscribe();
      win.removeEventListener('popstate', onPopState);
      win.removeEventListener('keydown', onKey);
    },
  };
}
