/**
 * The parameter kinds, by name: the one list of them (`ParamSpec` and `KindModules`). Adding a
 * kind means adding its module beside this file, its spec to `ParamSpec` and its builder to the
 * facade (../params.ts), which hands the kind's module to `registerKind` when a lesson declares a
 * parameter of that kind. So a page holds the modules of the kinds its lesson uses only (a chain's
 * or a lattice's editor is not in the other lessons' pages).
 */
import type { ParamKind } from './kind';
import type { AngleSpec } from './angle';
import type { LengthSpec } from './length';
import type { IntegerSpec } from './integer';
import type { ChoiceSpec } from './choice';
import type { Vec3Spec } from './vec3';
import type { QuaternionSpec } from './quaternion';
import type { ChainSpec } from './chain-spec';
import type { LatticeSpec } from './lattice-spec';

/** Any parameter declaration, discriminated by `kind`. */
export type ParamSpec = AngleSpec | LengthSpec | IntegerSpec | ChoiceSpec | Vec3Spec | QuaternionSpec | ChainSpec | LatticeSpec;

/** The module of each kind, by the kind's name. */
export type KindModules = { readonly [K in ParamSpec['kind']]: ParamKind<Extract<ParamSpec, { kind: K }>> };

const KINDS = new Map<string, ParamKind<ParamSpec>>();

/** Make a kind's module known (the facade's builders do, before checking a declaration). */
export function registerKind<K extends ParamSpec['kind']>(name: K, kind: KindModules[K]): void {
  KINDS.set(name, kind as unknown as ParamKind<ParamSpec>);
}

/** The module of a declaration's kind. @throws RangeError for a kind no builder has registered */
export function kindOf<P extends ParamSpec>(spec: P): ParamKind<P> {
  const kind = KINDS.get(spec.kind);
  if (!kind) throw new RangeError(`parameter '${spec.name}': unknown kind '${spec.kind}' (declare it with its builder in params.ts)`);
  return kind as unknown as ParamKind<P>;
}
