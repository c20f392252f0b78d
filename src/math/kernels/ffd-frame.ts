/**
 * The box lattice's frame as the mesh kernels use it: the dual frame of (R, S, T) (the slide's
 * quotients "Calcul des paramètres 0 ≤ (r, s, t) ≤ 1" formed once per mesh), the inside test with
 * its tolerance, the affine short cut, and the argument checks the mesh functions share.
 *
 * Trap: `fillDual` and `insideParameter` are what ../ffd.ts's `localCoords` and `deformPoint` use
 * too, so that a vertex gets bit for bit the same (r, s, t) in the slide's form and in the kernels:
 * change them here and both move together. No module-level mutable state (the constants below are
 * numbers).
 */
import type { Lattice } from './lattices';
import { writeUnit as writeUnit_ } from './normals';

const writeUnit = writeUnit_;

// A point counts as inside the box when its (r, s, t) are within this of [0, 1] (and are then
// clamped): rounding on a face (r = 1 + 2e-16 for a vertex exactly on it) must not decide whether a
// mesh's boundary vertex is deformed or left behind.
export const INSIDE_TOLERANCE = 1e-9;
// Axes are coplanar when |R·(S∧T)| ≤ this·‖R‖‖S‖‖T‖ (the volume of the box relative to its edges).
const COPLANAR_RATIO = 1e-12;
// A lattice is treated as affine when every P_ijk is within this (relative to the lattice's size)
// of the affine grid through its corners; since Bernstein weights are ≥ 0 and sum to 1, the error of
// the affine shortcut is at most that distance, far below Float32 precision.
const AFFINE_RATIO = 1e-12;

export function checkDegree(name: string, d: number): void {
  if (!Number.isInteger(d) || d < 1) throw new RangeError(`${name} must be an integer ≥ 1, got ${d}`);
}

/** Throws unless the lattice's degrees are integers ≥ 1 and its points hold (l+1)(m+1)(n+1) nodes. */
export function checkLattice(lattice: Lattice): void {
  const { l, m, n } = lattice;
  checkDegree('l', l);
  checkDegree('m', m);
  checkDegree('n', n);
  if (lattice.points.length !== (l + 1) * (m + 1) * (n + 1) * 3) {
    throw new RangeError('lattice.points does not hold (l+1)(m+1)(n+1) control points');
  }
}

/** The binomial coefficient n! / (i!(n − i)!), exact in doubles for the degrees lattices use. */
export function binomial(n: number, i: number): number {
  let c = 1;
  for (let q = 1; q <= i; q++) c = (c * (n - i + q)) / q;
  return c;
}

/**
 * The dual frame of (R, S, T): the rows (S∧T)/(R·(S∧T)), (R∧T)/(S·(R∧T)), (R∧S)/(T·(R∧S)) of the
 * slide's formulas, so that r = dual₀·(X − X0) and so on. Writes them into `dual` (9 numbers).
 * @returns false when the axes are coplanar.
 */
export function fillDual(lattice: Lattice, dual: Float64Array): boolean {
  const { R, S, T } = lattice;
  const Rx = R[0], Ry = R[1], Rz = R[2], Sx = S[0], Sy = S[1], Sz = S[2], Tx = T[0], Ty = T[1], Tz = T[2];
  // S∧T, R∧T, R∧S written out: this runs once per mesh pass, which allocates nothing
  const STx = Sy * Tz - Sz * Ty, STy = Sz * Tx - Sx * Tz, STz = Sx * Ty - Sy * Tx;
  const RTx = Ry * Tz - Rz * Ty, RTy = Rz * Tx - Rx * Tz, RTz = Rx * Ty - Ry * Tx;
  const RSx = Ry * Sz - Rz * Sy, RSy = Rz * Sx - Rx * Sz, RSz = Rx * Sy - Ry * Sx;
  const dr = Rx * STx + Ry * STy + Rz * STz; // R·(S∧T), the box's signed volume
  const scale = Math.hypot(Rx, Ry, Rz) * Math.hypot(Sx, Sy, Sz) * Math.hypot(Tx, Ty, Tz);
  if (!(Math.abs(dr) > COPLANAR_RATIO * scale) || !Number.isFinite(dr)) return false;
  const ds = Sx * RTx + Sy * RTy + Sz * RTz; // S·(R∧T) = −R·(S∧T)
  const dt = Tx * RSx + Ty * RSy + Tz * RSz; // T·(R∧S) = R·(S∧T)
  dual[0] = STx / dr;
  dual[1] = STy / dr;
  dual[2] = STz / dr;
  dual[3] = RTx / ds;
  dual[4] = RTy / ds;
  dual[5] = RTz / ds;
  dual[6] = RSx / dt;
  dual[7] = RSy / dt;
  dual[8] = RSz / dt;
  return true;
}

/** Whether R, S, T are coplanar as fillDual decides it (fillDual would return false), without its array. */
export function coplanarAxes(lattice: Lattice): boolean {
  const { R, S, T } = lattice;
  const dr = R[0] * (S[1] * T[2] - S[2] * T[1]) + R[1] * (S[2] * T[0] - S[0] * T[2]) + R[2] * (S[0] * T[1] - S[1] * T[0]);
  const scale = Math.hypot(R[0], R[1], R[2]) * Math.hypot(S[0], S[1], S[2]) * Math.hypot(T[0], T[1], T[2]);
  return !(Math.abs(dr) > COPLANAR_RATIO * scale) || !Number.isFinite(dr);
}

/**
 * affineGrid(lattice, ·) && isRestState(lattice, ·) (the identity: deformPositions' copy) with the
 * affine grid in locals: no array for the call that a lesson with an undeformed lattice makes on
 * every update. The same tests, the same numbers.
 */
export function isRestLattice(lattice: Lattice): boolean {
  const { l, m, n, points: P, origin: o, R, S, T } = lattice;
  const il = l * (m + 1) * (n + 1) * 3, jm = m * (n + 1) * 3, kn = n * 3;
  const A0 = P[0]!, A1 = P[1]!, A2 = P[2]!;
  const a0 = P[il]! - A0, a1 = P[il + 1]! - A1, a2 = P[il + 2]! - A2;
  const b0 = P[jm]! - A0, b1 = P[jm + 1]! - A1, b2 = P[jm + 2]! - A2;
  const c0 = P[kn]! - A0, c1 = P[kn + 1]! - A1, c2 = P[kn + 2]! - A2;
  let rest = 0;
  for (let c = 0; c < 3; c++) rest = Math.max(rest, Math.abs(o[c]!), Math.abs(R[c]!), Math.abs(S[c]!), Math.abs(T[c]!));
  const tolRest = AFFINE_RATIO * rest;
  const far = (x: number, y: number) => !(Math.abs(x - y) <= tolRest);
  if (far(A0, o[0]) || far(A1, o[1]) || far(A2, o[2]) || far(a0, R[0]) || far(a1, R[1]) || far(a2, R[2])) return false;
  if (far(b0, S[0]) || far(b1, S[1]) || far(b2, S[2]) || far(c0, T[0]) || far(c1, T[1]) || far(c2, T[2])) return false;
  const size = Math.max(Math.abs(A0), Math.abs(a0), Math.abs(b0), Math.abs(c0), Math.abs(A1), Math.abs(a1), Math.abs(b1), Math.abs(c1),
    Math.abs(A2), Math.abs(a2), Math.abs(b2), Math.abs(c2));
  const tol = AFFINE_RATIO * size;
  let p = 0;
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++, p += 3) {
        if (!(Math.abs(P[p]! - (A0 + (i / l) * a0 + (j / m) * b0 + (k / n) * c0)) <= tol)) return false;
        if (!(Math.abs(P[p + 1]! - (A1 + (i / l) * a1 + (j / m) * b1 + (k / n) * c1)) <= tol)) return false;
        if (!(Math.abs(P[p + 2]! - (A2 + (i / l) * a2 + (j / m) * b2 + (k / n) * c2)) <= tol)) return false;
      }
    }
  }
  return true;
}

/** 1/det(D) = R·(S∧T), D the gradients of r, s, t: D̃ n = (R·n, S·n, T·n)/det(D)… times this. */
export function boxVolumeInverse(lattice: Lattice): number {
  const { R, S, T } = lattice;
  return 1 / (R[0] * (S[1] * T[2] - S[2] * T[1]) + R[1] * (S[2] * T[0] - S[0] * T[2]) + R[2] * (S[0] * T[1] - S[1] * T[0]));
}

/** Clamps u to [0, 1] when it is inside up to INSIDE_TOLERANCE; NaN when it is outside. */
export function insideParameter(u: number): number {
  if (u >= 0 && u <= 1) return u;
  if (u >= -INSIDE_TOLERANCE && u < 0) return 0;
  if (u > 1 && u <= 1 + INSIDE_TOLERANCE) return 1;
  return NaN;
}

/**
 * Whether the control points form an affine grid P_ijk = A + (i/l)a + (j/m)b + (k/n)c (A = P_000,
 * a = P_l00 − A, b = P_0m0 − A, c = P_00n − A), up to AFFINE_RATIO of the lattice's size. Then, by
 * the linear precision of Bernstein polynomials (Σᵢ B_{l,i}(r)·i/l = r), X_def = A + r a + s b + t c.
 * Writes A, a, b, c into `affine` (12 numbers).
 */
export function affineGrid(lattice: Lattice, affine: Float64Array): boolean {
  const { l, m, n, points: P } = lattice;
  const il = ((l * (m + 1)) * (n + 1)) * 3, jm = (m * (n + 1)) * 3, kn = n * 3;
  let size = 0;
  for (let c = 0; c < 3; c++) {
    const A = P[c]!;
    affine[c] = A;
    affine[3 + c] = P[il + c]! - A;
    affine[6 + c] = P[jm + c]! - A;
    affine[9 + c] = P[kn + c]! - A;
    size = Math.max(size, Math.abs(A), Math.abs(affine[3 + c]!), Math.abs(affine[6 + c]!), Math.abs(affine[9 + c]!));
  }
  const tol = AFFINE_RATIO * size;
  let p = 0;
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        for (let c = 0; c < 3; c++) {
          const expected = affine[c]! + (i / l) * affine[3 + c]! + (j / m) * affine[6 + c]! + (k / n) * affine[9 + c]!;
          if (!(Math.abs(P[p++]! - expected) <= tol)) return false;
        }
      }
    }
  }
  return true;
}

/** Whether the affine grid (A; a, b, c) is the lattice's rest state (X0; R, S, T): the identity map. */
export function isRestState(lattice: Lattice, affine: Float64Array): boolean {
  const { origin, R, S, T } = lattice;
  let size = 0;
  for (let c = 0; c < 3; c++) size = Math.max(size, Math.abs(origin[c]!), Math.abs(R[c]!), Math.abs(S[c]!), Math.abs(T[c]!));
  const tol = AFFINE_RATIO * size;
  for (let c = 0; c < 3; c++) {
    if (!(Math.abs(affine[c]! - origin[c]!) <= tol)) return false;
    if (!(Math.abs(affine[3 + c]! - R[c]!) <= tol)) return false;
    if (!(Math.abs(affine[6 + c]! - S[c]!) <= tol)) return false;
    if (!(Math.abs(affine[9 + c]! - T[c]!) <= tol)) return false;
  }
  return true;
}


export function checkMesh(src: Float32Array, out: Float32Array): void {
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  if (out.length < src.length) throw new RangeError('out must be at least as long as src');
}

export function checkNormals(srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array): void {
  if (srcPositions.length % 3 !== 0) throw new RangeError('srcPositions must hold x, y, z per vertex (length a multiple of 3)');
  if (srcNormals.length < srcPositions.length) throw new RangeError('srcNormals needs one normal per vertex');
  if (outNormals.length < srcPositions.length) throw new RangeError('outNormals needs one normal per vertex');
}

/** Normals unchanged but normalised (the rest lattice, or coplanar axes), as the kernels write them. */
export function copyUnitNormals(srcP: Float32Array, srcN: Float32Array, outN: Float32Array): void {
  for (let v = 0; v < srcP.length; v += 3) writeUnit(outN, v, srcN[v]!, srcN[v + 1]!, srcN[v + 2]!);
}

/**
 * The flat offset of P_ijk in lattice.points: ((i·(m+1) + j)·(n+1) + k)·3.
 * @throws RangeError when i, j, k are not integers in 0..l, 0..m, 0..n.
 */
export function controlPointOffset(lattice: Lattice, i: number, j: number, k: number): number {
  const { l, m, n } = lattice;
  const ok = (v: number, max: number) => Number.isInteger(v) && v >= 0 && v <= max;
  if (!ok(i, l) || !ok(j, m) || !ok(k, n)) {
    throw new RangeError(`control point (${i}, ${j}, ${k}) is outside 0..${l} × 0..${m} × 0..${n}`);
  }
  return ((i * (m + 1) + j) * (n + 1) + k) * 3;
}
