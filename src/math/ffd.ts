/**
 * Free-form deformation (T. Sederberg and S. R. Parry, SIGGRAPH '86). Slides: "Modèles de
 * Sedberg/Parry", "FFD : Free Form Deformation", "Calcul des paramètres 0 ≤ (r, s, t) ≤ 1",
 * "Grille de points de contrôles", "Calcul de déformation".
 *
 * A lattice is a parallelepiped X = X0 + rR + sS + tT, 0 ≤ r, s, t ≤ 1, cut by (l + 1) planes along
 * R (index i), (m + 1) along S (index j) and (n + 1) along T (index k). Its control points P_ijk
 * are stored flat, three numbers each, with k varying fastest:
 *   lattice.points[((i·(m+1) + j)·(n+1) + k)·3 + c],  c = 0, 1, 2 for x, y, z.
 * A point inside the box moves to the triple Bernstein sum of the control points; a point outside
 * stays where it is. Every function returns new values, except the mesh hot paths
 * (`deformPositions`, `deformNormals`, `deformPositionsAndNormals`, `controlPointWeights`,
 * `applyControlPointDelta`, `controlPointNormalBasis`, `applyControlPointDeltaNormals`), which
 * write into caller-given Float32Arrays (x, y, z per vertex) and allocate nothing per vertex.
 * Normals follow the slides on Barr's Jacobian ("Calcul de la normale au point déformé"):
 * N = det(J)·ᵗ[J⁻¹]·n, the cofactor matrix of J = ∂X_def/∂X times n, normalised for shading.
 */
import type { Mat3, Vec3 } from './types';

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

// A point counts as inside the box when its (r, s, t) are within this of [0, 1] (and are then
// clamped): rounding on a face (r = 1 + 2e-16 for a vertex exactly on it) must not decide whether a
// mesh's boundary vertex is deformed or left behind.
const INSIDE_TOLERANCE = 1e-9;
// Axes are coplanar when |R·(S∧T)| ≤ this·‖R‖‖S‖‖T‖ (the volume of the box relative to its edges).
const COPLANAR_RATIO = 1e-12;
// A lattice is treated as affine when every P_ijk is within this (relative to the lattice's size)
// of the affine grid through its corners; since Bernstein weights are ≥ 0 and sum to 1, the error of
// the affine shortcut is at most that distance, far below Float32 precision.
const AFFINE_RATIO = 1e-12;

function checkDegree(name: string, d: number): void {
  if (!Number.isInteger(d) || d < 1) throw new RangeError(`${name} must be an integer ≥ 1, got ${d}`);
}

/** The binomial coefficient n! / (i!(n − i)!), exact in doubles for the degrees lattices use. */
function binomial(n: number, i: number): number {
  let c = 1;
  for (let q = 1; q <= i; q++) c = (c * (n - i + q)) / q;
  return c;
}

/**
 * The Bernstein polynomial (slide "Calcul de déformation"):
 * B_{n,i}(u) = n! / (i!(n − i)!) · uⁱ (1 − u)ⁿ⁻ⁱ.
 * @param n the degree, an integer ≥ 0.
 * @param i the index; 0 when i is outside 0..n.
 * @param u the parameter (any real; the lattice uses 0 ≤ u ≤ 1).
 * @returns B_{n,i}(u).
 * @throws RangeError when n or i is not an integer, or n < 0.
 */
export function bernstein(n: number, i: number, u: number): number {
  if (!Number.isInteger(n) || n < 0) throw new RangeError(`bernstein: the degree n must be an integer ≥ 0, got ${n}`);
  if (!Number.isInteger(i)) throw new RangeError(`bernstein: the index i must be an integer, got ${i}`);
  if (i < 0 || i > n) return 0;
  return binomial(n, i) * u ** i * (1 - u) ** (n - i);
}

/**
 * All n + 1 Bernstein weights B_{n,0}(u) … B_{n,n}(u), by the de Casteljau recurrence
 * B_{d,i} = (1 − u)·B_{d−1,i} + u·B_{d−1,i−1} (what the probe panel of the FFD lesson shows).
 * @param n the degree, an integer ≥ 0.
 * @param u the parameter.
 * @returns a new Float64Array of n + 1 weights (they sum to 1).
 * @throws RangeError when n is not an integer ≥ 0.
 */
export function bernsteinWeights(n: number, u: number): Float64Array {
  if (!Number.isInteger(n) || n < 0) throw new RangeError(`bernsteinWeights: n must be an integer ≥ 0, got ${n}`);
  const w = new Float64Array(n + 1);
  fillBernsteinWeights(w, n, u);
  return w;
}

/**
 * The allocation-free twin of `bernsteinWeights` for hot loops: w[i] = B_{n,i}(u) for i = 0..n.
 * @param w receives the weights (length ≥ n + 1; not checked, for speed).
 * @param n the degree (an integer ≥ 0; not checked).
 * @param u the parameter.
 */
export function fillBernsteinWeights(w: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  w[0] = 1;
  for (let d = 1; d <= n; d++) {
    w[d] = u * w[d - 1]!;
    for (let i = d - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
    w[0] = v * w[0]!;
  }
}

/**
 * The Bernstein weights and their derivatives at u, for the Jacobian (slide "Solution : Jacobien de
 * la déformation" applied to the slide's sum): w[i] = B_{n,i}(u) and
 * dw[i] = d/du B_{n,i}(u) = n·(B_{n−1,i−1}(u) − B_{n−1,i}(u)) (B_{n−1,−1} = B_{n−1,n} = 0), both
 * from one run of the de Casteljau recurrence (stopped at degree n − 1 for the derivative).
 * Allocation-free, for hot loops.
 * @param w receives B_{n,0..n}(u) (length ≥ n + 1; not checked); dw receives the derivatives.
 * @param n the degree, an integer ≥ 1 (not checked).
 * @param u the parameter.
 */
export function fillBernsteinWeightsAndDerivatives(w: Float64Array, dw: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  w[0] = 1;
  for (let d = 1; d < n; d++) {
    w[d] = u * w[d - 1]!;
    for (let i = d - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
    w[0] = v * w[0]!;
  }
  dw[0] = -n * w[0]!;
  for (let i = 1; i < n; i++) dw[i] = n * (w[i - 1]! - w[i]!);
  dw[n] = n * w[n - 1]!;
  w[n] = u * w[n - 1]!;
  for (let i = n - 1; i >= 1; i--) w[i] = v * w[i]! + u * w[i - 1]!;
  w[0] = v * w[0]!;
}

/**
 * The slide's triple sum and its three partial derivatives in one pass, for a net laid out as
 * F[((a·nb + b)·nk + k)·3 + c] (a slowest, k fastest) and the weights wa, wb, wk of its three
 * indices (dwa, dwb, dwk their derivatives): writes into res
 *   res[0..2] = Σ wa wb wk F,  res[3..5] = Σ dwa wb wk F,  res[6..8] = Σ wa dwb wk F,  res[9..11] = Σ wa wb dwk F,
 * summing a from a0 to na − 1 over F from its start. FFD passes (i, j, k) = (a, b, k) on
 * lattice.points; EFFD its folded net. The contraction goes k, then b, then a, so the partials
 * cost (na·nb·nk)·2 + (na·nb)·3 + na·4 multiply-adds per coordinate. Allocation-free.
 */
export function contractWithPartials(
  res: Float64Array, F: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  wk: Float64Array, dwk: Float64Array, nk: number,
): void {
  if (nk === 4) {
    contractWithPartialsCubicK(res, F, wa, dwa, a0, na, wb, dwb, nb, wk, dwk);
    return;
  }
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++) {
      let X2 = 0, Y2 = 0, Z2 = 0, X2k = 0, Y2k = 0, Z2k = 0;
      for (let k = 0; k < nk; k++, p += 3) {
        const w = wk[k]!, dw = dwk[k]!;
        const Px = F[p]!, Py = F[p + 1]!, Pz = F[p + 2]!;
        X2 += w * Px;
        Y2 += w * Py;
        Z2 += w * Pz;
        X2k += dw * Px;
        Y2k += dw * Py;
        Z2k += dw * Pz;
      }
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * X2k;
      Y1k += w * Y2k;
      Z1k += w * Z2k;
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

// contractWithPartials with the sum over k written out for 4 nodes (cubic in the fastest index,
// the usual 4×4×4 lattice and the lesson's EFFD lattice): the weights stay in registers.
function contractWithPartialsCubicK(
  res: Float64Array, F: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  wk: Float64Array, dwk: Float64Array,
): void {
  const w0 = wk[0]!, w1 = wk[1]!, w2 = wk[2]!, w3 = wk[3]!;
  const e0 = dwk[0]!, e1 = dwk[1]!, e2 = dwk[2]!, e3 = dwk[3]!;
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++, p += 12) {
      const Ax = F[p]!, Ay = F[p + 1]!, Az = F[p + 2]!, Bx = F[p + 3]!, By = F[p + 4]!, Bz = F[p + 5]!;
      const Cx = F[p + 6]!, Cy = F[p + 7]!, Cz = F[p + 8]!, Dx = F[p + 9]!, Dy = F[p + 10]!, Dz = F[p + 11]!;
      const X2 = w0 * Ax + w1 * Bx + w2 * Cx + w3 * Dx;
      const Y2 = w0 * Ay + w1 * By + w2 * Cy + w3 * Dy;
      const Z2 = w0 * Az + w1 * Bz + w2 * Cz + w3 * Dz;
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * (e0 * Ax + e1 * Bx + e2 * Cx + e3 * Dx);
      Y1k += w * (e0 * Ay + e1 * By + e2 * Cy + e3 * Dy);
      Z1k += w * (e0 * Az + e1 * Bz + e2 * Cz + e3 * Dz);
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

/**
 * For a net cubic in its fastest index (nk = 4), the power-basis form of every column: the cubic
 * Σₖ B_{3,k}(t) Pₖ = c₀ + c₁t + c₂t² + c₃t³ with c₀ = P₀, c₁ = 3(P₁ − P₀), c₂ = 3(P₂ − 2P₁ + P₀),
 * c₃ = P₃ − 3P₂ + 3P₁ − P₀, so that `contractWithPartialsCubicPower` evaluates the value and the
 * t-derivative by Horner's rule (5 multiply-adds per coordinate instead of 8). The differences are
 * of neighbouring control points, so the rounding stays at a few ulps of the net's size.
 * Writes `count` nodes (a multiple of 4) of F into C, same layout.
 */
export function cubicPowerBasis(C: Float64Array, F: Float64Array, count: number): void {
  for (let p = 0; p < count * 3; p += 12) {
    for (let c = 0; c < 3; c++) {
      const P0 = F[p + c]!, P1 = F[p + 3 + c]!, P2 = F[p + 6 + c]!, P3 = F[p + 9 + c]!;
      C[p + c] = P0;
      C[p + 3 + c] = 3 * (P1 - P0);
      C[p + 6 + c] = 3 * (P2 - 2 * P1 + P0);
      C[p + 9 + c] = P3 - 3 * P2 + 3 * P1 - P0;
    }
  }
}

/**
 * contractWithPartials for a net in the power basis of `cubicPowerBasis` (cubic in k): each
 * column's value c₀ + t(c₁ + t(c₂ + t c₃)) and t-derivative c₁ + t(2c₂ + 3t c₃) by Horner's rule,
 * then the same sums over b and a. Same outputs (res[0..11]) up to rounding. Allocation-free.
 */
export function contractWithPartialsCubicPower(
  res: Float64Array, C: Float64Array,
  wa: Float64Array, dwa: Float64Array, a0: number, na: number,
  wb: Float64Array, dwb: Float64Array, nb: number,
  t: number,
): void {
  const t3 = 3 * t;
  let X = 0, Y = 0, Z = 0, Xa = 0, Ya = 0, Za = 0, Xb = 0, Yb = 0, Zb = 0, Xk = 0, Yk = 0, Zk = 0;
  let p = 0;
  for (let a = a0; a < na; a++) {
    let X1 = 0, Y1 = 0, Z1 = 0, X1b = 0, Y1b = 0, Z1b = 0, X1k = 0, Y1k = 0, Z1k = 0;
    for (let b = 0; b < nb; b++, p += 12) {
      const c1x = C[p + 3]!, c1y = C[p + 4]!, c1z = C[p + 5]!;
      const c2x = C[p + 6]!, c2y = C[p + 7]!, c2z = C[p + 8]!;
      const c3x = C[p + 9]!, c3y = C[p + 10]!, c3z = C[p + 11]!;
      const X2 = C[p]! + t * (c1x + t * (c2x + t * c3x));
      const Y2 = C[p + 1]! + t * (c1y + t * (c2y + t * c3y));
      const Z2 = C[p + 2]! + t * (c1z + t * (c2z + t * c3z));
      const w = wb[b]!, dw = dwb[b]!;
      X1 += w * X2;
      Y1 += w * Y2;
      Z1 += w * Z2;
      X1b += dw * X2;
      Y1b += dw * Y2;
      Z1b += dw * Z2;
      X1k += w * (c1x + t * (2 * c2x + t3 * c3x));
      Y1k += w * (c1y + t * (2 * c2y + t3 * c3y));
      Z1k += w * (c1z + t * (2 * c2z + t3 * c3z));
    }
    const w = wa[a]!, dw = dwa[a]!;
    X += w * X1;
    Y += w * Y1;
    Z += w * Z1;
    Xa += dw * X1;
    Ya += dw * Y1;
    Za += dw * Z1;
    Xb += w * X1b;
    Yb += w * Y1b;
    Zb += w * Z1b;
    Xk += w * X1k;
    Yk += w * Y1k;
    Zk += w * Z1k;
  }
  res[0] = X;
  res[1] = Y;
  res[2] = Z;
  res[3] = Xa;
  res[4] = Ya;
  res[5] = Za;
  res[6] = Xb;
  res[7] = Yb;
  res[8] = Zb;
  res[9] = Xk;
  res[10] = Yk;
  res[11] = Zk;
}

/**
 * The normal N = J̃ n for a Jacobian J = M·D, M = [Xa Xb Xk] the partials of the sum in its three
 * parameters (columns, res[3..11] of contractWithPartials) and D the parameters' gradients (rows):
 * since the cofactor matrix is multiplicative, J̃ = M̃·D̃, and M̃'s columns are Xb∧Xk, Xk∧Xa, Xa∧Xb,
 * so N = m₀ (Xb∧Xk) + m₁ (Xk∧Xa) + m₂ (Xa∧Xb) with (m₀, m₁, m₂) = D̃ n, which the caller computes
 * (one form per lattice kind). Writes N/‖N‖ at out[v..v+2] (0, 0, 0 where N = 0: a fold of the
 * lattice, where the deformed surface has no normal).
 */
export function writeCofactorNormal(out: Float32Array, v: number, res: Float64Array, m0: number, m1: number, m2: number): void {
  const ax = res[3]!, ay = res[4]!, az = res[5]!;
  const bx = res[6]!, by = res[7]!, bz = res[8]!;
  const kx = res[9]!, ky = res[10]!, kz = res[11]!;
  const Nx = m0 * (by * kz - bz * ky) + m1 * (ky * az - kz * ay) + m2 * (ay * bz - az * by);
  const Ny = m0 * (bz * kx - bx * kz) + m1 * (kz * ax - kx * az) + m2 * (az * bx - ax * bz);
  const Nz = m0 * (bx * ky - by * kx) + m1 * (kx * ay - ky * ax) + m2 * (ax * by - ay * bx);
  writeUnit(out, v, Nx, Ny, Nz);
}

/** Writes (x, y, z)/‖(x, y, z)‖ at out[v..v+2], or 0, 0, 0 for the zero (or non-finite) vector. */
export function writeUnit(out: Float32Array, v: number, x: number, y: number, z: number): void {
  const len = Math.sqrt(x * x + y * y + z * z);
  if (len > 0 && len < Infinity) {
    const inv = 1 / len; // one division, not three (the result is stored in Float32 anyway)
    out[v] = x * inv;
    out[v + 1] = y * inv;
    out[v + 2] = z * inv;
  } else {
    out[v] = 0;
    out[v + 1] = 0;
    out[v + 2] = 0;
  }
}

/**
 * A lattice in its rest state (slide "Grille de points de contrôles"):
 * P_ijk = X0 + (i/l)R + (j/m)S + (k/n)T, 0 ≤ i ≤ l, 0 ≤ j ≤ m, 0 ≤ k ≤ n.
 * @param origin X0 (length units).
 * @param R the box edge along which r (and i) runs; S for s (j); T for t (k).
 * @param l the degree along R (l + 1 planes), an integer ≥ 1; m along S; n along T.
 * @returns a new Lattice (coplanar axes are allowed here; the functions that use them return null).
 * @throws RangeError when l, m or n is not an integer ≥ 1.
 */
export function createLattice(origin: Vec3, R: Vec3, S: Vec3, T: Vec3, l: number, m: number, n: number): Lattice {
  checkDegree('l', l);
  checkDegree('m', m);
  checkDegree('n', n);
  const points = new Float64Array((l + 1) * (m + 1) * (n + 1) * 3);
  let p = 0;
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        for (let c = 0; c < 3; c++) points[p++] = origin[c]! + (i / l) * R[c]! + (j / m) * S[c]! + (k / n) * T[c]!;
      }
    }
  }
  return { origin: [...origin], R: [...R], S: [...S], T: [...T], l, m, n, points };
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

/** The control point P_ijk. @throws RangeError for indices outside the lattice. */
export function controlPoint(lattice: Lattice, i: number, j: number, k: number): Vec3 {
  const o = controlPointOffset(lattice, i, j, k);
  const P = lattice.points;
  return [P[o]!, P[o + 1]!, P[o + 2]!];
}

/**
 * The same lattice with P_ijk moved to p (the learner drags one control point).
 * @returns a new Lattice; the given one is unchanged.
 * @throws RangeError for indices outside the lattice.
 */
export function setControlPoint(lattice: Lattice, i: number, j: number, k: number, p: Vec3): Lattice {
  const o = controlPointOffset(lattice, i, j, k);
  const points = Float64Array.from(lattice.points);
  points[o] = p[0];
  points[o + 1] = p[1];
  points[o + 2] = p[2];
  return { ...lattice, points };
}

// Per-lattice scratch: the Bernstein weights of one vertex, the dual frame and the affine grid. Kept on a WeakMap
// keyed by the lattice (so it dies with it) rather than in module-level variables.
type Scratch = {
  wr: Float64Array; ws: Float64Array; wt: Float64Array; dual: Float64Array; affine: Float64Array;
  /** the derivatives of wr, ws, wt, and the sum with its partials (contractWithPartials) */
  dwr: Float64Array; dws: Float64Array; dwt: Float64Array; partials: Float64Array;
  /** the net in the power basis along k (n = 3), rebuilt per normals pass */
  power: Float64Array;
};
const scratchOf = new WeakMap<Lattice, Scratch>();

function scratch(lattice: Lattice): Scratch {
  let s = scratchOf.get(lattice);
  if (s === undefined) {
    const { l, m, n } = lattice;
    checkDegree('l', l);
    checkDegree('m', m);
    checkDegree('n', n);
    if (lattice.points.length !== (l + 1) * (m + 1) * (n + 1) * 3) {
      throw new RangeError('lattice.points does not hold (l+1)(m+1)(n+1) control points');
    }
    s = {
      wr: new Float64Array(l + 1),
      ws: new Float64Array(m + 1),
      wt: new Float64Array(n + 1),
      dual: new Float64Array(9),
      affine: new Float64Array(12),
      dwr: new Float64Array(l + 1),
      dws: new Float64Array(m + 1),
      dwt: new Float64Array(n + 1),
      partials: new Float64Array(12),
      power: new Float64Array(lattice.points.length),
    };
    scratchOf.set(lattice, s);
  }
  return s;
}

/**
 * The dual frame of (R, S, T): the rows (S∧T)/(R·(S∧T)), (R∧T)/(S·(R∧T)), (R∧S)/(T·(R∧S)) of the
 * slide's formulas, so that r = dual₀·(X − X0) and so on. Writes them into `dual`.
 * @returns false when the axes are coplanar.
 */
function fillDual(lattice: Lattice, dual: Float64Array): boolean {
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

/**
 * The lattice coordinates of X (slide "Calcul des paramètres 0 ≤ (r, s, t) ≤ 1"):
 * r = (S∧T)·(X − X0) / R·(S∧T),  s = (R∧T)·(X − X0) / S·(R∧T),  t = (R∧S)·(X − X0) / T·(R∧S),
 * so that X = X0 + rR + sS + tT. Not clamped: X is inside the box when all three are in [0, 1].
 * The three quotients' vectors (S∧T)/R·(S∧T), … are formed once (the dual frame), as the mesh
 * functions do, so that a vertex gets bit for bit the same (r, s, t) here and there.
 * @param lattice the lattice (only its frame is used).
 * @param X a point (length units).
 * @returns (r, s, t), or null when R, S, T are coplanar (|R·(S∧T)| ≤ 1e-12·‖R‖‖S‖‖T‖).
 */
export function localCoords(lattice: Lattice, X: Vec3): Vec3 | null {
  const dual = new Float64Array(9);
  if (!fillDual(lattice, dual)) return null;
  const o = lattice.origin;
  const dx = X[0] - o[0], dy = X[1] - o[1], dz = X[2] - o[2];
  return [
    dual[0]! * dx + dual[1]! * dy + dual[2]! * dz,
    dual[3]! * dx + dual[4]! * dy + dual[5]! * dz,
    dual[6]! * dx + dual[7]! * dy + dual[8]! * dz,
  ];
}

// Clamps u to [0, 1] when it is inside up to INSIDE_TOLERANCE; NaN when it is outside.
function insideParameter(u: number): number {
  if (u >= 0 && u <= 1) return u;
  if (u >= -INSIDE_TOLERANCE && u < 0) return 0;
  if (u > 1 && u <= 1 + INSIDE_TOLERANCE) return 1;
  return NaN;
}

/**
 * The slide's triple sum at given parameters (slide "Calcul de déformation"), for any net of
 * control points laid out as `Lattice.points` (the cylindrical lattice of EFFD uses it too):
 * X(r, s, t) = Σ_{i=0..l} B_{l,i}(r) [ Σ_{j=0..m} B_{m,j}(s) ( Σ_{k=0..n} B_{n,k}(t) P_ijk ) ].
 * @param points P_ijk at ((i·(m+1) + j)·(n+1) + k)·3.
 * @param l the degree in r (integer ≥ 1); m in s; n in t.
 * @param r the parameters, normally in [0, 1] (not clamped here); s; t.
 * @returns the point X(r, s, t).
 * @throws RangeError when the degrees are not integers ≥ 1 or points has the wrong length.
 */
export function bernsteinVolume(
  points: Float64Array,
  l: number,
  m: number,
  n: number,
  r: number,
  s: number,
  t: number,
): Vec3 {
  checkDegree('l', l);
  checkDegree('m', m);
  checkDegree('n', n);
  if (points.length !== (l + 1) * (m + 1) * (n + 1) * 3) {
    throw new RangeError('points does not hold (l+1)(m+1)(n+1) control points');
  }
  return weightedVolume(points, l, m, n, bernsteinWeights(l, r), bernsteinWeights(m, s), bernsteinWeights(n, t));
}

/**
 * The slide's triple sum (slide "Calcul de déformation") with its Bernstein weights given:
 * Σ_i wr_i [ Σ_j ws_j ( Σ_k wt_k P_ijk ) ], in bernsteinVolume's order (k, then j, then i), so that
 * it gives bernsteinVolume's very numbers. For points whose parameters never change (weights made
 * once, the sum redone as the control points move).
 * @param points P_ijk at ((i·(m+1) + j)·(n+1) + k)·3.
 * @param l the degree in r; m in s; n in t (not checked: the weights' lengths are l + 1, m + 1, n + 1).
 * @param wr the weights B_l,i(r) (bernsteinWeights); ws, wt.
 * @returns the point.
 */
export function weightedVolume(points: ArrayLike<number>, l: number, m: number, n: number, wr: ArrayLike<number>, ws: ArrayLike<number>, wt: ArrayLike<number>): Vec3 {
  let X = 0, Y = 0, Z = 0;
  for (let i = 0; i <= l; i++) {
    let Xi = 0, Yi = 0, Zi = 0;
    for (let j = 0; j <= m; j++) {
      let Xj = 0, Yj = 0, Zj = 0;
      for (let k = 0; k <= n; k++) {
        const o = ((i * (m + 1) + j) * (n + 1) + k) * 3;
        Xj += wt[k]! * points[o]!;
        Yj += wt[k]! * points[o + 1]!;
        Zj += wt[k]! * points[o + 2]!;
      }
      Xi += ws[j]! * Xj;
      Yi += ws[j]! * Yj;
      Zi += ws[j]! * Zj;
    }
    X += wr[i]! * Xi;
    Y += wr[i]! * Yi;
    Z += wr[i]! * Zi;
  }
  return [X, Y, Z];
}

/**
 * The deformed point (slide "Calcul de déformation"):
 * X_def = Σ_{i=0..l} B_{l,i}(r) [ Σ_{j=0..m} B_{m,j}(s) ( Σ_{k=0..n} B_{n,k}(t) P_ijk ) ]
 * for (r, s, t) = localCoords(X) in [0, 1]³ (within 1e-9, then clamped); X itself outside the box.
 * @param lattice the lattice.
 * @param X a point (length units).
 * @returns X_def, or null only when the axes are coplanar.
 */
export function deformPoint(lattice: Lattice, X: Vec3): Vec3 | null {
  const rst = localCoords(lattice, X);
  if (rst === null) return null;
  const r = insideParameter(rst[0]), s = insideParameter(rst[1]), t = insideParameter(rst[2]);
  if (Number.isNaN(r) || Number.isNaN(s) || Number.isNaN(t)) return [X[0], X[1], X[2]]; // outside: unchanged
  return bernsteinVolume(lattice.points, lattice.l, lattice.m, lattice.n, r, s, t);
}

/**
 * The slide's triple sum Σᵢ B_l,i(r) [Σⱼ B_m,j(s) (Σₖ B_n,k(t) P_ijk)] for weights already
 * evaluated (wr, ws, wt), contracted as the slide nests it (over k, then j, then i; k is
 * contiguous in P), written into out[v], out[v+1], out[v+2]. The mesh kernels of FFD and EFFD
 * share it; it allocates nothing.
 */
export function contractInto(
  out: Float32Array, v: number, P: Float64Array,
  wr: Float64Array, ws: Float64Array, wt: Float64Array, l: number, m: number, n: number,
): void {
  let X = 0, Y = 0, Z = 0;
  let p = 0;
  for (let i = 0; i <= l; i++) {
    let Xi = 0, Yi = 0, Zi = 0;
    for (let j = 0; j <= m; j++) {
      let Xj = 0, Yj = 0, Zj = 0;
      for (let k = 0; k <= n; k++, p += 3) {
        const w = wt[k]!;
        Xj += w * P[p]!;
        Yj += w * P[p + 1]!;
        Zj += w * P[p + 2]!;
      }
      const w = ws[j]!;
      Xi += w * Xj;
      Yi += w * Yj;
      Zi += w * Zj;
    }
    const w = wr[i]!;
    X += w * Xi;
    Y += w * Yi;
    Z += w * Zi;
  }
  out[v] = X;
  out[v + 1] = Y;
  out[v + 2] = Z;
}

// The mesh kernel for any degree: the same sum as deformPoint, contracted as the slide nests it
// (over k, then j, then i; k is contiguous in P), so a vertex costs (l+1)(m+1)(n+1) + (l+1)(m+1) + (l+1)
// multiply-adds per coordinate instead of 3 multiplications more per control point.
function deformMesh(lattice: Lattice, sc: Scratch, src: Float32Array, out: Float32Array): void {
  const { l, m, n, points: P } = lattice;
  const o = lattice.origin, ox = o[0], oy = o[1], oz = o[2];
  const { wr, ws, wt, dual: d } = sc;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  for (let v = 0; v < src.length; v += 3) {
    const x = src[v]!, y = src[v + 1]!, z = src[v + 2]!;
    const dx = x - ox, dy = y - oy, dz = z - oz;
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const t = insideParameter(d6 * dx + d7 * dy + d8 * dz);
    if (r !== r || s !== s || t !== t) {
      // a NaN parameter: outside the box, the vertex stays where it is
      out[v] = x;
      out[v + 1] = y;
      out[v + 2] = z;
      continue;
    }
    fillBernsteinWeights(wr, l, r);
    fillBernsteinWeights(ws, m, s);
    fillBernsteinWeights(wt, n, t);
    contractInto(out, v, P, wr, ws, wt, l, m, n);
  }
}

// The same kernel with the innermost sum written out for n = 3 (cubic in t, the usual 4×4×4
// lattice): B_{3,k}(t) = (1−t)³, 3t(1−t)², 3t²(1−t), t³ held in locals. About 30% faster than
// the loop over k in V8, and the innermost sum is where the time goes.
function deformMeshCubicT(lattice: Lattice, sc: Scratch, src: Float32Array, out: Float32Array): void {
  const { l, m, points: P } = lattice;
  const o = lattice.origin, ox = o[0], oy = o[1], oz = o[2];
  const { wr, ws, dual: d } = sc;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  for (let v = 0; v < src.length; v += 3) {
    const x = src[v]!, y = src[v + 1]!, z = src[v + 2]!;
    const dx = x - ox, dy = y - oy, dz = z - oz;
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const t = insideParameter(d6 * dx + d7 * dy + d8 * dz);
    if (r !== r || s !== s || t !== t) {
      out[v] = x;
      out[v + 1] = y;
      out[v + 2] = z;
      continue;
    }
    fillBernsteinWeights(wr, l, r);
    fillBernsteinWeights(ws, m, s);
    const u = 1 - t, t2 = t * t, u2 = u * u;
    const w0 = u2 * u, w1 = 3 * t * u2, w2 = 3 * t2 * u, w3 = t2 * t;
    let X = 0, Y = 0, Z = 0;
    let p = 0;
    for (let i = 0; i <= l; i++) {
      let Xi = 0, Yi = 0, Zi = 0;
      for (let j = 0; j <= m; j++, p += 12) {
        const w = ws[j]!;
        Xi += w * (w0 * P[p]! + w1 * P[p + 3]! + w2 * P[p + 6]! + w3 * P[p + 9]!);
        Yi += w * (w0 * P[p + 1]! + w1 * P[p + 4]! + w2 * P[p + 7]! + w3 * P[p + 10]!);
        Zi += w * (w0 * P[p + 2]! + w1 * P[p + 5]! + w2 * P[p + 8]! + w3 * P[p + 11]!);
      }
      const w = wr[i]!;
      X += w * Xi;
      Y += w * Yi;
      Z += w * Zi;
    }
    out[v] = X;
    out[v + 1] = Y;
    out[v + 2] = Z;
  }
}

/**
 * Whether the control points form an affine grid P_ijk = A + (i/l)a + (j/m)b + (k/n)c (A = P_000,
 * a = P_l00 − A, b = P_0m0 − A, c = P_00n − A), up to AFFINE_RATIO of the lattice's size. Then, by
 * the linear precision of Bernstein polynomials (Σᵢ B_{l,i}(r)·i/l = r), X_def = A + r a + s b + t c.
 * Writes A, a, b, c into `affine` (12 numbers).
 */
function affineGrid(lattice: Lattice, affine: Float64Array): boolean {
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
function isRestState(lattice: Lattice, affine: Float64Array): boolean {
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

function checkMesh(src: Float32Array, out: Float32Array): void {
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  if (out.length < src.length) throw new RangeError('out must be at least as long as src');
}

/**
 * Deforms a whole mesh (the slide's sum for every vertex; `deformPoint` per vertex, in Float32).
 * Allocation-free in steady state: per-lattice scratch lives on a WeakMap; nothing per vertex.
 * Vertices outside the box are copied unchanged. When the control points are an affine grid (in
 * particular the rest state, where FFD is the identity) the sum reduces to X_def = A + r a + s b + t c
 * and is evaluated that way (a plain copy for the rest state).
 * @param lattice the lattice.
 * @param src vertex positions x, y, z, x, y, z, … (length a multiple of 3); not modified unless out is src.
 * @param out receives the deformed positions (length ≥ src.length); may be src itself.
 * @returns true, or false when the axes are coplanar (out is then a copy of src).
 * @throws RangeError when src.length is not a multiple of 3 or out is shorter than src.
 */
export function deformPositions(lattice: Lattice, src: Float32Array, out: Float32Array): boolean {
  checkMesh(src, out);
  const sc = scratch(lattice);
  if (!fillDual(lattice, sc.dual)) {
    if (out !== src) out.set(src);
    return false;
  }
  const affine = sc.affine;
  if (affineGrid(lattice, affine)) {
    if (isRestState(lattice, affine)) {
      if (out !== src) out.set(src);
      return true;
    }
    deformAffine(lattice, sc.dual, affine, src, out);
    return true;
  }
  if (lattice.n === 3) deformMeshCubicT(lattice, sc, src, out);
  else deformMesh(lattice, sc, src, out);
  return true;
}

// The affine-lattice path: X_def = A + r a + s b + t c inside the box, X outside.
function deformAffine(lattice: Lattice, d: Float64Array, f: Float64Array, src: Float32Array, out: Float32Array): void {
  const o = lattice.origin, ox = o[0], oy = o[1], oz = o[2];
  for (let v = 0; v < src.length; v += 3) {
    const x = src[v]!, y = src[v + 1]!, z = src[v + 2]!;
    const dx = x - ox, dy = y - oy, dz = z - oz;
    const r = insideParameter(d[0]! * dx + d[1]! * dy + d[2]! * dz);
    const s = insideParameter(d[3]! * dx + d[4]! * dy + d[5]! * dz);
    const t = insideParameter(d[6]! * dx + d[7]! * dy + d[8]! * dz);
    if (r !== r || s !== s || t !== t) {
      out[v] = x;
      out[v + 1] = y;
      out[v + 2] = z;
      continue;
    }
    out[v] = f[0]! + r * f[3]! + s * f[6]! + t * f[9]!;
    out[v + 1] = f[1]! + r * f[4]! + s * f[7]! + t * f[10]!;
    out[v + 2] = f[2]! + r * f[5]! + s * f[8]! + t * f[11]!;
  }
}

/**
 * The weight of one control point in every vertex, for dragging it (slide "Calcul de déformation":
 * X_def is linear in each P_ijk, so moving P_ijk by Δ moves a vertex by B_{l,i}(r)B_{m,j}(s)B_{n,k}(t)·Δ):
 * weights[v] = B_{l,i}(r_v)·B_{m,j}(s_v)·B_{n,k}(t_v) inside the box, 0 outside.
 * Compute it once when the drag starts; `applyControlPointDelta` then updates the mesh per frame.
 * @param lattice the lattice (only its frame and degrees matter, not where its points are).
 * @param src vertex positions x, y, z, … (length a multiple of 3), the UNDEFORMED mesh.
 * @param i the control point's index along R (0..l); j along S (0..m); k along T (0..n).
 * @param out receives one weight per vertex (length ≥ src.length / 3).
 * @returns true, or false when the axes are coplanar (all weights 0, matching deformPositions,
 *   which then leaves the mesh unchanged).
 * @throws RangeError for indices outside the lattice or mis-sized arrays.
 */
export function controlPointWeights(
  lattice: Lattice,
  src: Float32Array,
  i: number,
  j: number,
  k: number,
  out: Float32Array,
): boolean {
  controlPointOffset(lattice, i, j, k); // validates the indices
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  const count = src.length / 3;
  if (out.length < count) throw new RangeError('out needs one weight per vertex');
  const sc = scratch(lattice);
  if (!fillDual(lattice, sc.dual)) {
    out.fill(0, 0, count);
    return false;
  }
  const { origin, l, m, n } = lattice;
  const d = sc.dual;
  const bi = binomial(l, i), bj = binomial(m, j), bk = binomial(n, k);
  for (let v = 0; v < count; v++) {
    const dx = src[3 * v]! - origin[0], dy = src[3 * v + 1]! - origin[1], dz = src[3 * v + 2]! - origin[2];
    const r = insideParameter(d[0]! * dx + d[1]! * dy + d[2]! * dz);
    const s = insideParameter(d[3]! * dx + d[4]! * dy + d[5]! * dz);
    const t = insideParameter(d[6]! * dx + d[7]! * dy + d[8]! * dz);
    if (r !== r || s !== s || t !== t) {
      out[v] = 0;
      continue;
    }
    out[v] =
      bi * r ** i * (1 - r) ** (l - i) *
      (bj * s ** j * (1 - s) ** (m - j)) *
      (bk * t ** k * (1 - t) ** (n - k));
  }
  return true;
}

/**
 * The drag update: out = base + weights·Δ per vertex (out_v = base_v + w_v Δ), i.e. the mesh after
 * the control point whose `controlPointWeights` these are has moved by Δ since `base` was deformed.
 * @param base the deformed positions before the move (x, y, z per vertex).
 * @param weights one weight per vertex, from controlPointWeights.
 * @param delta Δ, the control point's displacement (length units).
 * @param out receives the positions (length ≥ base.length); may be base itself (then Δ accumulates).
 * @throws RangeError for mis-sized arrays.
 */
export function applyControlPointDelta(
  base: Float32Array,
  weights: Float32Array,
  delta: Vec3,
  out: Float32Array,
): void {
  checkMesh(base, out);
  const count = base.length / 3;
  if (weights.length < count) throw new RangeError('weights needs one weight per vertex');
  const ddx = delta[0], ddy = delta[1], ddz = delta[2];
  for (let v = 0, p = 0; v < count; v++, p += 3) {
    const w = weights[v]!;
    out[p] = base[p]! + w * ddx;
    out[p + 1] = base[p + 1]! + w * ddy;
    out[p + 2] = base[p + 2]! + w * ddz;
  }
}

/**
 * The Jacobian of the deformation at X, J = ∂X_def/∂X (slide "Solution : Jacobien de la
 * déformation", for the slide's sum): by the chain rule J = [∂X_def/∂r ∂X_def/∂s ∂X_def/∂t]·D, the
 * partials of the Bernstein sum (with d/du B_{n,i} = n(B_{n−1,i−1} − B_{n−1,i})) times the rows of D,
 * the gradients of r, s, t (the dual frame (S∧T)/R·(S∧T), …). Outside the box the map is the
 * identity, and so is J. On a face the derivative is the one from inside (clamped parameters).
 * @param lattice the lattice.
 * @param X a point (length units).
 * @returns J as a Mat3 (column-major), or null when the axes are coplanar.
 */
export function deformJacobian(lattice: Lattice, X: Vec3): Mat3 | null {
  const sc = scratch(lattice);
  const d = new Float64Array(9);
  if (!fillDual(lattice, d)) return null;
  const J = new Float64Array(9);
  const o = lattice.origin;
  const dx = X[0] - o[0], dy = X[1] - o[1], dz = X[2] - o[2];
  const r = insideParameter(d[0]! * dx + d[1]! * dy + d[2]! * dz);
  const s = insideParameter(d[3]! * dx + d[4]! * dy + d[5]! * dz);
  const t = insideParameter(d[6]! * dx + d[7]! * dy + d[8]! * dz);
  if (r !== r || s !== s || t !== t) {
    J[0] = J[4] = J[8] = 1;
    return J;
  }
  const { l, m, n } = lattice;
  const { wr, ws, wt, dwr, dws, dwt, partials: res } = sc;
  fillBernsteinWeightsAndDerivatives(wr, dwr, l, r);
  fillBernsteinWeightsAndDerivatives(ws, dws, m, s);
  fillBernsteinWeightsAndDerivatives(wt, dwt, n, t);
  contractWithPartials(res, lattice.points, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
  // J_ab = Σ_c ∂X_a/∂u_c · ∂u_c/∂x_b, stored at J[b·3 + a]
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) J[b * 3 + a] = res[3 + a]! * d[b]! + res[6 + a]! * d[3 + b]! + res[9 + a]! * d[6 + b]!;
  }
  return J;
}

function checkNormals(srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array): void {
  if (srcPositions.length % 3 !== 0) throw new RangeError('srcPositions must hold x, y, z per vertex (length a multiple of 3)');
  if (srcNormals.length < srcPositions.length) throw new RangeError('srcNormals needs one normal per vertex');
  if (outNormals.length < srcPositions.length) throw new RangeError('outNormals needs one normal per vertex');
}

// The mesh kernel for normals (and, when outP is given, positions): per vertex the sum and its
// partials in one contraction (contractWithPartials), then N = M̃·(D̃ n) (writeCofactorNormal), with
// D̃ n = det(D)·(R·n, S·n, T·n), D⁻¹ being [R S T].
function deformMeshNormals(
  lattice: Lattice, sc: Scratch, srcP: Float32Array, srcN: Float32Array, outP: Float32Array | null, outN: Float32Array,
): void {
  const { l, m, n, points: P, R, S, T } = lattice;
  const o = lattice.origin, ox = o[0], oy = o[1], oz = o[2];
  const { wr, ws, wt, dwr, dws, dwt, partials: res, dual: d } = sc;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  const detD = 1 / (R[0] * (S[1] * T[2] - S[2] * T[1]) + R[1] * (S[2] * T[0] - S[0] * T[2]) + R[2] * (S[0] * T[1] - S[1] * T[0]));
  const Rx = R[0] * detD, Ry = R[1] * detD, Rz = R[2] * detD;
  const Sx = S[0] * detD, Sy = S[1] * detD, Sz = S[2] * detD;
  const Tx = T[0] * detD, Ty = T[1] * detD, Tz = T[2] * detD;
  const cubic = n === 3, C = sc.power;
  if (cubic) cubicPowerBasis(C, P, P.length / 3);
  for (let v = 0; v < srcP.length; v += 3) {
    const x = srcP[v]!, y = srcP[v + 1]!, z = srcP[v + 2]!;
    const nx = srcN[v]!, ny = srcN[v + 1]!, nz = srcN[v + 2]!;
    const dx = x - ox, dy = y - oy, dz = z - oz;
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const t = insideParameter(d6 * dx + d7 * dy + d8 * dz);
    if (r !== r || s !== s || t !== t) {
      // outside: the identity, J = I
      if (outP !== null) {
        outP[v] = x;
        outP[v + 1] = y;
        outP[v + 2] = z;
      }
      writeUnit(outN, v, nx, ny, nz);
      continue;
    }
    fillBernsteinWeightsAndDerivatives(wr, dwr, l, r);
    fillBernsteinWeightsAndDerivatives(ws, dws, m, s);
    if (cubic) {
      contractWithPartialsCubicPower(res, C, wr, dwr, 0, l + 1, ws, dws, m + 1, t);
    } else {
      fillBernsteinWeightsAndDerivatives(wt, dwt, n, t);
      contractWithPartials(res, P, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    }
    if (outP !== null) {
      outP[v] = res[0]!;
      outP[v + 1] = res[1]!;
      outP[v + 2] = res[2]!;
    }
    writeCofactorNormal(outN, v, res, Rx * nx + Ry * ny + Rz * nz, Sx * nx + Sy * ny + Sz * nz, Tx * nx + Ty * ny + Tz * nz);
  }
}

// Normals unchanged but normalised (the rest lattice, or coplanar axes), as the kernel writes them.
function copyUnitNormals(srcP: Float32Array, srcN: Float32Array, outN: Float32Array): void {
  for (let v = 0; v < srcP.length; v += 3) writeUnit(outN, v, srcN[v]!, srcN[v + 1]!, srcN[v + 2]!);
}

/**
 * The deformed mesh's normals from the deformation's Jacobian (slides "Calcul de la normale au
 * point déformé", "Matrice des cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n at each vertex (what
 * barr.ts's `deformNormal(deformJacobian(lattice, X), n)` gives), normalised for shading. Never
 * the naive J n, which carries normals as if they were points. Allocation-free (per-lattice
 * scratch), computed as J̃ = M̃·D̃ (M the partials of the Bernstein sum, D the gradients of r, s, t)
 * so that no 3×3 matrix is formed per vertex. Outside the box, J = I (the normal is normalised).
 * Where N = 0 (the lattice folds the surface onto a line) the normal is written as (0, 0, 0).
 * @param lattice the lattice.
 * @param srcPositions the UNDEFORMED positions x, y, z, … (length a multiple of 3).
 * @param srcNormals their normals (same length; any non-zero length).
 * @param outNormals receives the unit normals (length ≥ srcPositions.length); may be srcNormals.
 * @returns true, or false when the axes are coplanar (outNormals are then srcNormals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformNormals(lattice: Lattice, srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array): boolean {
  checkNormals(srcPositions, srcNormals, outNormals);
  const sc = scratch(lattice);
  if (!fillDual(lattice, sc.dual)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  if (affineGrid(lattice, sc.affine) && isRestState(lattice, sc.affine)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return true;
  }
  deformMeshNormals(lattice, sc, srcPositions, srcNormals, null, outNormals);
  return true;
}

/**
 * `deformPositions` and `deformNormals` in one pass over the mesh, sharing the Bernstein weights and
 * the contraction (the partials come out of the same sums as the point). The positions equal
 * deformPositions' up to rounding (one Float32 ulp; exactly for the rest lattice and outside the box).
 * @param lattice the lattice.
 * @param srcPositions the undeformed positions (length a multiple of 3).
 * @param srcNormals their normals (same length).
 * @param outPositions receives the deformed positions; may be srcPositions.
 * @param outNormals receives the unit normals; may be srcNormals.
 * @returns true, or false when the axes are coplanar (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormals(
  lattice: Lattice,
  srcPositions: Float32Array,
  srcNormals: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array,
): boolean {
  checkMesh(srcPositions, outPositions);
  checkNormals(srcPositions, srcNormals, outNormals);
  const sc = scratch(lattice);
  if (!fillDual(lattice, sc.dual) || (affineGrid(lattice, sc.affine) && isRestState(lattice, sc.affine))) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return fillDual(lattice, sc.dual);
  }
  deformMeshNormals(lattice, sc, srcPositions, srcNormals, outPositions, outNormals);
  return true;
}

/** Floats per vertex in a normal basis (controlPointNormalBasis, handleNormalBasis of effd.ts). */
export const NORMAL_BASIS_STRIDE = 6;

/**
 * Writes one vertex's normal basis at out[o..o+5]: N₀ and U such that the normal after a move Δ
 * of the dragged point is N₀ + U∧Δ (see controlPointNormalBasis), from the partials a, b, c of the
 * sum (res[3..11]), m = D̃ n and the gradient g of the dragged point's weight in the same parameters:
 * N₀ = m₀ b∧c + m₁ c∧a + m₂ a∧b,  U = m₀ (g₂b − g₁c) + m₁ (g₀c − g₂a) + m₂ (g₁a − g₀b).
 */
export function writeNormalBasis(
  out: Float32Array, o: number, res: Float64Array, m0: number, m1: number, m2: number, g0: number, g1: number, g2: number,
): void {
  const ax = res[3]!, ay = res[4]!, az = res[5]!;
  const bx = res[6]!, by = res[7]!, bz = res[8]!;
  const cx = res[9]!, cy = res[10]!, cz = res[11]!;
  out[o] = m0 * (by * cz - bz * cy) + m1 * (cy * az - cz * ay) + m2 * (ay * bz - az * by);
  out[o + 1] = m0 * (bz * cx - bx * cz) + m1 * (cz * ax - cx * az) + m2 * (az * bx - ax * bz);
  out[o + 2] = m0 * (bx * cy - by * cx) + m1 * (cx * ay - cy * ax) + m2 * (ax * by - ay * bx);
  out[o + 3] = m0 * (g2 * bx - g1 * cx) + m1 * (g0 * cx - g2 * ax) + m2 * (g1 * ax - g0 * bx);
  out[o + 4] = m0 * (g2 * by - g1 * cy) + m1 * (g0 * cy - g2 * ay) + m2 * (g1 * ay - g0 * by);
  out[o + 5] = m0 * (g2 * bz - g1 * cz) + m1 * (g0 * cz - g2 * az) + m2 * (g1 * az - g0 * bz);
}

// The basis of a vertex where the map is the identity (outside the box): N₀ = n, U = 0.
export function writeIdentityNormalBasis(out: Float32Array, o: number, nx: number, ny: number, nz: number): void {
  out[o] = nx;
  out[o + 1] = ny;
  out[o + 2] = nz;
  out[o + 3] = out[o + 4] = out[o + 5] = 0;
}

/**
 * What the normals need to follow the drag of one control point without a full pass. Moving P_ijk
 * by Δ adds Δ·B_l,i(r)B_m,j(s)B_n,k(t) to the sum, so its partials in r, s, t become a + g₀Δ,
 * b + g₁Δ, c + g₂Δ (g the gradient of that weight), and in N = m₀ b′∧c′ + m₁ c′∧a′ + m₂ a′∧b′
 * (deformNormals, m = D̃ n) the terms in Δ∧Δ vanish: a′∧b′ = a∧b + (g₁a − g₀b)∧Δ, and so on.
 * So N is affine in Δ, N = N₀ + U∧Δ, and the basis stores N₀ and U: NORMAL_BASIS_STRIDE = 6 floats
 * per vertex. Compute it once when the drag starts; `applyControlPointDeltaNormals` then gives the
 * normals per frame (one cross product and a normalisation per vertex).
 * @param lattice the lattice at drag start.
 * @param srcPositions the UNDEFORMED positions; srcNormals their normals.
 * @param i the control point's index along R (0..l); j along S (0..m); k along T (0..n).
 * @param out receives 6 floats per vertex (length ≥ 2·srcPositions.length).
 * @returns true, or false when the axes are coplanar (then a basis that keeps the normals).
 * @throws RangeError for indices outside the lattice or mis-sized arrays.
 */
export function controlPointNormalBasis(
  lattice: Lattice, srcPositions: Float32Array, srcNormals: Float32Array, i: number, j: number, k: number, out: Float32Array,
): boolean {
  controlPointOffset(lattice, i, j, k);
  checkNormals(srcPositions, srcNormals, srcNormals);
  if (out.length < (srcPositions.length / 3) * NORMAL_BASIS_STRIDE) throw new RangeError('out needs 6 floats per vertex');
  const sc = scratch(lattice);
  const coplanar = !fillDual(lattice, sc.dual);
  const { l, m, n, points: P, R, S, T } = lattice;
  const o = lattice.origin;
  const { wr, ws, wt, dwr, dws, dwt, partials: res, dual: d } = sc;
  const detD = coplanar ? 0 : 1 / (R[0] * (S[1] * T[2] - S[2] * T[1]) + R[1] * (S[2] * T[0] - S[0] * T[2]) + R[2] * (S[0] * T[1] - S[1] * T[0]));
  for (let v = 0, b = 0; v < srcPositions.length; v += 3, b += NORMAL_BASIS_STRIDE) {
    const nx = srcNormals[v]!, ny = srcNormals[v + 1]!, nz = srcNormals[v + 2]!;
    const dx = srcPositions[v]! - o[0], dy = srcPositions[v + 1]! - o[1], dz = srcPositions[v + 2]! - o[2];
    const r = insideParameter(d[0]! * dx + d[1]! * dy + d[2]! * dz);
    const s = insideParameter(d[3]! * dx + d[4]! * dy + d[5]! * dz);
    const t = insideParameter(d[6]! * dx + d[7]! * dy + d[8]! * dz);
    if (coplanar || r !== r || s !== s || t !== t) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    fillBernsteinWeightsAndDerivatives(wr, dwr, l, r);
    fillBernsteinWeightsAndDerivatives(ws, dws, m, s);
    fillBernsteinWeightsAndDerivatives(wt, dwt, n, t);
    contractWithPartials(res, P, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    writeNormalBasis(
      out, b, res,
      (R[0] * nx + R[1] * ny + R[2] * nz) * detD,
      (S[0] * nx + S[1] * ny + S[2] * nz) * detD,
      (T[0] * nx + T[1] * ny + T[2] * nz) * detD,
      dwr[i]! * ws[j]! * wt[k]!,
      wr[i]! * dws[j]! * wt[k]!,
      wr[i]! * ws[j]! * dwt[k]!,
    );
  }
  return !coplanar;
}

/**
 * The drag update of the normals: with a basis from `controlPointNormalBasis` (or effd.ts's
 * `handleNormalBasis`), the unit normals after the point has moved by Δ since the drag started:
 * N = N₀ + U∧Δ per vertex, normalised ((0, 0, 0) where N = 0). Equals deformNormals on the moved
 * lattice (tested).
 * @param basis 6 floats per vertex.
 * @param delta Δ, the displacement since the drag started (length units).
 * @param outNormals receives the unit normals (length ≥ basis.length / 2).
 * @throws RangeError for mis-sized arrays.
 */
export function applyControlPointDeltaNormals(basis: Float32Array, delta: Vec3, outNormals: Float32Array): void {
  if (basis.length % NORMAL_BASIS_STRIDE !== 0) throw new RangeError('basis must hold 6 floats per vertex');
  const count = basis.length / NORMAL_BASIS_STRIDE;
  if (outNormals.length < count * 3) throw new RangeError('outNormals needs one normal per vertex');
  const Dx = delta[0], Dy = delta[1], Dz = delta[2];
  for (let v = 0, b = 0; v < count * 3; v += 3, b += NORMAL_BASIS_STRIDE) {
    const Ux = basis[b + 3]!, Uy = basis[b + 4]!, Uz = basis[b + 5]!;
    writeUnit(outNormals, v, basis[b]! + (Uy * Dz - Uz * Dy), basis[b + 1]! + (Uz * Dx - Ux * Dz), basis[b + 2]! + (Ux * Dy - Uy * Dx));
  }
}
