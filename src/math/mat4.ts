/**
 * 4×4 homogeneous matrices. Slides: "Matrices homogènes", "Coordonnées homogènes",
 * "Transposés de vecteurs et produit matriciel".
 *
 * Storage: Float64Array(16), COLUMN-MAJOR (the slide's M_ij is m[(j-1)*4 + (i-1)]).
 * Convention: column vectors, P' = M P; P' = Mn … M1 P applies M1 first.
 * Every function returns a new matrix; `multiplyInto` is the allocation-free twin of
 * `multiply` for hot loops and benchmarks (tested against it).
 */
import type { Mat4, Vec3, Vec4 } from './types';

/** Rows as written on a slide: four rows of four numbers. */
export type Rows4 = readonly (readonly number[])[];

/** The identity matrix I₄ (the neutral element of the product). */
export function identity(): Mat4 {
  const m = new Float64Array(16);
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

/**
 * A matrix from its rows as a slide prints them: rows[i-1][j-1] = M_ij.
 * @throws when rows is not 4 rows of 4 numbers (a programming error, not a degeneracy).
 */
export function fromRows(rows: Rows4): Mat4 {
  if (rows.length !== 4 || rows.some((r) => r.length !== 4)) {
    throw new RangeError('fromRows expects 4 rows of 4 numbers');
  }
  const m = new Float64Array(16);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) m[j * 4 + i] = rows[i]![j]!;
  return m;
}

/** The rows of m as a slide prints them: toRows(m)[i-1][j-1] = M_ij. */
export function toRows(m: Mat4): number[][] {
  const rows: number[][] = [];
  for (let i = 0; i < 4; i++) rows.push([m[i]!, m[4 + i]!, m[8 + i]!, m[12 + i]!]);
  return rows;
}

/** The slide's entry M_ij, 1-based row i and column j: m[(j-1)*4 + (i-1)]. */
export function at(m: Mat4, i: number, j: number): number {
  if (!(i >= 1 && i <= 4 && j >= 1 && j <= 4 && Number.isInteger(i) && Number.isInteger(j))) {
    throw new RangeError(`at(m, ${i}, ${j}): i and j are 1..4`);
  }
  return m[(j - 1) * 4 + (i - 1)]!;
}

/**
 * Product out = A·B, (AB)_ij = Σₖ A_ik B_kj, written into `out` (which may alias a or b).
 * The allocation-free form of `multiply`, for hot loops.
 */
export function multiplyInto(out: Mat4, a: Mat4, b: Mat4): Mat4 {
  const a00 = a[0]!, a10 = a[1]!, a20 = a[2]!, a30 = a[3]!;
  const a01 = a[4]!, a11 = a[5]!, a21 = a[6]!, a31 = a[7]!;
  const a02 = a[8]!, a12 = a[9]!, a22 = a[10]!, a32 = a[11]!;
  const a03 = a[12]!, a13 = a[13]!, a23 = a[14]!, a33 = a[15]!;
  for (let j = 0; j < 4; j++) {
    // column j of B; read all four before writing so out may alias b
    const b0 = b[j * 4]!, b1 = b[j * 4 + 1]!, b2 = b[j * 4 + 2]!, b3 = b[j * 4 + 3]!;
    out[j * 4] = a00 * b0 + a01 * b1 + a02 * b2 + a03 * b3;
    out[j * 4 + 1] = a10 * b0 + a11 * b1 + a12 * b2 + a13 * b3;
    out[j * 4 + 2] = a20 * b0 + a21 * b1 + a22 * b2 + a23 * b3;
    out[j * 4 + 3] = a30 * b0 + a31 * b1 + a32 * b2 + a33 * b3;
  }
  return out;
}

/** Product A·B: (AB)_ij = Σₖ A_ik B_kj; applied to a point, B acts first. */
export function multiply(a: Mat4, b: Mat4): Mat4 {
  return multiplyInto(new Float64Array(16), a, b);
}

/**
 * The product of several matrices in the order a slide writes them:
 * product(Mu, Ru, Rz, T) = Mu·Ru·Rz·T (T acts first on a point). product() is I₄.
 */
export function product(...ms: Mat4[]): Mat4 {
  if (ms.length === 0) return identity();
  const out = Float64Array.from(ms[ms.length - 1]!);
  for (let k = ms.length - 2; k >= 0; k--) multiplyInto(out, ms[k]!, out);
  return out;
}

/** Transpose Mᵀ: (Mᵀ)_ij = M_ji, the matrix of the row-vector form P'ᵀ = Pᵀ Mᵀ. */
export function transpose(m: Mat4): Mat4 {
  const t = new Float64Array(16);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) t[j * 4 + i] = m[i * 4 + j]!;
  return t;
}

/** Determinant det(M), by cofactor expansion over 2×2 minors. */
export function determinant(m: Mat4): number {
  const [b00, b01, b02, b03, b04, b05, b06, b07, b08, b09, b10, b11] = minors(m);
  return b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
}

// The twelve 2×2 minors of the top and bottom row pairs that both det and the inverse use.
function minors(m: Mat4): number[] {
  const a00 = m[0]!, a01 = m[1]!, a02 = m[2]!, a03 = m[3]!;
  const a10 = m[4]!, a11 = m[5]!, a12 = m[6]!, a13 = m[7]!;
  const a20 = m[8]!, a21 = m[9]!, a22 = m[10]!, a23 = m[11]!;
  const a30 = m[12]!, a31 = m[13]!, a32 = m[14]!, a33 = m[15]!;
  return [
    a00 * a11 - a01 * a10, a00 * a12 - a02 * a10, a00 * a13 - a03 * a10,
    a01 * a12 - a02 * a11, a01 * a13 - a03 * a11, a02 * a13 - a03 * a12,
    a20 * a31 - a21 * a30, a20 * a32 - a22 * a30, a20 * a33 - a23 * a30,
    a21 * a32 - a22 * a31, a21 * a33 - a23 * a31, a22 * a33 - a23 * a32,
  ];
}

// ‖(a, b, c, d)‖: a sum of squares, unless a square over- or underflows (entries beyond about
// 1e±150), where Math.hypot, slower but exact in range, takes over.
function norm4(a: number, b: number, c: number, d: number): number {
  const s = a * a + b * b + c * c + d * d;
  return s > 1e-300 && s < 1e300 ? Math.sqrt(s) : Math.hypot(a, b, c, d);
}

// Hadamard's inequality: |det M| ≤ ∏‖column‖ and |det M| ≤ ∏‖row‖, with equality for
// orthogonal columns (rows). The smaller product, the scale against which det is judged.
function hadamardBound(m: Mat4): number {
  const columns = norm4(m[0]!, m[1]!, m[2]!, m[3]!) * norm4(m[4]!, m[5]!, m[6]!, m[7]!) *
    norm4(m[8]!, m[9]!, m[10]!, m[11]!) * norm4(m[12]!, m[13]!, m[14]!, m[15]!);
  const rows = norm4(m[0]!, m[4]!, m[8]!, m[12]!) * norm4(m[1]!, m[5]!, m[9]!, m[13]!) *
    norm4(m[2]!, m[6]!, m[10]!, m[14]!) * norm4(m[3]!, m[7]!, m[11]!, m[15]!);
  return Math.min(columns, rows);
}

/**
 * Inverse M⁻¹ = adj(M) / det(M) (the "transformation inverse" of the slides, in general).
 * @returns null when M is singular: det(M) is 0, or below 1e-12 of the Hadamard bound
 *   min(∏‖column‖, ∏‖row‖) (the rounding noise of a rank < 4 matrix), or the inverse is not
 *   finite.
 */
export function invert(m: Mat4): Mat4 | null {
  const a00 = m[0]!, a01 = m[1]!, a02 = m[2]!, a03 = m[3]!;
  const a10 = m[4]!, a11 = m[5]!, a12 = m[6]!, a13 = m[7]!;
  const a20 = m[8]!, a21 = m[9]!, a22 = m[10]!, a23 = m[11]!;
  const a30 = m[12]!, a31 = m[13]!, a32 = m[14]!, a33 = m[15]!;
  const [b00, b01, b02, b03, b04, b05, b06, b07, b08, b09, b10, b11] = minors(m) as [
    number, number, number, number, number, number, number, number, number, number, number, number,
  ];
  const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (det === 0 || !Number.isFinite(det)) return null;
  // A rank < 4 matrix rarely has det exactly 0 in floating point: det sums products of four
  // entries, so its rounding noise scales with them. |det| ≤ hadamardBound(m); below 1e-12 of
  // it, det is noise, not a value. (Should the bound itself over- or underflow, for entries of
  // wildly different magnitudes, det ≠ 0 alone decides, as before.)
  const bound = hadamardBound(m);
  if (bound > 0 && bound < Infinity && !(Math.abs(det) > 1e-12 * bound)) return null;
  const d = 1 / det;
  const out = new Float64Array(16); // entries written one by one: no intermediate array
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * d;
  out[1] = (a02 * b10 - a01 * b11 - a03 * b09) * d;
  out[2] = (a31 * b05 - a32 * b04 + a33 * b03) * d;
  out[3] = (a22 * b04 - a21 * b05 - a23 * b03) * d;
  out[4] = (a12 * b08 - a10 * b11 - a13 * b07) * d;
  out[5] = (a00 * b11 - a02 * b08 + a03 * b07) * d;
  out[6] = (a32 * b02 - a30 * b05 - a33 * b01) * d;
  out[7] = (a20 * b05 - a22 * b02 + a23 * b01) * d;
  out[8] = (a10 * b10 - a11 * b08 + a13 * b06) * d;
  out[9] = (a01 * b08 - a00 * b10 - a03 * b06) * d;
  out[10] = (a30 * b04 - a31 * b02 + a33 * b00) * d;
  out[11] = (a21 * b02 - a20 * b04 - a23 * b00) * d;
  out[12] = (a11 * b07 - a10 * b09 - a12 * b06) * d;
  out[13] = (a00 * b09 - a01 * b07 + a02 * b06) * d;
  out[14] = (a31 * b01 - a30 * b03 - a32 * b00) * d;
  out[15] = (a20 * b03 - a21 * b01 + a22 * b00) * d;
  for (let k = 0; k < 16; k++) if (!Number.isFinite(out[k]!)) return null;
  return out;
}

/**
 * Translation by (x, y, z): rows [1 0 0 x; 0 1 0 y; 0 0 1 z; 0 0 0 1]
 * (slide "Translation au point d'observation", [T]).
 */
export function translation(x: number, y: number, z: number): Mat4 {
  const m = identity();
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

/** Rotation by angle a (radians) about i: rows [1 0 0; 0 cos a −sin a; 0 sin a cos a]. */
export function rotationX(a: number): Mat4 {
  const c = Math.cos(a), s = Math.sin(a);
  return fromRows([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]);
}

/** Rotation by angle a (radians) about j: rows [cos a 0 sin a; 0 1 0; −sin a 0 cos a]. */
export function rotationY(a: number): Mat4 {
  const c = Math.cos(a), s = Math.sin(a);
  return fromRows([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]);
}

/**
 * Rotation by angle a (radians) about k: rows [cos a −sin a 0; sin a cos a 0; 0 0 1]
 * (slide "Rotation autour de l'axe k de WCS", [R_z]).
 */
export function rotationZ(a: number): Mat4 {
  const c = Math.cos(a), s = Math.sin(a);
  return fromRows([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
}

/** Scaling diag(eₓ, e_y, e_z, 1) (slide "Transformation d'échelle"). */
export function scaling(ex: number, ey: number, ez: number): Mat4 {
  const m = identity();
  m[0] = ex;
  m[5] = ey;
  m[10] = ez;
  return m;
}

/**
 * Homogeneous product v' = M v with v = (x, y, z, w) (slide "Coordonnées homogènes").
 */
export function transformHomogeneous(m: Mat4, v: Vec4): Vec4 {
  const [x, y, z, w] = v;
  return [
    m[0]! * x + m[4]! * y + m[8]! * z + m[12]! * w,
    m[1]! * x + m[5]! * y + m[9]! * z + m[13]! * w,
    m[2]! * x + m[6]! * y + m[10]! * z + m[14]! * w,
    m[3]! * x + m[7]! * y + m[11]! * z + m[15]! * w,
  ];
}

/**
 * The point P' = M P with P = (x, y, z, 1), brought back to 3D by dividing by w':
 * (x'/w', y'/w', z'/w').
 * @returns null when w' = 0 (a point sent to infinity) or the result is not finite.
 */
export function transformPoint(m: Mat4, p: Vec3): Vec3 | null {
  const [x, y, z, w] = transformHomogeneous(m, [p[0], p[1], p[2], 1]);
  if (w === 0) return null;
  const r: Vec3 = [x / w, y / w, z / w];
  return Number.isFinite(r[0]) && Number.isFinite(r[1]) && Number.isFinite(r[2]) ? r : null;
}
