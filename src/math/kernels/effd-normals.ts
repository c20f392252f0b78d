/**
 * EFFD normals on a whole mesh (slides "Calcul de la normale au point déformé", "Matrice des
 * cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n per vertex, normalised, from the folded sum's partials
 * (`foldedPartials`, in the power basis along k when n = 3), alone or in one pass with the
 * positions, for the slide's sum and for the sum of the moves. The readable form is barr.ts's
 * `deformNormal(deformJacobianCylindrical(lattice, X), n)` (../effd.ts); tested equal to it
 * (tests/unit/math/effd.test.ts, tests/unit/math/kernels/effd-normals.test.ts).
 *
 * Scratch: per call, or the caller's workspace (./effd-workspace.ts). No module-level state.
 * Trap: a vertex on the axis (within AXIS_NUDGE·radius) takes the normal just off it, at the angle
 * π/l, where the angle, hence J, is defined. With a workspace whose drag tables are for this mesh
 * and cylinder, a pass also keeps the partials of the slide's sum (before the identity's) there,
 * for the next drag start (./effd-drag.ts).
 */
import type { CylindricalLattice } from './lattices';
import { fillBernsteinWeightsAndDerivatives as fillBernsteinWeightsAndDerivatives_ } from './bernstein';
import { contractWithPartials as contractWithPartials_, contractWithPartialsCubicPower as contractWithPartialsCubicPower_ } from './contract';
import { writeCofactorNormal as writeCofactorNormal_, writeUnit as writeUnit_ } from './normals';
import { checkNormals as checkNormals_, copyUnitNormals as copyUnitNormals_ } from './ffd-frame';
import { addIdentityPartials as addIdentityPartials_, AXIS_NUDGE as AXIS_NUDGE_, checkMesh as checkMesh_, degenerate as degenerate_, insideHeight as insideHeight_, insideRadial as insideRadial_, TWO_PI as TWO_PI_ } from './effd-frame';
import { prepareNormals } from './effd-net';
import { effdScratch, matchingEffdTables, type EffdScratch, type EffdWorkspace } from './effd-workspace';
import { keptPartials, partialsToKeep } from './vertex-tables';

// Bound once to module constants (see ./ffd-deform.ts).
const fillBernsteinWeightsAndDerivatives = fillBernsteinWeightsAndDerivatives_;
const contractWithPartials = contractWithPartials_, contractWithPartialsCubicPower = contractWithPartialsCubicPower_;
const writeCofactorNormal = writeCofactorNormal_, writeUnit = writeUnit_;
const checkNormals = checkNormals_, copyUnitNormals = copyUnitNormals_;
const addIdentityPartials = addIdentityPartials_, AXIS_NUDGE = AXIS_NUDGE_, checkMesh = checkMesh_, degenerate = degenerate_, insideHeight = insideHeight_, insideRadial = insideRadial_, TWO_PI = TWO_PI_;

// The folded sum and its partials at (r, s, t) into sc.partials, in the order (s, r, t):
// res[3..5] = ∂/∂s, res[6..8] = ∂/∂r, res[9..11] = ∂/∂t (the folded net has j slowest).
export function foldedPartials(lattice: CylindricalLattice, sc: EffdScratch, r: number, s: number, t: number): void {
  const { l, m, n } = lattice;
  const { wr, ws, wt, dr, ds, dt, partials: res, net } = sc;
  const { table: F, axis: A, rings, axisMerged } = net;
  fillBernsteinWeightsAndDerivatives(wr, dr, l, r);
  if (rings === l) {
    wr[0]! += wr[l]!;
    dr[0]! += dr[l]!;
  }
  fillBernsteinWeightsAndDerivatives(ws, ds, m, s);
  const j0 = axisMerged ? 1 : 0;
  if (n === 3) {
    contractWithPartialsCubicPower(res, net.power, ws, ds, j0, m + 1, wr, dr, rings, t);
    if (!axisMerged) return;
    fillBernsteinWeightsAndDerivatives(wt, dt, n, t);
  } else {
    fillBernsteinWeightsAndDerivatives(wt, dt, n, t);
    contractWithPartials(res, F, ws, ds, j0, m + 1, wr, dr, rings, wt, dt, n + 1);
    if (!axisMerged) return;
  }
  // the merged axis: Σᵢ B_l,i(r) = 1 and Σᵢ B′_l,i(r) = 0, so it adds to the point, ∂/∂s and ∂/∂t only
  let Xa = 0, Ya = 0, Za = 0, Xt = 0, Yt = 0, Zt = 0;
  for (let k = 0, q = 0; k <= n; k++, q += 3) {
    const w = wt[k]!, dw = dt[k]!;
    Xa += w * A[q]!;
    Ya += w * A[q + 1]!;
    Za += w * A[q + 2]!;
    Xt += dw * A[q]!;
    Yt += dw * A[q + 1]!;
    Zt += dw * A[q + 2]!;
  }
  const w = ws[0]!, dw = ds[0]!;
  res[0]! += w * Xa;
  res[1]! += w * Ya;
  res[2]! += w * Za;
  res[3]! += dw * Xa;
  res[4]! += dw * Ya;
  res[5]! += dw * Za;
  res[9]! += w * Xt;
  res[10]! += w * Yt;
  res[11]! += w * Zt;
}

// The mesh kernel for normals (and positions when outP is given). N = M̃·(D̃ n) (ffd.ts's
// writeCofactorNormal) with M = [∂/∂s ∂/∂r ∂/∂t] and D̃ n, the rows of D being ∇s, ∇r, ∇t, equal to
// ((∇r∧∇t)·n, (∇t∧∇s)·n, (∇s∧∇r)·n) = (σR(dx nx + dy ny), 2πσρ(dx ny − dy nx), ρ|h| nz)/(2πρ²R|h|),
// σ the sign of the height; the positive factor is dropped, since N is normalised.
function deformCylindricalNormals(
  lattice: CylindricalLattice, sc: EffdScratch, srcP: Float32Array, srcN: Float32Array, outP: Float32Array | null, outN: Float32Array,
  addIdentity: boolean, keep: Float64Array | null,
): void {
  const { l, radius, height } = lattice;
  const res = sc.partials;
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  const sigmaR = height > 0 ? radius : -radius, sigma2Pi = height > 0 ? TWO_PI : -TWO_PI, absH = Math.abs(height);
  const nudge = AXIS_NUDGE * radius, nudgeX = nudge * Math.cos(Math.PI / l), nudgeY = nudge * Math.sin(Math.PI / l);
  for (let v = 0; v < srcP.length; v += 3) {
    const x = srcP[v]!, y = srcP[v + 1]!, z = srcP[v + 2]!;
    const nx = srcN[v]!, ny = srcN[v + 1]!, nz = srcN[v + 2]!;
    let dx = x - cx, dy = y - cy;
    let rho = Math.sqrt(dx * dx + dy * dy);
    const s = insideRadial(rho / radius);
    const t = insideHeight((z - cz) / height);
    if (s !== s || t !== t) {
      if (outP !== null) {
        outP[v] = x;
        outP[v + 1] = y;
        outP[v + 2] = z;
      }
      writeUnit(outN, v, nx, ny, nz);
      continue;
    }
    let angle = Math.atan2(dy, dx); // angleParameter(dx, dy), written out in the per-vertex loop
    if (angle < 0) angle += TWO_PI;
    let r = angle / TWO_PI;
    if (!(r < 1)) r = 0;
    foldedPartials(lattice, sc, r, s, t);
    if (outP !== null) {
      outP[v] = addIdentity ? res[0]! + x : res[0]!;
      outP[v + 1] = addIdentity ? res[1]! + y : res[1]!;
      outP[v + 2] = addIdentity ? res[2]! + z : res[2]!;
    }
    if (keep !== null && rho >= nudge) for (let q = 0, p = 3 * v; q < 9; q++) keep[p + q] = res[3 + q]!;
    if (rho < nudge) {
      // on (or next to) the axis the angle is undefined: take the normal just off it, at the angle
      // π/l (inside the first sector, away from the seam)
      dx = nudgeX;
      dy = nudgeY;
      rho = nudge;
      foldedPartials(lattice, sc, 0.5 / l, AXIS_NUDGE, t);
    }
    if (addIdentity) addIdentityPartials(res, 3, dx, dy, rho, radius, height);
    writeCofactorNormal(
      outN, v, res,
      sigmaR * (dx * nx + dy * ny),
      sigma2Pi * rho * (dx * ny - dy * nx),
      rho * absH * nz,
    );
  }
}


/**
 * The EFFD mesh's normals from the Jacobian (slides "Calcul de la normale au point déformé",
 * "Matrice des cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n at each vertex, what barr.ts's
 * `deformNormal(deformJacobianCylindrical(lattice, X), n)` gives, normalised for shading.
 * Nothing allocated per vertex; J̃ is formed as M̃·D̃ (the sum's partials, the parameters' gradients), never as a
 * matrix. Outside the cylinder J = I. A vertex on the axis (within 1e-6·radius of it, where the
 * angle is undefined) gets the normal at 1e-6·radius off the axis at the angle π/l; where N = 0
 * (a fold) the normal is (0, 0, 0).
 * @param lattice the cylindrical lattice.
 * @param srcPositions the UNDEFORMED positions x, y, z, … (length a multiple of 3).
 * @param srcNormals their normals (same length).
 * @param outNormals receives the unit normals; may be srcNormals.
 * @param ws optional caller-owned scratch (createEffdWorkspace).
 * @returns true, or false when the cylinder is degenerate (normals then srcNormals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformNormalsCylindrical(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array, ws?: EffdWorkspace,
): boolean {
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(lattice)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = effdScratch(lattice, ws);
  prepareNormals(lattice, sc.net);
  const kept = matchingEffdTables(lattice, srcPositions, ws);
  deformCylindricalNormals(lattice, sc, srcPositions, srcNormals, null, outNormals, false, kept && partialsToKeep(kept));
  if (kept) keptPartials(kept, lattice.points);
  return true;
}

/**
 * `deformPositionsCylindrical` and `deformNormalsCylindrical` in one pass, sharing the weights and
 * the contraction. Positions equal deformPositionsCylindrical's up to rounding (one Float32 ulp).
 * @param lattice the cylindrical lattice.
 * @param srcPositions the undeformed positions; srcNormals their normals.
 * @param outPositions receives the positions (may be srcPositions); outNormals the unit normals
 *   (may be srcNormals).
 * @param ws optional caller-owned scratch (createEffdWorkspace).
 * @returns true, or false when the cylinder is degenerate (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormalsCylindrical(
  lattice: CylindricalLattice,
  srcPositions: Float32Array,
  srcNormals: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array,
  ws?: EffdWorkspace,
): boolean {
  checkMesh(srcPositions, outPositions, 3);
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(lattice)) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = effdScratch(lattice, ws);
  prepareNormals(lattice, sc.net);
  const kept = matchingEffdTables(lattice, srcPositions, ws);
  deformCylindricalNormals(lattice, sc, srcPositions, srcNormals, outPositions, outNormals, false, kept && partialsToKeep(kept));
  if (kept) keptPartials(kept, lattice.points);
  return true;
}


/**
 * Positions and unit normals of a mesh moved by the sum of the moves, in one pass: N = J̃ n with
 * J = I + J_Δ (the identity's partials added to the sum's before the cofactor product), normalised;
 * axis vertices as in deformNormalsCylindrical.
 * @param moves the lattice of moves; srcPositions, srcNormals the undeformed mesh.
 * @param outPositions receives the positions (may be srcPositions); outNormals the normals (may be srcNormals).
 * @param ws optional caller-owned scratch (createEffdWorkspace).
 * @returns true, or false when the cylinder is degenerate (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormalsCylindricalMoves(
  moves: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, outPositions: Float32Array, outNormals: Float32Array,
  ws?: EffdWorkspace,
): boolean {
  checkMesh(srcPositions, outPositions, 3);
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(moves)) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = effdScratch(moves, ws);
  prepareNormals(moves, sc.net);
  const kept = matchingEffdTables(moves, srcPositions, ws);
  deformCylindricalNormals(moves, sc, srcPositions, srcNormals, outPositions, outNormals, true, kept && partialsToKeep(kept));
  if (kept) keptPartials(kept, moves.points);
  return true;
}

