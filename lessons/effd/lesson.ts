/**
 * The EFFD lesson (slides "EFFD : Extended Free Form Deformation", "On fait coïncider les points
 * de contrôle"): Coquillart's cylindrical lattice around a vase or a cylinder, l = 8 angles,
 * m = 2 steps out, n = 3 levels up. The slides merge control points: the faces r = 0 and r = 1
 * (P_ljk = P_0jk, closing the ring) and the nodes on the axis (P_i00 = P_i'00, P_i0n = P_i'0n;
 * here every level of the axis, Coquillart's choice, see src/math/effd.ts). The learner moves
 * handles (a drag in the view, the editor's buttons, presets, the URL `P`), sees the selected
 * point's twins move with it, and the same moves tried on a box lattice beside it.
 *
 * Geometry, merges, presets and the box mapping are in model.ts (shared with the scene).
 */
import { handleNodes, handleOf, handlePosition } from '../../src/math/effd';
import type { Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, lattice, length, vec3, type LatticeMoves } from '../../src/kit/params';
import { formatNumber, formatVector } from '../../src/kit/format';
import {
  boxImage, boxMoves, canonicalMoves, cylindricalParams, effdImage, handleMoves, HEIGHT, L, lattices, M, movedBox, N, PRESETS, presetMoves,
  RADIUS, REST, restHandle, sameMoves, type Move, type Preset, type Sum,
} from './model';
import formulas from './formulas.ts?tex';

export { L, M, N, RADIUS, HEIGHT } from './model';

export type ObjectKind = 'vase' | 'cylinder';
export type MeshDensity = 'default' | 'dense';

export interface EffdModel {
  readonly object: ObjectKind;
  readonly mesh: MeshDensity;
  readonly sum: Sum;
  /** The moves, canonical (each handle once, under its smallest (i, j, k)), sorted. */
  readonly moves: readonly Move[];
  /** Every handle's displacement, x, y, z per handle (src/math/effd.ts's handle order). */
  readonly handleMoves: readonly number[];
  /** The box lattice's node displacements, x, y, z per node (src/math/ffd.ts's order). */
  readonly boxMoves: readonly number[];
  /** The selected node (i, j, k), its handle, and every node bound to that handle (itself included). */
  readonly select: Vec3;
  readonly selectedHandle: number;
  readonly twins: readonly (readonly [number, number, number])[];
  /** The selected control point P_ijk (its handle's position) and its move ΔP. */
  readonly Psel: Vec3;
  readonly dPsel: Vec3;
  /** The probe X, its cylindrical parameters (r, s, t), and its images by EFFD and by the box lattice. */
  readonly probe: Vec3;
  readonly rst: Vec3;
  readonly inside: boolean;
  readonly Xdef: Vec3;
  readonly Xbox: Vec3;
}

const OPTIONS_PRESET = [
  { value: 'none', label: { fr: 'aucun', en: 'none' } },
  { value: 'bulge', label: { fr: 'renflement', en: 'bulge' } },
  { value: 'pinch', label: { fr: 'pincement', en: 'pinch' } },
  { value: 'twist', label: { fr: 'torsion', en: 'twist' } },
  { value: 'lean', label: { fr: 'inclinaison', en: 'lean' } },
  { value: 'custom', label: { fr: 'à la main', en: 'by hand' } },
] as const;

/** The default amount and preset: the page opens on a bulge. */
export const DEFAULT_PRESET: Preset = 'bulge';
export const DEFAULT_AMOUNT = 0.3;

export const params = [
  choice('object', { fr: 'Objet', en: 'Object' }, {
    options: [{ value: 'vase', label: { fr: 'vase', en: 'vase' } }, { value: 'cylinder', label: { fr: 'cylindre', en: 'cylinder' } }],
    default: 'vase',
  }),
  choice('preset', { fr: 'Déformation type', en: 'Preset' }, { options: OPTIONS_PRESET, default: DEFAULT_PRESET }),
  length('amount', { fr: 'Intensité a', en: 'Amount a' }, { min: -1, max: 1, step: 0.01, default: DEFAULT_AMOUNT }),
  lattice('P', { fr: 'Points de contrôle déplacés P', en: 'Moved control points P' }, {
    maxIndex: [L, M, N], range: 2, step: 0.001, default: presetMoves(DEFAULT_PRESET, DEFAULT_AMOUNT),
  }),
  vec3('select', { fr: 'Point choisi (i, j, k)', en: 'Selected point (i, j, k)' }, { min: [0, 0, 0], max: [L, M, N], step: 1, default: [0, M, 2] }),
  vec3('probe', { fr: 'Point sondé X', en: 'Probe X' }, { min: [-RADIUS, -RADIUS, 0], max: [RADIUS, RADIUS, HEIGHT], step: 0.01, default: [0.75, 0, 1] }),
  choice('sum', { fr: 'Somme', en: 'Sum' }, {
    options: [{ value: 'moves', label: { fr: 'X + Σ B ΔP', en: 'X + Σ B ΔP' } }, { value: 'slide', label: { fr: 'Σ B P (telle quelle)', en: 'Σ B P (as written)' } }],
    default: 'moves',
  }),
  choice('mesh', { fr: 'Maillage', en: 'Mesh' }, {
    options: [{ value: 'default', label: { fr: 'léger', en: 'light' } }, { value: 'dense', label: { fr: 'dense (100 000 sommets)', en: 'dense (100,000 vertices)' } }],
    default: 'default',
  }),
] as const;

export type EffdParams = {
  object: ObjectKind; preset: Preset | 'custom'; amount: number; P: LatticeMoves; select: Vec3; probe: Vec3; sum: Sum; mesh: MeshDensity;
};

export function compute(p: EffdParams): EffdModel {
  const moves = canonicalMoves(p.P);
  const d = handleMoves(moves);
  const l = lattices(d);
  const select: Vec3 = [p.select[0], p.select[1], p.select[2]];
  const h = handleOf(REST, select[0], select[1], select[2]);
  const box = boxMoves(l.moves);
  const X: Vec3 = [p.probe[0], p.probe[1], p.probe[2]];
  const rst = cylindricalParams(X);
  const r0 = restHandle(h), Psel = handlePosition(l.moved, h);
  return {
    object: p.object, mesh: p.mesh, sum: p.sum, moves, handleMoves: d, boxMoves: box,
    select, selectedHandle: h, twins: handleNodes(REST, h),
    Psel, dPsel: [Psel[0] - r0[0], Psel[1] - r0[1], Psel[2] - r0[2]],
    probe: X, rst, inside: rst[1] <= 1 && rst[2] >= 0 && rst[2] <= 1,
    Xdef: effdImage(p.sum, l, X), Xbox: boxImage(movedBox(box), X),
  };
}

/**
 * The preset sets P; a P that is no preset's (a drag, the editor, a URL) makes the preset
 * `custom`; every P is written canonically (a move named under another twin goes to its
 * canonical node). When both change at once (a URL holding both), P wins.
 */
function derive(changed: ReadonlySet<string>, p: EffdParams): Readonly<Record<string, unknown>> | null {
  if (changed.has('P')) {
    const P = canonicalMoves(p.P);
    const patch: Record<string, unknown> = {};
    if (!sameMoves(P, p.P)) patch.P = P;
    if (p.preset !== 'custom' && !sameMoves(P, presetMoves(p.preset, p.amount))) patch.preset = 'custom';
    return Object.keys(patch).length ? patch : null;
  }
  if ((changed.has('preset') || changed.has('amount')) && p.preset !== 'custom') {
    const P = presetMoves(p.preset, p.amount);
    return sameMoves(P, p.P) ? null : { P };
  }
  return null;
}

const nodeName = (n: readonly number[]) => `P${n[0]},${n[1]},${n[2]}`;

/** The move of handle (canonical node) i, j, k in the model, or [0, 0, 0]. */
export function moveOf(m: EffdModel, i: number, j: number, k: number): Vec3 {
  const h = handleOf(REST, i, j, k);
  return [m.handleMoves[3 * h]!, m.handleMoves[3 * h + 1]!, m.handleMoves[3 * h + 2]!];
}

export default defineLesson({
  slug: 'effd',
  params,
  steps: [{ id: 'lattice' }, { id: 'seam' }, { id: 'axis' }, { id: 'sum' }, { id: 'box' }],
  compute,
  derive,
  groups: { param: 'preset', params: { amount: PRESETS.filter((x) => x !== 'none') } },
  status: (m) => (m.inside ? null : { kind: 'info', slot: 'probe-outside' }),
  statusSlots: ['probe-outside'],
  panels: [
    { name: 'rst', kind: 'vector', value: (m) => m.rst, formula: 'rst', steps: [0] },
    { name: 'Psel', kind: 'vector', value: (m) => m.Psel, formula: 'Psel', steps: [1, 2] },
    { name: 'dPsel', kind: 'vector', value: (m) => m.dPsel, formula: 'dPsel', steps: [1, 2] },
    { name: 'Xdef', kind: 'vector', value: (m) => m.Xdef, formula: 'Xdef', steps: [3] },
    { name: 'Xbox', kind: 'vector', value: (m) => m.Xbox, formula: 'Xbox', steps: [4] },
  ],
  formulas,
  prose: ['lattice', 'seam', 'axis', 'sum', 'rest', 'box', 'drag', 'further'],
  exercises: [
    {
      id: 'lift-top',
      kind: 'state',
      // the top centre, the handle of every (i, 0, 3), lifted by 0.3 or more and nothing else moved; one of its nodes selected
      check: (p, m) => m.moves.length === 1 && m.moves[0]!.i === 0 && m.moves[0]!.j === 0 && m.moves[0]!.k === N
        && m.moves[0]!.d[2] >= 0.3 - 1e-9 && Math.hypot(m.moves[0]!.d[0], m.moves[0]!.d[1]) <= 0.05 && p.select[1] === 0 && p.select[2] === N,
    },
    {
      id: 'seam-twin',
      kind: 'state',
      // P_8,j,k (on the face r = 1) selected and moved outwards (+x at the angle 0) by 0.25 or more, alone
      check: (p, m) => p.select[0] === L && p.select[1] > 0 && m.moves.length === 1 && m.dPsel[0] >= 0.25 - 1e-9
        && Math.hypot(m.dPsel[1], m.dPsel[2]) <= 0.05,
    },
    { id: 'handles', kind: 'choice', options: ['108', '96', '68'], answer: '68' },
    { id: 'round', kind: 'choice', options: ['effd', 'box', 'both'], answer: 'effd' },
  ],
  live: (m, _p, lang) => ({
    selected: nodeName(m.select),
    twinCount: String(m.twins.length),
    twins: m.twins.map(nodeName).join(', '),
    moved: String(m.moves.length),
    gap: formatNumber(Math.hypot(m.Xdef[0] - m.Xbox[0], m.Xdef[1] - m.Xbox[1], m.Xdef[2] - m.Xbox[2]), 2, lang),
    rst: formatVector(m.rst, 2, lang),
  }),
  partSlots: ['editor-title', 'editor-select', 'editor-move', 'editor-reset', 'editor-keys', 'twins-title'],
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D en deux moitiés : à gauche, le vase dans la grille cylindrique de l’EFFD, ses points de contrôle et le point choisi avec ses jumeaux ; à droite, le même vase déformé par une grille parallélépipédique 4 × 4 × 4 qui reçoit les mêmes déplacements.',
    en: '3D view in two halves: on the left, the vase in the EFFD’s cylindrical lattice, its control points and the selected point with its twins; on the right, the same vase deformed by a 4 × 4 × 4 box lattice given the same moves.',
  },
});
