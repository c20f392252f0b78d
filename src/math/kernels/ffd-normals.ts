/**
 * FFD normals on a whole mesh (slides "Calcul de la normale au point déformé", "Matrice des
 * cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n per vertex, normalised, alone or in one pass with the
 * positions. The readable form is barr.ts's `deformNormal(deformJacobian(lattice, X), n)` (../ffd.ts
 * for deformJacobian); tested equal to it (tests/unit/math/kernels/ffd-normals.test.ts and
 * tests/unit/math/ffd.test.ts).
 *
 * Scratch: see ./ffd-workspace.ts (per call, or the caller's workspace). No module-level state.
 * Trap: outNormals may be srcNormals and outPositions srcPositions (each vertex is read whole first).
 * With a workspace whose drag tables are for this mesh and frame (made by a drag start), the pass
 * also keeps the partials it computes there (9 numbers a vertex), so that the next drag start
 * (after a preset, a typed P, …) needs no contraction of its own.
 */
import type { Lattice } from './lattices';
import { fillBernsteinWeightsAndDerivatives as fillBernsteinWeightsAndDerivatives_ } from './bernstein';
import { contractWithPartials as contractWithPartials_, contractWithPartialsCubicPower as contractWithPartialsCubicPower_, cubicPowerBasis as cubicPowerBasis_ } from './contract';
import { writeCofactorNormal as writeCofactorNormal_, writeUnit as writeUnit_ } from './normals';
import { affineGrid as affineGrid_, boxVolumeInverse as boxVolumeInverse_, checkMesh as checkMesh_, checkNormals as checkNormals_, copyUnitNormals as copyUnitNormals_, fillDual as fillDual_, insideParameter as insideParameter_, isRestState as isRestState_ } from './ffd-frame';
import { ffdScratch, matchingFfdTables, type FfdScratch, type FfdWorkspace } from './ffd-workspace';
import { keptPartials, partialsToKeep } from './vertex-tables';

// Bound once to module constants (see ./ffd-deform.ts).
const fillBernsteinWeightsAndDerivatives = fillBernsteinWeightsAndDerivatives_;
const contractWithPartials = contractWithPartials_, contractWithPartialsCubicPower = contractWithPartialsCubicPower_, cubicPowerBasis = cubicPowerBasis_;
const writeCofactorNormal = writeCofactorNormal_, writeUnit = writeUnit_;
const affineGrid = affineGrid_, boxVolumeInverse = boxVolumeInverse_, checkMesh = checkMesh_, checkNormals = checkNormals_, copyUnitNormals = copyUnitNormals_, fillDual = fillDual_, insideParameter = insideParameter_, isRestState = isRestState_;

// The mesh kernel for normals (and, when outP is given, positions): per vertex the sum and its
// partials in one contraction (contractWithPartials), then N = M̃·(D̃ n) (writeCofactorNormal), with
// D̃ n = det(D)·(R·n, S·n, T·n), D⁻¹ being [R S T].
function deformMeshNormals(
  lattice: Lattice, sc: FfdScratch, srcP: Float32Array, srcN: Float32Array, outP: Float32Array | null, outN: Float32Array,
  keep: Float64Array | null,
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
    if (keep !== null) for (let c = 0, p = 3 * v; c < 9; c++) keep[p + c] = res[3 + c]!;
    writeCofactorNormal(outN, v, res, Rx * nx + Ry * ny + Rz * nz, Sx * nx + Sy * ny + Sz * nz, Tx * nx + Ty * ny + Tz * nz);
  }
}


/**
 * The deformed mesh's normals from the deformation's Jacobian (slides "Calcul de la normale au
 * point déformé", "Matrice des cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n at each vertex (what
 * barr.ts's `deformNormal(deformJacobian(lattice, X), n)` gives), normalised for shading. Never
 * the naive J n, which carries normals as if they were points. Nothing allocated per vertex
 * (scratch: the workspace's or per call), computed as J̃ = M̃·D̃ (M the partials of the Bernstein sum, D the gradients of r, s, t)
 * so that no 3×3 matrix is formed per vertex. Outside the box, J = I (the normal is normalised).
 * Where N = 0 (the lattice folds the surface onto a line) the normal is written as (0, 0, 0).
 * @param lattice the lattice.
 * @param srcPositions the UNDEFORMED positions x, y, z, … (length a multiple of 3).
 * @param srcNormals their normals (same length; any non-zero length).
 * @param outNormals receives the unit normals (length ≥ srcPositions.length); may be srcNormals.
 * @param ws optional caller-owned scratch (createFfdWorkspace).
 * @returns true, or false when the axes are coplanar (outNormals are then srcNormals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformNormals(
  lattice: Lattice, srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array, ws?: FfdWorkspace,
): boolean {
  checkNormals(srcPositions, srcNormals, outNormals);
  const sc = ffdScratch(lattice, ws);
  if (!fillDual(lattice, sc.dual)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  if (affineGrid(lattice, sc.affine) && isRestState(lattice, sc.affine)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return true;
  }
  const kept = matchingFfdTables(lattice, srcPositions, ws);
  deformMeshNormals(lattice, sc, srcPositions, srcNormals, null, outNormals, kept && partialsToKeep(kept));
  if (kept) keptPartials(kept, lattice.points);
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
 * @param ws optional caller-owned scratch (createFfdWorkspace).
 * @returns true, or false when the axes are coplanar (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormals(
  lattice: Lattice,
  srcPositions: Float32Array,
  srcNormals: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array,
  ws?: FfdWorkspace,
): boolean {
  checkMesh(srcPositions, outPositions);
  checkNormals(srcPositions, srcNormals, outNormals);
  const sc = ffdScratch(lattice, ws);
  if (!fillDual(lattice, sc.dual) || (affineGrid(lattice, sc.affine) && isRestState(lattice, sc.affine))) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return fillDual(lattice, sc.dual);
  }
  const kept = matchingFfdTables(lattice, srcPositions, ws);
  deformMeshNormals(lattice, sc, srcPositions, srcNormals, outPositions, outNormals, kept && partialsToKeep(kept));
  if (kept) keptPartials(kept, lattice.points);
  return true;
}

