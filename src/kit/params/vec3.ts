/**
 * The vec3 kind: a 3D vector written `x,y,z` in the URL (`axis=0,-1,1`). By default each
 * component is clamped into its own range. A `direction` (a rotation axis) is a direction, not a
 * point: a vector whose components leave the box is scaled down as a whole until it fits, so it
 * keeps its direction (`1,6,6` in ±2 becomes `0.33,2,2`, never `1,2,2`), and silently, as the
 * same direction is the same value; only the step grid then rounds its components.
 */
import type { Vec3 } from '../../math/types';
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { fitNumber, perComponent, rangeProblem, vectorKind } from './numeric';
import { checked } from './registry';

/** A 3D vector written `x,y,z` in the URL, with a range per component and one step. */
export interface Vec3Spec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'vec3';
  readonly min: Vec3;
  readonly max: Vec3;
  readonly step: number;
  readonly default: Vec3;
  /** A direction: scaled as a whole into the box instead of clamped per component (the range must hold 0 inside). */
  readonly direction?: boolean;
  /** What the control writes beside each component (default x, y, z; a lattice index is i, j, k). The URL and the fields' names keep x, y, z. */
  readonly shown?: readonly [string, string, string];
}

type Vec3Options = { min: number | Vec3; max: number | Vec3; step: number; default: Vec3; direction?: boolean; shown?: readonly [string, string, string] };

/** The declaration as data, not yet checked (`vec3()` checks it). */
export function vec3Spec<N extends string>(name: N, label: Label, o: Vec3Options): Vec3Spec<N> {
  return {
    kind: 'vec3', name, label, step: o.step,
    min: perComponent(o.min, 3) as unknown as Vec3, max: perComponent(o.max, 3) as unknown as Vec3, default: Object.freeze([...o.default]) as unknown as Vec3,
    ...(o.direction ? { direction: true } : {}),
    ...(o.shown ? { shown: Object.freeze([...o.shown]) as unknown as readonly [string, string, string] } : {}),
  };
}

/** The largest s ≤ 1 with s·v inside [min, max] per component (min < 0 < max). */
function fitScale(v: readonly number[], min: Vec3, max: Vec3): number {
  let s = 1;
  v.forEach((x, k) => {
    if (x > max[k]!) s = Math.min(s, max[k]! / x);
    else if (x < min[k]!) s = Math.min(s, min[k]! / x);
  });
  return s;
}

const COMPONENTS = ['x', 'y', 'z'] as const;
const perComponentKind = vectorKind<Vec3Spec>(3);

export const vec3Kind: ParamKind<Vec3Spec> = {
  ...perComponentKind,
  check(spec) {
    const problem = rangeProblem(spec.min, spec.max, spec.step);
    if (problem || !spec.direction) return problem;
    return spec.min.every((m, k) => m < 0 && spec.max[k]! > 0) ? null : 'a direction needs 0 strictly inside every component range';
  },
  fit(spec, value) {
    if (!spec.direction || !Array.isArray(value) || value.length !== 3 || !value.every((x) => typeof x === 'number' && Number.isFinite(x))) return perComponentKind.fit(spec, value);
    const s = fitScale(value as number[], spec.min, spec.max);
    const xs = (value as number[]).map((x, k) => fitNumber(x * s, spec.min[k]!, spec.max[k]!, spec.step, false)!.value);
    return { value: xs as unknown as Vec3, status: 'ok' };
  },
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: COMPONENTS, shown: (k) => (spec.shown ?? COMPONENTS)[k]!, unit: '',
    range: (k) => ({ min: spec.min[k]!, max: spec.max[k]!, step: spec.step }), fit: (v) => vec3Kind.fit(spec, v).value,
  }, ctx),
};

/**
 * A 3D vector, `x,y,z` in the URL; min and max are one number for all components or one per component.
 * With `direction: true` (a rotation axis) a vector outside the box is scaled as a whole into it, keeping its direction.
 * @example vec3('axis', { fr: 'axe', en: 'axis' }, { min: -1, max: 1, step: 0.01, default: [0, -1, 1] })
 * @throws RangeError on an invalid declaration
 */
export function vec3<N extends string>(name: N, label: Label, o: Vec3Options): Vec3Spec<N> {
  return checked(vec3Kind, vec3Spec(name, label, o));
}
