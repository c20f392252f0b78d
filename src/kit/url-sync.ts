/**
 * The URL and the store: what a query opens on, and the query the state writes back.
 * The query holds every parameter in interface units, then `lang`, `present=1`, `embed=1` (the
 * lesson alone, in an iframe: kept in every URL the page writes) and `step=k` (only when it is not
 * the first step, the default: a lesson opens at its beginning). Pure, except `createUrlWriter`, which is
 * handed its clock and its `history.replaceState`.
 */
import type { Lang } from './i18n';
import { parseKitOptions, parseParams, serializeParams, type Notice, type ParamSpec, type ParamValues } from './params';

/** What a page opens on. */
export interface UrlState<S extends readonly ParamSpec[]> {
  readonly params: ParamValues<S>;
  /** The parameters the query names (a lesson's `derive` runs on them at load). */
  readonly given: ReadonlySet<string>;
  /** The step the query names, or null (none, or not a step of this lesson). */
  readonly step: number | null;
  readonly lang: Lang | null;
  readonly present: boolean;
  /** `embed=1`: the lesson alone, without the site's header, for an iframe. */
  readonly embed: boolean;
  readonly notices: readonly Notice[];
}

/** Read a query (`location.search`) for a lesson of `steps` steps; never throws. */
export function readUrl<const S extends readonly ParamSpec[]>(specs: S, search: string, steps: number): UrlState<S> {
  const q = new URLSearchParams(search);
  const parsed = parseParams(specs, q);
  const kit = parseKitOptions(q);
  const stepText = q.get('step');
  const k = stepText === null || stepText.trim() === '' ? NaN : Number(stepText);
  return {
    params: parsed.values,
    given: new Set(specs.map((s) => s.name).filter((n) => q.has(n))),
    step: Number.isInteger(k) && k >= 0 && k < steps ? k : null,
    lang: kit.lang,
    present: kit.present,
    embed: kit.embed,
    notices: [...parsed.notices, ...kit.notices],
  };
}

/** The query (without '?') for this state: the parameters, lang, present=1, embed=1, and step unless it is the first. */
export function urlQuery<const S extends readonly ParamSpec[]>(
  specs: S,
  state: { params: ParamValues<S>; lang: Lang; present: boolean; embed?: boolean; step: number },
  steps: number,
): string {
  const q = serializeParams(specs, state.params, { lang: state.lang, present: state.present, embed: state.embed });
  return state.step === 0 || steps <= 1 ? q : `${q}&step=${state.step}`;
}

export interface UrlWriter {
  /**
   * Write this query after `delay` ms of quiet (a newer one replaces it). Given a function, the
   * query is made only when the timer fires: a burst of updates serializes the state once.
   */
  write(query: string | (() => string)): void;
}

/**
 * A debounced URL writer: no history entry per slider tick and no browser throttling warning.
 * `replace` is `(query) => history.replaceState(...)` in the page.
 */
export function createUrlWriter(replace: (query: string) => void, delay: number, timers: {
  set: (fn: () => void, ms: number) => number;
  /** The clock (ms): a write during the wait moves the deadline, with no timer cleared and set again per update. */
  now: () => number;
}): UrlWriter {
  let timer: number | undefined;
  let latest: string | (() => string) = '';
  let lastWrite = 0;
  const fire = () => {
    const quiet = timers.now() - lastWrite;
    if (quiet < delay) {
      timer = timers.set(fire, delay - quiet);
      return;
    }
    timer = undefined;
    replace(typeof latest === 'function' ? latest() : latest);
  };
  return {
    write(query) {
      latest = query;
      lastWrite = timers.now();
      if (timer === undefined) timer = timers.set(fire, delay);
    },
  };
}
