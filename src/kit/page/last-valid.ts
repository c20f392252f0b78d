/**
 * The model the 3D view shows while the current one is degenerate: the last valid one. A page
 * opened on a degenerate state has none yet, so the view shows the defaults' model and says so
 * (`showsDefaults`), when the defaults are valid themselves.
 */
export interface LastValidInputs<M, P> {
  /** Whether the lesson has no answer for this model (lesson.ts, `status` of kind 'degenerate'). */
  readonly degenerate: (model: M, params: P) => boolean;
  readonly compute: (params: P) => M;
  /** The lesson's default parameters. */
  readonly defaults: () => P;
}

export interface LastValid<M, P> {
  /** The last valid model; null: none yet, and the defaults are degenerate too. */
  readonly model: M | null;
  /** Whether `model` is the defaults' (the page opened on a degenerate state and none was valid since). */
  readonly showsDefaults: boolean;
  /** A new model: kept when it is valid. */
  observe(model: M, params: P): void;
}

/** Start from the state the page opens on. */
export function lastValid<M, P>(inputs: LastValidInputs<M, P>, model: M, params: P): LastValid<M, P> {
  let kept: M | null = null;
  let showsDefaults = false;
  if (inputs.degenerate(model, params)) {
    const fallback = inputs.defaults();
    const atDefaults = inputs.compute(fallback);
    if (!inputs.degenerate(atDefaults, fallback)) {
      kept = atDefaults;
      showsDefaults = true;
    }
  }
  return {
    get model() {
      return kept;
    },
    get showsDefaults() {
      return showsDefaults;
    },
    observe(m, p) {
      if (inputs.degenerate(m, p)) return;
      kept = m;
      showsDefaults = false;
    },
  };
}
