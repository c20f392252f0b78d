/**
 * Quaternions. Slides "Quaternions : Définition", "Groupe algébrique", "Lois de compositions",
 * "Quaternions et rotations", "Enchaînement de rotations", "Conversion Quaternion/Matrice de
 * rotation", "Conversion Matrice de rotation/Quaternion", and the annex "Quaternions : Classe /
 * Tests".
 *
 * Storage: Quat = [q0, q1, q2, q3] = q0 + q1 i + q2 j + q3 k, SCALAR FIRST as on the slides.
 * Trap: gl-matrix and three.js store x, y, z, w (scalar LAST); convert with `toXYZW`/`fromXYZW`.
 * Product: Hamilton's, ij = k; rotations act as p' = q p q⁻¹ (column vectors, M P), so
 * mul(q2, q1) rotates by q1 first. Matrices are Mat4, column-major (M_ij is m[(j-1)*4 + (i-1)]).
 * Every function returns a new value; `mulInto` and `rotatePointUnitInto` are the allocation-free
 * twins of `mul` and `rotatePointUnit` (which is the fast twin of `rotatePoint` for unit
 * quaternions), for animation loops; the tests check each fast form against its readable one.
 */
import type { Mat4, Quat, Vec3 } from './types';

/** A quaternion in the x, y, z, w order of gl-matrix and three.js (scalar LAST). */
export type QuatXYZW = readonly [number, number, number, number];

/** Which of the slide's four cases `fromMatrix` took: the largest of Trace(M), M11, M22, M33. */
export type MatrixPivot = 'trace' | 'M11' | 'M22' | 'M33';

/** A complex number re + im·i (the annex's Python `complex`). */
export interface Complex {
  readonly re: number;
  readonly im: number;
}

/** The annex's pair (a, b) with q = a + b j, a = q0 + q1 i, b = q2 + q3 i. */
export interface ComplexPair {
  readonly a: Complex;
  readonly b: Complex;
}

const isFiniteQuat = (q: Quat): boolean =>
  Number.isFinite(q[0]) && Number.isFinite(q[1]) && Number.isFinite(q[2]) && Number.isFinite(q[3]);

/** The neutral element [1, (0, 0, 0)] (slide "Groupe algébrique": "Élément neutre"). */
export function identity(): Quat {
  return [1, 0, 0, 0];
}

/**
 * The pure quaternion of a point (slide "Quaternions et rotations": p = [0, p⃗]; the annex's
 * point_to_quaternion).
 * @param p a point or vector (world units)
 */
export function fromVector(p: Vec3): Quat {
  return [0, p[0], p[1], p[2]];
}

/** The vector part q⃗ = (q1, q2, q3) (the annex's get_point: p⃗' from p' = [0, p⃗']). */
export function vectorPart(q: Quat): Vec3 {
  return [q[1], q[2], q[3]];
}

/** Sum p + q = [p0 + q0, p⃗ + q⃗] (slide "Lois de compositions"). */
export function add(p: Quat, q: Quat): Quat {
  return [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]];
}

/** Difference p − q = [p0 − q0, p⃗ − q⃗] (the annex's __sub__). */
export function sub(p: Quat, q: Quat): Quat {
  return [p[0] - q[0], p[1] - q[1], p[2] - q[2], p[3] - q[3]];
}

/** Scalar multiple s·q = [s q0, s q⃗] (the annex's __rmul__). */
export function scale(q: Quat, s: number): Quat {
  return [q[0] * s, q[1] * s, q[2] * s, q[3] * s];
}

/** The 4D dot product p0q0 + p⃗·q⃗ (cos of the angle between unit quaternions, used by slerp). */
export function dot(p: Quat, q: Quat): number {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
}

/**
 * Hamilton product (slide "Lois de compositions"):
 * pq = [p0q0 − p⃗·q⃗, q0p⃗ + p0q⃗ + p⃗∧q⃗]. Not commutative: pq ≠ qp in general (the ∧ term flips).
 * @param p the left factor
 * @param q the right factor
 * @returns the quaternion pq (as a rotation: q first, then p)
 */
export function mul(p: Quat, q: Quat): Quat {
  const p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3];
  const q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  return [
    p0 * q0 - (p1 * q1 + p2 * q2 + p3 * q3), //   p0q0 − p⃗·q⃗
    q0 * p1 + p0 * q1 + (p2 * q3 - p3 * q2), //   q0p⃗ + p0q⃗ + p⃗∧q⃗, component i
    q0 * p2 + p0 * q2 + (p3 * q1 - p1 * q3), //                          component j
    q0 * p3 + p0 * q3 + (p1 * q2 - p2 * q1), //                          component k
  ];
}

/**
 * The Hamilton product pq written into `out` (no allocation), the same formula as `mul` (slide
 * "Lois de compositions": pq = [p0q0 − p⃗·q⃗, q0p⃗ + p0q⃗ + p⃗∧q⃗]) and tested against it; `out` may
 * alias p or q (every input is read before the first write). For animation loops: with `out` an
 * array or Float64Array kept across frames it allocates nothing, like three.js's
 * `multiplyQuaternions`, which writes into an existing Quaternion.
 * @param out receives pq as [q0, q1, q2, q3] (scalar first)
 * @returns out
 */
export function mulInto<T extends { [k: number]: number }>(out: T, p: ArrayLike<number>, q: ArrayLike<number>): T {
  const p0 = p[0]!, p1 = p[1]!, p2 = p[2]!, p3 = p[3]!;
  const q0 = q[0]!, q1 = q[1]!, q2 = q[2]!, q3 = q[3]!;
  out[0] = p0 * q0 - (p1 * q1 + p2 * q2 + p3 * q3);
  out[1] = q0 * p1 + p0 * q1 + (p2 * q3 - p3 * q2);
  out[2] = q0 * p2 + p0 * q2 + (p3 * q1 - p1 * q3);
  out[3] = q0 * p3 + p0 * q3 + (p1 * q2 - p2 * q1);
  return out;
}

/** Conjugate q̄ = [q0, −q⃗] (slide "Groupe algébrique"). */
export function conjugate(q: Quat): Quat {
  return [q[0], -q[1], -q[2], -q[3]];
}

/**
 * Modulus ‖q‖ = √(q q̄) = √(q0² + q1² + q2² + q3²) (slide "Groupe algébrique"), computed with
 * hypot so tiny or huge entries neither underflow nor overflow.
 */
export function norm(q: Quat): number {
  return Math.hypot(q[0], q[1], q[2], q[3]);
}

/**
 * Inverse q⁻¹ = q̄ / ‖q‖² (slide "Groupe algébrique"; q⁻¹ = q̄ when ‖q‖ = 1), so q q⁻¹ = [1, (0,0,0)].
 * Computed as (q̄/‖q‖)/‖q‖ so that ‖q‖² never underflows for small but representable q.
 * @returns null for the zero quaternion, a non-finite q, or a norm so small that 1/‖q‖²
 *   overflows (subnormal q)
 */
export function inverse(q: Quat): Quat | null {
  const n = norm(q);
  if (!(n > 0) || !Number.isFinite(n)) return null;
  const r: Quat = [q[0] / n / n, -q[1] / n / n, -q[2] / n / n, -q[3] / n / n];
  return isFiniteQuat(r) ? r : null;
}

/**
 * Right division p / q = p q⁻¹ = p q̄ / ‖q‖², as the annex's class defines it ("Quaternions :
 * Classe", __div__: `self*(1./abs(other)**2*other.conjugate())`, i.e. self times q̄/‖q‖²).
 * Trap: the product does not commute, so p q⁻¹ and q⁻¹ p differ in general (they agree when
 * p⃗ ∧ q⃗ = 0); "p / q" on the slide is the first one. (p / q) q = p.
 * @param p the dividend
 * @param q the divisor
 * @returns p q⁻¹, or null when q has no inverse (q = 0; see `inverse`)
 */
export function divide(p: Quat, q: Quat): Quat | null {
  const qInv = inverse(q);
  return qInv === null ? null : mul(p, qInv);
}

/**
 * Integer power qⁿ = q q … q (n factors), the annex's __pow__ (`r=1; for i in range(n): r=r*self`),
 * with q⁰ = [1, (0, 0, 0)]. Powers of one quaternion commute with each other, so the order of the
 * factors does not matter; for a unit q = [cos(θ/2), sin(θ/2) u⃗], qⁿ rotates by nθ about u⃗.
 * A negative n gives (q⁻¹)^|n|, where the annex's loop, run zero times, returns 1 (its trap).
 * @param q the quaternion
 * @param n the exponent, an integer (any sign)
 * @returns qⁿ, or null when n < 0 and q has no inverse (q = 0)
 * @throws RangeError when n is not an integer
 */
export function power(q: Quat, n: number): Quat | null {
  if (!Number.isInteger(n)) throw new RangeError(`power: the exponent must be an integer, got ${n}`);
  const base = n < 0 ? inverse(q) : q;
  if (base === null) return null;
  let r = identity();
  for (let k = 0; k < Math.abs(n); k++) r = mul(r, base);
  return r;
}

/**
 * Unit quaternion q / ‖q‖.
 * @returns null for the zero quaternion or a non-finite q
 */
export function normalize(q: Quat): Quat | null {
  const n = norm(q);
  if (!(n > 0) || !Number.isFinite(n)) return null;
  const r: Quat = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  return isFiniteQuat(r) ? r : null;
}

/**
 * Rotation quaternion (slide "Quaternions et rotations"): q = [cos(θ/2), sin(θ/2) q⃗] with the
 * axis normalised first, q⃗ = axis/‖axis‖. The slide's q⃗ must be a unit vector; we normalise
 * it so any non-zero axis works (the annex's (0, −√2/2, √2/2) is already unit).
 * @param axis the rotation axis (any non-zero length)
 * @param theta the angle θ in radians, counter-clockwise seen from the tip of the axis (right-hand rule)
 * @returns a unit quaternion, or null for a zero (or non-finite) axis
 */
export function fromAxisAngle(axis: Vec3, theta: number): Quat | null {
  const l = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(l > 0) || !Number.isFinite(l) || !Number.isFinite(theta)) return null;
  const s = Math.sin(theta / 2) / l;
  return [Math.cos(theta / 2), s * axis[0], s * axis[1], s * axis[2]];
}

/**
 * Axis and angle of the rotation q represents (the inverse of `fromAxisAngle`):
 * θ = 2 atan2(‖q⃗‖, q0) ∈ [0, 2π], axis = q⃗/‖q⃗‖, so fromAxisAngle(axis, θ) = q/‖q‖ exactly
 * (not only up to sign). q is normalised first.
 * The identity rotation (q⃗ = 0) has every axis; we return i = (1, 0, 0), as gl-matrix does,
 * with θ = 0 (q0 > 0) or 2π (q0 < 0).
 * @returns {axis (unit), theta (radians)}, or null for the zero quaternion or a non-finite q
 */
export function toAxisAngle(q: Quat): { axis: Vec3; theta: number } | null {
  const u = normalize(q);
  if (u === null) return null;
  const s = Math.hypot(u[1], u[2], u[3]);
  const theta = 2 * Math.atan2(s, u[0]);
  if (s === 0) return { axis: [1, 0, 0], theta };
  return { axis: [u[1] / s, u[2] / s, u[3] / s], theta };
}

/**
 * Rotation of a point (slide "Quaternions et rotations", "Résultat de la rotation"):
 * p' = q p q⁻¹ with p = [0, p⃗]; returns p⃗', the vector part. Written as the slide writes it
 * (two Hamilton products and an inverse), so it works for ANY non-zero q: the scale of q
 * cancels between q and q⁻¹. For unit q in a hot loop, see `rotatePointUnit`.
 * @param q the rotation (any non-zero quaternion)
 * @param p the point (world units)
 * @returns the rotated point, or null for the zero quaternion (no inverse) or a non-finite result
 */
export function rotatePoint(q: Quat, p: Vec3): Vec3 | null {
  const qInv = inverse(q);
  if (qInv === null) return null;
  const r = mul(mul(q, fromVector(p)), qInv);
  return Number.isFinite(r[1]) && Number.isFinite(r[2]) && Number.isFinite(r[3]) ? vectorPart(r) : null;
}

/**
 * Fast rotation of a point by a UNIT quaternion q = [w, v⃗], the expansion of q p q̄ used by
 * gl-matrix and three.js: p' = p + 2w (v⃗ ∧ p) + 2 v⃗ ∧ (v⃗ ∧ p).
 * It skips the inverse and the two full products of `rotatePoint` (which it equals for unit q;
 * tested against it). Not for non-unit q: it does not divide by ‖q‖² (use `rotatePoint`).
 * @param q a unit quaternion
 * @param p the point (world units)
 * @returns the rotated point
 */
export function rotatePointUnit(q: Quat, p: Vec3): Vec3 {
  const w = q[0], vx = q[1], vy = q[2], vz = q[3];
  const px = p[0], py = p[1], pz = p[2];
  // t = 2 v⃗ ∧ p
  const tx = 2 * (vy * pz - vz * py);
  const ty = 2 * (vz * px - vx * pz);
  const tz = 2 * (vx * py - vy * px);
  // p' = p + w t + v⃗ ∧ t
  return [px + w * tx + (vy * tz - vz * ty), py + w * ty + (vz * tx - vx * tz), pz + w * tz + (vx * ty - vy * tx)];
}

/**
 * `rotatePointUnit` written into `out` (no allocation): p' = p + 2w (v⃗ ∧ p) + 2 v⃗ ∧ (v⃗ ∧ p) for a
 * UNIT quaternion q = [w, v⃗], the expansion of the slide's q [0, p⃗] q̄ ("Quaternions et rotations",
 * "Résultat de la rotation"), as three.js's `applyQuaternion` and gl-matrix's `transformQuat`
 * compute it; tested against `rotatePointUnit` and `rotatePoint`. `out` may alias p.
 * @param out receives the rotated point (x, y, z)
 * @param q a unit quaternion, scalar first
 * @param p the point (world units)
 * @returns out
 */
export function rotatePointUnitInto<T extends { [k: number]: number }>(out: T, q: ArrayLike<number>, p: ArrayLike<number>): T {
  const w = q[0]!, vx = q[1]!, vy = q[2]!, vz = q[3]!;
  const px = p[0]!, py = p[1]!, pz = p[2]!;
  const tx = 2 * (vy * pz - vz * py);
  const ty = 2 * (vz * px - vx * pz);
  const tz = 2 * (vx * py - vy * px);
  out[0] = px + w * tx + (vy * tz - vz * ty);
  out[1] = py + w * ty + (vz * tx - vx * tz);
  out[2] = pz + w * tz + (vx * ty - vy * tx);
  return out;
}

/**
 * The matrix of q in the slide's GENERAL form (slide "Conversion Quaternion/Matrice de rotation"):
 *   M11 = q0² + q1² − q2² − q3²   M12 = 2q1q2 − 2q0q3           M13 = 2q1q3 + 2q0q2
 *   M21 = 2q1q2 + 2q0q3           M22 = q0² − q1² + q2² − q3²   M23 = 2q2q3 − 2q0q1
 *   M31 = 2q1q3 − 2q0q2           M32 = 2q2q3 + 2q0q1           M33 = q0² − q1² − q2² + q3²
 *   M44 = q0² + q1² + q2² + q3² = ‖q‖², the rest of row and column 4 zero.
 * For a unit q it is the rotation matrix; for any q its 3×3 block is ‖q‖²·R and M44 = ‖q‖², so
 * `transformPoint` (which divides by w) still applies the rotation R of q/‖q‖.
 * @returns a Mat4 (column-major)
 */
export function toMatrix(q: Quat): Mat4 {
  const q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  const m = new Float64Array(16);
  // m[(j-1)*4 + (i-1)] = M_ij
  m[0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3; // M11
  m[1] = 2 * q1 * q2 + 2 * q0 * q3; // M21
  m[2] = 2 * q1 * q3 - 2 * q0 * q2; // M31
  m[4] = 2 * q1 * q2 - 2 * q0 * q3; // M12
  m[5] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3; // M22
  m[6] = 2 * q2 * q3 + 2 * q0 * q1; // M32
  m[8] = 2 * q1 * q3 + 2 * q0 * q2; // M13
  m[9] = 2 * q2 * q3 - 2 * q0 * q1; // M23
  m[10] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3; // M33
  m[15] = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3; // M44
  return m;
}

/**
 * The quaternion of a rotation matrix, by the slide's four cases (slide "Conversion Matrice de
 * rotation/Quaternion"), Trace(M) = M11 + M22 + M33, pivot = max(Trace(M), M11, M22, M33), ties
 * resolved in that order (Trace first):
 * - Trace: q0 = ½√(Trace + 1), q1 = (M32 − M23)/4q0, q2 = (M13 − M31)/4q0, q3 = (M21 − M12)/4q0;
 * - M11:   q1 = ½√(2M11 − Trace + 1), q0 = (M32 − M23)/4q1, q2 = (M21 + M12)/4q1, q3 = (M13 + M31)/4q1;
 * - M22:   q2 = ½√(2M22 − Trace + 1), q0 = (M13 − M31)/4q2, q1 = (M21 + M12)/4q2, q3 = (M32 + M23)/4q2;
 * - M33:   q3 = ½√(2M33 − Trace + 1), q0 = (M21 − M12)/4q3, q1 = (M13 + M31)/4q3, q2 = (M32 + M23)/4q3.
 * Only the 3×3 block is read (the slide's M44 = 1). The pivot's square root is always of a
 * number ≥ 1 (the largest of the four makes it so), so no case divides by zero.
 * For a rotation matrix the result is a unit quaternion equal to the original q up to sign
 * (q and −q give the same matrix: the double cover), with its pivot component positive.
 * A matrix that is not a rotation still gives a number (the formulas do not check); detect
 * non-rotations with `isRotationMatrix`. For toMatrix(q) with ‖q‖ ≠ 1, normalise q first
 * (that block is ‖q‖²R).
 * @param m a 4×4 matrix (column-major) whose 3×3 block is a rotation
 * @returns {q, pivot}, or null when m has a non-finite entry (or the result overflows)
 */
export function fromMatrix(m: Mat4): { q: Quat; pivot: MatrixPivot } | null {
  for (let k = 0; k < 16; k++) if (!Number.isFinite(m[k]!)) return null;
  const M11 = m[0]!, M21 = m[1]!, M31 = m[2]!;
  const M12 = m[4]!, M22 = m[5]!, M32 = m[6]!;
  const M13 = m[8]!, M23 = m[9]!, M33 = m[10]!;
  const trace = M11 + M22 + M33;
  let pivot: MatrixPivot = 'trace';
  let largest = trace;
  // strict > so that a tie keeps the earlier case, in the slide's order Trace, M11, M22, M33
  if (M11 > largest) {
    pivot = 'M11';
    largest = M11;
  }
  if (M22 > largest) {
    pivot = 'M22';
    largest = M22;
  }
  if (M33 > largest) pivot = 'M33';
  let q: Quat;
  if (pivot === 'trace') {
    const q0 = 0.5 * Math.sqrt(trace + 1);
    q = [q0, (M32 - M23) / (4 * q0), (M13 - M31) / (4 * q0), (M21 - M12) / (4 * q0)];
  } else if (pivot === 'M11') {
    const q1 = 0.5 * Math.sqrt(2 * M11 - trace + 1);
    q = [(M32 - M23) / (4 * q1), q1, (M21 + M12) / (4 * q1), (M13 + M31) / (4 * q1)];
  } else if (pivot === 'M22') {
    const q2 = 0.5 * Math.sqrt(2 * M22 - trace + 1);
    q = [(M13 - M31) / (4 * q2), (M21 + M12) / (4 * q2), q2, (M32 + M23) / (4 * q2)];
  } else {
    const q3 = 0.5 * Math.sqrt(2 * M33 - trace + 1);
    q = [(M21 - M12) / (4 * q3), (M13 + M31) / (4 * q3), (M32 + M23) / (4 * q3), q3];
  }
  return isFiniteQuat(q) ? { q, pivot } : null;
}

/**
 * Whether m is a homogeneous rotation matrix: its 3×3 block R is orthonormal (RᵀR = I) with
 * det R = +1 (no mirror), the rest of row and column 4 is zero and M44 = 1, each within tol.
 * The lesson uses it to say when `fromMatrix`'s answer means nothing.
 * @param m a 4×4 matrix (column-major)
 * @param tol absolute tolerance on each checked entry of RᵀR − I, on det R − 1 and on row/column 4
 *   (default 1e-9)
 */
export function isRotationMatrix(m: Mat4, tol = 1e-9): boolean {
  for (let k = 0; k < 16; k++) if (!Number.isFinite(m[k]!)) return false;
  const col = (j: number): Vec3 => [m[j * 4]!, m[j * 4 + 1]!, m[j * 4 + 2]!];
  const c = [col(0), col(1), col(2)];
  for (let a = 0; a < 3; a++) {
    for (let b = a; b < 3; b++) {
      const d = c[a]![0] * c[b]![0] + c[a]![1] * c[b]![1] + c[a]![2] * c[b]![2];
      if (!(Math.abs(d - (a === b ? 1 : 0)) <= tol)) return false;
    }
  }
  const [x, y, z] = c as [Vec3, Vec3, Vec3];
  const det = x[0] * (y[1] * z[2] - y[2] * z[1]) - y[0] * (x[1] * z[2] - x[2] * z[1]) + z[0] * (x[1] * y[2] - x[2] * y[1]);
  if (!(Math.abs(det - 1) <= tol)) return false;
  const border = [m[3]!, m[7]!, m[11]!, m[12]!, m[13]!, m[14]!, m[15]! - 1];
  return border.every((e) => Math.abs(e) <= tol);
}

/**
 * Successive rotations about the pitch, yaw and roll axes (slide "Enchaînement de rotations"):
 * q = q_pitch q_yaw q_roll, as the slide writes it, in the z-up world:
 * roll about x (i), pitch about y (j), yaw about z (k), each q_axis = [cos(a/2), sin(a/2)·axis].
 * Applied to a point, roll acts first, then yaw, then pitch (about the fixed world axes).
 * @param pitch angle about j (radians)
 * @param yaw angle about k (radians)
 * @param roll angle about i (radians)
 * @returns a unit quaternion
 */
export function fromPitchYawRoll(pitch: number, yaw: number, roll: number): Quat {
  const qPitch: Quat = [Math.cos(pitch / 2), 0, Math.sin(pitch / 2), 0];
  const qYaw: Quat = [Math.cos(yaw / 2), 0, 0, Math.sin(yaw / 2)];
  const qRoll: Quat = [Math.cos(roll / 2), Math.sin(roll / 2), 0, 0];
  return mul(mul(qPitch, qYaw), qRoll);
}

/** ‖â + b̂‖ at or below this (a few rounding errors) means b̂ = −â: antipodal, no single arc. */
const ANTIPODAL_TOLERANCE = 1e-14;

/**
 * Spherical linear interpolation along the great arc of the unit sphere S³ from a to b AS GIVEN:
 * slerp(a, b, t) = [sin((1 − t)Ω) a + sin(tΩ) b] / sin Ω, with Ω ∈ [0, π] the angle between a
 * and b (cos Ω = a·b). There is no hemisphere flip: when a·b < 0 this is the long way round (a
 * rotation through more than π), and slerp(a, −b, t) is the short way (what gl-matrix and
 * three.js always take). a and b are normalised first.
 * Computed in the equivalent form cos(tΩ) a + sin(tΩ) w, where w = (b − (a·b) a)/‖…‖ is the unit
 * direction of b orthogonal to a and Ω = atan2(‖b − (a·b) a‖, a·b): accurate at every angle,
 * and exactly b at t = 1 up to rounding.
 * @param a the start (t = 0)
 * @param b the end (t = 1), any non-zero length
 * @param t the parameter (0..1 interpolates; outside extrapolates along the same circle)
 * @returns a unit quaternion, or null when a or b is zero or non-finite, t is not finite, or
 *   b̂ = −â (antipodal, ‖â + b̂‖ ≤ 1e-14: every great circle joins them, the path is undefined).
 *   When Ω < 1e-9 (a ≈ b) it falls back to the normalised linear interpolation, which agrees
 *   with the arc to rounding there and avoids dividing by a vanishing ‖b − (a·b) a‖.
 */
export function slerp(a: Quat, b: Quat, t: number): Quat | null {
  const ua = normalize(a);
  const ub = normalize(b);
  if (ua === null || ub === null || !Number.isFinite(t)) return null;
  if (norm(add(ua, ub)) <= ANTIPODAL_TOLERANCE) return null;
  const c = dot(ua, ub);
  const perp = sub(ub, scale(ua, c)); // b's component orthogonal to a, of length sin Ω
  const sinOmega = norm(perp);
  const omega = Math.atan2(sinOmega, c);
  if (omega < 1e-9) return normalize(add(scale(ua, 1 - t), scale(ub, t)));
  const r = add(scale(ua, Math.cos(t * omega)), scale(perp, Math.sin(t * omega) / sinOmega));
  return isFiniteQuat(r) ? r : null;
}

/** [q0, q1, q2, q3] -> [x, y, z, w] = [q1, q2, q3, q0], the order of gl-matrix and three.js. */
export function toXYZW(q: Quat): QuatXYZW {
  return [q[1], q[2], q[3], q[0]];
}

/** [x, y, z, w] (gl-matrix, three.js `toArray()`) -> [q0, q1, q2, q3] = [w, x, y, z]. */
export function fromXYZW(v: ArrayLike<number>): Quat {
  return [v[3]!, v[0]!, v[1]!, v[2]!];
}

// The annex's complex helpers, on (re, im) pairs.
const cMul = (z: Complex, w: Complex): Complex => ({ re: z.re * w.re - z.im * w.im, im: z.re * w.im + z.im * w.re });
const cAdd = (z: Complex, w: Complex): Complex => ({ re: z.re + w.re, im: z.im + w.im });
const cSub = (z: Complex, w: Complex): Complex => ({ re: z.re - w.re, im: z.im - w.im });
const cConj = (z: Complex): Complex => ({ re: z.re, im: -z.im });

/** The annex's pair: q = a + b j with a = q0 + q1 i, b = q2 + q3 i (since i j = k). */
export function toComplexPair(q: Quat): ComplexPair {
  return { a: { re: q[0], im: q[1] }, b: { re: q[2], im: q[3] } };
}

/** The quaternion [a.re, a.im, b.re, b.im] of the annex's pair (a, b). */
export function fromComplexPair(pair: ComplexPair): Quat {
  return [pair.a.re, pair.a.im, pair.b.re, pair.b.im];
}

/**
 * The product as the annex's Python class computes it ("Quaternions : Classe", __mul__), on
 * pairs of complex numbers: with p = (a, b), q = (a', b'),
 *   c = a a' − b conj(b'),   d = a b' + b conj(a'),   pq = (c, d).
 * Why it works: j z = conj(z) j for a complex z = x + y i, and j² = −1. Equals `mul`.
 * @returns the Hamilton product pq
 */
export function complexPairMul(p: Quat, q: Quat): Quat {
  const { a, b } = toComplexPair(p);
  const { a: a2, b: b2 } = toComplexPair(q);
  const c = cSub(cMul(a, a2), cMul(b, cConj(b2)));
  const d = cAdd(cMul(a, b2), cMul(b, cConj(a2)));
  return fromComplexPair({ a: c, b: d });
}
