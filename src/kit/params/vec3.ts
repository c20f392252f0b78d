/** The vec3 kind: a 3D vector written `x,y,z` in the URL (`axis=0,-1,1`), each component clamped into its range. */
import type { Vec3 } from '../../math/types';
import { buildNumberControl } from '../dom/number-control';
import { perComponent, vectorKind, type Label, type ParamKind, type SpecBase } from './kind';

/** A 3D vector written `x,y,z` in the URL, with a range per component and one step. */
export interface Vec3Spec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'vec3';
  readonly min: Vec3;
  readonly max: Vec3;
  readonly step: number;
  readonly default: Vec3;
}

/** Declare a vector (checked by the facade's `checked`). */
export function vec3Spec<N extends string>(name: N, label: Label, o: { min: number | Vec3; max: number | Vec3; step: number; default: Vec3 }): Vec3Spec<N> {
  return {
    kind: 'vec3', name, label, step: o.step,
    min: perComponent(o.min, 3) as unknown as Vec3, max: perComponent(o.max, 3) as unknown as Vec3, default: Object.freeze([...o.default]) as unknown as Vec3,
  };
}

const COMPONENTS = ['x', 'y', 'z'] as const;

export const vec3Kind: ParamKind<Vec3Spec> = {
  ...vectorKind<Vec3Spec>(3),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: COMPONENTS, shown: (k) => COMPONENTS[k]!, unit: '',
    range: (k) => ({ min: spec.min[k]!, max: spec.max[k]!, step: spec.step }), fit: (v) => vec3Kind.fit(spec, v).value,
  }, ctx),
};
