/**
 * The FFD lesson (slides "Modèles de Sedberg/Parry", "FFD : Free Form Deformation", "Calcul des
 * paramètres 0 ≤ (r, s, t) ≤ 1", "Grille de points de contrôles", "Calcul de déformation"): a
 * box X0 + rR + sS + tT (skewed if R, S, T are), its grid of (l+1)(m+1)(n+1) control points
 * P_ijk, some of them moved (the URL's P), and a teapot inside it deformed by the triple
 * Bernstein sum. At the probe X the page shows the slide's r, s, t, the Bernstein weights
 * B_l,i(r), B_m,j(s), B_n,k(t) (a page part draws them as bars), the deformed probe X_def, and the
 * selected control point with its weight at the probe.
 *
 * The lattice is built from the model's plain data by lattice.ts, the same in compute and in the
 * scene (the worker), which keeps the mesh: only the frame, the degrees and the moves cross.
 */
import { bernsteinWeights, controlPoint, deformPoint, localCoords } from '../../src/math/ffd';
import { add, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, integer, vec3 } from '../../src/kit/params';
import { lattice } from '../../src/kit/params/lattice';
import { formatNumber, formatVector } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import { DRAG_CONSTRAINTS, type DragConstraint } from '../../src/three/drag-constraints';
import {
  buildLattice, DEFAULT_FRAME, matchingPreset, MAX_DEGREE, presetMoves, restPoint, splitMoves,
  type Frame, type Move, type PresetName,
} from './lattice';
import formulas from './formulas.ts?tex';

export type MeshKind = 'teapot' | 'box' | 'dense';
export type PresetChoice = PresetName | 'custom';

/** The default state: the bulge preset on the default 4 × 4 × 4 lattice. */
const DEFAULT_MOVES = presetMoves('bulge', DEFAULT_FRAME);

const axisLabels = { x: 'x', y: 'y', z: 'z', xy: 'xy', yz: 'yz', zx: 'zx' } as const;

export const params = [
  choice('preset', { fr: 'Préréglage', en: 'Preset' }, {
    options: [
      { value: 'rest', label: { fr: 'aucun point déplacé', en: 'no point moved' } },
      { value: 'bulge', label: { fr: 'renflement', en: 'bulge' } },
      { value: 'bend', label: { fr: 'flexion', en: 'bend' } },
      { value: 'twist', label: { fr: 'torsion', en: 'twist' } },
      { value: 'custom', label: { fr: 'vos points', en: 'your own points' } },
    ],
    default: 'bulge',
  }),
  lattice('P', { fr: 'Points déplacés P', en: 'Moved points P' }, { maxIndex: [MAX_DEGREE, MAX_DEGREE, MAX_DEGREE], range: 10, step: 0.001, default: DEFAULT_MOVES }),
  vec3('select', { fr: 'Point choisi (i, j, k)', en: 'Selected point (i, j, k)' }, { min: 0, max: MAX_DEGREE, step: 1, default: [3, 0, 3], shown: ['i', 'j', 'k'] }),
  choice('constraint', { fr: 'Glisser', en: 'Drag' }, {
    options: DRAG_CONSTRAINTS.map((c) => ({
      value: c,
      label: c === 'view' ? { fr: 'face à la vue', en: 'facing the view' } : c.length === 1
        ? { fr: `le long de ${axisLabels[c]}`, en: `along ${axisLabels[c]}` }
        : { fr: `dans le plan ${axisLabels[c]}`, en: `in the ${axisLabels[c]} plane` },
    })) as { value: DragConstraint; label: { fr: string; en: string } }[],
    default: 'view',
  }),
  integer('l', { fr: 'Degré l (selon R)', en: 'Degree l (along R)' }, { min: 1, max: MAX_DEGREE, default: DEFAULT_FRAME.l }),
  integer('m', { fr: 'Degré m (selon S)', en: 'Degree m (along S)' }, { min: 1, max: MAX_DEGREE, default: DEFAULT_FRAME.m }),
  integer('n', { fr: 'Degré n (selon T)', en: 'Degree n (along T)' }, { min: 1, max: MAX_DEGREE, default: DEFAULT_FRAME.n }),
  vec3('X0', { fr: 'Origine X₀', en: 'Origin X₀' }, { min: -4, max: 4, step: 0.01, default: DEFAULT_FRAME.X0 }),
  vec3('R', { fr: 'Arête R', en: 'Edge R' }, { min: -5, max: 5, step: 0.01, default: DEFAULT_FRAME.R }),
  vec3('S', { fr: 'Arête S', en: 'Edge S' }, { min: -5, max: 5, step: 0.01, default: DEFAULT_FRAME.S }),
  vec3('T', { fr: 'Arête T', en: 'Edge T' }, { min: -5, max: 5, step: 0.01, default: DEFAULT_FRAME.T }),
  vec3('probe', { fr: 'Point sondé X', en: 'Probe X' }, { min: -4, max: 4, step: 0.01, default: [0.6, -0.4, 1] }),
  choice('mesh', { fr: 'Objet', en: 'Object' }, {
    options: [
      { value: 'teapot', label: { fr: 'théière', en: 'teapot' } },
      { value: 'box', label: { fr: 'pavé subdivisé', en: 'subdivided box' } },
      { value: 'dense', label: { fr: 'théière dense (104 000 sommets)', en: 'dense teapot (104,000 vertices)' } },
    ],
    default: 'teapot',
  }),
] as const;

export interface FfdParams {
  readonly preset: PresetChoice;
  readonly P: readonly Move[];
  readonly select: Vec3;
  readonly constraint: DragConstraint;
  readonly l: number;
  readonly m: number;
  readonly n: number;
  readonly X0: Vec3;
  readonly R: Vec3;
  readonly S: Vec3;
  readonly T: Vec3;
  readonly probe: Vec3;
  readonly mesh: MeshKind;
}

export interface FfdModel {
  readonly frame: Frame;
  /** The moves that apply to this lattice, and the points of P beyond its degrees (ignored). */
  readonly moves: readonly Move[];
  readonly ignored: readonly Move[];
  /** R, S, T coplanar: no box, no r, s, t (degenerate). */
  readonly coplanar: boolean;
  /** The probe X, its r, s, t (null when coplanar), and whether it is inside the box (0 ≤ r, s, t ≤ 1). */
  readonly X: Vec3;
  readonly rst: Vec3 | null;
  readonly inside: boolean;
  /** X_def: the triple Bernstein sum at (r, s, t) inside the box, X itself outside; null when coplanar. */
  readonly Xdef: Vec3 | null;
  /** B_l,i(r), B_m,j(s), B_n,k(t) at the probe (null outside the box or when coplanar). */
  readonly weights: { readonly r: readonly number[]; readonly s: readonly number[]; readonly t: readonly number[] } | null;
  /** The selected point (its indices brought inside the degrees), at rest and where it is. */
  readonly selected: readonly [number, number, number];
  readonly selectedRest: Vec3;
  readonly selectedPoint: Vec3;
  /** Its weight at the probe, B_l,i(r) B_m,j(s) B_n,k(t) (null outside the box). */
  readonly selectedWeight: number | null;
  /** The control point with the largest weight at the probe (null outside the box). */
  readonly heaviest: readonly [number, number, number] | null;
  readonly constraint: DragConstraint;
  readonly mesh: MeshKind;
}

const frameOf = (p: FfdParams): Frame => ({ X0: p.X0, R: p.R, S: p.S, T: p.T, l: p.l, m: p.m, n: p.n });

const argmax = (w: readonly number[]): number => w.reduce((best, x, q) => (x > w[best]! ? q : best), 0);

export function compute(p: FfdParams): FfdModel {
  const frame = frameOf(p);
  const { applied, ignored } = splitMoves(frame, p.P);
  const lat = buildLattice(frame, applied);
  const X: Vec3 = [p.probe[0], p.probe[1], p.probe[2]];
  const rst = localCoords(lat, X);
  const coplanar = rst === null;
  const inside = rst !== null && rst.every((u) => u >= 0 && u <= 1);
  const weights = inside ? { r: [...bernsteinWeights(frame.l, rst[0])], s: [...bernsteinWeights(frame.m, rst[1])], t: [...bernsteinWeights(frame.n, rst[2])] } : null;
  const selected = [Math.min(p.select[0], frame.l), Math.min(p.select[1], frame.m), Math.min(p.select[2], frame.n)] as const;
  const [si, sj, sk] = selected;
  return {
    frame,
    moves: applied,
    ignored,
    coplanar,
    X,
    rst,
    inside,
    Xdef: deformPoint(lat, X),
    weights,
    selected,
    selectedRest: restPoint(frame, si, sj, sk),
    selectedPoint: controlPoint(lat, si, sj, sk),
    selectedWeight: weights ? weights.r[si]! * weights.s[sj]! * weights.t[sk]! : null,
    heaviest: weights ? [argmax(weights.r), argmax(weights.s), argmax(weights.t)] : null,
    constraint: p.constraint,
    mesh: p.mesh,
  };
}

const FRAME_PARAMS = ['l', 'm', 'n', 'X0', 'R', 'S', 'T'] as const;

/**
 * The preset and the moved points kept in step: choosing a preset writes its moves; moving
 * points (a drag, a key, the P field) selects the preset they now equal, or "your own points"; a
 * new frame or degree recomputes a chosen preset for the new lattice (your own points keep their
 * displacements, and those beyond the new degrees are ignored, kept in P: compute says so).
 * P given in the URL wins over a preset given with it.
 */
export function derive(changed: ReadonlySet<string>, p: FfdParams): Record<string, unknown> | null {
  const frame = frameOf(p);
  if (changed.has('P')) {
    const preset = matchingPreset(frame, p.P) ?? 'custom';
    return preset === p.preset ? null : { preset };
  }
  if (p.preset !== 'custom' && (changed.has('preset') || FRAME_PARAMS.some((name) => changed.has(name)))) {
    return { P: presetMoves(p.preset, frame) };
  }
  return null;
}

/** The page's status: no box (coplanar edges), the probe outside the box, or points of P beyond the degrees. */
function status(m: FfdModel): { kind: 'degenerate' | 'info'; slot: string } | null {
  if (m.coplanar) return { kind: 'degenerate', slot: 'coplanar' };
  if (!m.inside) return { kind: 'info', slot: 'outside' };
  if (m.ignored.length) return { kind: 'info', slot: 'ignored' };
  return null;
}

const num = (x: number, lang: Lang, decimals: 2 | 4 = 2): string => formatNumber(x, decimals, lang);
const pointName = (ijk: readonly number[]): string => `P${ijk.join('')}`;

export const near = (a: number, b: number, eps: number): boolean => Math.abs(a - b) <= eps;

export default defineLesson({
  slug: 'ffd',
  params,
  steps: [{ id: 'box' }, { id: 'rst' }, { id: 'grid' }, { id: 'bernstein' }, { id: 'sum' }, { id: 'normals' }],
  compute,
  derive,
  status,
  statusSlots: ['coplanar', 'outside', 'ignored'],
  degenerateScene: 'last-valid',
  panels: [
    { name: 'rst', kind: 'vector', value: (m) => m.rst, formula: 'rst', steps: [1] },
    { name: 'Pijk', kind: 'vector', value: (m) => m.selectedPoint, formula: 'Pijk', steps: [2] },
    { name: 'w', kind: 'scalar', value: (m) => m.selectedWeight, formula: 'w', steps: [3] },
    { name: 'Xdef', kind: 'vector', value: (m) => m.Xdef, formula: 'Xdef', steps: [4] },
  ],
  formulas,
  prose: ['box', 'rst', 'grid', 'bernstein', 'sum', 'editing', 'degrees', 'normals', 'speed'],
  exercises: [
    {
      id: 'centre',
      kind: 'state',
      // r = s = t = 1/2: the probe at X0 + (R + S + T)/2, whatever the box
      check: (_p, m) => m.rst !== null && m.rst.every((u) => near(u, 0.5, 0.002)),
    },
    {
      id: 'heaviest',
      kind: 'state',
      // the selected point is the one whose B_l,i(r) B_m,j(s) B_n,k(t) is the largest at the probe
      check: (p, m) => m.heaviest !== null && m.heaviest.every((x, a) => x === p.select[a]) && m.selected.every((x, a) => x === p.select[a]),
    },
    {
      id: 'lift',
      kind: 'state',
      // one point moved, and X_def − X = (0, 0, 0.1): its weight w times its displacement d
      check: (_p, m) => {
        if (m.moves.length !== 1 || m.Xdef === null || !m.inside) return false;
        const shift = sub(m.Xdef, m.X);
        return near(shift[0], 0, 0.002) && near(shift[1], 0, 0.002) && near(shift[2], 0.1, 0.002);
      },
    },
    { id: 'partition', kind: 'choice', options: ['zero', 'one', 'depends'], answer: 'one' },
  ],
  live: (m, p, lang) => ({
    rst: m.rst ? formatVector(m.rst, 2, lang) : '—',
    selected: pointName(m.selected),
    selectedRest: formatVector(m.selectedRest, 2, lang),
    weight: m.selectedWeight === null ? '—' : num(m.selectedWeight, lang, 4),
    heaviest: m.heaviest ? pointName(m.heaviest) : '—',
    count: String((m.frame.l + 1) * (m.frame.m + 1) * (m.frame.n + 1)),
    moved: String(m.moves.length),
    ignored: String(m.ignored.length),
    ignoredList: m.ignored.map((mv) => pointName([mv.i, mv.j, mv.k])).join(', '),
    degrees: `l = ${p.l}, m = ${p.m}, n = ${p.n}`,
    shift: m.Xdef ? formatVector(sub(m.Xdef, m.X), 2, lang) : '—',
    centre: formatVector(add(p.X0, [(p.R[0] + p.S[0] + p.T[0]) / 2, (p.R[1] + p.S[1] + p.T[1]) / 2, (p.R[2] + p.S[2] + p.T[2]) / 2]), 2, lang),
  }),
  partSlots: [
    'bars-title', 'bars-r', 'bars-s', 'bars-t', 'keys-title', 'keys-help', 'keys-previous', 'keys-next', 'keys-selected',
    'degree-kept', 'degree-ignored', 'degree-preset', 'degree-none',
  ],
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : une théière dans une boîte de déformation, la grille de ses points de contrôle reliés par des arêtes, le point choisi en orange, le point sondé et son image déformée. Les points se déplacent à la souris ou au doigt, ou au clavier avec les boutons sous la vue.',
    en: '3D view: a teapot inside a deformation box, the grid of its control points joined by edges, the selected point in orange, the probe and its deformed image. Points move with the mouse or a finger, or from the keyboard with the buttons below the view.',
  },
});
