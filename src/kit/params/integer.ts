/** The integer kind: an integer in [min, max] (a lattice degree, a number of steps); the URL text must be an integer. */
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { readNumber, scalarKind } from './numeric';
import { checked } from './registry';

/** An integer in [min, max] (a lattice degree, a number of steps). */
export interface IntegerSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'integer';
  readonly min: number;
  readonly max: number;
  readonly default: number;
}

type IntegerOptions = { min: number; max: number; default: number };

/** The declaration as data, not yet checked (`integer()` checks it). */
export function integerSpec<N extends string>(name: N, label: Label, o: IntegerOptions): IntegerSpec<N> {
  return { kind: 'integer', name, label, min: o.min, max: o.max, default: o.default };
}

const scalar = scalarKind<IntegerSpec>((s) => ({ min: s.min, max: s.max, step: 1, wrap: false }));

export const integerKind: ParamKind<IntegerSpec> = {
  ...scalar,
  check(spec) {
    return scalar.check(spec) ?? (Number.isInteger(spec.min) && Number.isInteger(spec.max) ? null : 'integer bounds must be integers');
  },
  read(_spec, text) {
    const x = readNumber(text);
    return x !== undefined && Number.isInteger(x) ? x : undefined;
  },
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: [null], shown: () => null, unit: '',
    range: () => ({ min: spec.min, max: spec.max, step: 1 }), fit: (v) => integerKind.fit(spec, v).value,
  }, ctx),
};

/**
 * An integer in [min, max].
 * @example integer('l', { fr: 'degré l', en: 'degree l' }, { min: 1, max: 5, default: 2 })
 * @throws RangeError on an invalid declaration (bounds or default not integers)
 */
export function integer<N extends string>(name: N, label: Label, o: IntegerOptions): IntegerSpec<N> {
  return checked(integerKind, integerSpec(name, label, o));
}
