/**
 * The lesson store: the one place a lesson's state changes. Every source of change — a control,
 * the URL, a drag in the scene, a key, a page part, the reset button — calls `setParams(patch)`
 * or `setStep(i)`; the store validates the patch through the parameter kinds, lets the lesson's
 * `derive` set the parameters that follow others, and then runs ONE update (compute, then its
 * subscribers: panels, parts, the scene message, the URL) on the next tick of its scheduler —
 * once per animation frame in the page, however many inputs arrive in between.
 *
 * Pure: no DOM. The scheduler is injected, so Node tests drive it by hand.
 */
import type { Lang } from './i18n';
import { clampValue, paramOptions, sameParamValue, type ParamSpec, type ParamValue } from './params';

/** What the store holds after an update: the model is always `compute(params)`. */
export interface StoreState<P, M> {
  readonly params: P;
  readonly model: M;
  readonly step: number;
  readonly lang: Lang;
  /** The update's number: 0 for the state the store starts with, +1 for each update. */
  readonly rev: number;
}

/** What an update changed (a subscriber redraws only that). */
export interface StoreChange {
  /** Names of the parameters whose value changed (derived ones included). */
  readonly params: ReadonlySet<string>;
  readonly step: boolean;
  readonly lang: boolean;
}

export type StoreListener<P, M> = (state: StoreState<P, M>, change: StoreChange) => void;

export interface LessonStore<P, M> {
  /** The state of the last update. */
  get(): StoreState<P, M>;
  /** Called after each update, in the order of subscription; returns the unsubscribe function. */
  subscribe(fn: StoreListener<P, M>): () => void;
  /** Change parameters: validated and clamped like any input; unknown keys are ignored. */
  setParams(patch: Readonly<Record<string, unknown>>): void;
  /** Go to step i (clamped into the lesson's steps). */
  setStep(i: number): void;
  /** Move by `delta` steps from the last step asked for (two key presses before a frame move two steps). */
  moveStep(delta: number): void;
  setLang(lang: Lang): void;
  /** Run the pending update now (the first paint does not wait for a frame). */
  flush(): void;
}

/** A lesson's rule for parameters that set others: given what changed, the patch to apply, or null. */
export type Derive<P> = (changed: ReadonlySet<string>, params: P) => Readonly<Record<string, unknown>> | null;

/** Runs `fn` later, once: `requestAnimationFrame` in the page, a queue in tests. */
export type Scheduler = (fn: () => void) => void;

export interface StoreOptions<P, M> {
  readonly specs: readonly ParamSpec[];
  readonly compute: (params: P) => M;
  readonly params: P;
  /** The step to open on; null: the first one (or the one `stepsFollow` names). */
  readonly step: number | null;
  readonly steps: number;
  /**
   * Parameters given explicitly (by the URL): `derive` runs on them before the first state, and
   * with `stepsFollow`, a given parameter wins over a given step.
   */
  readonly given?: ReadonlySet<string>;
  readonly lang: Lang;
  readonly derive?: Derive<P>;
  /** A parameter whose kind offers values to pick from (a choice): its k-th is step k (choosing it moves to its step, and back). */
  readonly stepsFollow?: string;
  readonly schedule: Scheduler;
}

// derive may chain (a preset sets vectors, which select the preset): a few rounds reach a fixed point
const DERIVE_ROUNDS = 4;

/** Create a lesson's store; its initial state is computed at once (rev 0). */
export function createStore<P, M>(o: StoreOptions<P, M>): LessonStore<P, M> {
  const byName = new Map(o.specs.map((s) => [s.name, s]));
  const followed = o.stepsFollow ? byName.get(o.stepsFollow) : undefined;
  // the followed parameter's k-th value (a choice's k-th option, as its kind lists them) is step k
  const stepValues: readonly ParamValue[] = followed ? paramOptions(followed) : [];
  const clampStep = (i: number) => Math.max(0, Math.min(o.steps - 1, Math.round(i)));

  let pending: Record<string, ParamValue> | null = null;
  let changed = new Set<string>();
  let pendingStep: number | null = null;
  let pendingLang: Lang | null = null;
  let scheduled = false;
  const listeners = new Set<StoreListener<P, M>>();

  const merge = (patch: Readonly<Record<string, unknown>>) => {
    const next = pending ?? { ...(state.params as Record<string, ParamValue>) };
    for (const [name, given] of Object.entries(patch)) {
      const spec = byName.get(name);
      if (!spec) continue;
      const value = clampValue(spec, given as never) as ParamValue;
      if (sameParamValue(spec, value as never, next[name] as never)) continue; // the kind's rule: a lattice's dozens of moves are not turned into text
      next[name] = value;
      changed.add(name);
    }
    pending = next;
  };

  // The pending inputs made whole: the followed parameter and the step agree, derive has run.
  const settle = (): { params: Record<string, ParamValue>; step: number; lang: Lang; change: StoreChange } => {
    const all = new Set(changed);
    if (pendingStep !== null && followed && stepValues[pendingStep] !== undefined && !changed.has(followed.name)) {
      merge({ [followed.name]: stepValues[pendingStep] });
    }
    for (let round = 0; o.derive && round < DERIVE_ROUNDS && changed.size; round++) {
      const seen = changed;
      seen.forEach((n) => all.add(n));
      changed = new Set();
      const patch = o.derive(seen, (pending ?? state.params) as P);
      if (patch) merge(patch);
    }
    changed.forEach((n) => all.add(n));
    const params = pending ?? (state.params as Record<string, ParamValue>);
    let step = pendingStep ?? state.step;
    if (followed && all.has(followed.name)) {
      const k = stepValues.findIndex((v) => sameParamValue(followed, v as never, params[followed.name] as never));
      if (k >= 0) step = clampStep(k);
    }
    const lang = pendingLang ?? state.lang;
    const change: StoreChange = { params: all, step: step !== state.step, lang: lang !== state.lang };
    pending = null;
    changed = new Set();
    pendingStep = null;
    pendingLang = null;
    return { params, step, lang, change };
  };

  // The first state: what was given, made whole like any input, without an update.
  let state: StoreState<P, M> = { params: o.params, model: undefined as M, step: clampStep(o.step ?? 0), lang: o.lang, rev: 0 };
  if (followed) {
    const givenStep = o.step !== null && !o.given?.has(followed.name);
    if (givenStep) pendingStep = state.step;
    else changed.add(followed.name);
  }
  for (const name of o.given ?? []) if (byName.has(name)) changed.add(name);
  pending = { ...(o.params as Record<string, ParamValue>) };
  const first = settle();
  state = { params: first.params as P, model: o.compute(first.params as P), step: first.step, lang: o.lang, rev: 0 };

  const schedule = () => {
    if (scheduled) return;
    scheduled = true;
    o.schedule(() => {
      if (scheduled) flush();
    });
  };

  function flush(): void {
    scheduled = false;
    if (pending === null && pendingStep === null && pendingLang === null) return;
    const { params, step, lang, change } = settle();
    if (!change.params.size && !change.step && !change.lang) return;
    const model = change.params.size ? o.compute(params as P) : state.model;
    state = { params: params as P, model, step, lang, rev: state.rev + 1 };
    for (const fn of [...listeners]) fn(state, change);
  }

  return {
    get: () => state,
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    setParams(patch) {
      merge(patch);
      schedule();
    },
    setStep(i) {
      if (!Number.isFinite(i)) return;
      pendingStep = clampStep(i);
      schedule();
    },
    moveStep(delta) {
      if (!Number.isFinite(delta)) return;
      pendingStep = clampStep((pendingStep ?? state.step) + delta);
      schedule();
    },
    setLang(lang) {
      pendingLang = lang;
      schedule();
    },
    flush,
  };
}

/** The changes a derive rule may test: the parameters of `changed` among `names`. */
export function anyChanged(changed: ReadonlySet<string>, names: readonly string[]): boolean {
  return names.some((n) => changed.has(n));
}
