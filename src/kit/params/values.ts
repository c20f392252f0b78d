/**
 * A lesson's parameter values, by their kinds' rules: defaults, the valid value nearest to a
 * candidate, comparing, writing, and the values a kind offers to pick from. Every function asks
 * the declaration's kind (registry.ts); none looks at a kind's own fields. Pure: no DOM.
 */
import { kindOf } from './registry';
import type { ParamSpec, ParamValues, ValueOf } from './kinds';

/** The default value of every parameter. */
export function defaults<S extends readonly ParamSpec[]>(specs: S): ParamValues<S> {
  return Object.fromEntries(specs.map((s) => [s.name, s.default])) as ParamValues<S>;
}

/**
 * The valid value nearest to `value`, for the controls: clamped (or wrapped, for a wrapping
 * angle) into range, snapped onto the step grid, −0 made 0; a value with no valid reading
 * (NaN, a wrong-length vector, an unknown choice, a forbidden zero quaternion) gives the default.
 */
export function clampValue<P extends ParamSpec>(spec: P, value: ValueOf<P>): ValueOf<P> {
  return kindOf(spec).fit(spec, value).value as ValueOf<P>;
}

/** Whether two values of the parameter are the same value, by its kind's rule (no text made). */
export function sameParamValue<P extends ParamSpec>(spec: P, a: ValueOf<P>, b: ValueOf<P>): boolean {
  return a === b || kindOf(spec).same(a, b);
}

/** Whether value equals the parameter's default (component by component for vectors). */
export function isDefault<P extends ParamSpec>(spec: P, value: ValueOf<P>): boolean {
  return kindOf(spec).same(spec.default, value);
}

/** The value in URL syntax: `30`, `0.5`, `0,-1,1`, `perspective` (not percent-encoded). */
export function paramToString<P extends ParamSpec>(spec: P, value: ValueOf<P>): string {
  return kindOf(spec).write(spec, value);
}

/** The values the parameter offers to pick from, in order (a choice's options), or [] for a kind that offers none. */
export function paramOptions<P extends ParamSpec>(spec: P): readonly ValueOf<P>[] {
  const kind = kindOf(spec);
  return kind.options ? kind.options(spec) : [];
}
