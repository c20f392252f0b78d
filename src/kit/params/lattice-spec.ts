/**
 * A lattice parameter's declaration and values, apart from its kind (lattice.ts), so that its
 * control (../dom/lattice-control.ts) can name them without a cycle. Pure data and functions.
 */
import type { Vec3 } from '../../math/types';
import type { Label, SpecBase } from './kind';

/** One moved control point: its indices and its displacement from rest (world units). */
export interface LatticeMove {
  readonly i: number;
  readonly j: number;
  readonly k: number;
  readonly d: Vec3;
}

/** The moved points of a lattice, sorted by (i, j, k), no point twice, no zero displacement. */
export type LatticeMoves = readonly LatticeMove[];

/** A lattice's moved points; `maxIndex` bounds i, j, k (the largest degrees the lesson allows). */
export interface LatticeSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'lattice';
  readonly maxIndex: readonly [number, number, number];
  /** Each displacement component lies in [−range, range]. */
  readonly range: number;
  readonly step: number;
  /** The most points that may be moved (a bound on the URL and on the model's size). */
  readonly maxMoves: number;
  readonly default: LatticeMoves;
}

/** The declaration as data, not yet checked (`lattice()` in lattice.ts checks it). */
export function latticeSpec<N extends string>(
  name: N,
  label: Label,
  o: { maxIndex: readonly [number, number, number]; range: number; step: number; maxMoves?: number; default?: LatticeMoves },
): LatticeSpec<N> {
  const maxIndex = Object.freeze([...o.maxIndex]) as unknown as readonly [number, number, number];
  const maxMoves = o.maxMoves ?? maxIndex.reduce((n, m) => n * (m + 1), 1);
  return { kind: 'lattice', name, label, maxIndex, range: o.range, step: o.step, maxMoves, default: freezeMoves(o.default ?? []) };
}

/** The displacement of point (i, j, k), or undefined when it is at rest. */
export function latticeMoveAt(moves: LatticeMoves, i: number, j: number, k: number): Vec3 | undefined {
  return moves.find((m) => m.i === i && m.j === j && m.k === k)?.d;
}

/**
 * The moves with point (i, j, k) displaced by d (removed when d is zero), still sorted. It does
 * not fit d onto the spec's grid: the store does that when the value is set.
 */
export function withLatticeMove(moves: LatticeMoves, i: number, j: number, k: number, d: Vec3): LatticeMoves {
  const others = moves.filter((m) => !(m.i === i && m.j === j && m.k === k));
  const zero = d[0] === 0 && d[1] === 0 && d[2] === 0;
  return freezeMoves(zero ? others : [...others, { i, j, k, d }]);
}

const byIndex = (a: LatticeMove, b: LatticeMove): number => a.i - b.i || a.j - b.j || a.k - b.k;

/** The moves sorted by (i, j, k) and frozen. */
export function freezeMoves(moves: readonly LatticeMove[]): LatticeMoves {
  return Object.freeze(
    [...moves].sort(byIndex).map((m) => Object.freeze({ i: m.i, j: m.j, k: m.k, d: Object.freeze([...m.d]) as unknown as Vec3 })),
  );
}

