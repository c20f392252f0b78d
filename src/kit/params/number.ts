/**
 * The number kind: a dimensionless real number (a ratio, a weight, a parameter t) in [min, max]
 * on the grid min + k·step, clamped into range; `?t=0.25` in the URL (a point: the URL is data),
 * `0,25` or `0.25` in its field on either page (the field reads both marks, ../dom/number-field.ts).
 * The worked example of README.md here: how to add a kind.
 */
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { scalarKind } from './numeric';
import { checked } from './registry';

/** A dimensionless number in [min, max] on the grid min + k·step. */
export interface NumberSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'number';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly default: number;
}

type NumberOptions = { min: number; max: number; step: number; default: number };

/** The declaration as data, not yet checked (`number()` checks it). */
export function numberSpec<N extends string>(name: N, label: Label, o: NumberOptions): NumberSpec<N> {
  return { kind: 'number', name, label, min: o.min, max: o.max, step: o.step, default: o.default };
}

export const numberKind: ParamKind<NumberSpec> = {
  // check (finite bounds, min ≤ max, step > 0), read, fit (clamp, snap), write (shortest) and same
  ...scalarKind<NumberSpec>((s) => ({ min: s.min, max: s.max, step: s.step, wrap: false })),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: [null], shown: () => null, unit: '',
    range: () => ({ min: spec.min, max: spec.max, step: spec.step }), fit: (v) => numberKind.fit(spec, v).value,
  }, ctx),
};

/**
 * A dimensionless number.
 * @example number('t', { fr: 'paramètre t', en: 'parameter t' }, { min: 0, max: 1, step: 0.01, default: 0.5 })
 * @throws RangeError on an invalid declaration (bounds not finite or min > max, step ≤ 0, default off range or grid)
 */
export function number<N extends string>(name: N, label: Label, o: NumberOptions): NumberSpec<N> {
  return checked(numberKind, numberSpec(name, label, o));
}
