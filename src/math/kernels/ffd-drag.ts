/**
 * The drag start of FFD: one control point's weight in every vertex (`controlPointWeights`) and
 * the normal basis N₀, U of every vertex (`controlPointNormalBasis`), so that a drag frame is
 * ./drag-frame.ts's multiply-add. Readable forms: the weight is ../ffd.ts's `bernstein` three
 * times (slide "Calcul de déformation"), the basis the normal of `deformJacobian` (barr.ts's
 * `deformNormal`) and its derivative in Δ. Tested equal to them, with and without a workspace
 * (tests/unit/math/kernels/ffd-drag.test.ts).
 *
 * Two paths, the same numbers up to rounding (≤ 1e-12 relative, tested):
 * - without a workspace: per vertex its (r, s, t), weights and the contraction with partials, as a
 *   normals pass does; nothing kept;
 * - with the caller's workspace (./ffd-workspace.ts): the per-vertex tables of ./vertex-tables.ts
 *   are made once for the mesh and the frame, and the partials of the sum are kept and updated by
 *   the nodes moved since (a drag moves one): the next drag start is then table look-ups and a few
 *   cross products a vertex, instead of a full contraction.
 * Trap: the workspace's tables are for ONE mesh at a time (checked value by value, so a different
 * mesh rebuilds them rather than giving wrong numbers). No module-level state.
 */
import type { Lattice } from './lattices';
import { fillBernsteinWeightsAndDerivatives as fillBernsteinWeightsAndDerivatives_, fillBernsteinWeightsAndDerivativesAt as fillBernsteinWeightsAndDerivativesAt_ } from './bernstein';
import { contractWithPartials as contractWithPartials_, contractWithPartialsCubicPower as contractWithPartialsCubicPower_, cubicPowerBasis as cubicPowerBasis_ } from './contract';
import { NORMAL_BASIS_STRIDE as NORMAL_BASIS_STRIDE_, writeIdentityNormalBasis as writeIdentityNormalBasis_, writeNormalBasisAt as writeNormalBasisAt_ } from './normals';
import { binomial as binomial_, boxVolumeInverse as boxVolumeInverse_, checkNormals as checkNormals_, controlPointOffset as controlPointOffset_, fillDual as fillDual_, insideParameter as insideParameter_ } from './ffd-frame';
import { ffdScratch, ffdTableKey, type FfdScratch, type FfdWorkspace } from './ffd-workspace';
import { newTables, refreshPartials, tablesMatch, type VertexTables } from './vertex-tables';

// Bound once to module constants (see ./ffd-deform.ts).
const fillBernsteinWeightsAndDerivatives = fillBernsteinWeightsAndDerivatives_, fillBernsteinWeightsAndDerivativesAt = fillBernsteinWeightsAndDerivativesAt_;
const contractWithPartials = contractWithPartials_, contractWithPartialsCubicPower = contractWithPartialsCubicPower_, cubicPowerBasis = cubicPowerBasis_;
const NORMAL_BASIS_STRIDE = NORMAL_BASIS_STRIDE_, writeIdentityNormalBasis = writeIdentityNormalBasis_, writeNormalBasisAt = writeNormalBasisAt_;
const binomial = binomial_, boxVolumeInverse = boxVolumeInverse_, checkNormals = checkNormals_, controlPointOffset = controlPointOffset_, fillDual = fillDual_, insideParameter = insideParameter_;

/**
 * The weight of one control point in every vertex, for dragging it (slide "Calcul de déformation":
 * X_def is linear in each P_ijk, so moving P_ijk by Δ moves a vertex by B_{l,i}(r)B_{m,j}(s)B_{n,k}(t)·Δ):
 * weights[v] = B_{l,i}(r_v)·B_{m,j}(s_v)·B_{n,k}(t_v) inside the box, 0 outside.
 * Compute it once when the drag starts; `applyControlPointDelta` then updates the mesh per frame.
 * @param lattice the lattice (only its frame and degrees matter, not where its points are).
 * @param src vertex positions x, y, z, … (length a multiple of 3), the UNDEFORMED mesh.
 * @param i the control point's index along R (0..l); j along S (0..m); k along T (0..n).
 * @param out receives one weight per vertex (length ≥ src.length / 3).
 * @param ws optional caller-owned workspace: the weights are then read from its per-vertex tables
 *   (made here if they are not there yet; controlPointNormalBasis reuses them).
 * @returns true, or false when the axes are coplanar (all weights 0, matching deformPositions,
 *   which then leaves the mesh unchanged).
 * @throws RangeError for indices outside the lattice or mis-sized arrays.
 */
export function controlPointWeights(
  lattice: Lattice, src: Float32Array, i: number, j: number, k: number, out: Float32Array, ws?: FfdWorkspace,
): boolean {
  controlPointOffset(lattice, i, j, k); // validates the indices
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  const count = src.length / 3;
  if (out.length < count) throw new RangeError('out needs one weight per vertex');
  const sc = ffdScratch(lattice, ws);
  if (!fillDual(lattice, sc.dual)) {
    out.fill(0, 0, count);
    return false;
  }
  const { origin, l, m, n } = lattice;
  if (ws) {
    const t = ffdTables(lattice, src, sc, ws);
    const { w, stride, inside } = t;
    const pi = i, pj = 2 * (l + 1) + j, pk = 2 * (l + 1) + 2 * (m + 1) + k;
    for (let v = 0, b = 0; v < count; v++, b += stride) out[v] = inside[v] === 0 ? 0 : w[b + pi]! * w[b + pj]! * w[b + pk]!;
    return true;
  }
  const d = sc.dual;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  const ox = origin[0], oy = origin[1], oz = origin[2];
  const bi = binomial(l, i), bj = binomial(m, j), bk = binomial(n, k);
  for (let v = 0; v < count; v++) {
    const dx = src[3 * v]! - ox, dy = src[3 * v + 1]! - oy, dz = src[3 * v + 2]! - oz;
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const t = insideParameter(d6 * dx + d7 * dy + d8 * dz);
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
 * @param ws optional caller-owned workspace (see the module header): the next drag start on the
 *   same mesh and frame costs a fraction of the first.
 * @returns true, or false when the axes are coplanar (then a basis that keeps the normals).
 * @throws RangeError for indices outside the lattice or mis-sized arrays.
 */
export function controlPointNormalBasis(
  lattice: Lattice, srcPositions: Float32Array, srcNormals: Float32Array, i: number, j: number, k: number, out: Float32Array,
  ws?: FfdWorkspace,
): boolean {
  controlPointOffset(lattice, i, j, k);
  checkNormals(srcPositions, srcNormals, srcNormals);
  if (out.length < (srcPositions.length / 3) * NORMAL_BASIS_STRIDE) throw new RangeError('out needs 6 floats per vertex');
  const sc = ffdScratch(lattice, ws);
  if (!fillDual(lattice, sc.dual)) {
    for (let v = 0, b = 0; v < srcPositions.length; v += 3, b += NORMAL_BASIS_STRIDE) {
      writeIdentityNormalBasis(out, b, srcNormals[v]!, srcNormals[v + 1]!, srcNormals[v + 2]!);
    }
    return false;
  }
  if (ws) basisFromTables(lattice, sc, ffdTables(lattice, srcPositions, sc, ws), srcNormals, i, j, k, out);
  else basisDirect(lattice, sc, srcPositions, srcNormals, i, j, k, out);
  return true;
}

// Without tables: per vertex, (r, s, t), the weights with their derivatives and the contraction
// with partials (in the power basis along k when n = 3, as deformNormals).
function basisDirect(
  lattice: Lattice, sc: FfdScratch, srcP: Float32Array, srcN: Float32Array, i: number, j: number, k: number, out: Float32Array,
): void {
  const { l, m, n, points: P, R, S, T } = lattice;
  const o = lattice.origin, ox = o[0], oy = o[1], oz = o[2];
  const { wr, ws, wt, dwr, dws, dwt, partials: res, dual: d } = sc;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  const detD = boxVolumeInverse(lattice);
  const Rx = R[0] * detD, Ry = R[1] * detD, Rz = R[2] * detD;
  const Sx = S[0] * detD, Sy = S[1] * detD, Sz = S[2] * detD;
  const Tx = T[0] * detD, Ty = T[1] * detD, Tz = T[2] * detD;
  const cubic = n === 3, C = sc.power;
  if (cubic) cubicPowerBasis(C, P, P.length / 3);
  for (let v = 0, b = 0; v < srcP.length; v += 3, b += NORMAL_BASIS_STRIDE) {
    const nx = srcN[v]!, ny = srcN[v + 1]!, nz = srcN[v + 2]!;
    const dx = srcP[v]! - ox, dy = srcP[v + 1]! - oy, dz = srcP[v + 2]! - oz;
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const t = insideParameter(d6 * dx + d7 * dy + d8 * dz);
    if (r !== r || s !== s || t !== t) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    fillBernsteinWeightsAndDerivatives(wr, dwr, l, r);
    fillBernsteinWeightsAndDerivatives(ws, dws, m, s);
    fillBernsteinWeightsAndDerivatives(wt, dwt, n, t);
    if (cubic) contractWithPartialsCubicPower(res, C, wr, dwr, 0, l + 1, ws, dws, m + 1, t);
    else contractWithPartials(res, P, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    writeNormalBasisAt(out, b, res, 3,
      Rx * nx + Ry * ny + Rz * nz, Sx * nx + Sy * ny + Sz * nz, Tx * nx + Ty * ny + Tz * nz,
      dwr[i]! * ws[j]! * wt[k]!, wr[i]! * dws[j]! * wt[k]!, wr[i]! * ws[j]! * dwt[k]!,
    );
  }
}

// The workspace's tables for this mesh and frame, made when they are not there.
function ffdTables(lattice: Lattice, src: Float32Array, sc: FfdScratch, ws: FfdWorkspace): VertexTables {
  const { l, m, n, origin: o } = lattice;
  const key = ffdTableKey(lattice);
  if (tablesMatch(ws.tables, 'ffd', src, key, l, m, n)) return ws.tables;
  const t = newTables('ffd', src, key, l, m, n, ws.tables);
  ws.tables = null; // until they are filled
  const { inside, params, w, stride } = t;
  const d = sc.dual;
  const d0 = d[0]!, d1 = d[1]!, d2 = d[2]!, d3 = d[3]!, d4 = d[4]!, d5 = d[5]!, d6 = d[6]!, d7 = d[7]!, d8 = d[8]!;
  const oS = 2 * (l + 1), oT = oS + 2 * (m + 1);
  for (let v = 0, b = 0; v < t.count; v++, b += stride) {
    const dx = src[3 * v]! - o[0], dy = src[3 * v + 1]! - o[1], dz = src[3 * v + 2]! - o[2];
    const r = insideParameter(d0 * dx + d1 * dy + d2 * dz);
    const s = insideParameter(d3 * dx + d4 * dy + d5 * dz);
    const u = insideParameter(d6 * dx + d7 * dy + d8 * dz);
    if (r !== r || s !== s || u !== u) continue; // inside[v] stays 0
    inside[v] = 1;
    params[3 * v] = r;
    params[3 * v + 1] = s;
    params[3 * v + 2] = u;
    fillBernsteinWeightsAndDerivativesAt(w, b, l, r);
    fillBernsteinWeightsAndDerivativesAt(w, b + oS, m, s);
    fillBernsteinWeightsAndDerivativesAt(w, b + oT, n, u);
  }
  ws.tables = t;
  return t;
}

// The partials of the sum for every inside vertex, afresh: the contraction of basisDirect, from
// the tables' parameters.
function freshPartials(lattice: Lattice, sc: FfdScratch, t: VertexTables): void {
  const { l, m, n, points: P } = lattice;
  const { wr, ws, wt, dwr, dws, dwt, partials: res } = sc;
  const M = t.partials ?? new Float64Array(t.count * 9);
  const cubic = n === 3, C = sc.power;
  if (cubic) cubicPowerBasis(C, P, P.length / 3);
  const { inside, params } = t;
  for (let v = 0, p = 0; v < t.count; v++, p += 9) {
    if (inside[v] === 0) continue;
    const r = params[3 * v]!, s = params[3 * v + 1]!, u = params[3 * v + 2]!;
    fillBernsteinWeightsAndDerivatives(wr, dwr, l, r);
    fillBernsteinWeightsAndDerivatives(ws, dws, m, s);
    if (cubic) {
      contractWithPartialsCubicPower(res, C, wr, dwr, 0, l + 1, ws, dws, m + 1, u);
    } else {
      fillBernsteinWeightsAndDerivatives(wt, dwt, n, u);
      contractWithPartials(res, P, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    }
    for (let c = 0; c < 9; c++) M[p + c] = res[3 + c]!;
  }
  t.partials = M;
  t.points = P.slice();
  t.updates = 0;
}

function basisFromTables(
  lattice: Lattice, sc: FfdScratch, t: VertexTables, srcN: Float32Array, i: number, j: number, k: number, out: Float32Array,
): void {
  if (!refreshPartials(t, lattice.points, 'rst')) freshPartials(lattice, sc, t);
  const { l, m, R, S, T } = lattice;
  const detD = boxVolumeInverse(lattice);
  const Rx = R[0] * detD, Ry = R[1] * detD, Rz = R[2] * detD;
  const Sx = S[0] * detD, Sy = S[1] * detD, Sz = S[2] * detD;
  const Tx = T[0] * detD, Ty = T[1] * detD, Tz = T[2] * detD;
  const M = t.partials!, { w, stride, inside } = t;
  const oS = 2 * (l + 1), oT = oS + 2 * (m + 1), n1 = lattice.n + 1;
  const pi = i, pdi = l + 1 + i, pj = oS + j, pdj = oS + m + 1 + j, pk = oT + k, pdk = oT + n1 + k;
  for (let v = 0, b = 0, q = 0, p = 0; v < t.count; v++, b += NORMAL_BASIS_STRIDE, q += stride, p += 9) {
    const nx = srcN[3 * v]!, ny = srcN[3 * v + 1]!, nz = srcN[3 * v + 2]!;
    if (inside[v] === 0) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    const wi = w[q + pi]!, wj = w[q + pj]!, wk = w[q + pk]!;
    writeNormalBasisAt(
      out, b, M, p,
      Rx * nx + Ry * ny + Rz * nz, Sx * nx + Sy * ny + Sz * nz, Tx * nx + Ty * ny + Tz * nz,
      w[q + pdi]! * wj * wk, wi * w[q + pdj]! * wk, wi * wj * w[q + pdk]!,
    );
  }
}
