// Undo, redo and the browser's history wired to a lesson's store (src/kit/dom/history.ts), in
// Node: the real store on a hand-run scheduler, and a fake window whose history keeps its entries
// (pushState cuts the forward ones, back and forward answer with popstate as a later task, as a
// browser does) beside a URL writer that replaces the current entry's query like the kit's.
import { describe, expect, it } from 'vitest';
import { attachHistory, HISTORY_MARK, typingIn, type HistoryWindow } from '../../../src/kit/dom/history';
import { angle, choice, defaults, serializeParams } from '../../../src/kit/params';
import { createStore, type Scheduler } from '../../../src/kit/store';

const specs = [
  angle('theta', { fr: 'θ', en: 'θ' }, { min: -180, max: 180, step: 1, default: 30 }),
  angle('phi', { fr: 'φ', en: 'φ' }, { min: 0, max: 180, step: 1, default: 60 }),
  choice('mode', { fr: 'mode', en: 'mode' }, { options: [{ value: 'a', label: { fr: 'a', en: 'a' } }, { value: 'b', label: { fr: 'b', en: 'b' } }], default: 'a' }),
] as const;
type P = { theta: number; phi: number; mode: 'a' | 'b' };
const query = (p: P) => serializeParams(specs, p, { lang: 'en' });

/** A window on the page at `search`, after the entries `before` (of earlier pages or loads). */
function fakeWindow(search: string, before: { state: unknown; url: string }[] = []) {
  const entries: { state: unknown; url: string }[] = [...before, { state: null, url: `/lessons/x/?${search}` }];
  let index = before.length;
  let left = false; // went back past the page's first entry
  const tasks: (() => void)[] = [];
  const listeners = new Map<string, Set<(e: Event) => void>>();
  const fire = (type: string, e: object) => listeners.get(type)?.forEach((l) => l(e as Event));
  const go = (d: number) => {
    const to = index + d;
    if (to < 0) left = true;
    if (to < 0 || to >= entries.length) return;
    index = to;
    fire('popstate', { type: 'popstate', state: structuredClone(entries[index]!.state) });
  };
  const here = () => new URL(entries[index]!.url, 'http://x');
  const win: HistoryWindow = {
    history: {
      get state() {
        return structuredClone(entries[index]!.state);
      },
      pushState(state, _unused, url) {
        entries.splice(index + 1);
        entries.push({ state: structuredClone(state), url: url ?? entries[index]!.url });
        index++;
      },
      replaceState(state, _unused, url) {
        entries[index] = { state: structuredClone(state), url: url ?? entries[index]!.url };
      },
      back: () => void tasks.push(() => go(-1)),
      forward: () => void tasks.push(() => go(1)),
    },
    location: {
      get pathname() {
        return here().pathname;
      },
      get search() {
        return here().search;
      },
      get hash() {
        return here().hash;
      },
    },
    addEventListener(type, l) {
      if (!listeners.has(type)) listeners.set(type, new Set());
      listeners.get(type)!.add(l);
    },
    removeEventListener(type, l) {
      listeners.get(type)?.delete(l);
    },
  };
  return {
    win,
    entries,
    index: () => index,
    left: () => left,
    /** The browser's own Back / Forward buttons. */
    userBack: () => void tasks.push(() => go(-1)),
    userForward: () => void tasks.push(() => go(1)),
    /** Let the browser answer (popstate). */
    run: () => {
      while (tasks.length) tasks.shift()!();
    },
    key: (key: string, o: { ctrlKey?: boolean; shiftKey?: boolean; metaKey?: boolean; inTextField?: boolean } = {}) => {
      const e = { type: 'keydown', key, ctrlKey: !!o.ctrlKey, shiftKey: !!o.shiftKey, metaKey: !!o.metaKey, altKey: false, defaultPrevented: false, target: { closest: () => (o.inTextField ? {} : null) }, preventDefault() { this.defaultPrevented = true; } };
      fire('keydown', e);
      return e.defaultPrevented;
    },
  };
}

/** A page: the store, the window, the URL writer (the kit's, writing at once here), the history, a clock. */
function page(options: { writerKeepsState?: boolean; before?: { state: unknown; url: string }[] } = {}) {
  const frames: (() => void)[] = [];
  const schedule: Scheduler = (fn) => frames.push(fn);
  const store = createStore<P, null>({ specs, compute: () => null, params: defaults(specs) as P, step: null, steps: 1, lang: 'en', schedule });
  const w = fakeWindow(query(store.get().params), options.before);
  // the kit's URL writer: the current entry's query after every update (debounced in the page)
  store.subscribe((s) => w.win.history.replaceState(options.writerKeepsState === false ? null : w.win.history.state, '', `${w.win.location.pathname}?${query(s.params)}`));
  let t = 0;
  const history = attachHistory(store, { specs, query, window: w.win, now: () => t });
  const frame = () => frames.splice(0).forEach((fn) => fn());
  /** A change through the store, `after` ms after the previous one, drawn at the next frame. */
  const set = (patch: Partial<P>, after = 1000) => {
    t += after;
    store.setParams(patch);
    frame();
  };
  const params = () => store.get().params;
  const urls = () => w.entries.map((e) => new URL(e.url, 'http://x').search.slice(1));
  return { store, w, history, set, params, urls };
}

const S0: P = { theta: 30, phi: 60, mode: 'a' };

describe('attachHistory', () => {
  it('attached after changes were made (page-store loads it at the first change): they are recorded as if it had been there', () => {
    const frames: (() => void)[] = [];
    const store = createStore<P, null>({ specs, compute: () => null, params: defaults(specs) as P, step: null, steps: 1, lang: 'en', schedule: (fn) => frames.push(fn) });
    const w = fakeWindow(query(store.get().params));
    store.subscribe((s) => w.win.history.replaceState(w.win.history.state, '', `${w.win.location.pathname}?${query(s.params)}`));
    const opening = store.get().params;
    const changes: { params: P; names: ReadonlySet<string>; at: number }[] = [];
    store.subscribe((st, change) => {
      if (change.params.size) changes.push({ params: st.params, names: change.params, at: changes.length * 1000 });
    });
    const S1 = { ...S0, theta: 40 }, S2 = { ...S1, mode: 'b' as const };
    store.setParams({ theta: 40 });
    frames.splice(0).forEach((fn) => fn());
    store.setParams({ mode: 'b' });
    frames.splice(0).forEach((fn) => fn());
    attachHistory(store, { specs, query, window: w.win, now: () => 5000, since: { params: opening, changes, popstates: [] } });
    expect(w.entries.map((e) => new URL(e.url, 'http://x').search.slice(1))).toEqual([S0, S1, S2].map(query));
    w.key('z', { ctrlKey: true });
    w.run();
    expect(store.get().params).toEqual(S1);
    w.key('z', { ctrlKey: true });
    w.run();
    expect(store.get().params).toEqual(S0);
  });

  it('one browser entry per settled state: a drag is one, a pause or another parameter makes the next', () => {
    const p = page();
    for (let k = 1; k <= 10; k++) p.set({ theta: 30 + k }, 40); // a slider dragged
    p.set({ phi: 70 }, 100); // another parameter, at once
    p.set({ phi: 80 }, 700); // the same one, after a pause
    const S1 = { ...S0, theta: 40 }, S2 = { ...S1, phi: 70 }, S3 = { ...S2, phi: 80 };
    expect(p.urls()).toEqual([S0, S1, S2, S3].map(query));
    expect(p.w.index()).toBe(3);
    expect(p.w.entries.map((e) => (e.state as Record<string, { index: number }>)[HISTORY_MARK]!.index)).toEqual([0, 1, 2, 3]);
  });

  it('Ctrl+Z and Ctrl+Y (Ctrl+Shift+Z) are Back and Forward through those states, and never leave the page', () => {
    const p = page();
    const S1 = { ...S0, theta: 40 }, S2 = { ...S1, mode: 'b' as const };
    p.set({ theta: 40 });
    p.set({ mode: 'b' });
    expect(p.w.key('z', { ctrlKey: true })).toBe(true);
    p.w.run();
    expect(p.params()).toEqual(S1);
    expect(p.w.index()).toBe(1);
    p.w.key('z', { ctrlKey: true });
    p.w.run();
    expect(p.params()).toEqual(S0);
    expect(p.w.key('z', { ctrlKey: true })).toBe(true); // nothing left to undo: handled, and the page stays
    p.w.run();
    expect(p.params()).toEqual(S0);
    expect(p.w.left()).toBe(false);
    p.w.key('y', { ctrlKey: true });
    p.w.run();
    expect(p.params()).toEqual(S1);
    p.w.key('Z', { ctrlKey: true, shiftKey: true });
    p.w.run();
    expect(p.params()).toEqual(S2);
    expect(p.history.redo()).toBe(false);
    expect(p.urls()).toEqual([S0, S1, S2].map(query));
  });

  it('undo pressed faster than the browser answers: each press one step, none past the first entry', () => {
    const p = page();
    p.set({ theta: 40 });
    p.set({ theta: 50 });
    for (let k = 0; k < 5; k++) p.w.key('z', { ctrlKey: true });
    p.w.run();
    expect(p.w.left()).toBe(false);
    expect(p.w.index()).toBe(0);
    expect(p.params()).toEqual(S0);
    for (let k = 0; k < 5; k++) p.history.redo();
    p.w.run();
    expect(p.w.index()).toBe(2);
    expect(p.params()).toEqual({ ...S0, theta: 50 });
  });

  it('the browser’s Back and Forward restore the parameters, and a change after Back cuts the forward entries and redo', () => {
    const p = page();
    p.set({ theta: 40 });
    p.set({ phi: 90 });
    p.w.userBack();
    p.w.userBack();
    p.w.run();
    expect(p.params()).toEqual(S0);
    p.w.userForward();
    p.w.run();
    expect(p.params()).toEqual({ ...S0, theta: 40 });
    p.set({ mode: 'b' });
    expect(p.urls()).toEqual([S0, { ...S0, theta: 40 }, { ...S0, theta: 40, mode: 'b' as const }].map(query));
    expect(p.history.redo()).toBe(false);
    p.w.key('z', { ctrlKey: true });
    p.w.run();
    expect(p.params()).toEqual({ ...S0, theta: 40 });
  });

  it('in a text field Ctrl+Z is the field’s: the page’s history does nothing and leaves the key alone', () => {
    const p = page();
    p.set({ theta: 40 });
    expect(p.w.key('z', { ctrlKey: true, inTextField: true })).toBe(false);
    p.w.run();
    expect(p.params()).toEqual({ ...S0, theta: 40 });
    expect(p.w.key('z')).toBe(false); // no Ctrl: a letter
  });

  it('a URL writer that drops history.state: undo and redo still work, on the page alone', () => {
    const p = page({ writerKeepsState: false });
    p.set({ theta: 40 });
    p.set({ phi: 90 });
    p.w.key('z', { ctrlKey: true });
    p.w.run();
    expect(p.params()).toEqual({ ...S0, theta: 40 });
    p.w.key('z', { ctrlKey: true });
    expect(p.params()).toEqual(S0);
    p.w.key('y', { ctrlKey: true });
    expect(p.params()).toEqual({ ...S0, theta: 40 });
    expect(p.w.left()).toBe(false);
  });

  it('Back to an entry of an earlier load of the page (before a reload) applies the parameters its query holds', () => {
    const earlier = { ...S0, theta: -20, mode: 'b' as const };
    const p = page({ before: [{ state: { [HISTORY_MARK]: { page: 'an earlier load', index: 3 } }, url: `/lessons/x/?${query(earlier)}` }] });
    p.set({ theta: 40 });
    p.w.userBack();
    p.w.userBack();
    p.w.run();
    expect(p.params()).toEqual(earlier);
    // and Forward comes back to this load's entries
    p.w.userForward();
    p.w.userForward();
    p.w.run();
    expect(p.params()).toEqual({ ...S0, theta: 40 });
    // a change made on the earlier entry: that entry keeps its state, the change is the next one
    p.w.userBack();
    p.w.userBack();
    p.w.run();
    p.set({ phi: 100 });
    expect(p.urls()).toEqual([earlier, { ...earlier, phi: 100 }].map(query));
    p.w.key('z', { ctrlKey: true });
    p.w.run();
    expect(p.params()).toEqual(earlier);
  });

  it('detach stops it', () => {
    const p = page();
    p.history.detach();
    p.set({ theta: 40 });
    expect(p.w.entries).toHaveLength(1);
    expect(p.w.key('z', { ctrlKey: true })).toBe(false);
  });
});

describe('typingIn', () => {
  it('asks the target for a text field around it; a target without closest (the window) is not one', () => {
    expect(typingIn({ closest: (s: string) => (s.includes('input[type="number"]') && s.includes('textarea') ? {} : null) } as unknown as EventTarget)).toBe(true);
    expect(typingIn({ closest: () => null } as unknown as EventTarget)).toBe(false);
    expect(typingIn({} as EventTarget)).toBe(false);
    expect(typingIn(null)).toBe(false);
  });
});
