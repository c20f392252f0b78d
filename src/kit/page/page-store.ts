/**
 * A lesson's store on its page (store.ts): one update per animation frame, each recorded as the
 * `lesson-update` performance measure scripts/budgets.mjs reads; body[data-pending] while an update
 * waits for its frame (tests wait for state, not for time). Its state is kept in the URL, which
 * undo and the browser's history walk through (url-sync.ts, dom/history.ts, loaded at the first
 * change or Back: `lazyHistory`).
 */
import type { Lang } from '../i18n';
import type { ParamSpec, ParamValues } from '../params';
import type { LessonSpec } from '../lesson';
import { createStore, type LessonStore } from '../store';
import { createUrlWriter, urlQuery, type UrlState } from '../url-sync';
import { isSeed } from '../seed-rule';

/** Run one update (compute and draw; `ran` says whether there was one) as the `lesson-update` measure. */
export function measured(update: () => void, ran: () => boolean = () => true): void {
  const t0 = performance.now();
  update();
  if (ran()) performance.measure('lesson-update', { start: t0, end: performance.now() });
}

/** The store of the state the page opened on (`opened`, read from its URL), in `lang`. */
export function pageStore<const S extends readonly ParamSpec[], M, V>(spec: LessonSpec<S, M, V>, opened: UrlState<S>, lang: Lang): LessonStore<ParamValues<S>, M> {
  const store = createStore<ParamValues<S>, M>({
    specs: spec.params, compute: spec.compute, params: opened.params, given: opened.given, step: opened.step, steps: spec.steps.length,
    lang, derive: spec.derive, stepsFollow: spec.stepsFollow,
    schedule: (fn) => {
      document.body.dataset.pending = '';
      requestAnimationFrame(() => {
        delete document.body.dataset.pending;
        const rev = store.get().rev;
        measured(fn, () => store.get().rev !== rev);
      });
    },
  });
  return store;
}

/**
 * The page's query (without '?') for its store's state, with these parameters (by default the
 * store's): the mode (`present`, as it is now), `embed` and `seed` (as the page opened) go with it.
 */
export function pageQuery<const S extends readonly ParamSpec[], M, V>(
  spec: LessonSpec<S, M, V>, store: LessonStore<ParamValues<S>, M>, present: () => boolean, embed: boolean, seed: string | null = null,
): (params?: ParamValues<S>) => string {
  // a class's seed= (the entry exercises' givens, answers/seed.ts) stays too, as it was given
  const kept = isSeed(seed) ? `&seed=${seed}` : '';
  return (params = store.get().params) => urlQuery(spec.params, { ...store.get(), params, present: present(), embed }, spec.steps.length) + kept;
}

/**
 * Keep the page's URL in step with its store (`query`: pageQuery's): returns the write to call
 * after each update (debounced; the query is made when it fires). Ctrl+Z / Ctrl+Shift+Z and the
 * browser's Back and Forward walk through the settled states.
 */
export function syncUrl<const S extends readonly ParamSpec[], M, V>(spec: LessonSpec<S, M, V>, store: LessonStore<ParamValues<S>, M>, query: (params?: ParamValues<S>) => string): () => void {
  const writer = createUrlWriter(
    // history.state keeps undo's marker (dom/history.ts)
    (q) => history.replaceState(history.state, '', `${location.pathname}?${q}${location.hash}`),
    120,
    { set: (fn, ms) => window.setTimeout(fn, ms), now: () => performance.now() },
  );
  lazyHistory(store, spec.params, query);
  return () => writer.write(() => query());
}

/**
 * Undo, redo and the browser's Back and Forward through the parameters (dom/history.ts), loaded
 * at the first parameter change or popstate: until then there is nothing to undo. The changes and
 * popstates of before it arrives are handed to it (its `since`), so none is lost.
 */
function lazyHistory<P, M>(store: LessonStore<P, M>, specs: readonly ParamSpec[], query: (params: P) => string): void {
  const params = store.get().params;
  const changes: { params: P; names: ReadonlySet<string>; at: number }[] = [];
  const popstates: PopStateEvent[] = [];
  let loading: Promise<void> | null = null;
  const load = () => {
    loading ??= import('../dom/history').then(({ attachHistory }) => {
      stopListening();
      window.removeEventListener('popstate', onPopState);
      attachHistory(store, { specs, query, since: { params, changes, popstates } });
    });
  };
  const stopListening = store.subscribe((state, change) => {
    if (!change.params.size) return;
    changes.push({ params: state.params, names: change.params, at: performance.now() });
    load();
  });
  const onPopState = (e: PopStateEvent) => {
    popstates.push(e);
    load();
  };
  window.addEventListener('popstate', onPopState);
}
