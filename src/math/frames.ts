/**
 * Changes of frame. Slides: "Transformation de repères", "Repères usuels: WCS, OCS, CCS",
 * "Repère orthonormé".
 *
 * A frame is an origin O and three axes U, V, N given by their world components, as the slide
 * writes them: U = c11 i + c12 j + c13 k, V = c21 i + …, N = c31 i + ….
 * Storage: Mat4 = Float64Array(16), column-major; column vectors, P' = M P.
 * `frameMatrix` maps world coordinates to frame coordinates (WCS → OCS or CCS);
 * `frameToWorld` maps frame coordinates back. They are inverse to each other only when
 * (U, V, N) is orthonormal; `orthonormality` says which of its conditions fail.
 */
import { handedness, type Handedness } from './coordinates';
import type { Mat4, Vec3 } from './types';
import { dot, length } from './vec3';

/** How far a triad (U, V, N) is from orthonormal, for the lesson to say what breaks. */
export interface Orthonormality {
  /** (‖U‖, ‖V‖, ‖N‖): each is 1 in an orthonormal frame. */
  readonly norms: Vec3;
  /** The pairwise dot products: each is 0 in an orthonormal frame. */
  readonly dots: { readonly UV: number; readonly UN: number; readonly VN: number };
  /** Every |norm − 1| and every |dot| is at most 1e-9. */
  readonly isOrthonormal: boolean;
  /** The sign of (U ∧ V) · N; null when the triad is flat (see `handedness`). */
  readonly handedness: Handedness | null;
}

// Tolerance of `isOrthonormal`: far above rounding (1e-16) in frames built from unit vectors,
// far below anything a learner's slider can produce by accident.
const ORTHONORMAL_TOL = 1e-9;

/**
 * The world → frame matrix (slide "Transformation de repères"): rows U, V, N, so the frame
 * coordinates of a world point P are (U·(P − O), V·(P − O), N·(P − O)):
 *   [ c11 c12 c13  −U·O ]
 *   [ c21 c22 c23  −V·O ]     (R = the 3×3 block of rows U, V, N;
 *   [ c31 c32 c33  −N·O ]      translation column −R·O)
 *   [  0   0   0     1  ]
 * Any vectors are accepted: for a non-orthonormal triad it is simply that linear map.
 * @param U first axis, world components (c11, c12, c13)
 * @param V second axis, world components (c21, c22, c23)
 * @param N third axis, world components (c31, c32, c33)
 * @param origin the frame's origin O in world coordinates (length unit)
 * @returns a new Mat4
 */
export function frameMatrix(U: Vec3, V: Vec3, N: Vec3, origin: Vec3): Mat4 {
  const m = new Float64Array(16);
  const axes = [U, V, N];
  for (let i = 0; i < 3; i++) {
    const a = axes[i]!;
    m[i] = a[0]; // column 1
    m[4 + i] = a[1]; // column 2
    m[8 + i] = a[2]; // column 3
    m[12 + i] = -dot(a, origin); // column 4: −R·O
  }
  m[15] = 1;
  return m;
}

/**
 * The frame → world matrix: columns U, V, N and O, so the frame point (u, v, n) is the world
 * point O + u U + v V + n N:
 *   [ Ux Vx Nx Ox ]
 *   [ Uy Vy Ny Oy ]
 *   [ Uz Vz Nz Oz ]
 *   [ 0  0  0  1  ]
 * It is the inverse of `frameMatrix(U, V, N, origin)` when (U, V, N) is orthonormal
 * (then R⁻¹ = Rᵀ); otherwise use `invert(frameMatrix(…))`.
 * @param U first axis, world components
 * @param V second axis, world components
 * @param N third axis, world components
 * @param origin the frame's origin O in world coordinates (length unit)
 * @returns a new Mat4
 */
export function frameToWorld(U: Vec3, V: Vec3, N: Vec3, origin: Vec3): Mat4 {
  // Column-major storage: the literal lists the columns U, V, N, O one after the other.
  return new Float64Array([...U, 0, ...V, 0, ...N, 0, ...origin, 1]);
}

/**
 * The conditions of the slide "Repère orthonormé", measured:
 * ‖U‖ = ‖V‖ = ‖N‖ = 1 and U·V = U·N = V·N = 0; and the handedness of (U, V, N).
 * @returns the norms, the dot products, whether all hold within 1e-9, and 'direct' /
 *   'indirect' / null (flat triad)
 */
export function orthonormality(U: Vec3, V: Vec3, N: Vec3): Orthonormality {
  const norms: Vec3 = [length(U), length(V), length(N)];
  const dots = { UV: dot(U, V), UN: dot(U, N), VN: dot(V, N) };
  const isOrthonormal =
    norms.every((n) => Math.abs(n - 1) <= ORTHONORMAL_TOL) &&
    [dots.UV, dots.UN, dots.VN].every((d) => Math.abs(d) <= ORTHONORMAL_TOL);
  return { norms, dots, isOrthonormal, handedness: handedness(U, V, N) };
}
