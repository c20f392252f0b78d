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
 *
 * This file is the slides' formulas and the lattice's bookkeeping. The same sums over a whole mesh
 * (deformPositionsCylindrical, the normals, the drag start, and their `…Moves` twins) are tuned
 * kernels in ./kernels/effd-*.ts (the folded net, the power basis, per-vertex tables), re-exported
 * at the end of this file and tested equal to the forms here; their scratch is per call or in a
 * workspace the caller owns (`createEffdWorkspace`, kernels/effd-workspace.ts).
 */
import { bernstein, bernsteinVolume, bernsteinWeights, weightedVolume } from './ffd';
import { angleParameter, checkHandle, degenerate, handleCount, handleNodes, insideHeight, insideRadial, TWO_PI } from './kernels/effd-frame';
import type { AxisMerge, CylindricalLattice } from './kernels/lattices';
import type { Mat3, Vec3 } from './types';

/** The axis merges and the cylindrical lattice with its merged control points (see the module header; kernels/lattices.ts). */
export type { AxisMerge, CylindricalLattice } from './kernels/lattices';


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

/**
 * The number of distinct handles: (n + 1)(1 + l·m) with the whole axis merged, (n + 1)·l·m + 2 +
 * (n − 1)·l with only the caps merged.
 */
export { handleCount };

/** The handle node (i, j, k) is bound to. @throws RangeError for indices outside the lattice. */
export function handleOf(lattice: CylindricalLattice, i: number, j: number, k: number): number {
  return lattice.nodeHandle[nodeIndex(lattice, i, j, k)]!;
}


/** Every node (i, j, k) bound to handle h, in flat order. @throws RangeError for an unknown handle. */
export { handleNodes };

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
  const { l, m, n, radius, height, points: P } = lattice;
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
  const r = angleParameter(dx, dy);
  const dB = (deg: number, i: number, u: number) => deg * (bernstein(deg - 1, i - 1, u) - bernstein(deg - 1, i, u));
  // the partials of the slide's sum over the plain net (i, j, k): Xu[0..2] = ∂/∂r, [3..5] = ∂/∂s, [6..8] = ∂/∂t
  const Xu = new Float64Array(9);
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const Br = bernstein(l, i, r), Bs = bernstein(m, j, s), Bt = bernstein(n, k, t);
        const gr = dB(l, i, r) * Bs * Bt, gs = Br * dB(m, j, s) * Bt, gt = Br * Bs * dB(n, k, t);
        const q = ((i * (m + 1) + j) * (n + 1) + k) * 3;
        for (let a = 0; a < 3; a++) {
          Xu[a] += gr * P[q + a]!;
          Xu[3 + a] += gs * P[q + a]!;
          Xu[6 + a] += gt * P[q + a]!;
        }
      }
    }
  }
  const D = [-dy / (TWO_PI * rho * rho), dx / (TWO_PI * rho * rho), 0, dx / (rho * radius), dy / (rho * radius), 0, 0, 0, 1 / height];
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) J[b * 3 + a] = Xu[a]! * D[b]! + Xu[3 + a]! * D[3 + b]! + Xu[6 + a]! * D[6 + b]!;
  }
  return J;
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


// The mesh functions: the tuned kernels of ./kernels/, each tested equal to the forms above.
export { createEffdWorkspace, type EffdWorkspace } from './kernels/effd-workspace';
export { deformPositionsCylindrical, deformPositionsCylindricalMoves } from './kernels/effd-deform';
export {
  deformNormalsCylindrical, deformPositionsAndNormalsCylindrical, deformPositionsAndNormalsCylindricalMoves,
} from './kernels/effd-normals';
export { handleNormalBasis, handleNormalBasisMoves, handleWeights } from './kernels/effd-drag';
