/** The length kind: any real quantity with a range, a step and a unit to print ('' or 'u'), clamped into range. */
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { scalarKind } from './numeric';
import { checked } from './registry';

/** A length or any real quantity with a range, a step and a unit to print ('' or 'u'). */
export interface LengthSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'length';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly unit: string;
  readonly default: number;
}

type LengthOptions = { min: number; max: number; step: number; default: number; unit?: string };

/** The declaration as data, not yet checked (`length()` checks it). */
export function lengthSpec<N extends string>(name: N, label: Label, o: LengthOptions): LengthSpec<N> {
  return { kind: 'length', name, label, min: o.min, max: o.max, step: o.step, unit: o.unit ?? '', default: o.default };
}

export const lengthKind: ParamKind<LengthSpec> = {
  ...scalarKind<LengthSpec>((s) => ({ min: s.min, max: s.max, step: s.step, wrap: false })),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: [null], shown: () => null, unit: spec.unit,
    range: () => ({ min: spec.min, max: spec.max, step: spec.step }), fit: (v) => lengthKind.fit(spec, v).value,
  }, ctx),
};

/**
 * A length (or any real quantity) with its unit, '' by default.
 * @example length('rho', { fr: 'ρ', en: 'ρ' }, { min: 1, max: 20, step: 0.1, default: 6, unit: 'u' })
 * @throws RangeError on an invalid declaration
 */
export function length<N extends string>(name: N, label: Label, o: LengthOptions): LengthSpec<N> {
  return checked(lengthKind, lengthSpec(name, label, o));
}
