/**
 * The FFD lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): what
 * `compute` reads and returns, and `compute` itself, pure (it runs in Node, and in the browser
 * tests without the build's text plugin), on the lattice that lattice.ts builds from plain data.
 */
import { bernsteinWeights, controlPoint, deformPoint, localCoords } from '../../src/math/ffd';
import type { Vec3 } from '../../src/math/types';
import type { DragConstraint } from '../../src/three/drag-constraints';
import { buildLattice, moveAt, restPoint, splitMoves, type Frame, type Move, type PresetName } from './lattice';

export type MeshKind = 'teapot' | 'box' | 'dense';
export type Undeformed = 'hide' | 'show';
export type PresetChoice = PresetName | 'custom';

export interface FfdParams {
  readonly preset: PresetChoice;
  readonly P: readonly Move[];
  readonly select: Vec3;
  readonly constraint: DragConstraint;
  readonly l: number;
  readonly m: number;
  readonly n: number;
  readonly X0: Vec3;
  readonly R: Vec3;
  readonly S: Vec3;
  readonly T: Vec3;
  readonly probe: Vec3;
  readonly mesh: MeshKind;
  readonly undeformed: Undeformed;
}

export interface FfdModel {
  readonly frame: Frame;
  /** The moves that apply to this lattice, and the points of P beyond its degrees (ignored). */
  readonly moves: readonly Move[];
  readonly ignored: readonly Move[];
  /** R, S, T coplanar: no box, no r, s, t (degenerate). */
  readonly coplanar: boolean;
  /** The probe X, its r, s, t (null when coplanar), and whether it is inside the box (0 ≤ r, s, t ≤ 1). */
  readonly X: Vec3;
  readonly rst: Vec3 | null;
  readonly inside: boolean;
  /** X_def: the triple Bernstein sum at (r, s, t) inside the box, X itself outside; null when coplanar. */
  readonly Xdef: Vec3 | null;
  /** B_l,i(r), B_m,j(s), B_n,k(t) at the probe (null outside the box or when coplanar). */
  readonly weights: { readonly r: readonly number[]; readonly s: readonly number[]; readonly t: readonly number[] } | null;
  /** The selected point (its indices brought inside the degrees), at rest, where it is, and its displacement d_ijk. */
  readonly selected: readonly [number, number, number];
  readonly selectedRest: Vec3;
  readonly selectedPoint: Vec3;
  readonly selectedMove: Vec3;
  /** Its weight at the probe, B_l,i(r) B_m,j(s) B_n,k(t) (null outside the box). */
  readonly selectedWeight: number | null;
  /**
   * The control points with the largest weight at the probe, every one of them when several tie
   * (at the centre of a 3 × 3 × 3 box, eight do), in (i, j, k) order; null outside the box.
   */
  readonly heaviest: readonly (readonly [number, number, number])[] | null;
  readonly constraint: DragConstraint;
  readonly mesh: MeshKind;
  /** Draw the object at rest beside the deformed one (a faint wireframe). */
  readonly undeformed: boolean;
}

/** The lattice's frame and degrees, from the parameters. */
export const frameOf = (p: FfdParams): Frame => ({ X0: p.X0, R: p.R, S: p.S, T: p.T, l: p.l, m: p.m, n: p.n });

/**
 * Two weights this close (relative) are a tie: B_3,1(1/2) = B_3,2(1/2) exactly, but r, s, t come
 * from cross products and may miss 1/2 by a rounding.
 */
export const TIE = 1e-9;

/** Whether B_n,i(u) = w[i] is one of the largest of w (ties included). */
export const isLargest = (w: readonly number[], i: number): boolean => {
  const top = Math.max(...w);
  return w[i] !== undefined && w[i]! >= top * (1 - TIE);
};

/** Every index of a largest weight of w. */
const largest = (w: readonly number[]): number[] => w.map((_, q) => q).filter((q) => isLargest(w, q));

export function compute(p: FfdParams): FfdModel {
  const frame = frameOf(p);
  const { applied, ignored } = splitMoves(frame, p.P);
  const lat = buildLattice(frame, applied);
  const X: Vec3 = [p.probe[0], p.probe[1], p.probe[2]];
  const rst = localCoords(lat, X);
  const coplanar = rst === null;
  const inside = rst !== null && rst.every((u) => u >= 0 && u <= 1);
  const weights = inside ? { r: [...bernsteinWeights(frame.l, rst[0])], s: [...bernsteinWeights(frame.m, rst[1])], t: [...bernsteinWeights(frame.n, rst[2])] } : null;
  const selected = [Math.min(p.select[0], frame.l), Math.min(p.select[1], frame.m), Math.min(p.select[2], frame.n)] as const;
  const [si, sj, sk] = selected;
  return {
    frame,
    moves: applied,
    ignored,
    coplanar,
    X,
    rst,
    inside,
    Xdef: deformPoint(lat, X),
    weights,
    selected,
    selectedRest: restPoint(frame, si, sj, sk),
    selectedPoint: controlPoint(lat, si, sj, sk),
    selectedMove: moveAt(applied, si, sj, sk),
    selectedWeight: weights ? weights.r[si]! * weights.s[sj]! * weights.t[sk]! : null,
    heaviest: weights ? largest(weights.r).flatMap((i) => largest(weights.s).flatMap((j) => largest(weights.t).map((k) => [i, j, k] as const))) : null,
    constraint: p.constraint,
    mesh: p.mesh,
    undeformed: p.undeformed === 'show',
  };
}
