/**
 * The drag start of EFFD: one handle's weight in every vertex (`handleWeights`) and the normal
 * basis N₀, U of every vertex (`handleNormalBasis`, `handleNormalBasisMoves`), the twins of
 * ./ffd-drag.ts for the cylindrical lattice; a drag frame is then ./drag-frame.ts's multiply-add.
 * Readable forms: the weight is the sum of the slide's weights B_l,i(r)B_m,j(s)B_n,k(t) over the
 * handle's merged nodes (../effd.ts's `cylindricalWeights`), the basis the normal of
 * `deformJacobianCylindrical` and its derivative in Δ. Tested equal to them, with and without a
 * workspace (tests/unit/math/kernels/effd-drag.test.ts, tests/unit/math/effd.test.ts).
 *
 * Two paths, the same numbers up to rounding: per vertex from scratch, or with the caller's
 * workspace (./effd-workspace.ts), whose per-vertex tables (./vertex-tables.ts) keep every
 * vertex's parameters, weights and the partials of the sum, updated by the nodes moved since.
 * Trap: a vertex on the axis (within AXIS_NUDGE·radius) has its weight at the axis itself but its
 * normal basis just off it (as deformNormalsCylindrical); the tables hold the former, so the basis
 * of such a vertex (a handful on a mesh, if any) is always computed from scratch. No module-level
 * state.
 */
import type { CylindricalLattice } from './lattices';
import { fillBernsteinWeights as fillBernsteinWeights_, fillBernsteinWeightsAndDerivatives as fillBernsteinWeightsAndDerivatives_, fillBernsteinWeightsAndDerivativesAt as fillBernsteinWeightsAndDerivativesAt_ } from './bernstein';
import { NORMAL_BASIS_STRIDE as NORMAL_BASIS_STRIDE_, writeIdentityNormalBasis as writeIdentityNormalBasis_, writeNormalBasisAt as writeNormalBasisAt_ } from './normals';
import { checkNormals } from './ffd-frame';
import { addIdentityPartials as addIdentityPartials_, angleParameter as angleParameter_, AXIS_NUDGE as AXIS_NUDGE_, checkHandle as checkHandle_, checkMesh as checkMesh_, degenerate as degenerate_, handleNodes as handleNodes_, insideHeight as insideHeight_, insideRadial as insideRadial_, TWO_PI as TWO_PI_ } from './effd-frame';
import { prepareNormals } from './effd-net';
import { foldedPartials as foldedPartials_ } from './effd-normals';
import { effdScratch, effdTableKey, type EffdScratch, type EffdWorkspace } from './effd-workspace';
import { newTables, refreshPartials, tablesMatch, type VertexTables } from './vertex-tables';

// Bound once to module constants (see ./ffd-deform.ts).
const fillBernsteinWeights = fillBernsteinWeights_, fillBernsteinWeightsAndDerivatives = fillBernsteinWeightsAndDerivatives_, fillBernsteinWeightsAndDerivativesAt = fillBernsteinWeightsAndDerivativesAt_;
const NORMAL_BASIS_STRIDE = NORMAL_BASIS_STRIDE_, writeIdentityNormalBasis = writeIdentityNormalBasis_, writeNormalBasisAt = writeNormalBasisAt_;
const addIdentityPartials = addIdentityPartials_, angleParameter = angleParameter_, AXIS_NUDGE = AXIS_NUDGE_, checkHandle = checkHandle_, checkMesh = checkMesh_, degenerate = degenerate_, handleNodes = handleNodes_, insideHeight = insideHeight_, insideRadial = insideRadial_, TWO_PI = TWO_PI_;
const foldedPartials = foldedPartials_;

/** inside[v] of the tables: outside the cylinder, inside, inside on the axis (basis from scratch). */
const OUTSIDE = 0, INSIDE = 1, ON_AXIS = 2;

/**
 * The weight of one handle in every vertex, for dragging it: X_def is linear in the handles, and a
 * handle stands for all the nodes merged into it, so moving handle h by Δ moves a vertex by
 * w·Δ with w = Σ_{(i,j,k) bound to h} B_{l,i}(r)·B_{m,j}(s)·B_{n,k}(t) (0 outside the cylinder).
 * Compute it once when the drag starts; per frame, ffd.ts's `applyControlPointDelta(base, weights,
 * Δ, out)` then gives the mesh.
 * @param lattice the cylindrical lattice.
 * @param src vertex positions x, y, z, … (length a multiple of 3), the UNDEFORMED mesh.
 * @param h the handle (0 ≤ h < handleCount).
 * @param out receives one weight per vertex (length ≥ src.length / 3).
 * @param ws optional caller-owned workspace: the weights are then read from its per-vertex tables
 *   (made here if they are not there yet; the normal basis reuses them).
 * @returns true, or false when the cylinder is degenerate (all weights 0).
 * @throws RangeError for an unknown handle or mis-sized arrays.
 */
export function handleWeights(lattice: CylindricalLattice, src: Float32Array, h: number, out: Float32Array, ws?: EffdWorkspace): boolean {
  checkHandle(lattice, h);
  checkMesh(src, out, 1);
  const count = src.length / 3;
  if (degenerate(lattice)) {
    out.fill(0, 0, count);
    return false;
  }
  const { l, m, n, radius, height } = lattice;
  const nodes = Int32Array.from(handleNodes(lattice, h).flat()); // i, j, k per merged node
  const sc = effdScratch(lattice, ws);
  if (ws) {
    const t = effdTables(lattice, src, ws);
    const { w, stride, inside } = t;
    const oS = 2 * (l + 1), oT = oS + 2 * (m + 1);
    for (let q = 0; q < nodes.length; q += 3) {
      nodes[q + 1]! += oS;
      nodes[q + 2]! += oT;
    }
    for (let v = 0, b = 0; v < count; v++, b += stride) {
      let x = 0;
      if (inside[v] !== OUTSIDE) for (let q = 0; q < nodes.length; q += 3) x += w[b + nodes[q]!]! * w[b + nodes[q + 1]!]! * w[b + nodes[q + 2]!]!;
      out[v] = x;
    }
    return true;
  }
  const { wr, ws: wS, wt } = sc;
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  for (let v = 0; v < count; v++) {
    const dx = src[3 * v]! - cx, dy = src[3 * v + 1]! - cy;
    const s = insideRadial(Math.sqrt(dx * dx + dy * dy) / radius);
    const t = insideHeight((src[3 * v + 2]! - cz) / height);
    if (s !== s || t !== t) {
      out[v] = 0;
      continue;
    }
    const r = angleParameter(dx, dy);
    fillBernsteinWeights(wr, l, r);
    fillBernsteinWeights(wS, m, s);
    fillBernsteinWeights(wt, n, t);
    let x = 0;
    for (let q = 0; q < nodes.length; q += 3) x += wr[nodes[q]!]! * wS[nodes[q + 1]!]! * wt[nodes[q + 2]!]!;
    out[v] = x;
  }
  return true;
}

/**
 * What the normals need to follow the drag of handle h without a full pass (the EFFD twin of
 * ffd.ts's `controlPointNormalBasis`, with the same 6-float layout, so that ffd.ts's
 * `applyControlPointDeltaNormals(basis, Δ, out)` gives the normals per frame): per vertex N₀ and U
 * of N = N₀ + U∧Δ, formed from the partials of the sum in (s, r, t), D̃ n as
 * deformNormalsCylindrical forms it, and the gradient in (s, r, t) of the handle's weight
 * Σ_{(i,j,k) bound to h} B_l,i(r)B_m,j(s)B_n,k(t). Axis vertices use the point just off the axis,
 * as deformNormalsCylindrical does.
 * @param lattice the cylindrical lattice at drag start.
 * @param srcPositions the UNDEFORMED positions; srcNormals their normals.
 * @param h the handle (0 ≤ h < handleCount).
 * @param out receives NORMAL_BASIS_STRIDE = 6 floats per vertex.
 * @param ws optional caller-owned workspace (see the module header).
 * @returns true, or false when the cylinder is degenerate (then a basis that keeps the normals).
 * @throws RangeError for an unknown handle or mis-sized arrays.
 */
export function handleNormalBasis(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array, ws?: EffdWorkspace,
): boolean {
  return normalBasis(lattice, srcPositions, srcNormals, h, out, false, ws);
}

/**
 * handleNormalBasis for the sum of the moves (N = N₀ + U∧Δ while handle h moves by Δ, with J =
 * I + J_Δ), for ffd.ts's applyControlPointDeltaNormals; the positions follow with handleWeights
 * (the same weights: the sum is linear in the handles either way) and applyControlPointDelta.
 * @param moves the lattice of moves at drag start; the rest as in handleNormalBasis.
 * @returns true, or false when the cylinder is degenerate.
 * @throws RangeError for an unknown handle or mis-sized arrays.
 */
export function handleNormalBasisMoves(
  moves: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array, ws?: EffdWorkspace,
): boolean {
  return normalBasis(moves, srcPositions, srcNormals, h, out, true, ws);
}

/** What every vertex's basis needs: the handle's nodes, the unfolded weight rows, the cylinder's constants. */
type BasisContext = {
  lattice: CylindricalLattice; sc: EffdScratch; nodes: Int32Array; addIdentity: boolean;
  wr: Float64Array; dr: Float64Array; ws: Float64Array; ds: Float64Array; wt: Float64Array; dt: Float64Array;
};

function normalBasis(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array, addIdentity: boolean,
  ws?: EffdWorkspace,
): boolean {
  checkHandle(lattice, h);
  checkNormals(srcPositions, srcNormals, srcNormals);
  if (out.length < (srcPositions.length / 3) * NORMAL_BASIS_STRIDE) throw new RangeError('out needs 6 floats per vertex');
  const sc = effdScratch(lattice, ws);
  if (degenerate(lattice)) {
    for (let v = 0, b = 0; v < srcPositions.length; v += 3, b += NORMAL_BASIS_STRIDE) {
      writeIdentityNormalBasis(out, b, srcNormals[v]!, srcNormals[v + 1]!, srcNormals[v + 2]!);
    }
    return false;
  }
  prepareNormals(lattice, sc.net);
  const { l, m, n } = lattice;
  // unfolded weights for the handle's own sum (the folded ones add B_l,l into B_l,0)
  const ctx: BasisContext = {
    lattice, sc, nodes: Int32Array.from(handleNodes(lattice, h).flat()), addIdentity,
    wr: new Float64Array(l + 1), dr: new Float64Array(l + 1), ws: new Float64Array(m + 1),
    ds: new Float64Array(m + 1), wt: new Float64Array(n + 1), dt: new Float64Array(n + 1),
  };
  if (ws) {
    basisFromTables(ctx, effdTables(lattice, srcPositions, ws), srcPositions, srcNormals, out);
    return true;
  }
  basisDirect(ctx, srcPositions, srcNormals, out);
  return true;
}

// Every vertex's basis from scratch (basisAt's steps, written in the loop).
function basisDirect(ctx: BasisContext, srcPositions: Float32Array, srcNormals: Float32Array, out: Float32Array): void {
  const { lattice, sc, nodes, addIdentity, wr, dr, ws, ds, wt, dt } = ctx;
  const { l, m, n, radius, height } = lattice;
  const res = sc.partials;
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  const sigmaR = height > 0 ? radius : -radius, sigma2Pi = height > 0 ? TWO_PI : -TWO_PI, absH = Math.abs(height);
  const nudge = AXIS_NUDGE * radius, nudgeX = nudge * Math.cos(Math.PI / l), nudgeY = nudge * Math.sin(Math.PI / l);
  for (let v = 0, b = 0; v < srcPositions.length; v += 3, b += NORMAL_BASIS_STRIDE) {
    const nx = srcNormals[v]!, ny = srcNormals[v + 1]!, nz = srcNormals[v + 2]!;
    let dx = srcPositions[v]! - cx, dy = srcPositions[v + 1]! - cy;
    let rho = Math.sqrt(dx * dx + dy * dy);
    let s = insideRadial(rho / radius);
    const t = insideHeight((srcPositions[v + 2]! - cz) / height);
    if (s !== s || t !== t) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    let r: number;
    if (rho < nudge) {
      dx = nudgeX;
      dy = nudgeY;
      rho = nudge;
      r = 0.5 / l;
      s = AXIS_NUDGE;
    } else {
      r = angleParameter(dx, dy);
    }
    foldedPartials(lattice, sc, r, s, t);
    if (addIdentity) {
      // addIdentityPartials(res, 3, …) written out: this loop runs per vertex
      res[3]! += (radius * dx) / rho;
      res[4]! += (radius * dy) / rho;
      res[6]! += -TWO_PI * dy;
      res[7]! += TWO_PI * dx;
      res[11]! += height;
    }
    fillBernsteinWeightsAndDerivatives(wr, dr, l, r);
    fillBernsteinWeightsAndDerivatives(ws, ds, m, s);
    fillBernsteinWeightsAndDerivatives(wt, dt, n, t);
    let gs = 0, gr = 0, gt = 0;
    for (let q = 0; q < nodes.length; q += 3) {
      const i = nodes[q]!, j = nodes[q + 1]!, k = nodes[q + 2]!;
      gs += wr[i]! * ds[j]! * wt[k]!;
      gr += dr[i]! * ws[j]! * wt[k]!;
      gt += wr[i]! * ws[j]! * dt[k]!;
    }
    writeNormalBasisAt(out, b, res, 3, sigmaR * (dx * nx + dy * ny), sigma2Pi * rho * (dx * ny - dy * nx), rho * absH * nz, gs, gr, gt);
  }
}

// The workspace's tables for this mesh and cylinder: per vertex r, s, t as handleWeights takes
// them, dx, dy, ρ, and the unfolded weight rows with their derivatives.
function effdTables(lattice: CylindricalLattice, src: Float32Array, ws: EffdWorkspace): VertexTables {
  const { l, m, n, radius, height, baseCenter: c } = lattice;
  const key = effdTableKey(lattice);
  if (tablesMatch(ws.tables, 'effd', src, key, l, m, n)) return ws.tables;
  const t = newTables('effd', src, key, l, m, n, ws.tables);
  ws.tables = null; // until they are filled
  const { inside, params, w, stride } = t;
  const G = t.geometry!;
  const oS = 2 * (l + 1), oT = oS + 2 * (m + 1), nudge = AXIS_NUDGE * radius;
  for (let v = 0, b = 0; v < t.count; v++, b += stride) {
    const dx = src[3 * v]! - c[0], dy = src[3 * v + 1]! - c[1];
    const rho = Math.sqrt(dx * dx + dy * dy);
    const s = insideRadial(rho / radius);
    const u = insideHeight((src[3 * v + 2]! - c[2]) / height);
    if (s !== s || u !== u) continue; // OUTSIDE
    const r = angleParameter(dx, dy);
    inside[v] = rho < nudge ? ON_AXIS : INSIDE;
    params[3 * v] = r;
    params[3 * v + 1] = s;
    params[3 * v + 2] = u;
    G[3 * v] = dx;
    G[3 * v + 1] = dy;
    G[3 * v + 2] = rho;
    fillBernsteinWeightsAndDerivativesAt(w, b, l, r);
    fillBernsteinWeightsAndDerivativesAt(w, b + oS, m, s);
    fillBernsteinWeightsAndDerivativesAt(w, b + oT, n, u);
  }
  ws.tables = t;
  return t;
}

// The folded sum's partials (s, r, t) of every INSIDE vertex afresh (the net prepared by normalBasis).
function freshPartials(lattice: CylindricalLattice, sc: EffdScratch, t: VertexTables): void {
  const M = t.partials ?? new Float64Array(t.count * 9);
  const { inside, params } = t;
  const res = sc.partials;
  for (let v = 0, p = 0; v < t.count; v++, p += 9) {
    if (inside[v] !== INSIDE) continue;
    foldedPartials(lattice, sc, params[3 * v]!, params[3 * v + 1]!, params[3 * v + 2]!);
    for (let q = 0; q < 9; q++) M[p + q] = res[3 + q]!;
  }
  t.partials = M;
  t.points = lattice.points.slice();
  t.updates = 0;
}

function basisFromTables(ctx: BasisContext, t: VertexTables, srcP: Float32Array, srcN: Float32Array, out: Float32Array): void {
  const { lattice, sc, nodes, addIdentity } = ctx;
  if (!refreshPartials(t, lattice.points, 'srt')) freshPartials(lattice, sc, t);
  const { l, m, radius, height } = lattice;
  const sigmaR = height > 0 ? radius : -radius, sigma2Pi = height > 0 ? TWO_PI : -TWO_PI, absH = Math.abs(height);
  const M = t.partials!, G = t.geometry!, { w, stride, inside } = t;
  const res = sc.partials;
  const oS = 2 * (l + 1), oT = oS + 2 * (m + 1), l1 = l + 1, m1 = m + 1, n1 = lattice.n + 1;
  for (let v = 0, b = 0, q = 0, p = 0; v < t.count; v++, b += NORMAL_BASIS_STRIDE, q += stride, p += 9) {
    const nx = srcN[3 * v]!, ny = srcN[3 * v + 1]!, nz = srcN[3 * v + 2]!;
    const where = inside[v];
    if (where === OUTSIDE) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    if (where === ON_AXIS) {
      // (a few vertices, if any: views of one vertex)
      basisDirect(ctx, srcP.subarray(3 * v, 3 * v + 3), srcN.subarray(3 * v, 3 * v + 3), out.subarray(b, b + NORMAL_BASIS_STRIDE));
      continue;
    }
    let gs = 0, gr = 0, gt = 0;
    for (let e = 0; e < nodes.length; e += 3) {
      const i = q + nodes[e]!, j = q + oS + nodes[e + 1]!, k = q + oT + nodes[e + 2]!;
      const wi = w[i]!, wj = w[j]!, wk = w[k]!;
      gs += wi * w[j + m1]! * wk;
      gr += w[i + l1]! * wj * wk;
      gt += wi * wj * w[k + n1]!;
    }
    const dx = G[3 * v]!, dy = G[3 * v + 1]!, rho = G[3 * v + 2]!;
    const m0 = sigmaR * (dx * nx + dy * ny), mr = sigma2Pi * rho * (dx * ny - dy * nx), mt = rho * absH * nz;
    if (addIdentity) {
      for (let e = 0; e < 9; e++) res[3 + e] = M[p + e]!;
      addIdentityPartials(res, 3, dx, dy, rho, radius, height);
      writeNormalBasisAt(out, b, res, 3, m0, mr, mt, gs, gr, gt);
    } else {
      writeNormalBasisAt(out, b, M, p, m0, mr, mt, gs, gr, gt);
    }
  }
}
