/** The choice kind: one of a fixed set of string values (`?mode=perspective`); a value not offered is invalid. */
import { buildChoiceControl } from '../dom/choice-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { checked } from './registry';

/** One option of a choice: the URL value and its label. */
export interface ChoiceOption<V extends string = string> {
  readonly value: V;
  readonly label: Label;
}

/** One of a fixed set of string values (`?mode=perspective`). */
export interface ChoiceSpec<N extends string = string, V extends string = string> extends SpecBase<N> {
  readonly kind: 'choice';
  readonly options: readonly ChoiceOption<V>[];
  readonly default: V;
}

/** The declaration as data, not yet checked (`choice()` checks it). */
export function choiceSpec<N extends string, V extends string>(name: N, label: Label, o: { options: readonly ChoiceOption<V>[]; default: V }): ChoiceSpec<N, V> {
  const options = Object.freeze(o.options.map((opt) => Object.freeze({ value: opt.value, label: opt.label })));
  return { kind: 'choice', name, label, options, default: o.default };
}

const offers = (spec: ChoiceSpec, value: unknown) => spec.options.some((o) => o.value === value);

export const choiceKind: ParamKind<ChoiceSpec> = {
  check(spec) {
    const values = spec.options.map((o) => o.value);
    if (values.length === 0) return 'a choice needs options';
    if (values.some((v) => v === '')) return 'an option value may not be empty';
    if (new Set(values).size !== values.length) return 'option values must be distinct';
    return null;
  },
  read: (spec, text) => (offers(spec, text) ? text : undefined),
  fit: (spec, value) => (offers(spec, value) ? { value: value as string, status: 'ok' } : { value: spec.default, status: 'invalid' }),
  write: (_spec, value) => value,
  same: (a, b) => a === b,
  labels: (spec, print) => ({ ...spec, options: Object.freeze(spec.options.map((o) => Object.freeze({ ...o, label: print(o.label) }))) }),
  options: (spec) => spec.options.map((o) => o.value),
  control: (spec, ctx) => buildChoiceControl(spec, ctx),
};

/**
 * One of a set of string values; the value type is the union of the options' values.
 * @example choice('mode', { fr: 'projection', en: 'projection' }, { options: [{ value: 'parallel', label: … }, { value: 'perspective', label: … }], default: 'perspective' })
 * @throws RangeError on no options, duplicate values, or a default not among them
 */
export function choice<N extends string, const V extends string>(
  name: N,
  label: Label,
  o: { options: readonly ChoiceOption<V>[]; default: NoInfer<V> },
): ChoiceSpec<N, V> {
  return checked(choiceKind, choiceSpec<N, V>(name, label, o));
}
