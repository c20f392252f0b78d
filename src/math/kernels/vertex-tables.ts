/**
 * What a drag start keeps between drags, per vertex, in a caller's workspace (./ffd-workspace.ts,
 * ./effd-workspace.ts): the parameters (r, s, t) of every vertex, its Bernstein weights and their
 * derivatives along each axis (the tensor-product factors of the slide's sum, which depend on the
 * vertex and the lattice's frame, never on the control points), and the partials of the sum
 * M = [∂X/∂u₀ ∂X/∂u₁ ∂X/∂u₂] for the net they were computed from.
 *
 * Why it pays: the sum is linear in the nodes, so when a drag has moved a few nodes by ΔP_q since
 * the partials were made, M becomes M + Σ_q ∇(B_q) ⊗ ΔP_q, about 20 operations a vertex and a
 * moved node, where computing M again is a full contraction (≈ 700). The normal basis of the next
 * drag start is then a few cross products a vertex.
 *
 * Trap: the updated M differs from a fresh contraction by rounding only (a few ulps of the net's
 * size per update); after MAX_UPDATES updates it is computed afresh, so the difference stays below
 * 1e-13 of the net's size (tested at 1e-12). The tables are valid for one set of positions (checked
 * value by value), one frame and one set of degrees (checked on every call by `tablesMatch`).
 * No module-level state.
 */

/** The per-vertex tables of one mesh in one lattice frame (see the module header). */
export type VertexTables = {
  readonly kind: 'ffd' | 'effd';
  readonly count: number;
  /** a copy of the positions the tables are for */
  readonly src: Float32Array;
  /** the frame they are for: FFD origin, R, S, T; EFFD base centre, radius, height */
  readonly key: Float64Array;
  readonly l: number; readonly m: number; readonly n: number;
  /** numbers per vertex in `w`: wr, dwr (l + 1 each), ws, dws (m + 1), wt, dwt (n + 1) */
  readonly stride: number;
  /** 1 when the vertex is inside the lattice (deformed), 0 outside (the identity); EFFD: 2 on the axis */
  readonly inside: Uint8Array;
  /** the parameters as the kernels use them, r, s, t per vertex (EFFD: the axis nudge applied) */
  readonly params: Float64Array;
  readonly w: Float64Array;
  /** EFFD only: dx, dy, ρ per vertex (from the axis, the nudge applied) */
  readonly geometry: Float64Array | null;
  /** 9 per vertex, the partials in the kernel's order, for the net `points`; null until made */
  partials: Float64Array | null;
  points: Float64Array | null;
  /** incremental updates since the partials were last computed afresh */
  updates: number;
};

/** Updates before the partials are computed afresh (bounds the rounding of the updates). */
export const MAX_UPDATES = 64;
/** Above this many moved nodes a fresh contraction is cheaper than the update. */
export const MAX_MOVED_NODES = 12;

/** Whether `t` holds the tables of these positions, frame and degrees. */
export function tablesMatch(
  t: VertexTables | null, kind: 'ffd' | 'effd', src: Float32Array, key: ArrayLike<number>, l: number, m: number, n: number,
): t is VertexTables {
  if (t === null || t.kind !== kind || t.l !== l || t.m !== m || t.n !== n || t.src.length !== src.length) return false;
  for (let q = 0; q < key.length; q++) if (t.key[q] !== key[q]) return false;
  const a = t.src;
  for (let q = 0; q < a.length; q++) if (a[q] !== src[q]) return false;
  return true;
}

/** Empty tables for these positions, frame and degrees (the caller fills inside, params, w, geometry). */
export function newTables(
  kind: 'ffd' | 'effd', src: Float32Array, key: ArrayLike<number>, l: number, m: number, n: number, old: VertexTables | null = null,
): VertexTables {
  const count = src.length / 3;
  const stride = 2 * (l + m + n + 3);
  // the old tables' memory when it fits (a new frame, the mesh changed in place): no 20-30 MB to allocate again
  const reuse = old !== null && old.kind === kind && old.count === count && old.stride === stride;
  if (reuse) {
    old.src.set(src);
    old.inside.fill(0);
  }
  return {
    kind, count, src: reuse ? old.src : src.slice(), key: Float64Array.from(key), l, m, n, stride,
    inside: reuse ? old.inside : new Uint8Array(count),
    params: reuse ? old.params : new Float64Array(count * 3),
    w: reuse ? old.w : new Float64Array(count * stride),
    geometry: reuse ? old.geometry : kind === 'effd' ? new Float64Array(count * 3) : null,
    partials: reuse ? old.partials : null, points: null, updates: 0,
  };
}

/**
 * The nodes whose position differs between two nets of the same size, as flat node indices, or
 * null when more than MAX_MOVED_NODES differ.
 */
export function movedNodes(a: Float64Array, b: Float64Array): number[] | null {
  const moved: number[] = [];
  for (let q = 0; q < a.length; q += 3) {
    if (a[q] !== b[q] || a[q + 1] !== b[q + 1] || a[q + 2] !== b[q + 2]) {
      if (moved.length === MAX_MOVED_NODES) return null;
      moved.push(q / 3);
    }
  }
  return moved;
}

/**
 * M += Σ_q ∇B_q ⊗ (points_q − t.points_q) over the moved nodes q = (i, j, k), the gradient of
 * B_q = B_l,i(r)B_m,j(s)B_n,k(t) taken in the kernel's order of the parameters: 'rst' (FFD:
 * ∂/∂r, ∂/∂s, ∂/∂t) or 'srt' (EFFD's folded kernels: ∂/∂s, ∂/∂r, ∂/∂t). Then t.points = points.
 */
export function updatePartials(t: VertexTables, points: Float64Array, moved: number[], order: 'rst' | 'srt'): void {
  const M = t.partials!, old = t.points!;
  const { l, m, n, stride, w, inside, count } = t;
  const oS = 2 * (l + 1), oT = oS + 2 * (m + 1);
  for (const q of moved) {
    const i = Math.floor(q / ((m + 1) * (n + 1))), j = Math.floor(q / (n + 1)) % (m + 1), k = q % (n + 1);
    const dx = points[3 * q]! - old[3 * q]!, dy = points[3 * q + 1]! - old[3 * q + 1]!, dz = points[3 * q + 2]! - old[3 * q + 2]!;
    const pi = i, pdi = l + 1 + i, pj = oS + j, pdj = oS + m + 1 + j, pk = oT + k, pdk = oT + n + 1 + k;
    for (let v = 0, b = 0, p = 0; v < count; v++, b += stride, p += 9) {
      if (inside[v] !== 1) continue; // outside (or, for EFFD, on the axis: its basis is made from scratch)
      const wi = w[b + pi]!, wj = w[b + pj]!, wk = w[b + pk]!;
      const gr = w[b + pdi]! * wj * wk, gs = wi * w[b + pdj]! * wk, gt = wi * wj * w[b + pdk]!;
      const g0 = order === 'rst' ? gr : gs, g1 = order === 'rst' ? gs : gr;
      M[p]! += g0 * dx;
      M[p + 1]! += g0 * dy;
      M[p + 2]! += g0 * dz;
      M[p + 3]! += g1 * dx;
      M[p + 4]! += g1 * dy;
      M[p + 5]! += g1 * dz;
      M[p + 6]! += gt * dx;
      M[p + 7]! += gt * dy;
      M[p + 8]! += gt * dz;
    }
  }
  t.points = points.slice();
  t.updates++;
}

/**
 * Whether the partials are for `points` after at most a cheap update (applied here); false when
 * they must be computed afresh (none yet, too many moved nodes, or MAX_UPDATES reached).
 */
export function refreshPartials(t: VertexTables, points: Float64Array, order: 'rst' | 'srt'): boolean {
  if (t.partials === null || t.points === null || t.points.length !== points.length || t.updates >= MAX_UPDATES) return false;
  const moved = movedNodes(t.points, points);
  if (moved === null) return false;
  if (moved.length > 0) updatePartials(t, points, moved, order);
  return true;
}

/**
 * For a full normals pass that keeps the partials it computes (when the workspace's tables are
 * for its mesh): the array to write them into, 9 a vertex at 9v, in the kernel's order.
 */
export function partialsToKeep(t: VertexTables): Float64Array {
  t.partials ??= new Float64Array(t.count * 9);
  t.points = null; // not valid until keptPartials
  return t.partials;
}

/** The pass that wrote partialsToKeep(t) is over: they are now the partials of `points`. */
export function keptPartials(t: VertexTables, points: Float64Array): void {
  t.points = points.slice();
  t.updates = 0;
}
