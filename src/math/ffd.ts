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
 * stays where it is. Normals follow the slides on Barr's Jacobian ("Calcul de la normale au point
 * déformé"): N = det(J)·ᵗ[J⁻¹]·n, the cofactor matrix of J = ∂X_def/∂X times n.
 *
 * This file is the slides' formulas, written as the slides write them: `bernstein`, the lattice,
 * `localCoords`, the triple sum (`bernsteinVolume`, `weightedVolume`), `deformPoint` and its
 * Jacobian. The same sums over a whole mesh of 100k vertices (`deformPositions`, the normals, the
 * drag start and the drag frame) are tuned kernels in ./kernels/ (unrolled, in the power basis,
 * incremental), re-exported at the end of this file; each is tested equal to the forms here.
 * They write into caller-given Float32Arrays and allocate nothing per vertex; their scratch is
 * per call or in a workspace the caller owns (`createFfdWorkspace`, see kernels/ffd-workspace.ts).
 */
import { fillBernsteinWeights as fillBernsteinWeights_, fillBernsteinWeightsAndDerivatives as fillBernsteinWeightsAndDerivatives_ } from './kernels/bernstein';
import { binomial, checkDegree, controlPointOffset, fillDual, insideParameter } from './kernels/ffd-frame';
import type { Lattice } from './kernels/lattices';
import type { Mat3, Vec3 } from './types';

const fillBernsteinWeights = fillBernsteinWeights_, fillBernsteinWeightsAndDerivatives = fillBernsteinWeightsAndDerivatives_;

/** A Sederberg–Parry lattice: its frame (X0; R, S, T), its degrees l, m, n and its control points P_ijk at ((i·(m+1) + j)·(n+1) + k)·3 (kernels/lattices.ts). */
export type { Lattice } from './kernels/lattices';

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

/** The flat offset of P_ijk in lattice.points, ((i·(m+1) + j)·(n+1) + k)·3 (throws RangeError outside the lattice). */
export { controlPointOffset };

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
  const d = new Float64Array(9); // the rows of D: ∇r, ∇s, ∇t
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
  const { l, m, n, points: P } = lattice;
  const dB = (deg: number, i: number, u: number) => deg * (bernstein(deg - 1, i - 1, u) - bernstein(deg - 1, i, u));
  // the partials of the slide's sum, one factor differentiated: Xu[c·3 + a] = ∂X_a/∂u_c
  const Xu = new Float64Array(9);
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const Br = bernstein(l, i, r), Bs = bernstein(m, j, s), Bt = bernstein(n, k, t);
        const gr = dB(l, i, r) * Bs * Bt, gs = Br * dB(m, j, s) * Bt, gt = Br * Bs * dB(n, k, t);
        const q = ((i * (m + 1) + j) * (n + 1) + k) * 3;
        for (let a = 0; a < 3; a++) {
          Xu[a] += gr * P[q + a]!;
          Xu[3 + a] += gs * P[q + a]!;
          Xu[6 + a] += gt * P[q + a]!;
        }
      }
    }
  }
  // J_ab = Σ_c ∂X_a/∂u_c · ∂u_c/∂x_b, stored at J[b·3 + a]
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) J[b * 3 + a] = Xu[a]! * d[b]! + Xu[3 + a]! * d[3 + b]! + Xu[6 + a]! * d[6 + b]!;
  }
  return J;
}

// The mesh functions: the tuned kernels of ./kernels/, each tested equal to the forms above.
export { fillBernsteinWeights, fillBernsteinWeightsAndDerivatives };
export { createFfdWorkspace, type FfdWorkspace } from './kernels/ffd-workspace';
export { deformPositions } from './kernels/ffd-deform';
export { deformNormals, deformPositionsAndNormals } from './kernels/ffd-normals';
export { controlPointNormalBasis, controlPointWeights } from './kernels/ffd-drag';
export { applyControlPointDelta, applyControlPointDeltaNormals } from './kernels/drag-frame';
export { NORMAL_BASIS_STRIDE } from './kernels/normals';
