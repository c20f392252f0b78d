/**
 * The EFFD lesson's geometry and pure maths, shared by its compute (model.ts) and its scene
 * (scene.ts, in the worker): Coquillart's cylindrical lattice around the object (l = 8 angles,
 * m = 2 steps out, n = 3 up), its merged nodes, the presets, and the box lattice of the
 * comparison with the moves mapped onto it.
 *
 * A move is the displacement of a control point from its rest position, as the lattice parameter
 * `P` stores it. Merged nodes share one handle, so a handle is written once, under its CANONICAL
 * node: the smallest (i, j, k) of its twins — (0, j, k) for the seam twin (l, j, k), (0, 0, k) for
 * every axis node (i, 0, k). `canonicalMoves` maps a move written under another twin onto it.
 */
import {
  createCylindricalLattice, cylindricalLocalCoords, cylindricalWeights, deformPointCylindrical, deformPointCylindricalMoves, handleCount, handleNodes,
  handleOf, handlePosition, withHandles, type CylindricalLattice,
} from '../../src/math/effd';
import { createLattice, deformPoint, type Lattice } from '../../src/math/ffd';
import type { Vec3 } from '../../src/math/types';

/** The lattice's degrees: l around (8 distinct angles, node 8 is node 0), m outwards, n up. */
export const L = 8;
export const M = 2;
export const N = 3;
/** The cylinder of the lattice: base centre, radius, height (the object fits inside). */
export const BASE: Vec3 = [0, 0, 0];
export const RADIUS = 1.2;
export const HEIGHT = 2;
/** The box lattice of the comparison: degrees 3 × 3 × 3 (4 × 4 × 4 nodes) around the same cylinder. */
export const BOX_DEGREE = 3;

/** A control point's move, as the lattice parameter stores it (indices from 0; d from the rest position, world units). */
export interface Move {
  readonly i: number;
  readonly j: number;
  readonly k: number;
  readonly d: Vec3;
}

export type Sum = 'moves' | 'slide';
export type ObjectKind = 'vase' | 'cylinder';
export type MeshDensity = 'default' | 'dense';

/** The rest lattice (one for the module: it is never changed, every moved lattice is a copy). */
export const REST: CylindricalLattice = createCylindricalLattice(BASE, RADIUS, HEIGHT, L, M, N);
export const HANDLES = handleCount(REST);

/** The box lattice at rest, X0 = (−R, −R, 0), R = (2R, 0, 0), S = (0, 2R, 0), T = (0, 0, H). */
export const BOX_REST: Lattice = createLattice(
  [BASE[0] - RADIUS, BASE[1] - RADIUS, BASE[2]], [2 * RADIUS, 0, 0], [0, 2 * RADIUS, 0], [0, 0, HEIGHT], BOX_DEGREE, BOX_DEGREE, BOX_DEGREE,
);

// Every handle's nodes, found once: the rest lattice never changes, and a scan of all its nodes per
// move (in canonicalMoves, on every update) was most of the page's update time.
const NODES_OF: readonly (readonly [number, number, number])[][] = Array.from({ length: HANDLES }, (_, h) => handleNodes(REST, h));

/** Every node (i, j, k) bound to handle h, in flat order (src/math/effd.ts's handleNodes on REST). */
export function nodesOf(h: number): readonly (readonly [number, number, number])[] {
  const nodes = NODES_OF[h];
  if (!nodes) throw new RangeError(`effd: no handle ${h}`);
  return nodes;
}

/** The canonical node of handle h (its smallest (i, j, k)). */
export function canonicalNode(h: number): readonly [number, number, number] {
  return nodesOf(h)[0]!;
}

const compareNodes = (a: Move, b: Move) => a.i - b.i || a.j - b.j || a.k - b.k;

/**
 * The moves with every twin written under its canonical node, sorted by (i, j, k), zero moves
 * dropped. Where two entries name one handle, the one written under the canonical node wins,
 * else the first.
 */
export function canonicalMoves(moves: readonly Move[]): Move[] {
  const byHandle = new Map<number, { move: Move; canonical: boolean }>();
  for (const m of moves) {
    const h = handleOf(REST, m.i, m.j, m.k);
    const [i, j, k] = canonicalNode(h);
    const canonical = m.i === i && m.j === j && m.k === k;
    const had = byHandle.get(h);
    if (had && (had.canonical || !canonical)) continue;
    byHandle.set(h, { move: { i, j, k, d: [m.d[0], m.d[1], m.d[2]] }, canonical });
  }
  return [...byHandle.values()].map((e) => e.move).filter((m) => m.d.some((x) => x !== 0)).sort(compareNodes);
}

/** The displacement of every handle (x, y, z per handle, 0 for an unmoved one), from canonical moves. */
export function handleMoves(moves: readonly Move[]): number[] {
  const d = new Array<number>(HANDLES * 3).fill(0);
  for (const m of moves) {
    const h = handleOf(REST, m.i, m.j, m.k);
    d[3 * h] = m.d[0];
    d[3 * h + 1] = m.d[1];
    d[3 * h + 2] = m.d[2];
  }
  return d;
}

/** The lattice of the moves (handles = displacements) and the moved lattice (handles = P⁰ + ΔP). */
export function lattices(handleDisplacements: ArrayLike<number>): { readonly moves: CylindricalLattice; readonly moved: CylindricalLattice } {
  const D = Float64Array.from(handleDisplacements);
  // the moved lattice is made when asked for: the sum of moves (the page's default) never reads it
  let moved: CylindricalLattice | null = null;
  return {
    moves: withHandles(REST, D),
    get moved() {
      return (moved ??= withHandles(REST, Float64Array.from(REST.handles, (x, q) => x + D[q]!)));
    },
  };
}

/**
 * The EFFD image of X: with `moves`, X + Σ B ΔP (the identity at rest); with `slide`, the slide's
 * Σ B P on the moved lattice (which does not give the cylinder back at rest). X outside the
 * cylinder stays.
 */
export function effdImage(sum: Sum, l: { moves: CylindricalLattice; moved: CylindricalLattice }, X: Vec3): Vec3 {
  return (sum === 'moves' ? deformPointCylindricalMoves(l.moves, X) : deformPointCylindrical(l.moved, X))!;
}

/** The rest position of handle h. */
export const restHandle = (h: number): Vec3 => handlePosition(REST, h);

// ---------------------------------------------------------------------------------------------
// The box lattice of the comparison.

/**
 * The box lattice's node moves (x, y, z per node, at ffd.ts's flat index): each box node takes the
 * move the cylindrical lattice's sum of moves gives at its own rest position — brought radially
 * onto the cylinder's wall when it lies outside (the box's corners) — which is the closest a box
 * grid can come to the same handle moves.
 */
export function boxMoves(moves: CylindricalLattice): number[] {
  // the handles that moved (a preset moves a few of them): only their columns are summed
  const D = moves.handles;
  const moved: number[] = [];
  for (let h = 0; h < HANDLES; h++) if (D[3 * h] !== 0 || D[3 * h + 1] !== 0 || D[3 * h + 2] !== 0) moved.push(h);
  const d = new Array<number>(BOX_NODE_COUNT * 3);
  for (let q = 0; q < BOX_NODE_COUNT; q++) {
    let x = 0, y = 0, z = 0;
    const row = q * HANDLES;
    for (const h of moved) {
      const w = BOX_WEIGHTS[row + h]!;
      x += w * D[3 * h]!;
      y += w * D[3 * h + 1]!;
      z += w * D[3 * h + 2]!;
    }
    d[3 * q] = x;
    d[3 * q + 1] = y;
    d[3 * q + 2] = z;
  }
  return d;
}

// The sum of moves at a box node's place (brought radially onto the wall when outside), X + Σ B ΔP,
// is linear in the handles' moves: BOX_WEIGHTS[q · HANDLES + h] is handle h's weight at node q, the
// sum of B_l,i(r) B_m,j(s) B_n,k(t) over the nodes (i, j, k) bound to h. The places, and so the
// weights, depend on the rest lattice only: made once, an update only sums.
const BOX_NODE_COUNT = BOX_REST.points.length / 3;
const BOX_WEIGHTS = (() => {
  const P = BOX_REST.points;
  const W = new Float64Array(BOX_NODE_COUNT * HANDLES);
  const { m, n } = REST;
  for (let q = 0; q < BOX_NODE_COUNT; q++) {
    const x = P[3 * q]! - BASE[0], y = P[3 * q + 1]! - BASE[1];
    const rho = Math.hypot(x, y);
    const f = rho > RADIUS ? RADIUS / rho : 1;
    const w = cylindricalWeights(REST, [BASE[0] + x * f, BASE[1] + y * f, P[3 * q + 2]!]);
    if (w === null || w === 'outside') continue; // no move there
    const [wr, ws, wt] = w;
    for (let i = 0; i < wr.length; i++) {
      for (let j = 0; j < ws.length; j++) {
        for (let k = 0; k < wt.length; k++) W[q * HANDLES + REST.nodeHandle[(i * (m + 1) + j) * (n + 1) + k]!]! += wr[i]! * ws[j]! * wt[k]!;
      }
    }
  }
  return W;
})();

/** The box lattice with its nodes moved by `nodeMoves` (boxMoves' layout). */
export function movedBox(nodeMoves: ArrayLike<number>): Lattice {
  const points = Float64Array.from(BOX_REST.points, (x, q) => x + nodeMoves[q]!);
  return { ...BOX_REST, points };
}

/** The box lattice's image of X (FFD, X itself outside the box). */
export const boxImage = (box: Lattice, X: Vec3): Vec3 => deformPoint(box, X)!;

// ---------------------------------------------------------------------------------------------
// Presets.

export type Preset = 'none' | 'bulge' | 'pinch' | 'twist' | 'lean';
export const PRESETS: readonly Preset[] = ['none', 'bulge', 'pinch', 'twist', 'lean'];

/** The canonical nodes of the handles whose rest position satisfies `where`, with their rest positions. */
function handlesWhere(where: (j: number, k: number) => boolean): { node: readonly [number, number, number]; p: Vec3 }[] {
  const out: { node: readonly [number, number, number]; p: Vec3 }[] = [];
  for (let h = 0; h < HANDLES; h++) {
    const node = canonicalNode(h);
    if (where(node[1], node[2])) out.push({ node, p: restHandle(h) });
  }
  return out;
}

// Each preset's handles, found once: the amount changes on every slider tick, the handles never.
const handlesOfPreset = new Map<Preset, ReturnType<typeof handlesWhere>>();
function presetHandles(preset: Preset, where: (j: number, k: number) => boolean): ReturnType<typeof handlesWhere> {
  let found = handlesOfPreset.get(preset);
  // sorted by (i, j, k) as canonical moves are, so that presetMoves need not sort on every tick
  if (!found) handlesOfPreset.set(preset, (found = handlesWhere(where).sort((a, b) => a.node[0] - b.node[0] || a.node[1] - b.node[1] || a.node[2] - b.node[2])));
  return found;
}

const round = (x: number) => Math.round(x * 1000) / 1000 + 0; // the lattice kind's step (0.001), no −0

/**
 * A preset's moves for an amount a (−1 … 1):
 * - bulge: the outer ring at the two middle levels pushed out radially by a;
 * - pinch: the outer ring at the upper middle level pulled in by a, the middle ring by a/2;
 * - twist: every level turned about the axis by a·90°·k/n (the axis stays);
 * - lean: every level, axis included, shifted along x by a·(k/n)².
 */
export function presetMoves(preset: Preset, a: number): Move[] {
  const moves: Move[] = [];
  // each handle once, under its canonical node, in (i, j, k) order: canonical moves once the zero ones are left out
  const push = (node: readonly [number, number, number], d: Vec3) => {
    const r: Vec3 = [round(d[0]), round(d[1]), round(d[2])];
    if (r[0] !== 0 || r[1] !== 0 || r[2] !== 0) moves.push({ i: node[0], j: node[1], k: node[2], d: r });
  };
  const radial = (p: Vec3): [number, number] => {
    const x = p[0] - BASE[0], y = p[1] - BASE[1], r = Math.hypot(x, y);
    return [x / r, y / r];
  };
  if (preset === 'bulge') {
    for (const { node, p } of presetHandles('bulge', (j, k) => j === M && (k === 1 || k === 2))) {
      const [ux, uy] = radial(p);
      push(node, [a * ux, a * uy, 0]);
    }
  } else if (preset === 'pinch') {
    for (const { node, p } of presetHandles('pinch', (j, k) => j > 0 && k === 2)) {
      const [ux, uy] = radial(p);
      const f = (-a * node[1]) / M;
      push(node, [f * ux, f * uy, 0]);
    }
  } else if (preset === 'twist') {
    for (const { node, p } of presetHandles('twist', (j) => j > 0)) {
      const angle = ((a * Math.PI) / 2) * (node[2] / N);
      const x = p[0] - BASE[0], y = p[1] - BASE[1], c = Math.cos(angle), s = Math.sin(angle);
      push(node, [c * x - s * y - x, s * x + c * y - y, 0]);
    }
  } else if (preset === 'lean') {
    for (const { node } of presetHandles('lean', () => true)) push(node, [a * (node[2] / N) ** 2, 0, 0]);
  }
  return moves;
}

/** Whether two canonical move lists are the same (same nodes, displacements equal to the kind's step). */
export function sameMoves(a: readonly Move[], b: readonly Move[]): boolean {
  if (a.length !== b.length) return false;
  return a.every((m, q) => {
    const o = b[q]!;
    return m.i === o.i && m.j === o.j && m.k === o.k && m.d.every((x, c) => Math.abs(x - o.d[c]!) < 5e-4);
  });
}

/** The starting camera: where it stands and the point it aims at (scene.ts; moved back on a narrow canvas, see framingDistance). */
export const HOME_CAMERA = { position: [5.3, -6.2, 4.5] as Vec3, target: [0, 0, 0.9] as Vec3 };

export { framingDistance } from '../../src/three/framing';

/** The cylindrical parameters (r, s, t) of X (s > 1 or t outside [0, 1]: X is outside). */
export const cylindricalParams = (X: Vec3): Vec3 => cylindricalLocalCoords(REST, X)!;
