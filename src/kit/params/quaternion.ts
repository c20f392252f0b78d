/**
 * The quaternion kind: `q0,q1,q2,q3` in the URL (scalar first, as on the slides), each component
 * clamped into its range; 0,0,0,0 is invalid unless the declaration allows it.
 */
import type { Quat } from '../../math/types';
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { perComponent, vectorKind } from './numeric';
import { checked } from './registry';

/** A quaternion written `q0,q1,q2,q3` (scalar first, as on the slides). */
export interface QuaternionSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'quaternion';
  readonly min: Quat;
  readonly max: Quat;
  readonly step: number;
  /** Whether 0,0,0,0 is a valid value (false: it is 'invalid' and gets the default). */
  readonly allowZero: boolean;
  readonly default: Quat;
}

type QuaternionOptions = { min: number | Quat; max: number | Quat; step: number; default: Quat; allowZero?: boolean };

/** The declaration as data, not yet checked (`quaternion()` checks it). */
export function quaternionSpec<N extends string>(name: N, label: Label, o: QuaternionOptions): QuaternionSpec<N> {
  return {
    kind: 'quaternion', name, label, step: o.step, allowZero: o.allowZero ?? false,
    min: perComponent(o.min, 4) as unknown as Quat, max: perComponent(o.max, 4) as unknown as Quat, default: Object.freeze([...o.default]) as unknown as Quat,
  };
}

// `name=` of the fields: p-q0 … p-q3; what the learner reads: the quaternion's own letter, p₀ … p₃
const COMPONENTS = ['q0', 'q1', 'q2', 'q3'] as const;

export const quaternionKind: ParamKind<QuaternionSpec> = {
  ...vectorKind<QuaternionSpec>(4, (spec, xs) => spec.allowZero || xs.some((x) => x !== 0)),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: COMPONENTS, shown: (k) => `${spec.name}${'₀₁₂₃'[k]}`, unit: '',
    range: (k) => ({ min: spec.min[k]!, max: spec.max[k]!, step: spec.step }), fit: (v) => quaternionKind.fit(spec, v).value,
  }, ctx),
};

/**
 * A quaternion q0,q1,q2,q3 (scalar first); min and max for all components or one per component;
 * `allowZero` (default false) says whether 0,0,0,0 is valid.
 * @example quaternion('q', { fr: 'q', en: 'q' }, { min: -1, max: 1, step: 0.01, default: [1, 0, 0, 0] })
 * @throws RangeError on an invalid declaration (including a zero default when zero is not allowed)
 */
export function quaternion<N extends string>(name: N, label: Label, o: QuaternionOptions): QuaternionSpec<N> {
  return checked(quaternionKind, quaternionSpec(name, label, o));
}
