/**
 * The registry of parameter kinds: a kind's builder hands its module and a declaration to
 * `checked`, which registers the module under the declaration's `kind` and validates the
 * declaration; `kindOf` finds the module again for the store, the URL and the controls. So a page
 * holds the modules of the kinds its lesson declares only (a chain's or a lattice's editor is not
 * in the other lessons' pages). This file imports no kind. How to add a kind: README.md here.
 */
import { frenchTypography } from '../typography';
import type { AnySpec, Label, ParamKind } from './kind';

/** Query keys the kit keeps for itself; no parameter may use them. */
export const RESERVED_NAMES: readonly string[] = ['lang', 'present', 'embed'];

const KINDS = new Map<string, ParamKind<AnySpec>>();

/** Make a kind's module known under its name (`checked` does, for every declaration it validates). */
export function registerKind<S extends AnySpec>(name: S['kind'], kind: ParamKind<S>): void {
  KINDS.set(name, kind as unknown as ParamKind<AnySpec>);
}

/** The module of a declaration's kind. @throws RangeError for a kind no builder has registered */
export function kindOf<P extends AnySpec>(spec: P): ParamKind<P> {
  const kind = KINDS.get(spec.kind);
  if (!kind) throw new RangeError(`parameter '${spec.name}': unknown kind '${spec.kind}' (declare it with its kind's builder)`);
  return kind as unknown as ParamKind<P>;
}

const NAME = /^[A-Za-z][A-Za-z0-9_]*$/;

function fail(spec: AnySpec, why: string): never {
  throw new RangeError(`parameter '${spec.name}': ${why}`);
}

/**
 * A declaration as a builder returns it: its kind's module registered, the declaration validated
 * (its name here, the rest by its kind's `check`, its default by its kind's `fit`), its labels as
 * printed (its own here, the others by its kind's `labels`) and frozen.
 * @throws RangeError on an invalid declaration
 */
export function checked<S extends AnySpec, P extends S>(kind: ParamKind<S>, spec: P): P {
  registerKind(spec.kind, kind);
  if (!NAME.test(spec.name)) fail(spec, 'a name is a letter then letters, digits or _');
  if (RESERVED_NAMES.includes(spec.name)) fail(spec, 'the name is reserved by the kit');
  const problem = kind.check(spec);
  if (problem) fail(spec, problem);
  const { value, status } = kind.fit(spec, spec.default);
  if (status !== 'ok' || !kind.same(value, spec.default)) {
    fail(spec, `default ${kind.write(spec, spec.default)} is not a valid value (out of range, off the step grid, or not allowed)`);
  }
  const own: P = { ...spec, label: printed(spec.label) };
  return Object.freeze((kind.labels ? kind.labels(own, printed) : own) as P);
}

/** A label as printed: its French with the French typography (typography.ts), so lessons type plain text. */
function printed(label: Label): Label {
  return { ...label, fr: frenchTypography(label.fr) };
}
