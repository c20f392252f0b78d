/**
 * Extended free-form deformation on a cylindrical lattice (S. Coquillart, SIGGRAPH '90). Slides:
 * "Extended Free Form Deformation", "EFFD : Extended Free Form Deformation", "On fait coïncider les
 * points de contrôle".
 *
 * The box of FFD becomes a cylinder about the vertical axis through `baseCenter` (the world is
 * z-up): a point X is described by cylindrical parameters
 *   r = angle/2π ∈ [0, 1) (the angle about the axis, from the x direction, counter-clockwise),
 *   s = ρ/radius ∈ [0, 1] (ρ, the distance from the axis),
 *   t = (z − z_base)/height ∈ [0, 1],
 * and moves to the same triple Bernstein sum as in FFD (`bernsteinVolume` of ffd.ts). The rest
 * control point P_ijk sits at angle 2πi/l, distance (j/m)·radius, height (k/n)·height; nodes are
 * stored as in ffd.ts, at ((i·(m+1) + j)·(n+1) + k)·3 of `points`.
 *
 * Merged control points ("On fait coïncider les points de contrôle"), represented explicitly: the
 * lattice holds a list of distinct HANDLES (the points a learner moves) and, for every node, the
 * handle it is bound to; `points` is the expansion handles → nodes. Merges:
 * - the seam, r = 0 and r = 1: P_ljk = P_0jk for every j, k (the angle 2π is the angle 0);
 * - the axis, s = 0: the slide merges P_i00 = P_i'00 (bottom centre) and P_i0n = P_i'0n (top
 *   centre). By default (`axisMerge: 'whole-axis'`, Coquillart's choice) every P_i0k with the same k
 *   is merged, for all k: the points on the axis have no angle, so unless all nodes of a level are
 *   one point, moving one of them would tear the axis open (the image of an axis point would depend
 *   on the angle it is approached from). `axisMerge: 'caps'` merges only k = 0 and k = n, literally
 *   as the slide lists them, so the lesson can show that tear.
 *
 * Trap: the rest lattice is NOT the identity. Along the angle, the sum is a Bézier curve whose
 * control polygon is the regular l-gon of the nodes, and a Bézier curve does not run along its
 * polygon's circumscribed circle: it cuts inside it. With l = 4 the rim half a turn from the seam
 * lands at 0.25 of the radius, a quarter turn round at 0.39 of it (and at 74°, not 90°); with l = 8,
 * 16, 32 the half-turn point lands at 0.53, 0.73, 0.86 of the radius (about exp(−2π²r(1−r)/l)), so
 * a lesson should show the rest image, not promise the identity. What does hold at rest (and is
 * tested): heights are kept, the axis maps to itself, the map is linear along each ray from the
 * axis, the angle 0 maps to itself, and the mirror y → −y is respected; after any move of the
 * handles: continuity across the seam and (whole-axis) across the axis, and partition of unity
 * (moving every handle by Δ moves every inside point by Δ).
 *
 * So the module also applies the slide's sum to the MOVES of the handles, X_def = X + Σ B ΔP with
 * ΔP = P − P⁰ (`displacementLattice`, `deformPointCylindricalMoves` and the other `…Moves`
 * functions at the end): the identity at rest, the same merges, still linear in the handles.
 *
 * Dragging a handle on a big mesh: `handleWeights` once at drag start, then ffd.ts's
 * `applyControlPointDelta` per frame (the sum is linear in the handles, as in FFD).
 */
import * as ffd from './ffd';
import type { Mat3, Vec3 } from './types';

// ffd.ts's kernels, bound once to module constants. The per-vertex loops call them 100k times a pass;
// a bundle calls them directly anyway, but an unbundled module loader (Vitest's, where the
// benchmarks run) may turn every call through an import into a property read on a namespace
// object, which costs as much as the kernel's arithmetic.
const { bernsteinVolume, bernsteinWeights, contractWithPartials, contractWithPartialsCubicPower, cubicPowerBasis, weightedVolume } = ffd;
const { fillBernsteinWeights, fillBernsteinWeightsAndDerivatives, writeCofactorNormal, writeUnit } = ffd;
const { NORMAL_BASIS_STRIDE, writeNormalBasis, writeIdentityNormalBasis } = ffd;

/** Which axis nodes are merged: all of them level by level (default), or only the two disc centres. */
export type AxisMerge = 'whole-axis' | 'caps';

/** A cylindrical EFFD lattice with its merged control points (see the module header). */
export type CylindricalLattice = {
  /** The centre of the bottom disc (length units); the axis is vertical (z-up) through it. */
  readonly baseCenter: Vec3;
  /** The cylinder's radius and height (length units); radius > 0 and height ≠ 0 to deform. */
  readonly radius: number;
  readonly height: number;
  /** The Bernstein degrees in r (around; l ≥ 3 distinct angles), s (outwards), t (up). */
  readonly l: number;
  readonly m: number;
  readonly n: number;
  readonly axisMerge: AxisMerge;
  /** The distinct control points, x, y, z per handle. */
  readonly handles: Float64Array;
  /** For node (i, j, k), at flat index (i·(m+1) + j)·(n+1) + k, the index of its handle. */
  readonly nodeHandle: Int32Array;
  /** Every node's position P_ijk (its handle's), at ((i·(m+1) + j)·(n+1) + k)·3; derived, read-only. */
  readonly points: Float64Array;
};

// Cylindrical parameters within this of their range count as inside (and are clamped), so that a
// vertex exactly on the cylinder's wall or caps is not left behind by rounding.
const INSIDE_TOLERANCE = 1e-9;
const TWO_PI = 2 * Math.PI;

function checkDegree(name: string, d: number, min: number): void {
  if (!Number.isInteger(d) || d < min) throw new RangeError(`${name} must be an integer ≥ ${min}, got ${d}`);
}

/**
 * A cylindrical lattice in its rest state, its merged nodes bound to shared handles. The rest
 * position of P_ijk is baseCenter + ((j/m)·radius·cos(2πi/l), (j/m)·radius·sin(2πi/l), (k/n)·height).
 * Handles are numbered in the order their first node appears in the flat node order (i slowest,
 * k fastest), so the handles of i = 0 come first.
 * @param baseCenter the centre of the bottom disc (length units).
 * @param radius the cylinder's radius; height its height (length units). Not checked here: a
 *   radius ≤ 0 or a zero height makes the deforming functions return null / false.
 * @param l the degree around the axis, an integer ≥ 3 (l distinct angles, node l is node 0).
 * @param m the degree outwards (integer ≥ 1); n the degree up (integer ≥ 1).
 * @param axisMerge 'whole-axis' (default) or 'caps' (see the module header).
 * @returns a new CylindricalLattice.
 * @throws RangeError for degrees that are not integers in range, or an unknown axisMerge.
 */
export function createCylindricalLattice(
  baseCenter: Vec3,
  radius: number,
  height: number,
  l: number,
  m: number,
  n: number,
  axisMerge: AxisMerge = 'whole-axis',
): CylindricalLattice {
  checkDegree('l', l, 3);
  checkDegree('m', m, 1);
  checkDegree('n', n, 1);
  if (axisMerge !== 'whole-axis' && axisMerge !== 'caps') {
    throw new RangeError(`unknown axisMerge ${String(axisMerge)}`);
  }
  const nodeCount = (l + 1) * (m + 1) * (n + 1);
  const nodeHandle = new Int32Array(nodeCount).fill(-1);
  const handleList: number[] = [];
  const axisMerged = (k: number) => axisMerge === 'whole-axis' || k === 0 || k === n;
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        // the node this one is merged into: the seam folds i = l onto i = 0, the axis folds i onto 0
        const ci = i === l || (j === 0 && axisMerged(k)) ? 0 : i;
        const canonical = (ci * (m + 1) + j) * (n + 1) + k;
        const node = (i * (m + 1) + j) * (n + 1) + k;
        if (nodeHandle[canonical] === -1) {
          nodeHandle[canonical] = handleList.length / 3;
          const angle = (TWO_PI * ci) / l, rho = (j / m) * radius;
          handleList.push(
            baseCenter[0] + rho * Math.cos(angle),
            baseCenter[1] + rho * Math.sin(angle),
            baseCenter[2] + (k / n) * height,
          );
        }
        nodeHandle[node] = nodeHandle[canonical]!;
      }
    }
  }
  const handles = Float64Array.from(handleList);
  const points = expand(handles, nodeHandle);
  return { baseCenter: [...baseCenter], radius, height, l, m, n, axisMerge, handles, nodeHandle, points };
}

// points[node] = handles[nodeHandle[node]].
function expand(handles: Float64Array, nodeHandle: Int32Array): Float64Array {
  const points = new Float64Array(nodeHandle.length * 3);
  for (let q = 0; q < nodeHandle.length; q++) {
    const h = nodeHandle[q]! * 3;
    points[3 * q] = handles[h]!;
    points[3 * q + 1] = handles[h + 1]!;
    points[3 * q + 2] = handles[h + 2]!;
  }
  return points;
}

function nodeIndex(lattice: CylindricalLattice, i: number, j: number, k: number): number {
  const { l, m, n } = lattice;
  const ok = (v: number, max: number) => Number.isInteger(v) && v >= 0 && v <= max;
  if (!ok(i, l) || !ok(j, m) || !ok(k, n)) {
    throw new RangeError(`node (${i}, ${j}, ${k}) is outside 0..${l} × 0..${m} × 0..${n}`);
  }
  return (i * (m + 1) + j) * (n + 1) + k;
}

function checkHandle(lattice: CylindricalLattice, h: number): void {
  if (!Number.isInteger(h) || h < 0 || h >= handleCount(lattice)) {
    throw new RangeError(`handle ${h} is outside 0..${handleCount(lattice) - 1}`);
  }
}

/**
 * The number of distinct handles: (n + 1)(1 + l·m) with the whole axis merged, (n + 1)·l·m + 2 +
 * (n − 1)·l with only the caps merged.
 */
export function handleCount(lattice: CylindricalLattice): number {
  return lattice.handles.length / 3;
}

/** The handle node (i, j, k) is bound to. @throws RangeError for indices outside the lattice. */
export function handleOf(lattice: CylindricalLattice, i: number, j: number, k: number): number {
  return lattice.nodeHandle[nodeIndex(lattice, i, j, k)]!;
}

/** Every node (i, j, k) bound to handle h, in flat order. @throws RangeError for an unknown handle. */
export function handleNodes(lattice: CylindricalLattice, h: number): [number, number, number][] {
  checkHandle(lattice, h);
  const { m, n } = lattice;
  const nodes: [number, number, number][] = [];
  lattice.nodeHandle.forEach((bound, q) => {
    if (bound === h) nodes.push([Math.floor(q / ((m + 1) * (n + 1))), Math.floor(q / (n + 1)) % (m + 1), q % (n + 1)]);
  });
  return nodes;
}

/** The position of handle h. @throws RangeError for an unknown handle. */
export function handlePosition(lattice: CylindricalLattice, h: number): Vec3 {
  checkHandle(lattice, h);
  const H = lattice.handles;
  return [H[3 * h]!, H[3 * h + 1]!, H[3 * h + 2]!];
}

/** The control point P_ijk (the position of its handle). @throws RangeError for indices outside the lattice. */
export function cylindricalControlPoint(lattice: CylindricalLattice, i: number, j: number, k: number): Vec3 {
  const o = nodeIndex(lattice, i, j, k) * 3;
  const P = lattice.points;
  return [P[o]!, P[o + 1]!, P[o + 2]!];
}

/**
 * The lattice with handle h moved to p: every node merged into h moves with it.
 * @returns a new CylindricalLattice; the given one is unchanged.
 * @throws RangeError for an unknown handle.
 */
export function moveHandle(lattice: CylindricalLattice, h: number, p: Vec3): CylindricalLattice {
  checkHandle(lattice, h);
  const handles = Float64Array.from(lattice.handles);
  handles[3 * h] = p[0];
  handles[3 * h + 1] = p[1];
  handles[3 * h + 2] = p[2];
  return { ...lattice, handles, points: expand(handles, lattice.nodeHandle) };
}

/**
 * The lattice with every handle set at once (a reset, an animation frame, or a scripted edit):
 * handle h moves to (handles[3h], handles[3h+1], handles[3h+2]), and its nodes with it.
 * @returns a new CylindricalLattice (the array is copied); the given one is unchanged.
 * @throws RangeError when handles does not hold exactly handleCount(lattice) points.
 */
export function withHandles(lattice: CylindricalLattice, handles: Float64Array): CylindricalLattice {
  if (handles.length !== lattice.handles.length) {
    throw new RangeError(
      `expected ${handleCount(lattice)} handles (${lattice.handles.length} numbers), got ${handles.length} numbers`,
    );
  }
  const copy = Float64Array.from(handles);
  return { ...lattice, handles: copy, points: expand(copy, lattice.nodeHandle) };
}

function degenerate(lattice: CylindricalLattice): boolean {
  const { radius, height, baseCenter: c } = lattice;
  const badRadius = !(radius > 0) || !Number.isFinite(radius);
  const badHeight = height === 0 || !Number.isFinite(height);
  return badRadius || badHeight || !c.every(Number.isFinite);
}

/**
 * The cylindrical parameters of X: r = angle/2π with the angle atan2(y − y_c, x − x_c) taken in
 * [0, 2π), s = ρ/radius with ρ = √((x − x_c)² + (y − y_c)²), t = (z − z_c)/height (the module's
 * cylindrical coordinates (ρ, angle, z) of DESIGN.md, relative to the base centre). On the axis
 * (ρ = 0) the angle is undefined and r = 0 is returned. Not clamped: X is inside the cylinder when
 * s ≤ 1 and 0 ≤ t ≤ 1.
 * @param lattice the cylindrical lattice (its base centre, radius and height).
 * @param X a point (length units).
 * @returns (r, s, t), or null when the cylinder is degenerate (radius ≤ 0, height 0, not finite).
 */
export function cylindricalLocalCoords(lattice: CylindricalLattice, X: Vec3): Vec3 | null {
  if (degenerate(lattice)) return null;
  const c = lattice.baseCenter;
  const dx = X[0] - c[0], dy = X[1] - c[1], dz = X[2] - c[2];
  let angle = Math.atan2(dy, dx);
  if (angle < 0) angle += TWO_PI;
  const r = angle / TWO_PI;
  return [r < 1 ? r : 0, Math.sqrt(dx * dx + dy * dy) / lattice.radius, dz / lattice.height];
}

// s and t clamped when inside up to INSIDE_TOLERANCE, NaN when outside.
function insideRadial(s: number): number {
  return s <= 1 ? s : s <= 1 + INSIDE_TOLERANCE ? 1 : NaN;
}
function insideHeight(t: number): number {
  if (t >= 0 && t <= 1) return t;
  if (t >= -INSIDE_TOLERANCE && t < 0) return 0;
  if (t > 1 && t <= 1 + INSIDE_TOLERANCE) return 1;
  return NaN;
}

/**
 * The EFFD image of X (slide "Extended Free Form Deformation"): with (r, s, t) its cylindrical
 * parameters, X_def = Σ_{i=0..l} B_{l,i}(r) [ Σ_{j=0..m} B_{m,j}(s) ( Σ_{k=0..n} B_{n,k}(t) P_ijk ) ],
 * the merged nodes sharing their handle's position; X itself outside the cylinder.
 * @param lattice the cylindrical lattice.
 * @param X a point (length units).
 * @returns X_def, or null when the cylinder is degenerate.
 */
export function deformPointCylindrical(lattice: CylindricalLattice, X: Vec3): Vec3 | null {
  const rst = cylindricalLocalCoords(lattice, X);
  if (rst === null) return null;
  const s = insideRadial(rst[1]), t = insideHeight(rst[2]);
  if (Number.isNaN(s) || Number.isNaN(t)) return [X[0], X[1], X[2]];
  return bernsteinVolume(lattice.points, lattice.l, lattice.m, lattice.n, rst[0], s, t);
}

// Per-lattice scratch on a WeakMap (no module-level mutable state shared across lattices): the
// Bernstein weights of one vertex (and their derivatives, for the normals) and the folded net.
type Scratch = {
  wr: Float64Array; ws: Float64Array; wt: Float64Array;
  dr: Float64Array; ds: Float64Array; dt: Float64Array;
  net: FoldedNet;
  /** the sum and its partials, from contractWithPartials */
  partials: Float64Array;
  /** the folded table in the power basis along k (n = 3), rebuilt per normals pass */
  power: Float64Array;
  /** C(l, i) for i = 0..l. */
  binomials: Float64Array;
};
const scratchOf = new WeakMap<CylindricalLattice, Scratch>();

function scratch(lattice: CylindricalLattice): Scratch {
  let sc = scratchOf.get(lattice);
  if (sc === undefined) {
    const { l, m, n } = lattice;
    if (lattice.points.length !== (l + 1) * (m + 1) * (n + 1) * 3) {
      throw new RangeError('lattice.points has the wrong length');
    }
    sc = {
      wr: new Float64Array(l + 1), ws: new Float64Array(m + 1), wt: new Float64Array(n + 1),
      dr: new Float64Array(l + 1), ds: new Float64Array(m + 1), dt: new Float64Array(n + 1),
      binomials: binomialRow(l),
      partials: new Float64Array(12),
      power: new Float64Array(lattice.points.length),
      net: { table: new Float64Array(lattice.points.length), axis: new Float64Array((n + 1) * 3), rings: l + 1, axisMerged: false },
    };
    scratchOf.set(lattice, sc);
  }
  return sc;
}

/**
 * The control net with the merges folded in, which is what makes the mesh kernels cheap: the sum
 * Σᵢ B_l,i(r) Pᵢ over the ring has only l distinct nodes when P_l = P_0 (the seam), so B_l,0 and
 * B_l,l are added first; and on the axis (s = 0) Σᵢ B_l,i(r) P_i0k = P_00k when every P_i0k is the
 * same point (partition of unity), so the axis costs n + 1 nodes instead of (l + 1)(n + 1).
 * For l = 8, m = 2, n = 3 that is 68 nodes instead of 108. Both are checked on the actual numbers
 * (exact equality), so a hand-built lattice whose merges do not hold still gets the plain sum.
 * Layout: table[((j·rings + i)·(n+1) + k)·3 + c] for the j it holds (j ≥ 1 when axisMerged), and
 * axis[k·3 + c] = P_00k.
 */
type FoldedNet = { table: Float64Array; axis: Float64Array; rings: number; axisMerged: boolean };

function foldNet(lattice: CylindricalLattice, net: FoldedNet): void {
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

// C(n, i) for i = 0..n, by Pascal's rule (exact in doubles for any degree a lattice uses).
function binomialRow(n: number): Float64Array {
  const c = new Float64Array(n + 1);
  c[0] = 1;
  for (let d = 1; d <= n; d++) for (let i = d; i >= 1; i--) c[i] = c[i]! + c[i - 1]!;
  return c;
}

// w[i] = C(n, i)·uⁱ·(1 − u)ⁿ⁻ⁱ, the slide's formula with the powers built up incrementally: 3n
// multiplications where the de Casteljau recurrence takes n(n + 1), which matters for l = 8 around
// the axis. The two agree to a few ulps (both are tested against the factorial formula).
function fillBernsteinByPowers(w: Float64Array, binomials: Float64Array, n: number, u: number): void {
  const v = 1 - u;
  let p = 1;
  for (let i = 0; i <= n; i++, p *= u) w[i] = p;
  let q = 1;
  for (let i = n; i >= 0; i--, q *= v) w[i] = w[i]! * q * binomials[i]!;
}

function checkMesh(src: Float32Array, out: Float32Array, perVertex: number): void {
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  if (out.length < (src.length / 3) * perVertex) throw new RangeError('out is too short for src');
}

/**
 * Deforms a whole mesh by EFFD (`deformPointCylindrical` per vertex, in Float32), allocation-free in
 * steady state (per-lattice scratch on a WeakMap; nothing per vertex). Vertices outside the cylinder
 * are copied unchanged. The sum runs over the folded net (see FoldedNet: the seam's and the axis's
 * merged nodes summed once), which equals the slide's sum over all nodes up to rounding.
 * @param lattice the cylindrical lattice.
 * @param src vertex positions x, y, z, … (length a multiple of 3); not modified unless out is src.
 * @param out receives the deformed positions (length ≥ src.length); may be src itself.
 * @returns true, or false when the cylinder is degenerate (out is then a copy of src).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsCylindrical(lattice: CylindricalLattice, src: Float32Array, out: Float32Array): boolean {
  checkMesh(src, out, 3);
  if (degenerate(lattice)) {
    if (out !== src) out.set(src);
    return false;
  }
  const sc = scratch(lattice);
  foldNet(lattice, sc.net);
  if (lattice.n === 3) deformCylindricalCubicT(lattice, sc, src, out, false);
  else deformCylindrical(lattice, sc, src, out, false);
  return true;
}

// The mesh kernel for any degree n: per vertex, the parameters as cylindricalLocalCoords computes
// them (bit for bit), the three weight rows by the recurrence, then the folded sum over k, i, j.
function deformCylindrical(lattice: CylindricalLattice, sc: Scratch, src: Float32Array, out: Float32Array, addX: boolean): void {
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
    let angle = Math.atan2(dy, dx);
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
function deformCylindricalCubicT(lattice: CylindricalLattice, sc: Scratch, src: Float32Array, out: Float32Array, addX: boolean): void {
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
    let angle = Math.atan2(dy, dx);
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
 * The weight of one handle in every vertex, for dragging it: X_def is linear in the handles, and a
 * handle stands for all the nodes merged into it, so moving handle h by Δ moves a vertex by
 * w·Δ with w = Σ_{(i,j,k) bound to h} B_{l,i}(r)·B_{m,j}(s)·B_{n,k}(t) (0 outside the cylinder).
 * Compute it once when the drag starts; per frame, ffd.ts's `applyControlPointDelta(base, weights,
 * Δ, out)` then gives the mesh.
 * @param lattice the cylindrical lattice.
 * @param src vertex positions x, y, z, … (length a multiple of 3), the UNDEFORMED mesh.
 * @param h the handle (0 ≤ h < handleCount).
 * @param out receives one weight per vertex (length ≥ src.length / 3).
 * @returns true, or false when the cylinder is degenerate (all weights 0).
 * @throws RangeError for an unknown handle or mis-sized arrays.
 */
export function handleWeights(lattice: CylindricalLattice, src: Float32Array, h: number, out: Float32Array): boolean {
  checkHandle(lattice, h);
  checkMesh(src, out, 1);
  const count = src.length / 3;
  if (degenerate(lattice)) {
    out.fill(0, 0, count);
    return false;
  }
  const { l, m, n, radius, height } = lattice;
  const nodes = Int32Array.from(handleNodes(lattice, h).flat()); // i, j, k per merged node
  const { wr, ws, wt } = scratch(lattice);
  const c = lattice.baseCenter, cx = c[0], cy = c[1], cz = c[2];
  for (let v = 0; v < count; v++) {
    const dx = src[3 * v]! - cx, dy = src[3 * v + 1]! - cy;
    const s = insideRadial(Math.sqrt(dx * dx + dy * dy) / radius);
    const t = insideHeight((src[3 * v + 2]! - cz) / height);
    if (s !== s || t !== t) {
      out[v] = 0;
      continue;
    }
    let angle = Math.atan2(dy, dx);
    if (angle < 0) angle += TWO_PI;
    let r = angle / TWO_PI;
    if (!(r < 1)) r = 0;
    fillBernsteinWeights(wr, l, r);
    fillBernsteinWeights(ws, m, s);
    fillBernsteinWeights(wt, n, t);
    let w = 0;
    for (let q = 0; q < nodes.length; q += 3) w += wr[nodes[q]!]! * ws[nodes[q + 1]!]! * wt[nodes[q + 2]!]!;
    out[v] = w;
  }
  return true;
}

// Off the axis by this fraction of the radius, the mesh normals of axis vertices are evaluated
// (see deformNormalsCylindrical): far below a Float32 mesh's spacing, far above rounding.
const AXIS_NUDGE = 1e-6;

/**
 * The Jacobian of the EFFD map at X, J = ∂X_def/∂X = [∂X_def/∂r ∂X_def/∂s ∂X_def/∂t]·D by the
 * chain rule, the partials of the slide's Bernstein sum (d/du B_{n,i} = n(B_{n−1,i−1} − B_{n−1,i}))
 * times the gradients of the cylindrical parameters, the rows of D:
 *   ∇r = (−dy, dx, 0)/(2πρ²),  ∇s = (dx, dy, 0)/(ρ·radius),  ∇t = (0, 0, 1/height),
 * with (dx, dy) = X − baseCenter horizontally and ρ = √(dx² + dy²). Outside the cylinder J = I. On the
 * seam (r = 0) the derivative is the one from r ≥ 0: the seam is only C⁰ (P_l = P_0 keeps the
 * surface closed, not smooth), so normals may jump there.
 * @param lattice the cylindrical lattice.
 * @param X a point (length units).
 * @returns J (Mat3, column-major), or null when the cylinder is degenerate or X is on the axis
 *   inside it (ρ = 0: the angle, hence the map's derivative, is undefined there in general).
 */
export function deformJacobianCylindrical(lattice: CylindricalLattice, X: Vec3): Mat3 | null {
  if (degenerate(lattice)) return null;
  const sc = scratch(lattice);
  const { l, m, n, radius, height } = lattice;
  const c = lattice.baseCenter;
  const dx = X[0] - c[0], dy = X[1] - c[1];
  const rho = Math.sqrt(dx * dx + dy * dy);
  const s = insideRadial(rho / radius), t = insideHeight((X[2] - c[2]) / height);
  const J = new Float64Array(9);
  if (s !== s || t !== t) {
    J[0] = J[4] = J[8] = 1;
    return J;
  }
  if (rho === 0) return null;
  let angle = Math.atan2(dy, dx);
  if (angle < 0) angle += TWO_PI;
  let r = angle / TWO_PI;
  if (!(r < 1)) r = 0;
  const { wr, ws, wt, dr, ds, dt, partials: res } = sc;
  fillBernsteinWeightsAndDerivatives(wr, dr, l, r);
  fillBernsteinWeightsAndDerivatives(ws, ds, m, s);
  fillBernsteinWeightsAndDerivatives(wt, dt, n, t);
  // the plain net (i, j, k): res[3..5] = ∂/∂r, res[6..8] = ∂/∂s, res[9..11] = ∂/∂t
  contractWithPartials(res, lattice.points, wr, dr, 0, l + 1, ws, ds, m + 1, wt, dt, n + 1);
  const D = [-dy / (TWO_PI * rho * rho), dx / (TWO_PI * rho * rho), 0, dx / (rho * radius), dy / (rho * radius), 0, 0, 0, 1 / height];
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) J[b * 3 + a] = res[3 + a]! * D[b]! + res[6 + a]! * D[3 + b]! + res[9 + a]! * D[6 + b]!;
  }
  return J;
}

// The folded sum and its partials at (r, s, t) into sc.partials, in the order (s, r, t):
// res[3..5] = ∂/∂s, res[6..8] = ∂/∂r, res[9..11] = ∂/∂t (the folded net has j slowest).
function foldedPartials(lattice: CylindricalLattice, sc: Scratch, r: number, s: number, t: number): void {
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
    contractWithPartialsCubicPower(res, sc.power, ws, ds, j0, m + 1, wr, dr, rings, t);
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
  lattice: CylindricalLattice, sc: Scratch, srcP: Float32Array, srcN: Float32Array, outP: Float32Array | null, outN: Float32Array,
  addIdentity: boolean,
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
    let angle = Math.atan2(dy, dx);
    if (angle < 0) angle += TWO_PI;
    let r = angle / TWO_PI;
    if (!(r < 1)) r = 0;
    foldedPartials(lattice, sc, r, s, t);
    if (outP !== null) {
      outP[v] = addIdentity ? res[0]! + x : res[0]!;
      outP[v + 1] = addIdentity ? res[1]! + y : res[1]!;
      outP[v + 2] = addIdentity ? res[2]! + z : res[2]!;
    }
    if (rho < nudge) {
      // on (or next to) the axis the angle is undefined: take the normal just off it, at the angle
      // π/l (inside the first sector, away from the seam)
      dx = nudgeX;
      dy = nudgeY;
      rho = nudge;
      foldedPartials(lattice, sc, 0.5 / l, AXIS_NUDGE, t);
    }
    if (addIdentity) addIdentityPartials(res, dx, dy, rho, radius, height);
    writeCofactorNormal(
      outN, v, res,
      sigmaR * (dx * nx + dy * ny),
      sigma2Pi * rho * (dx * ny - dy * nx),
      rho * absH * nz,
    );
  }
}

// Once per normals pass: the folded net, and for n = 3 its power-basis form (ffd.ts's cubicPowerBasis).
function prepareNormals(lattice: CylindricalLattice, sc: Scratch): void {
  foldNet(lattice, sc.net);
  if (lattice.n !== 3) return;
  const { rings, axisMerged, table } = sc.net;
  cubicPowerBasis(sc.power, table, (lattice.m + (axisMerged ? 0 : 1)) * rings * 4);
}

function checkNormals(srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array): void {
  if (srcPositions.length % 3 !== 0) throw new RangeError('srcPositions must hold x, y, z per vertex (length a multiple of 3)');
  if (srcNormals.length < srcPositions.length) throw new RangeError('srcNormals needs one normal per vertex');
  if (outNormals.length < srcPositions.length) throw new RangeError('outNormals needs one normal per vertex');
}

function copyUnitNormals(srcP: Float32Array, srcN: Float32Array, outN: Float32Array): void {
  for (let v = 0; v < srcP.length; v += 3) writeUnit(outN, v, srcN[v]!, srcN[v + 1]!, srcN[v + 2]!);
}

/**
 * The EFFD mesh's normals from the Jacobian (slides "Calcul de la normale au point déformé",
 * "Matrice des cofacteurs"): N = det(J)·ᵗ[J⁻¹]·n = J̃ n at each vertex, what barr.ts's
 * `deformNormal(deformJacobianCylindrical(lattice, X), n)` gives, normalised for shading.
 * Allocation-free; J̃ is formed as M̃·D̃ (the sum's partials, the parameters' gradients), never as a
 * matrix. Outside the cylinder J = I. A vertex on the axis (within 1e-6·radius of it, where the
 * angle is undefined) gets the normal at 1e-6·radius off the axis at the angle π/l; where N = 0
 * (a fold) the normal is (0, 0, 0).
 * @param lattice the cylindrical lattice.
 * @param srcPositions the UNDEFORMED positions x, y, z, … (length a multiple of 3).
 * @param srcNormals their normals (same length).
 * @param outNormals receives the unit normals; may be srcNormals.
 * @returns true, or false when the cylinder is degenerate (normals then srcNormals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformNormalsCylindrical(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, outNormals: Float32Array,
): boolean {
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(lattice)) {
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = scratch(lattice);
  prepareNormals(lattice, sc);
  deformCylindricalNormals(lattice, sc, srcPositions, srcNormals, null, outNormals, false);
  return true;
}

/**
 * `deformPositionsCylindrical` and `deformNormalsCylindrical` in one pass, sharing the weights and
 * the contraction. Positions equal deformPositionsCylindrical's up to rounding (one Float32 ulp).
 * @param lattice the cylindrical lattice.
 * @param srcPositions the undeformed positions; srcNormals their normals.
 * @param outPositions receives the positions (may be srcPositions); outNormals the unit normals
 *   (may be srcNormals).
 * @returns true, or false when the cylinder is degenerate (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormalsCylindrical(
  lattice: CylindricalLattice,
  srcPositions: Float32Array,
  srcNormals: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array,
): boolean {
  checkMesh(srcPositions, outPositions, 3);
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(lattice)) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = scratch(lattice);
  prepareNormals(lattice, sc);
  deformCylindricalNormals(lattice, sc, srcPositions, srcNormals, outPositions, outNormals, false);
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
 * @returns true, or false when the cylinder is degenerate (then a basis that keeps the normals).
 * @throws RangeError for an unknown handle or mis-sized arrays.
 */
export function handleNormalBasis(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array,
): boolean {
  return normalBasis(lattice, srcPositions, srcNormals, h, out, false);
}

function normalBasis(
  lattice: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array, addIdentity: boolean,
): boolean {
  checkHandle(lattice, h);
  checkNormals(srcPositions, srcNormals, srcNormals);
  if (out.length < (srcPositions.length / 3) * NORMAL_BASIS_STRIDE) throw new RangeError('out needs 6 floats per vertex');
  const bad = degenerate(lattice);
  const { l, m, n, radius, height } = lattice;
  const sc = scratch(lattice);
  if (!bad) prepareNormals(lattice, sc);
  const nodes = Int32Array.from(handleNodes(lattice, h).flat());
  // unfolded weights for the handle's own sum (the folded ones add B_l,l into B_l,0)
  const wr = new Float64Array(l + 1), dr = new Float64Array(l + 1), ws = new Float64Array(m + 1);
  const ds = new Float64Array(m + 1), wt = new Float64Array(n + 1), dt = new Float64Array(n + 1);
  const res = sc.partials;
  const c = lattice.baseCenter;
  const sigmaR = height > 0 ? radius : -radius, sigma2Pi = height > 0 ? TWO_PI : -TWO_PI, absH = Math.abs(height);
  const nudge = AXIS_NUDGE * radius;
  for (let v = 0, b = 0; v < srcPositions.length; v += 3, b += NORMAL_BASIS_STRIDE) {
    const nx = srcNormals[v]!, ny = srcNormals[v + 1]!, nz = srcNormals[v + 2]!;
    let dx = srcPositions[v]! - c[0], dy = srcPositions[v + 1]! - c[1];
    let rho = Math.sqrt(dx * dx + dy * dy);
    let s = insideRadial(rho / radius);
    const t = insideHeight((srcPositions[v + 2]! - c[2]) / height);
    if (bad || s !== s || t !== t) {
      writeIdentityNormalBasis(out, b, nx, ny, nz);
      continue;
    }
    let r: number;
    if (rho < nudge) {
      dx = nudge * Math.cos(Math.PI / l);
      dy = nudge * Math.sin(Math.PI / l);
      rho = nudge;
      r = 0.5 / l;
      s = AXIS_NUDGE;
    } else {
      let angle = Math.atan2(dy, dx);
      if (angle < 0) angle += TWO_PI;
      r = angle / TWO_PI;
      if (!(r < 1)) r = 0;
    }
    foldedPartials(lattice, sc, r, s, t);
    if (addIdentity) addIdentityPartials(res, dx, dy, rho, radius, height);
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
    writeNormalBasis(
      out, b, res,
      sigmaR * (dx * nx + dy * ny), sigma2Pi * rho * (dx * ny - dy * nx), rho * absH * nz,
      gs, gr, gt,
    );
  }
  return !bad;
}

// ---------------------------------------------------------------------------------------------
// The sum applied to the moves: X_def = X + Σ B_l,i(r) B_m,j(s) B_n,k(t) ΔP_ijk.

/*
 * The slide's sum on the rest lattice does not give the cylinder back (the trap in the module
 * header: along the angle, a Bézier curve cuts inside its polygon). The same sum applied to the
 * MOVES of the control points, ΔP_ijk = P_ijk − P⁰_ijk, added to X, is the identity at rest and
 * still linear in the handles, with the same merges (twins share their rest position, so they
 * share their move): X_def = X + Σ B ΔP = X + (Σ B P − Σ B P⁰). For FFD's box the two readings
 * agree (the box's Bernstein sum reproduces X at rest); for the cylinder only the second one
 * leaves an unmoved lattice's object in place. The functions below take the lattice of moves
 * (`displacementLattice`): a CylindricalLattice whose handles hold ΔP.
 */

// The identity's partials in (s, r, t) at (dx, dy) = X − baseCenter, added to the sum's: X =
// c + (sR cos 2πr, sR sin 2πr, t·h), so ∂X/∂s = R(dx, dy, 0)/ρ, ∂X/∂r = 2π(−dy, dx, 0),
// ∂X/∂t = (0, 0, h). With them J = (M_id + M)·D = I + M·D.
function addIdentityPartials(res: Float64Array, dx: number, dy: number, rho: number, radius: number, height: number): void {
  res[3]! += (radius * dx) / rho;
  res[4]! += (radius * dy) / rho;
  res[6]! += -TWO_PI * dy;
  res[7]! += TWO_PI * dx;
  res[11]! += height;
}

/**
 * The lattice of the moves: the same cylinder, degrees and merges, each handle holding its
 * displacement from its rest position, ΔP = P − P⁰ (what the lesson's URL stores).
 * @param lattice a cylindrical lattice (moved or not).
 * @returns a new CylindricalLattice whose handles are the displacements.
 */
export function displacementLattice(lattice: CylindricalLattice): CylindricalLattice {
  const { baseCenter, radius, height, l, m, n, axisMerge } = lattice;
  const rest = createCylindricalLattice(baseCenter, radius, height, l, m, n, axisMerge);
  const d = new Float64Array(lattice.handles.length);
  for (let q = 0; q < d.length; q++) d[q] = lattice.handles[q]! - rest.handles[q]!;
  return withHandles(rest, d);
}

/**
 * X moved by the sum of the moves: X_def = X + Σ_{i,j,k} B_l,i(r) B_m,j(s) B_n,k(t) ΔP_ijk (the
 * slide's sum "Extended Free Form Deformation" applied to the displacements); X itself outside
 * the cylinder. Equals X + deformPointCylindrical(moved) − deformPointCylindrical(rest) inside.
 * @param moves the lattice of moves (`displacementLattice`).
 * @param X a point (length units).
 * @returns X_def, or null when the cylinder is degenerate.
 */
export function deformPointCylindricalMoves(moves: CylindricalLattice, X: Vec3): Vec3 | null {
  const w = cylindricalWeights(moves, X);
  if (w === null) return null;
  if (w === 'outside') return [X[0], X[1], X[2]];
  const d = weightedVolume(moves.points, moves.l, moves.m, moves.n, w[0], w[1], w[2]);
  return [X[0] + d[0], X[1] + d[1], X[2] + d[2]];
}

/**
 * The weights of the slide's EFFD sum at X (slide "Extended Free Form Deformation"):
 * B_l,i(r), B_m,j(s), B_n,k(t) with (r, s, t) = cylindricalLocalCoords(X), s and t clamped
 * within 1e-9 as deformPointCylindrical does. They depend on X and the cylinder only, not on the
 * control points: a point that never moves (a node of the lesson's box lattice) has them made once,
 * and ffd.ts's `weightedVolume` then gives deformPointCylindricalMoves' very numbers.
 * @param lattice the cylindrical lattice (its base centre, radius, height and degrees).
 * @param X a point (length units).
 * @returns [wr, ws, wt], 'outside' when X is outside the cylinder, or null when the cylinder is degenerate.
 */
export function cylindricalWeights(lattice: CylindricalLattice, X: Vec3): [Float64Array, Float64Array, Float64Array] | 'outside' | null {
  const rst = cylindricalLocalCoords(lattice, X);
  if (rst === null) return null;
  const s = insideRadial(rst[1]), t = insideHeight(rst[2]);
  if (Number.isNaN(s) || Number.isNaN(t)) return 'outside';
  return [bernsteinWeights(lattice.l, rst[0]), bernsteinWeights(lattice.m, s), bernsteinWeights(lattice.n, t)];
}

/**
 * The Jacobian of X ↦ X + Σ B ΔP: I + J_Δ, J_Δ as deformJacobianCylindrical forms it on the moves.
 * @param moves the lattice of moves.
 * @param X a point (length units).
 * @returns the Mat3 (column-major), I outside the cylinder, or null when the cylinder is
 *   degenerate or X is on the axis inside it.
 */
export function deformJacobianCylindricalMoves(moves: CylindricalLattice, X: Vec3): Mat3 | null {
  const J = deformJacobianCylindrical(moves, X);
  if (J === null) return null;
  const c = moves.baseCenter;
  const dx = X[0] - c[0], dy = X[1] - c[1];
  const s = insideRadial(Math.sqrt(dx * dx + dy * dy) / moves.radius), t = insideHeight((X[2] - c[2]) / moves.height);
  if (s !== s || t !== t) return J; // outside: deformJacobianCylindrical gave I already
  J[0]! += 1;
  J[4]! += 1;
  J[8]! += 1;
  return J;
}

/**
 * A whole mesh moved by the sum of the moves (deformPointCylindricalMoves per vertex, in
 * Float32), with the folded kernels of deformPositionsCylindrical; allocation-free.
 * @param moves the lattice of moves; src the positions; out receives them (may be src).
 * @returns true, or false when the cylinder is degenerate (out is then a copy of src).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsCylindricalMoves(moves: CylindricalLattice, src: Float32Array, out: Float32Array): boolean {
  checkMesh(src, out, 3);
  if (degenerate(moves)) {
    if (out !== src) out.set(src);
    return false;
  }
  const sc = scratch(moves);
  foldNet(moves, sc.net);
  if (moves.n === 3) deformCylindricalCubicT(moves, sc, src, out, true);
  else deformCylindrical(moves, sc, src, out, true);
  return true;
}

/**
 * Positions and unit normals of a mesh moved by the sum of the moves, in one pass: N = J̃ n with
 * J = I + J_Δ (the identity's partials added to the sum's before the cofactor product), normalised;
 * axis vertices as in deformNormalsCylindrical.
 * @param moves the lattice of moves; srcPositions, srcNormals the undeformed mesh.
 * @param outPositions receives the positions (may be srcPositions); outNormals the normals (may be srcNormals).
 * @returns true, or false when the cylinder is degenerate (positions copied, normals normalised).
 * @throws RangeError for mis-sized arrays.
 */
export function deformPositionsAndNormalsCylindricalMoves(
  moves: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, outPositions: Float32Array, outNormals: Float32Array,
): boolean {
  checkMesh(srcPositions, outPositions, 3);
  checkNormals(srcPositions, srcNormals, outNormals);
  if (degenerate(moves)) {
    if (outPositions !== srcPositions) outPositions.set(srcPositions);
    copyUnitNormals(srcPositions, srcNormals, outNormals);
    return false;
  }
  const sc = scratch(moves);
  prepareNormals(moves, sc);
  deformCylindricalNormals(moves, sc, srcPositions, srcNormals, outPositions, outNormals, true);
  return true;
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
  moves: CylindricalLattice, srcPositions: Float32Array, srcNormals: Float32Array, h: number, out: Float32Array,
): boolean {
  return normalBasis(moves, srcPositions, srcNormals, h, out, true);
}
