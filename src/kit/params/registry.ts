/**
 * The parameter kinds, by name: the one list of them. Adding a kind means adding its module
 * beside this file and one entry here (its spec in `ParamSpec`, its module in `KINDS`).
 */
import type { ParamKind } from './kind';
import { angleKind, type AngleSpec } from './angle';
import { lengthKind, type LengthSpec } from './length';
import { integerKind, type IntegerSpec } from './integer';
import { choiceKind, type ChoiceSpec } from './choice';
import { vec3Kind, type Vec3Spec } from './vec3';
import { quaternionKind, type QuaternionSpec } from './quaternion';
import { chainKind, type ChainSpec } from './chain';
import { latticeKind, type LatticeSpec } from './lattice';

/** Any parameter declaration, discriminated by `kind`. */
export type ParamSpec = AngleSpec | LengthSpec | IntegerSpec | ChoiceSpec | Vec3Spec | QuaternionSpec | ChainSpec | LatticeSpec;

const KINDS: { readonly [K in ParamSpec['kind']]: ParamKind<Extract<ParamSpec, { kind: K }>> } = {
  angle: angleKind,
  length: lengthKind,
  integer: integerKind,
  choice: choiceKind,
  vec3: vec3Kind,
  quaternion: quaternionKind,
  chain: chainKind,
  lattice: latticeKind,
};

/** The module of a declaration's kind. */
export function kindOf<P extends ParamSpec>(spec: P): ParamKind<P> {
  const kind = (KINDS as Record<string, ParamKind<ParamSpec> | undefined>)[spec.kind];
  if (!kind) throw new RangeError(`parameter '${spec.name}': unknown kind '${spec.kind}'`);
  return kind as unknown as ParamKind<P>;
}
