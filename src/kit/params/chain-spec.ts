/**
 * A chain's declaration (its operations, fields and steps), apart from its kind module
 * (chain.ts) so that its control (dom/chain-control.ts) can read it without a cycle.
 */
import type { Label, SpecBase } from './kind';

/** One number of a chain step (`x` of a translation, `θ` of a rotation), fitted like a scalar. */
export interface ChainField {
  /** Short name, also the end of the control's `name` (`chain-2-x`). */
  readonly name: string;
  readonly label: Label;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The value a new step starts with. */
  readonly default: number;
  /** Out-of-range values wrap into [min, max] instead of being clamped (angles). */
  readonly wrap?: boolean;
  /** Printed after the field ('°' for degrees); default none. */
  readonly unit?: string;
}

/** One kind of step a chain may hold, written `<id>(<field>,<field>…)` in the URL: `T(1,0,0)`, `Rz(30)`. */
export interface ChainOp {
  /** A letter then letters or digits, case-sensitive: `T`, `Rz`, `S`. */
  readonly id: string;
  readonly label: Label;
  readonly fields: readonly ChainField[];
}

/** One step of a chain's value: its operation's id and its numbers, in the order of the op's fields. */
export interface ChainStep {
  readonly op: string;
  readonly args: readonly number[];
}

/**
 * An ordered list of steps (a chain of transformations M1, M2…), written `T(1,0,0);Rz(30)` in
 * the URL. The value is a frozen array of `ChainStep`. Its range is that of its LENGTH.
 */
export interface ChainSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'chain';
  readonly ops: readonly ChainOp[];
  /** The fewest steps (0 allows the empty chain). */
  readonly min: number;
  /** The most steps. */
  readonly max: number;
  /** What a step is called on screen, followed by its 1-based index: 'M' gives M1, M2… */
  readonly prefix: string;
  readonly default: readonly ChainStep[];
}

/** The declaration as data, not yet checked (`chain()` in chain.ts checks it). */
export function chainSpec<N extends string>(
  name: N,
  label: Label,
  o: { ops: readonly ChainOp[]; maxLength: number; minLength?: number; default: readonly ChainStep[]; prefix?: string },
): ChainSpec<N> {
  const ops = Object.freeze(
    o.ops.map((op) => Object.freeze({ id: op.id, label: op.label, fields: Object.freeze(op.fields.map((f) => Object.freeze({ ...f }))) })),
  );
  const steps = Object.freeze(o.default.map((st) => Object.freeze({ op: st.op, args: Object.freeze([...st.args]) })));
  return { kind: 'chain', name, label, ops, min: o.minLength ?? 0, max: o.maxLength, prefix: o.prefix ?? 'M', default: steps };
}

/** The declaration of a chain step's operation, or undefined for an id the chain does not offer. */
export function chainOp(spec: ChainSpec, id: string): ChainOp | undefined {
  return spec.ops.find((op) => op.id === id);
}

