/**
 * The FFD lesson's lattice, shared by its compute (lesson.ts) and its scene (scene.ts, in the
 * worker), so that both build the very same Sederberg–Parry lattice from the model's plain data:
 * the frame X0, R, S, T, the degrees l, m, n and the moved points (the URL's P).
 * Also the presets (a bulge, a bend, a twist), written as moves of the current lattice.
 */
import { controlPointOffset, createLattice, type Lattice } from '../../src/math/ffd';
import { add, cross, dot, length, normalize, scale, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';

/** One moved control point, as the lattice parameter holds it (src/kit/params/lattice-spec.ts). */
export interface Move {
  readonly i: number;
  readonly j: number;
  readonly k: number;
  readonly d: Vec3;
}

/** The lattice's frame and degrees: X = X0 + rR + sS + tT, l + 1 planes along R, m + 1 along S, n + 1 along T. */
export interface Frame {
  readonly X0: Vec3;
  readonly R: Vec3;
  readonly S: Vec3;
  readonly T: Vec3;
  readonly l: number;
  readonly m: number;
  readonly n: number;
}

/** The largest degree offered (the slides' grid with up to 6 planes each way). */
export const MAX_DEGREE = 5;

/**
 * The object: the Utah teapot, TEAPOT_SIZE tall, standing on z = 0, its spout-to-handle span
 * centred on x = 0; the default lattice encloses it with a margin.
 */
export const TEAPOT_SIZE = 1.6;
export const DEFAULT_FRAME: Frame = { X0: [-1.8, -1.2, -0.1], R: [3.6, 0, 0], S: [0, 2.4, 0], T: [0, 0, 1.8], l: 3, m: 3, n: 3 };

/**
 * The probe the page opens with: in the open, low in front of the teapot on the left as the
 * starting camera sees it (not inside the teapot, where it would be hidden), inside the box, its
 * image away from every control point; its heaviest point, P000, is far from the selected P303
 * (exercise 2 is not one click away).
 */
export const DEFAULT_PROBE: Vec3 = [-0.95, -1, 0.3];

/** The starting camera: where it stands and the point it aims at (scene.ts; moved back on a narrow canvas, see framingDistance). */
export const HOME_CAMERA = { position: [4.3, -5.4, 3.7] as Vec3, target: [0, 0, 0.75] as Vec3 };

export { framingDistance } from '../../src/three/framing';

/** The 8 corners of the box X0 + rR + sS + tT, 0 ≤ r, s, t ≤ 1. */
export function boxCorners(f: Frame): Vec3[] {
  const out: Vec3[] = [];
  for (const r of [0, 1]) for (const s of [0, 1]) for (const t of [0, 1]) out.push(add(add(add(f.X0, scale(f.R, r)), scale(f.S, s)), scale(f.T, t)));
  return out;
}

/** Whether (i, j, k) is a point of a lattice of degrees l, m, n. */
export const inLattice = (f: { l: number; m: number; n: number }, mv: { i: number; j: number; k: number }): boolean =>
  mv.i <= f.l && mv.j <= f.m && mv.k <= f.n;

/** The moves that apply to this lattice, and those beyond its degrees (kept in P, ignored). */
export function splitMoves(f: Frame, moves: readonly Move[]): { applied: Move[]; ignored: Move[] } {
  const applied: Move[] = [], ignored: Move[] = [];
  for (const mv of moves) (inLattice(f, mv) ? applied : ignored).push(mv);
  return { applied, ignored };
}

/** The rest position of P_ijk: X0 + (i/l)R + (j/m)S + (k/n)T (slide "Grille de points de contrôles"). */
export function restPoint(f: Frame, i: number, j: number, k: number): Vec3 {
  return add(add(add(f.X0, scale(f.R, i / f.l)), scale(f.S, j / f.m)), scale(f.T, k / f.n));
}

// The last lattice built, by its frame and moves: most changes (the probe, the selection, a step)
// leave both as they were, and the same lattice comes back, unbuilt (a lattice is never written once made).
let lastBuilt: { key: string; lattice: Lattice } | null = null;

/** The lattice with the moves that apply (those beyond the degrees left out). */
export function buildLattice(f: Frame, moves: readonly Move[]): Lattice {
  const key = JSON.stringify([f.X0, f.R, f.S, f.T, f.l, f.m, f.n, moves]);
  if (lastBuilt?.key === key) return lastBuilt.lattice;
  const lattice = createLattice(f.X0, f.R, f.S, f.T, f.l, f.m, f.n);
  // its points were just made here: the moves are written into them (one copy, not one per move)
  const points = lattice.points as Float64Array;
  for (const mv of moves) {
    if (!inLattice(f, mv)) continue;
    const o = controlPointOffset(lattice, mv.i, mv.j, mv.k);
    for (let c = 0; c < 3; c++) points[o + c] = points[o + c]! + mv.d[c]!;
  }
  lastBuilt = { key, lattice };
  return lattice;
}

/** The index of P_ijk among the lattice's points (the order of `lattice.points`, k fastest). */
export const pointIndex = (f: { m: number; n: number }, i: number, j: number, k: number): number => (i * (f.m + 1) + j) * (f.n + 1) + k;

/** (i, j, k) of point number h (the inverse of pointIndex). */
export function pointIndices(f: { m: number; n: number }, h: number): [number, number, number] {
  const k = h % (f.n + 1), ij = (h - k) / (f.n + 1), j = ij % (f.m + 1);
  return [(ij - j) / (f.m + 1), j, k];
}

/** The lattice's edges, as pairs of point indices: between neighbours along i, j and k. */
export function latticeEdges(f: { l: number; m: number; n: number }): number[] {
  const edges: number[] = [];
  for (let i = 0; i <= f.l; i++) {
    for (let j = 0; j <= f.m; j++) {
      for (let k = 0; k <= f.n; k++) {
        const h = pointIndex(f, i, j, k);
        if (i < f.l) edges.push(h, pointIndex(f, i + 1, j, k));
        if (j < f.m) edges.push(h, pointIndex(f, i, j + 1, k));
        if (k < f.n) edges.push(h, pointIndex(f, i, j, k + 1));
      }
    }
  }
  return edges;
}

/** A displacement on the lattice parameter's grid (0.001), so that the model equals what a drag drew. */
export const onGrid = (d: Vec3): Vec3 => d.map((x) => Math.round(x * 1000) / 1000 + 0) as unknown as Vec3;

/** The moves as the URL writes them: what identifies a lattice state between the page and the scene. */
export const movesText = (moves: readonly Move[]): string => moves.map((mv) => [mv.i, mv.j, mv.k, ...mv.d].join(',')).join(';');

/** The key of what the mesh shows: the frame, the degrees, the moves and the mesh. */
export function latticeKey(f: Frame, moves: readonly Move[], mesh: string): string {
  return [f.X0, f.R, f.S, f.T, [f.l, f.m, f.n]].map((v) => v.join(',')).join('|') + `|${movesText(moves)}|${mesh}`;
}

export type PresetName = 'rest' | 'bulge' | 'bend' | 'twist';
export const PRESETS: readonly PresetName[] = ['rest', 'bulge', 'bend', 'twist'];

/**
 * A preset as moves of this lattice, whatever its frame and degrees: every point P_ijk is moved
 * by a function of where it rests, relative to the box's centre c and its axis along T:
 * - bulge: the middle layers (0 < k < n) pushed out from the axis, most at mid-height
 *   (by 0.45·sin(πk/n) of their distance to the axis);
 * - bend: each layer shifted along R by 0.35‖T‖·(k/n)², the top most (a bar bent sideways);
 * - twist: each layer turned about the axis by 60°·k/n.
 * Displacements are on the parameter's grid; points that do not move are not listed.
 */
export function presetMoves(name: PresetName, f: Frame): Move[] {
  if (name === 'rest') return [];
  const axis = normalize(f.T) ?? [0, 0, 1];
  const centre = add(f.X0, scale(add(add(f.R, f.S), f.T), 0.5));
  const sideways = normalize(sub(f.R, scale(axis, dot(f.R, axis)))) ?? [1, 0, 0];
  const moves: Move[] = [];
  for (let i = 0; i <= f.l; i++) {
    for (let j = 0; j <= f.m; j++) {
      for (let k = 0; k <= f.n; k++) {
        const p = restPoint(f, i, j, k);
        const fromCentre = sub(p, centre);
        const radial = sub(fromCentre, scale(axis, dot(fromCentre, axis))); // from the axis, across it
        const t = k / f.n;
        let d: Vec3;
        if (name === 'bulge') d = scale(radial, 0.45 * Math.sin(Math.PI * t));
        else if (name === 'bend') d = scale(sideways, 0.35 * length(f.T) * t * t);
        else {
          // Rodrigues: radial turned by θ about the axis, minus radial
          const theta = (Math.PI / 3) * t, c = Math.cos(theta), s = Math.sin(theta);
          d = add(scale(radial, c - 1), scale(cross(axis, radial), s));
        }
        d = onGrid(d);
        if (d[0] !== 0 || d[1] !== 0 || d[2] !== 0) moves.push({ i, j, k, d });
      }
    }
  }
  return moves;
}

const sameMoves = (a: readonly Move[], b: readonly Move[]): boolean =>
  a.length === b.length && a.every((m, q) => m.i === b[q]!.i && m.j === b[q]!.j && m.k === b[q]!.k && m.d.every((x, c) => x === b[q]!.d[c]));

/** The preset these moves are, for this lattice, or null. */
export function matchingPreset(f: Frame, moves: readonly Move[]): PresetName | null {
  return PRESETS.find((p) => sameMoves(presetMoves(p, f), moves)) ?? null;
}

const byIndex = (a: Move, b: Move): number => a.i - b.i || a.j - b.j || a.k - b.k;

/**
 * The moves with P_ijk displaced by d from rest (left out when d is zero), sorted by (i, j, k)
 * as the lattice parameter keeps them (the same as its withLatticeMove; here so that the scene,
 * in the worker, does not load the kit's parameter code).
 */
export function withMove(moves: readonly Move[], i: number, j: number, k: number, d: Vec3): Move[] {
  const others = moves.filter((mv) => !(mv.i === i && mv.j === j && mv.k === k));
  const zero = d[0] === 0 && d[1] === 0 && d[2] === 0;
  return (zero ? others : [...others, { i, j, k, d }]).sort(byIndex);
}

/** The displacement of P_ijk in these moves ((0, 0, 0) at rest). */
export function moveAt(moves: readonly Move[], i: number, j: number, k: number): Vec3 {
  return moves.find((mv) => mv.i === i && mv.j === j && mv.k === k)?.d ?? [0, 0, 0];
}
