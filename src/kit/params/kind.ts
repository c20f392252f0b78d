/**
 * What a parameter kind is: the interface every kind's module (angle.ts, number.ts, … chain.ts)
 * implements. Nothing outside a kind's module looks at a declaration's own fields: the store, the
 * URL and the controls ask the kind (registry.ts's `kindOf`). How to add a kind: README.md here.
 * Pure: no DOM (a control is built only when `control` is called, in the page).
 */
import type { Lang } from '../i18n';

/** A text in both languages of the site. */
export interface Label {
  readonly fr: string;
  readonly en: string;
}

/** What every declaration has: its kind, its URL key (the control's `name`), its label and its default. */
export interface SpecBase<N extends string = string> {
  readonly kind: string;
  readonly name: N;
  readonly label: Label;
}

/** Any declaration of any kind, as the registry handles it. */
export type AnySpec = SpecBase & { readonly default: unknown };

/** How a candidate value was made valid: as given, clamped into range, or replaced by the default. */
export type Status = 'ok' | 'clamped' | 'invalid';

/** What a kind's control is handed. */
export interface ControlContext<V> {
  readonly initial: V;
  readonly lang: Lang;
  /** The learner chose a (valid) value. */
  readonly onChange: (value: V) => void;
}

/** A parameter's control on the page. */
export interface ParamControl<V> {
  readonly element: HTMLElement;
  /** Show this value (without reporting it back). */
  set(value: V): void;
  setLang(lang: Lang): void;
}

/** One kind of parameter: check, parse, fit, serialise, compare, its labels, its options, and its control. */
export interface ParamKind<S extends AnySpec> {
  /** What is wrong with a declaration beyond its name (bounds, step, options), or null. */
  check(spec: S): string | null;
  /** URL text → a candidate value, or undefined when the text is not a value of this kind. */
  read(spec: S, text: string): unknown;
  /** Any candidate (URL, control, scene, page part) → the valid value nearest to it, and how. */
  fit(spec: S, value: unknown): { value: S['default']; status: Status };
  /** A valid value in URL syntax, not percent-encoded: `30`, `0,-1,1`, `T(1,0,0);Rz(30)`. */
  write(spec: S, value: S['default']): string;
  /** Percent-encode a written value for the query (default: keep the commas readable). */
  encode?(text: string): string;
  /** Whether two values are the same value. */
  same(a: unknown, b: unknown): boolean;
  /**
   * The declaration with the labels it shows besides its own `label` passed through `print`
   * (a choice's options, a chain's operations and fields). Default: none besides `label`, which
   * `checked` prints itself.
   */
  labels?(spec: S, print: (label: Label) => Label): S;
  /**
   * The values a learner picks from, in order, for a kind that offers a fixed list (a choice's
   * options): what `stepsFollow` ties to the steps. Default: none.
   */
  options?(spec: S): readonly S['default'][];
  /** Build the control (DOM: called only in the page). */
  control(spec: S, ctx: ControlContext<S['default']>): ParamControl<S['default']>;
}
