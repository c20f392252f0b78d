/**
 * The parameter kinds a lesson may declare, listed once: `ParamSpec` is the union of their
 * declarations, so a value's type follows from its declaration (`ParamValues`). Types only: the
 * kinds' modules are loaded by the builders a lesson calls, never from here. How to add a kind:
 * README.md here.
 */
import type { AngleSpec } from './angle';
import type { LengthSpec } from './length';
import type { NumberSpec } from './number';
import type { IntegerSpec } from './integer';
import type { ChoiceSpec } from './choice';
import type { Vec3Spec } from './vec3';
import type { QuaternionSpec } from './quaternion';
import type { ChainSpec } from './chain-spec';
import type { LatticeSpec } from './lattice-spec';

/** Any parameter declaration, discriminated by `kind`. */
export type ParamSpec = AngleSpec | LengthSpec | NumberSpec | IntegerSpec | ChoiceSpec | Vec3Spec | QuaternionSpec | ChainSpec | LatticeSpec;

/** The value type of one declaration: number, the choice's union of values, Vec3, Quat, a list of chain steps or of lattice moves. */
export type ValueOf<P extends ParamSpec> = P['default'];

/** Any parameter value. */
export type ParamValue = ValueOf<ParamSpec>;

/**
 * The values of a list of declarations, keyed by name and typed per kind:
 * `ParamValues<typeof params>` is e.g. `{ theta: number; mode: 'parallel' | 'perspective'; axis: Vec3 }`.
 */
export type ParamValues<S extends readonly ParamSpec[]> = {
  readonly [P in S[number] as P['name']]: ValueOf<P>;
};
