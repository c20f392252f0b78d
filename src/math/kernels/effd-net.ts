/**
 * EFFD's folded control net, which is what makes its mesh kernels cheap: the sum
 * Σᵢ B_l,i(r) Pᵢ over the ring has only l distinct nodes when P_l = P_0 (the seam), so B_l,0 and
 * B_l,l are added first; and on the axis (s = 0) Σᵢ B_l,i(r) P_i0k = P_00k when every P_i0k is the
 * same point (partition of unity), so the axis costs n + 1 nodes instead of (l + 1)(n + 1).
 * For l = 8, m = 2, n = 3 that is 68 nodes instead of 108. Both are checked on the actual numbers
 * (exact equality), so a hand-built lattice whose merges do not hold still gets the plain sum.
 * Layout: table[((j·rings + i)·(n+1) + k)·3 + c] for the j it holds (j ≥ 1 when axisMerged), and
 * axis[k·3 + c] = P_00k.
 *
 * Trap: the folded sum equals the slide's sum over all nodes up to rounding only (tested to one
 * Float32 ulp on meshes, 1e-12 on points). No module-level state.
 */
import type { CylindricalLattice } from './lattices';
import { cubicPowerBasis as cubicPowerBasis_ } from './contract';

const cubicPowerBasis = cubicPowerBasis_;

export type FoldedNet = { table: Float64Array; axis: Float64Array; rings: number; axisMerged: boolean; power: Float64Array };

/** An empty net for a lattice of these degrees. */
export function newFoldedNet(lattice: CylindricalLattice): FoldedNet {
  const size = lattice.points.length;
  return { table: new Float64Array(size), axis: new Float64Array((lattice.n + 1) * 3), rings: lattice.l + 1, axisMerged: false, power: new Float64Array(size) };
}

/** Folds the lattice's nodes into `net` (see the module header). */
export function foldNet(lattice: CylindricalLattice, net: FoldedNet): void {
  const { l, m, n, points: P } = lattice;
  const stride = (m + 1) * (n + 1) * 3; // from node (i, j, k) to (i + 1, j, k)
  let seam = true;
  for (let q = 0; q < stride && seam; q++) seam = P[l * stride + q] === P[q];
  let axis = true;
  for (let i = 1; i <= l && axis; i++) {
    for (let q = 0; q < (n + 1) * 3 && axis; q++) axis = P[i * stride + q] === P[q];
  }
  const rings = seam ? l : l + 1;
  net.rings = rings;
  net.axisMerged = axis;
  for (let q = 0; q < (n + 1) * 3; q++) net.axis[q] = P[q]!;
  let p = 0;
  for (let j = axis ? 1 : 0; j <= m; j++) {
    for (let i = 0; i < rings; i++) {
      const o = (i * (m + 1) + j) * (n + 1) * 3;
      for (let q = 0; q < (n + 1) * 3; q++) net.table[p++] = P[o + q]!;
    }
  }
}

/** Once per normals pass: the folded net, and for n = 3 its power-basis form (contract.ts's cubicPowerBasis) in net.power. */
export function prepareNormals(lattice: CylindricalLattice, net: FoldedNet): void {
  foldNet(lattice, net);
  if (lattice.n !== 3) return;
  cubicPowerBasis(net.power, net.table, (lattice.m + (net.axisMerged ? 0 : 1)) * net.rings * 4);
}
