/**
 * The EFFD mesh functions' working memory, owned by the caller: `createEffdWorkspace()` once, then
 * pass it as the last argument of the mesh functions of ../effd.ts (deformPositionsCylindrical, the
 * normals, handleWeights, handleNormalBasis and their `…Moves` twins).
 *
 * Trap (why it is a parameter and not hidden): the scratch used to live on a module-level WeakMap
 * keyed by the lattice. Now, without a workspace, a function allocates its scratch per call (the
 * folded net and a few rows: at most (l+1)(m+1)(n+1)·3 numbers twice, nothing per vertex) and keeps
 * nothing; with one, the scratch is reused and the drag start keeps per-vertex tables
 * (./vertex-tables.ts: weights, derivatives and partials, ≈ 350 bytes a vertex for l = 8, m = 2,
 * n = 3), checked against the positions, the cylinder and the degrees on every call.
 * One workspace serves one mesh at a time; `release()` frees the memory.
 */
import type { CylindricalLattice } from './lattices';
import { binomialRow } from './bernstein';
import { checkCylinder } from './effd-frame';
import { newFoldedNet, type FoldedNet } from './effd-net';
import { tablesMatch, type VertexTables } from './vertex-tables';

/** The scratch of one vertex and one mesh pass, sized for one lattice's degrees. */
export type EffdScratch = {
  readonly l: number; readonly m: number; readonly n: number;
  readonly wr: Float64Array; readonly ws: Float64Array; readonly wt: Float64Array;
  readonly dr: Float64Array; readonly ds: Float64Array; readonly dt: Float64Array;
  readonly net: FoldedNet;
  /** the sum and its partials, from contractWithPartials */
  readonly partials: Float64Array;
  /** C(l, i) for i = 0..l. */
  readonly binomials: Float64Array;
};

/** The caller-owned memory of the EFFD mesh functions (see the module header). */
export type EffdWorkspace = {
  /** Internal: the scratch of the last lattice's degrees. */
  scratch: EffdScratch | null;
  /** Internal: the drag start's per-vertex tables. */
  tables: VertexTables | null;
  /** Frees the tables and the scratch (the workspace stays usable). */
  release(): void;
};

/** A new, empty workspace for the EFFD mesh functions. */
export function createEffdWorkspace(): EffdWorkspace {
  const ws: EffdWorkspace = {
    scratch: null,
    tables: null,
    release() {
      ws.scratch = null;
      ws.tables = null;
    },
  };
  return ws;
}

/** The scratch for this lattice's degrees (the workspace's when it fits). @throws RangeError for points of the wrong length. */
export function effdScratch(lattice: CylindricalLattice, ws?: EffdWorkspace): EffdScratch {
  checkCylinder(lattice);
  const { l, m, n } = lattice;
  const old = ws?.scratch;
  if (old && old.l === l && old.m === m && old.n === n) return old;
  const sc: EffdScratch = {
    l, m, n,
    wr: new Float64Array(l + 1), ws: new Float64Array(m + 1), wt: new Float64Array(n + 1),
    dr: new Float64Array(l + 1), ds: new Float64Array(m + 1), dt: new Float64Array(n + 1),
    binomials: binomialRow(l),
    partials: new Float64Array(12),
    net: newFoldedNet(lattice),
  };
  if (ws) ws.scratch = sc;
  return sc;
}

/** The cylinder the drag tables are for: base centre, radius, height. */
export function effdTableKey(lattice: CylindricalLattice): number[] {
  const c = lattice.baseCenter;
  return [c[0], c[1], c[2], lattice.radius, lattice.height];
}

/** The workspace's drag tables when they are for this mesh and this lattice's cylinder and degrees. */
export function matchingEffdTables(lattice: CylindricalLattice, src: Float32Array, ws?: EffdWorkspace): VertexTables | null {
  const t = ws?.tables ?? null;
  return tablesMatch(t, 'effd', src, effdTableKey(lattice), lattice.l, lattice.m, lattice.n) ? t : null;
}
