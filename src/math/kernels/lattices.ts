/**
 * The two lattice types, shared by the slides' functions (../ffd.ts, ../effd.ts, which re-export
 * them and describe their layout) and the kernels of this folder; in a file of their own so that a
 * kernel's import of a type is not a cycle through the module that re-exports the kernel.
 * Types only: no code, no state.
 */
import type { Vec3 } from '../types';

/** A Sederberg–Parry lattice: its frame (X0; R, S, T), its degrees l, m, n and its control points. */
export type Lattice = {
  /** X0, the origin of the deformation frame (length units). */
  readonly origin: Vec3;
  /** R, S, T, the edges of the box (length units); they must not be coplanar. */
  readonly R: Vec3;
  readonly S: Vec3;
  readonly T: Vec3;
  /** The Bernstein degrees along R, S, T: l + 1, m + 1, n + 1 planes of control points. */
  readonly l: number;
  readonly m: number;
  readonly n: number;
  /** P_ijk at ((i·(m+1) + j)·(n+1) + k)·3; treat as read-only (use setControlPoint). */
  readonly points: Float64Array;
};

/** Which axis nodes are merged: all of them level by level (default), or only the two disc centres. */
export type AxisMerge = 'whole-axis' | 'caps';

/** A cylindrical EFFD lattice with its merged control points (see ../effd.ts's header). */
export type CylindricalLattice = {
  /** The centre of the bottom disc (length units); the axis is vertical (z-up) through it. */
  readonly baseCenter: Vec3;
  /** The cylinder's radius and height (length units); radius > 0 and height ≠ 0 to deform. */
  readonly radius: number;
  readonly height: number;
  /** The Bernstein degrees in r (around; l ≥ 3 distinct angles), s (outwards), t (up). */
  readonly l: number;
  readonly m: number;
  readonly n: number;
  readonly axisMerge: AxisMerge;
  /** The distinct control points, x, y, z per handle. */
  readonly handles: Float64Array;
  /** For node (i, j, k), at flat index (i·(m+1) + j)·(n+1) + k, the index of its handle. */
  readonly nodeHandle: Int32Array;
  /** Every node's position P_ijk (its handle's), at ((i·(m+1) + j)·(n+1) + k)·3; derived, read-only. */
  readonly points: Float64Array;
};
