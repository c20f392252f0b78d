/**
 * EFFD on a whole mesh, positions only: the slide's sum over the cylindrical lattice (slide
 * "Extended Free Form Deformation"; the readable form is ../effd.ts's `deformPointCylindrical`,
 * and `deformPointCylindricalMoves` for X + Σ B ΔP) at every vertex, over the folded net
 * (./effd-net.ts), with the sum over k written out for n = 3. Tested equal to the readable forms
 * per vertex (tests/unit/math/kernels/effd-deform.test.ts, tests/unit/math/effd.test.ts).
 *
 * Scratch: per call, or the caller's workspace (./effd-workspace.ts). No module-level state.
 * Trap: `out` may be `src` (each vertex is read whole before it is written).
 */
import type { CylindricalLattice } from './lattices';
import { fillBernsteinByPowers as fillBernsteinByPowers_, fillBernsteinWeights as fillBernsteinWeights_ } from './bernstein';
import { checkMesh as checkMesh_, degenerate as degenerate_, insideHeight as insideHeight_, insideRadial as insideRadial_, TWO_PI as TWO_PI_ } from './effd-frame';
import { foldNet } from './effd-net';
import { effdScratch, type EffdScratch, type EffdWorkspace } from './effd-workspace';

// Bound once to module constants (see ./ffd-deform.ts).
const fillBernsteinByPowers = fillBernsteinByPowers_, fillBernsteinWeights = fillBernsteinWeights_;
const checkMesh = checkMesh_, degenerate = degenerate_, insideHeight = insideHeight_, insideRadial = insideRadial_, TWO_PI = TWO_PI_;

/**
 * Deforms a whole mesh by EFFD (`deformPointCylindrical` per vertex, in Float32), nothing allocated
 * per vertex (scratch: the workspace's or per call). Vertices outside the cylinder
 * are copied unchanged. The sum runs over the folded net (see FoldedNet: the seam's and the axis's
 * merged nodes summed once), which equals the slide's sum over all nodes up to rounding.
 * @param lattice the cylindrical lattice.
 * @param src vertex positions x, y, z, … (length a multiple of 3); not modified unless out is src.
 * @param out receives the deformed positions (length ≥ src.length); may be src itself.
 * @param ws optional caller-owned scratch (createEffdWorkspace).
 * @returns true, or false when the cylinder is degenerate (out is then a copy of src).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsCylindrical(lattice: CylindricalLattice, src: Float32Array, out: Float32Array, ws?: EffdWorkspace): boolean {
  checkMesh(src, out, 3);
  if (degenerate(lattice)) {
    if (out !== src) out.set(src);
    return false;
  }
  const sc = effdScratch(lattice, ws);
  foldNet(lattice, sc.net);
  if (lattice.n === 3) deformCylindricalCubicT(lattice, sc, src, out, false);
  else deformCylindrical(lattice, sc, src, out, false);
  return true;
}

// The mesh kernel for any degree n: per vertex, the parameters as cylindricalLocalCoords computes
// them (bit for bit), the three weight rows by the recurrence, then the folded sum over k, i, j.
function deformCylindrical(lattice: CylindricalLattice, sc: EffdScratch, src: Float32Array, out: Float32Array, addX: boolean): void {
  const { l, m, n, radius, height } = lattice;
  const { wr, ws, wt, net } = sc;
  const { table: F, axis: A, rings, axisMerged } = net;
  const fold = rings === l;
  const j0 = axisMerged ? 1 : 0;
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  for (let v = 0; v < src.length; v += 3) {
    const x = src[v]!, y = src[v + 1]!, z = src[v + 2]!;
    const dx = x - cx, dy = y - cy;
    const s = insideRadial(Math.sqrt(dx * dx + dy * dy) / radius);
    const t = insideHeight((z - cz) / height);
    if (s !== s || t !== t) {
      out[v] = x;
      out[v + 1] = y;
      out[v + 2] = z;
      continue;
    }
    let angle = Math.atan2(dy, dx); // angleParameter(dx, dy), written out in the per-vertex loop
    if (angle < 0) angle += TWO_PI;
    let r = angle / TWO_PI;
    if (!(r < 1)) r = 0;
    fillBernsteinWeights(wr, l, r);
    if (fold) wr[0]! += wr[l]!;
    fillBernsteinWeights(ws, m, s);
    fillBernsteinWeights(wt, n, t);
    let X = 0, Y = 0, Z = 0;
    if (axisMerged) {
      let Xa = 0, Ya = 0, Za = 0;
      for (let k = 0, q = 0; k <= n; k++, q += 3) {
        const w = wt[k]!;
        Xa += w * A[q]!;
        Ya += w * A[q + 1]!;
        Za += w * A[q + 2]!;
      }
      const w = ws[0]!;
      X = w * Xa;
      Y = w * Ya;
      Z = w * Za;
    }
    let p = 0;
    for (let j = j0; j <= m; j++) {
      let Xj = 0, Yj = 0, Zj = 0;
      for (let i = 0; i < rings; i++) {
        let Xi = 0, Yi = 0, Zi = 0;
        for (let k = 0; k <= n; k++, p += 3) {
          const w = wt[k]!;
          Xi += w * F[p]!;
          Yi += w * F[p + 1]!;
          Zi += w * F[p + 2]!;
        }
        const w = wr[i]!;
        Xj += w * Xi;
        Yj += w * Yi;
        Zj += w * Zi;
      }
      const w = ws[j]!;
      X += w * Xj;
      Y += w * Yj;
      Z += w * Zj;
    }
    if (addX) {
      X += x;
      Y += y;
      Z += z;
    }
    out[v] = X;
    out[v + 1] = Y;
    out[v + 2] = Z;
  }
}

// The same kernel with the sum over k written out for n = 3 (cubic in t, as FFD's 4×4×4 kernel).
function deformCylindricalCubicT(lattice: CylindricalLattice, sc: EffdScratch, src: Float32Array, out: Float32Array, addX: boolean): void {
  const { l, m, radius, height } = lattice;
  const { wr, ws, net, binomials } = sc;
  const { table: F, axis: A, rings, axisMerged } = net;
  const fold = rings === l;
  const j0 = axisMerged ? 1 : 0;
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  for (let v = 0; v < src.length; v += 3) {
    const x = src[v]!, y = src[v + 1]!, z = src[v + 2]!;
    const dx = x - cx, dy = y - cy;
    const s = insideRadial(Math.sqrt(dx * dx + dy * dy) / radius);
    const t = insideHeight((z - cz) / height);
    if (s !== s || t !== t) {
      out[v] = x;
      out[v + 1] = y;
      out[v + 2] = z;
      continue;
    }
    let angle = Math.atan2(dy, dx); // angleParameter(dx, dy), written out in the per-vertex loop
    if (angle < 0) angle += TWO_PI;
    let r = angle / TWO_PI;
    if (!(r < 1)) r = 0;
    fillBernsteinByPowers(wr, binomials, l, r);
    if (fold) wr[0]! += wr[l]!;
    fillBernsteinWeights(ws, m, s);
    const u = 1 - t, t2 = t * t, u2 = u * u;
    const w0 = u2 * u, w1 = 3 * t * u2, w2 = 3 * t2 * u, w3 = t2 * t;
    let X = 0, Y = 0, Z = 0;
    if (axisMerged) {
      const w = ws[0]!;
      X = w * (w0 * A[0]! + w1 * A[3]! + w2 * A[6]! + w3 * A[9]!);
      Y = w * (w0 * A[1]! + w1 * A[4]! + w2 * A[7]! + w3 * A[10]!);
      Z = w * (w0 * A[2]! + w1 * A[5]! + w2 * A[8]! + w3 * A[11]!);
    }
    let p = 0;
    for (let j = j0; j <= m; j++) {
      let Xj = 0, Yj = 0, Zj = 0;
      for (let i = 0; i < rings; i++, p += 12) {
        const w = wr[i]!;
        Xj += w * (w0 * F[p]! + w1 * F[p + 3]! + w2 * F[p + 6]! + w3 * F[p + 9]!);
        Yj += w * (w0 * F[p + 1]! + w1 * F[p + 4]! + w2 * F[p + 7]! + w3 * F[p + 10]!);
        Zj += w * (w0 * F[p + 2]! + w1 * F[p + 5]! + w2 * F[p + 8]! + w3 * F[p + 11]!);
      }
      const w = ws[j]!;
      X += w * Xj;
      Y += w * Yj;
      Z += w * Zj;
    }
    if (addX) {
      X += x;
      Y += y;
      Z += z;
    }
    out[v] = X;
    out[v + 1] = Y;
    out[v + 2] = Z;
  }
}

/**
 * A whole mesh moved by the sum of the moves (deformPointCylindricalMoves per vertex, in
 * Float32), with the folded kernels of deformPositionsCylindrical; nothing allocated per vertex.
 * @param moves the lattice of moves; src the positions; out receives them (may be src).
 * @param ws optional caller-owned scratch (createEffdWorkspace).
 * @returns true, or false when the cylinder is degenerate (out is then a copy of src).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsCylindricalMoves(moves: CylindricalLattice, src: Float32Array, out: Float32Array, ws?: EffdWorkspace): boolean {
  checkMesh(src, out, 3);
  if (degenerate(moves)) {
    if (out !== src) out.set(src);
    return false;
  }
  const sc = effdScratch(moves, ws);
  foldNet(moves, sc.net);
  if (moves.n === 3) deformCylindricalCubicT(moves, sc, src, out, true);
  else deformCylindrical(moves, sc, src, out, true);
  return true;
}

