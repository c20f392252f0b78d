/**
 * The FFD mesh functions' working memory, owned by the caller: `createFfdWorkspace()` once (a
 * scene, a benchmark), then pass it as the last argument of `deformPositions`, `deformNormals`,
 * `deformPositionsAndNormals`, `controlPointWeights`, `controlPointNormalBasis`.
 *
 * Trap (why it is a parameter and not hidden): the functions used to keep their scratch on a
 * module-level WeakMap keyed by the lattice, state nobody could see or free. Now:
 * - without a workspace a function allocates its small scratch per call (a few arrays of at most
 *   (l+1)(m+1)(n+1)·3 numbers: nothing per vertex, well under a microsecond), and keeps nothing;
 * - with one, that scratch is reused, and the drag start keeps per-vertex tables (the Bernstein
 *   weights of every vertex and the partials of the sum, ≈ 270 bytes a vertex for a 4×4×4 lattice,
 *   27 MB for 100k vertices) so that the next drag start costs a fraction of a full pass. The
 *   tables are checked against the positions (compared value by value, ≈ 0.3 ms for 100k
 *   vertices), the frame and the degrees on every call, so a workspace never gives stale numbers;
 *   drop it (or call `release`) to free the memory.
 * One workspace serves one mesh at a time (a second mesh just rebuilds the tables). Not shared
 * between threads (it is plain memory of the worker that made it).
 */
import type { Lattice } from './lattices';
import { checkLattice } from './ffd-frame';
import { tablesMatch, type VertexTables } from './vertex-tables';

/** The scratch of one vertex and of one mesh pass, sized for one lattice's degrees. */
export type FfdScratch = {
  readonly l: number; readonly m: number; readonly n: number;
  readonly wr: Float64Array; readonly ws: Float64Array; readonly wt: Float64Array;
  /** the derivatives of wr, ws, wt */
  readonly dwr: Float64Array; readonly dws: Float64Array; readonly dwt: Float64Array;
  /** the dual frame (9) and the affine grid A; a, b, c (12) */
  readonly dual: Float64Array; readonly affine: Float64Array;
  /** the sum and its partials (contractWithPartials) */
  readonly partials: Float64Array;
  /** the net in the power basis along k (n = 3), rebuilt per normals pass */
  readonly power: Float64Array;
};

/** The caller-owned memory of the FFD mesh functions (see the module header). */
export type FfdWorkspace = {
  /** Internal: the scratch of the last lattice's degrees. */
  scratch: FfdScratch | null;
  /** Internal: the drag start's per-vertex tables. */
  tables: VertexTables | null;
  /** Frees the tables and the scratch (the workspace stays usable). */
  release(): void;
};

/** A new, empty workspace for the FFD mesh functions. */
export function createFfdWorkspace(): FfdWorkspace {
  const ws: FfdWorkspace = {
    scratch: null,
    tables: null,
    release() {
      ws.scratch = null;
      ws.tables = null;
    },
  };
  return ws;
}

/**
 * The scratch for this lattice's degrees: the workspace's when it fits, else a new one (kept in the
 * workspace when there is one).
 * @throws RangeError when the degrees are not integers ≥ 1 or the points have the wrong length.
 */
export function ffdScratch(lattice: Lattice, ws?: FfdWorkspace): FfdScratch {
  checkLattice(lattice);
  const { l, m, n } = lattice;
  const old = ws?.scratch;
  if (old && old.l === l && old.m === m && old.n === n) return old;
  const sc: FfdScratch = {
    l, m, n,
    wr: new Float64Array(l + 1), ws: new Float64Array(m + 1), wt: new Float64Array(n + 1),
    dwr: new Float64Array(l + 1), dws: new Float64Array(m + 1), dwt: new Float64Array(n + 1),
    dual: new Float64Array(9), affine: new Float64Array(12), partials: new Float64Array(12),
    power: new Float64Array(lattice.points.length),
  };
  if (ws) ws.scratch = sc;
  return sc;
}

/** The frame the drag tables of a box lattice are for: origin, R, S, T. */
export function ffdTableKey(lattice: Lattice): number[] {
  const { origin: o, R, S, T } = lattice;
  return [o[0], o[1], o[2], R[0], R[1], R[2], S[0], S[1], S[2], T[0], T[1], T[2]];
}

/** The workspace's drag tables when they are for this mesh and this lattice's frame and degrees. */
export function matchingFfdTables(lattice: Lattice, src: Float32Array, ws?: FfdWorkspace): VertexTables | null {
  const t = ws?.tables ?? null;
  return tablesMatch(t, 'ffd', src, ffdTableKey(lattice), lattice.l, lattice.m, lattice.n) ? t : null;
}
