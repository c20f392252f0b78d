/** The angle kind: DEGREES in the URL and the controls (`?theta=30`), clamped or wrapped into range. */
import { buildNumberControl } from '../dom/number-control';
import { scalarKind, type Label, type ParamKind, type SpecBase } from './kind';

/** An angle in DEGREES (in the URL and the controls); optionally wrapped instead of clamped. */
export interface AngleSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'angle';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Out-of-range values wrap into [min, max] (modulo max − min) instead of being clamped. */
  readonly wrap: boolean;
  readonly default: number;
}

/** Declare an angle (checked by the facade's `checked`). */
export function angleSpec<N extends string>(name: N, label: Label, o: { min: number; max: number; step: number; default: number; wrap?: boolean }): AngleSpec<N> {
  return { kind: 'angle', name, label, min: o.min, max: o.max, step: o.step, wrap: o.wrap ?? false, default: o.default };
}

export const angleKind: ParamKind<AngleSpec> = {
  ...scalarKind<AngleSpec>((s) => ({ min: s.min, max: s.max, step: s.step, wrap: s.wrap })),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: [null], shown: () => null, unit: '°',
    range: () => ({ min: spec.min, max: spec.max, step: spec.step }), fit: (v) => angleKind.fit(spec, v).value,
  }, ctx),
};
