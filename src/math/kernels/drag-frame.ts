/**
 * The per-frame drag updates, shared by FFD and EFFD (the sum is linear in the control points, so
 * a drag is the drag-start mesh plus each vertex's weight times Δ; the normal N₀ + U∧Δ from the
 * basis of `controlPointNormalBasis` / `handleNormalBasis`). Tested equal to a full pass on the
 * moved lattice (tests/unit/math/ffd.test.ts, effd.test.ts, kernels/ffd-drag.test.ts).
 * No module-level state, nothing allocated; `out` may be `base`.
 */
import type { Vec3 } from '../types';
import { checkMesh } from './ffd-frame';
import { NORMAL_BASIS_STRIDE as NORMAL_BASIS_STRIDE_ } from './normals';

const NORMAL_BASIS_STRIDE = NORMAL_BASIS_STRIDE_;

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
    const x = basis[b]! + (Uy * Dz - Uz * Dy), y = basis[b + 1]! + (Uz * Dx - Ux * Dz), z = basis[b + 2]! + (Ux * Dy - Uy * Dx);
    // normals.ts's writeUnit, written out: this is the drag frame's loop
    const len = Math.sqrt(x * x + y * y + z * z);
    if (len > 0 && len < Infinity) {
      const inv = 1 / len;
      outNormals[v] = x * inv;
      outNormals[v + 1] = y * inv;
      outNormals[v + 2] = z * inv;
    } else {
      outNormals[v] = outNormals[v + 1] = outNormals[v + 2] = 0;
    }
  }
}
