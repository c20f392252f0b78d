/**
 * Projections. Slides: "Projections", "Calcul de projections sur un axe", "Projection sur
 * un axe", "Matrice de projection", "Projections sur trois axes", "Matrice Homogène et
 * transformations affines".
 *
 * Storage: Mat4 = Float64Array(16), column-major (M_ij is m[(j-1)*4 + (i-1)]); Mat3 likewise
 * with m[(j-1)*3 + (i-1)]. Column vectors: the image of P = (x, y, z, 1) is M P = (x', y', z', w'),
 * brought back to 3D by dividing by w' (the perspective divide). The centre of projection is
 * the origin; for `perspective` the image plane is z = d, as in the slides' similar triangles.
 */
import { transformHomogeneous, transformPoint } from './mat4';
import type { Mat3, Mat4, Vec3, Vec4 } from './types';

/** The two stages of a projection, for a lesson to show the divide. */
export interface ProjectionSteps {
  /** M (x, y, z, 1)ᵀ = (x', y', z', w'), before the divide. */
  readonly homogeneous: Vec4;
  /** (x'/w', y'/w', z'/w'), or null when w' = 0 (the point goes to infinity). */
  readonly divided: Vec3 | null;
}

/**
 * The perspective matrix of the slide "Matrice de projection", centre O, image plane z = d:
 *   [M_P] = [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/d 0]
 * so that w' = z/d and, after the divide, x_d = d·x/z, y_d = d·y/z (Thalès, slide
 * "Calcul de projections sur un axe"), z_d = d.
 * @param d distance from the centre of projection to the image plane (length unit, ≠ 0)
 * @returns a new Mat4, or null when d is 0 or not finite (no plane at that distance)
 */
export function perspective(d: number): Mat4 | null {
  if (d === 0 || !Number.isFinite(d)) return null;
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = 1;
  m[11] = 1 / d; // M_43
  return m;
}

/**
 * The three-axis perspective matrix of the slide "Projections sur trois axes":
 *   [M_P] = [1 0 0 0; 0 1 0 0; 0 0 1 0; 1/dx 1/dy 1/dz 0]
 * Lines along i, j, k meet at the vanishing points (dx, 0, 0), (0, dy, 0), (0, 0, dz); a
 * distance of ±Infinity puts no vanishing point on that axis (its entry is exactly 0), so
 * perspective3(∞, ∞, d) equals perspective(d). With all three infinite the last row is zero
 * and every point projects to infinity (`project` returns null).
 * @param dx distance of the vanishing point on x (length unit, ≠ 0, may be ±Infinity)
 * @param dy distance of the vanishing point on y (length unit, ≠ 0, may be ±Infinity)
 * @param dz distance of the vanishing point on z (length unit, ≠ 0, may be ±Infinity)
 * @returns a new Mat4, or null when a distance is 0 or NaN
 */
export function perspective3(dx: number, dy: number, dz: number): Mat4 | null {
  const ds = [dx, dy, dz];
  if (ds.some((d) => d === 0 || Number.isNaN(d))) return null;
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = 1;
  // last row M_41, M_42, M_43; 1/−∞ would be −0, so infinities are mapped to +0 explicitly
  for (let j = 0; j < 3; j++) m[j * 4 + 3] = Number.isFinite(ds[j]!) ? 1 / ds[j]! : 0;
  return m;
}

/**
 * The parallel (orthographic) projection onto the plane z = 0 along k (slide "Projections":
 * centre of projection at infinity):
 *   [1 0 0 0; 0 1 0 0; 0 0 0 0; 0 0 0 1]
 * @returns a new Mat4 mapping (x, y, z) to (x, y, 0)
 */
export function parallel(): Mat4 {
  const m = new Float64Array(16);
  m[0] = m[5] = m[15] = 1;
  return m;
}

/**
 * A homogeneous matrix from its blocks (slide "Matrice Homogène et transformations
 * affines"):
 *   [M] = [R T; Pᵀ E] = [R11 R12 R13 T14; R21 R22 R23 T24; R31 R32 R33 T34; P41 P42 P43 E44]
 * R is the linear part (rotation, scaling…), T the translation, P the perspective row, E the
 * overall scale (1 for an affine transformation).
 * @param R 3×3 block, column-major: R_ij = R[(j-1)*3 + (i-1)]
 * @param T translation column (T14, T24, T34)
 * @param P perspective row (P41, P42, P43)
 * @param E the entry E44
 * @returns a new Mat4
 * @throws RangeError when R does not have 9 entries
 */
export function fromBlocks(R: Mat3, T: Vec3, P: Vec3, E: number): Mat4 {
  if (R.length !== 9) throw new RangeError(`fromBlocks: R must have 9 entries, has ${R.length}`);
  const m = new Float64Array(16);
  for (let j = 0; j < 3; j++) {
    for (let i = 0; i < 3; i++) m[j * 4 + i] = R[j * 3 + i]!;
    m[12 + j] = T[j]; // column 4, rows 1..3
    m[j * 4 + 3] = P[j]; // row 4, columns 1..3
  }
  m[15] = E;
  return m;
}

/**
 * The Cartesian point of a homogeneous one: (x, y, z, w) → (x/w, y/w, z/w) (slide
 * "Coordonnées homogènes").
 * @returns the point, or null when w = 0 (a point at infinity, i.e. a direction) or the
 *   quotient is not finite
 */
export function divideByW(h: Vec4): Vec3 | null {
  const [x, y, z, w] = h;
  if (w === 0) return null;
  const r: Vec3 = [x / w, y / w, z / w];
  return r.every(Number.isFinite) ? r : null;
}

/**
 * The image of a point under a projection matrix: M (x, y, z, 1)ᵀ, then the divide by w'
 * (slides "Matrice de projection", "Coordonnées homogènes"). project(perspective(d), P) is
 * (d·x/z, d·y/z, d).
 * @param m the projection (or any homogeneous) matrix
 * @param p the point (x, y, z)
 * @returns the projected point, or null when w' = 0 (e.g. z = 0 under `perspective`: a point
 *   in the plane of the centre has no image)
 */
export function project(m: Mat4, p: Vec3): Vec3 | null {
  return transformPoint(m, p);
}

/**
 * `project` in two steps, for the lesson: the homogeneous product M (x, y, z, 1)ᵀ, then
 * the divide by w'.
 * @returns {homogeneous, divided}; divided is null when w' = 0 (as `project`)
 */
export function projectSteps(m: Mat4, p: Vec3): ProjectionSteps {
  const homogeneous = transformHomogeneous(m, [p[0], p[1], p[2], 1]);
  return { homogeneous, divided: divideByW(homogeneous) };
}

/**
 * The vanishing point of the lines of direction u (slide "Projections sur trois axes"):
 * the image of their common point at infinity (uₓ, u_y, u_z, 0), i.e. the limit of
 * project(m, P + t·u) as t → ∞. Under perspective3(dx, dy, dz) the direction i vanishes at
 * (dx, 0, 0).
 * @param m the projection matrix
 * @param u the lines' direction (any length)
 * @returns the vanishing point, or null when the lines have none (w' = 0: they are parallel
 *   to the image plane, and stay parallel in the image)
 */
export function vanishingPoint(m: Mat4, u: Vec3): Vec3 | null {
  return divideByW(transformHomogeneous(m, [u[0], u[1], u[2], 0]));
}
