/**
 * FFD on a whole mesh, positions only: the slide's sum (slide "Calcul de déformation", the readable
 * form is ../ffd.ts's `deformPoint`) at every vertex, with its tuned kernels: the nested sums for
 * any degree, the sum over k written out for n = 3, and the affine short cut (a copy for the rest
 * lattice). Tested equal to `deformPoint` per vertex (tests/unit/math/kernels/ffd-deform.test.ts).
 *
 * Scratch: see ./ffd-workspace.ts (per call, or the caller's workspace). No module-level state.
 * Trap: `out` may be `src` itself; each vertex is read whole before it is written, so the aliased
 * call gives the same numbers (tested).
 */
import type { Lattice } from './lattices';
import { fillBernsteinWeights as fillBernsteinWeights_ } from './bernstein';
import { contractInto as contractInto_ } from './contract';
import { affineGrid as affineGrid_, checkLattice as checkLattice_, checkMesh as checkMesh_, coplanarAxes as coplanarAxes_, fillDual as fillDual_, insideParameter as insideParameter_, isRestLattice as isRestLattice_ } from './ffd-frame';
import { ffdScratch, type FfdScratch, type FfdWorkspace } from './ffd-workspace';

// Bound once to module constants: an unbundled module loader (Vitest's, where the benchmarks run)
// may turn every call through an import into a property read on a namespace object, which costs as
// much as a kernel's arithmetic in a loop over 100k vertices (docs/benchmarks.md, 2026-12-16).
const fillBernsteinWeights = fillBernsteinWeights_;
const contractInto = contractInto_;
const affineGrid = affineGrid_, checkLattice = checkLattice_, checkMesh = checkMesh_, coplanarAxes = coplanarAxes_, fillDual = fillDual_, insideParameter = insideParameter_, isRestLattice = isRestLattice_;

// The mesh kernel for any degree: the same sum as deformPoint, contracted as the slide nests it
// (over k, then j, then i; k is contiguous in P), so a vertex costs (l+1)(m+1)(n+1) + (l+1)(m+1) + (l+1)
// multiply-adds per coordinate instead of 3 multiplications more per control point.
function deformMesh(lattice: Lattice, sc: FfdScratch, src: Float32Array, out: Float32Array): void {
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
function deformMeshCubicT(lattice: Lattice, sc: FfdScratch, src: Float32Array, out: Float32Array): void {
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
 * Deforms a whole mesh (the slide's sum for every vertex; `deformPoint` per vertex, in Float32).
 * Nothing allocated per vertex; the scratch is the workspace's, or a few small arrays per call.
 * Vertices outside the box are copied unchanged. When the control points are an affine grid (in
 * particular the rest state, where FFD is the identity) the sum reduces to X_def = A + r a + s b + t c
 * and is evaluated that way (a plain copy for the rest state).
 * @param lattice the lattice.
 * @param src vertex positions x, y, z, x, y, z, … (length a multiple of 3); not modified unless out is src.
 * @param out receives the deformed positions (length ≥ src.length); may be src itself.
 * @param ws optional caller-owned scratch (createFfdWorkspace); without it, allocated per call.
 * @returns true, or false when the axes are coplanar (out is then a copy of src).
 * @throws RangeError when src.length is not a multiple of 3 or out is shorter than src.
 */
export function deformPositions(lattice: Lattice, src: Float32Array, out: Float32Array, ws?: FfdWorkspace): boolean {
  checkMesh(src, out);
  checkLattice(lattice);
  // the two short cuts first, without any array (a lesson with an undeformed lattice calls this on every update)
  const coplanar = coplanarAxes(lattice);
  if (coplanar || isRestLattice(lattice)) {
    if (out !== src) out.set(src);
    return !coplanar;
  }
  const sc = ffdScratch(lattice, ws);
  fillDual(lattice, sc.dual);
  if (affineGrid(lattice, sc.affine)) {
    deformAffine(lattice, sc.dual, sc.affine, src, out);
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

