/**
 * 3×3 matrices, for the Jacobians of the deformations. Slides: "Modèles de Barr",
 * "Solution : Jacobien de la déformation", "Calcul de la normale au point déformé",
 * "Matrice des cofacteurs".
 *
 * Storage: Float64Array(9), COLUMN-MAJOR (the slide's M_ij, row i and column j 1-based, is
 * m[(j-1)*3 + (i-1)]), the layout of gl-matrix `mat3` and three.js `Matrix3.elements`.
 * Trap: `new Float64Array([...])` written row by row is the TRANSPOSE; use `fromRows3`.
 * Convention: column vectors, v' = M v. Every function returns a new value.
 */
import type { Mat3, Vec3 } from './types';

/** Rows as written on a slide: three rows of three numbers. */
export type Rows3 = readonly (readonly number[])[];

/** The identity matrix I₃. */
export function identity3(): Mat3 {
  const m = new Float64Array(9);
  m[0] = m[4] = m[8] = 1;
  return m;
}

/**
 * A matrix from its rows as a slide prints them: rows[i-1][j-1] = M_ij.
 * @throws RangeError when rows is not 3 rows of 3 numbers (a programming error).
 */
export function fromRows3(rows: Rows3): Mat3 {
  if (rows.length !== 3 || rows.some((r) => r.length !== 3)) {
    throw new RangeError('fromRows3 expects 3 rows of 3 numbers');
  }
  const m = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) m[j * 3 + i] = rows[i]![j]!;
  return m;
}

/** The rows of m as a slide prints them: toRows3(m)[i-1][j-1] = M_ij. */
export function toRows3(m: Mat3): number[][] {
  return [
    [m[0]!, m[3]!, m[6]!],
    [m[1]!, m[4]!, m[7]!],
    [m[2]!, m[5]!, m[8]!],
  ];
}

/** Product A·B, (AB)_ij = Σₖ A_ik B_kj (applied to a vector, B acts first). */
export function multiply3(a: Mat3, b: Mat3): Mat3 {
  const out = new Float64Array(9);
  for (let j = 0; j < 3; j++) {
    const b0 = b[j * 3]!, b1 = b[j * 3 + 1]!, b2 = b[j * 3 + 2]!;
    out[j * 3] = a[0]! * b0 + a[3]! * b1 + a[6]! * b2;
    out[j * 3 + 1] = a[1]! * b0 + a[4]! * b1 + a[7]! * b2;
    out[j * 3 + 2] = a[2]! * b0 + a[5]! * b1 + a[8]! * b2;
  }
  return out;
}

/** Transpose Mᵀ, (Mᵀ)_ij = M_ji (the slide writes it ᵗ[M]). */
export function transpose3(m: Mat3): Mat3 {
  return new Float64Array([m[0]!, m[3]!, m[6]!, m[1]!, m[4]!, m[7]!, m[2]!, m[5]!, m[8]!]);
}

/**
 * Determinant det(M) = M11(M22M33 − M23M32) − M12(M21M33 − M23M31) + M13(M21M32 − M22M31)
 * (slide "Remarques sur le calcul de déformation": det(J) = 1 means the volume is preserved).
 */
export function determinant3(m: Mat3): number {
  const m11 = m[0]!, m21 = m[1]!, m31 = m[2]!;
  const m12 = m[3]!, m22 = m[4]!, m32 = m[5]!;
  const m13 = m[6]!, m23 = m[7]!, m33 = m[8]!;
  return m11 * (m22 * m33 - m23 * m32) - m12 * (m21 * m33 - m23 * m31) + m13 * (m21 * m32 - m22 * m31);
}

/**
 * The cofactor matrix J̃ (slide "Matrice des cofacteurs"): J̃_ij = (−1)^(i+j) times the minor of
 * M without row i and column j. Its columns are cross products of M's columns,
 * J̃ = [c2∧c3 | c3∧c1 | c1∧c2], hence J̃ = det(M)·ᵗ[M⁻¹] whenever M is invertible, and J̃ stays
 * defined (and finite) when M is singular. It is the transpose of gl-matrix's `mat3.adjoint`.
 */
export function cofactor3(m: Mat3): Mat3 {
  const a0 = m[0]!, a1 = m[1]!, a2 = m[2]!; // column 1
  const b0 = m[3]!, b1 = m[4]!, b2 = m[5]!; // column 2
  const c0 = m[6]!, c1 = m[7]!, c2 = m[8]!; // column 3
  return new Float64Array([
    b1 * c2 - b2 * c1, b2 * c0 - b0 * c2, b0 * c1 - b1 * c0, // c2 ∧ c3
    c1 * a2 - c2 * a1, c2 * a0 - c0 * a2, c0 * a1 - c1 * a0, // c3 ∧ c1
    a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0, // c1 ∧ c2
  ]);
}

// |det M| / (‖c1‖‖c2‖‖c3‖) at or below this is rounding noise: M is treated as singular.
const SINGULAR_RATIO = 1e-13;

/**
 * Inverse M⁻¹ = ᵗJ̃ / det(M) (the transposed cofactor matrix over the determinant; the slide's
 * twist case writes [J⁻¹] = ᵗ[J̃] because det J = 1).
 * @returns null when M is singular. "Singular" is judged relative to M's size, not by det = 0
 *   alone, because an exactly singular matrix (two equal rows, say) usually gets a determinant of
 *   a few rounding errors: null when |det M| ≤ 1e-13·‖c1‖‖c2‖‖c3‖ (Hadamard's bound, the largest
 *   |det| columns of those lengths can have; a ratio that small means more than 13 of the 16
 *   digits of M⁻¹ would be noise), or when the inverse would not be finite.
 */
export function invert3(m: Mat3): Mat3 | null {
  const det = determinant3(m);
  const hadamard =
    Math.hypot(m[0]!, m[1]!, m[2]!) * Math.hypot(m[3]!, m[4]!, m[5]!) * Math.hypot(m[6]!, m[7]!, m[8]!);
  if (!(Math.abs(det) > SINGULAR_RATIO * hadamard) || !Number.isFinite(det)) return null;
  const cof = cofactor3(m);
  const inv = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) inv[j * 3 + i] = cof[i * 3 + j]! / det;
  for (let k = 0; k < 9; k++) if (!Number.isFinite(inv[k]!)) return null;
  return inv;
}

/** The vector M v, (Mv)_i = Σⱼ M_ij v_j (a direction: no translation in a 3×3). */
export function transformVec3(m: Mat3, v: Vec3): Vec3 {
  const [x, y, z] = v;
  return [
    m[0]! * x + m[3]! * y + m[6]! * z,
    m[1]! * x + m[4]! * y + m[7]! * z,
    m[2]! * x + m[5]! * y + m[8]! * z,
  ];
}
