/**
 * The FFD lesson (slides "Modèles de Sedberg/Parry", "FFD : Free Form Deformation", "Calcul des
 * paramètres 0 ≤ (r, s, t) ≤ 1", "Grille de points de contrôles", "Calcul de déformation"): a
 * box X0 + rR + sS + tT (skewed if R, S, T are), its grid of (l+1)(m+1)(n+1) control points
 * P_ijk, some of them moved (the URL's P), and a teapot inside it deformed by the triple
 * Bernstein sum. At the probe X the page shows the slide's r, s, t, the Bernstein weights
 * B_l,i(r), B_m,j(s), B_n,k(t) (a page part draws them as bars), the deformed probe X_def, and the
 * selected control point with its weight at the probe.
 *
 * The lattice is built from the model's plain data by lattice.ts, the same in compute (model.ts)
 * and in the scene (the worker), which keeps the mesh: only the frame, the degrees and the moves cross.
 */
import { add, sub } from '../../src/math/vec3';
import { defineLesson } from '../../src/kit/lesson';
import { choice, integer, vec3 } from '../../src/kit/params';
import { lattice } from '../../src/kit/params/lattice';
import { formatNumber, formatVector } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import { boundSelection, EDITOR_SHORTCUTS, withinDegrees } from '../../src/kit/lattice-keys';
import { DRAG_CONSTRAINTS, type DragConstraint } from '../../src/three/drag-constraints';
import { DEFAULT_FRAME, DEFAULT_PROBE, matchingPreset, MAX_DEGREE, presetMoves } from './lattice';
import { compute, frameOf, isLargest, type FfdModel, type FfdParams } from './model';
import { counted, describeView, pointName } from './view-words';
import formulas from './formulas.ts?tex';

export { compute, isLargest, TIE, type FfdModel, type FfdParams, type MeshKind, type PresetChoice, type Undeformed } from './model';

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
  vec3('probe', { fr: 'Point sondé X', en: 'Probe X' }, { min: -4, max: 4, step: 0.01, default: DEFAULT_PROBE }),
  choice('mesh', { fr: 'Objet', en: 'Object' }, {
    options: [
      { value: 'teapot', label: { fr: 'théière', en: 'teapot' } },
      { value: 'box', label: { fr: 'pavé subdivisé', en: 'subdivided box' } },
      { value: 'dense', label: { fr: 'théière dense (104\u202f000 sommets)', en: 'dense teapot (104,000 vertices)' } },
    ],
    default: 'teapot',
  }),
  choice('undeformed', { fr: 'Objet non déformé', en: 'Undeformed object' }, {
    options: [
      { value: 'hide', label: { fr: 'caché', en: 'hidden' } },
      { value: 'show', label: { fr: 'montré en fil de fer', en: 'shown as a wireframe' } },
    ],
    default: 'hide',
  }),
] as const;

const FRAME_PARAMS = ['l', 'm', 'n', 'X0', 'R', 'S', 'T'] as const;

/**
 * The preset and the moved points kept in step: choosing a preset writes its moves; moving
 * points (a drag, a key, the P field) selects the preset they now equal, or "your own points"; a
 * new frame or degree recomputes a chosen preset for the new lattice (your own points keep their
 * displacements, and those beyond the new degrees are ignored, kept in P: compute says so).
 * P given in the URL wins over a preset given with it.
 * The selection stays within the degrees: `select=5,5,5` on a 3 × 3 × 3 lattice becomes 3,3,3
 * (in the control and in the URL: what is shown is what is used), and a lower degree brings it in.
 */
export function derive(changed: ReadonlySet<string>, p: FfdParams): Record<string, unknown> | null {
  const frame = frameOf(p);
  const patch: Record<string, unknown> = {};
  if (!withinDegrees(p.select, [p.l, p.m, p.n])) patch.select = boundSelection(p.select, [p.l, p.m, p.n]);
  if (changed.has('P')) {
    // points given with « vos points » stay the learner's, even when they are a preset's (the URL
    // the page writes then opens on the same choice); else the points name their preset
    if (changed.has('preset') && p.preset === 'custom') return Object.keys(patch).length ? patch : null;
    const preset = matchingPreset(frame, p.P) ?? 'custom';
    if (preset !== p.preset) patch.preset = preset;
  } else if (p.preset !== 'custom' && (changed.has('preset') || FRAME_PARAMS.some((name) => changed.has(name)))) {
    patch.P = presetMoves(p.preset, frame);
  }
  return Object.keys(patch).length ? patch : null;
}

/** The page's status: no box (coplanar edges), the probe outside the box, or points of P beyond the degrees. */
function status(m: FfdModel): { kind: 'degenerate' | 'info'; slot: string } | null {
  if (m.coplanar) return { kind: 'degenerate', slot: 'coplanar' };
  if (!m.inside) return { kind: 'info', slot: 'outside' };
  // one point or several (a count ≥ 1 takes the same form in French and in English)
  if (m.ignored.length) return { kind: 'info', slot: m.ignored.length === 1 ? 'ignored-one' : 'ignored-other' };
  return null;
}


const num = (x: number, lang: Lang, decimals: 2 | 4 = 2): string => formatNumber(x, decimals, lang);

export const near = (a: number, b: number, eps: number): boolean => Math.abs(a - b) <= eps;

/** The steps, in order: a panel or a figure names the step that explains it by its id. */
export const STEPS = [{ id: 'box' }, { id: 'rst' }, { id: 'grid' }, { id: 'bernstein' }, { id: 'sum' }, { id: 'normals' }] as const;
export const stepOf = (id: (typeof STEPS)[number]['id']): number => STEPS.findIndex((s) => s.id === id);
/** The step whose text names the Bernstein bars (parts.ts shows them there while presenting). */
export const BERNSTEIN_STEP = stepOf('bernstein');

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: STEPS,
  compute,
  derive,
  status,
  statusSlots: ['coplanar', 'outside', 'ignored-one', 'ignored-other'],
  degenerateScene: 'last-valid',
  panels: [
    { name: 'rst', kind: 'vector', value: (m) => m.rst, formula: 'rst', steps: [stepOf('rst')] },
    { name: 'Pijk', kind: 'vector', value: (m) => m.selectedPoint, formula: 'Pijk', steps: [stepOf('grid')] },
    { name: 'w', kind: 'scalar', value: (m) => m.selectedWeight, formula: 'w', steps: [stepOf('bernstein')] },
    { name: 'Xdef', kind: 'vector', value: (m) => m.Xdef, formula: 'Xdef', steps: [stepOf('sum')] },
  ],
  formulas,
  prose: ['box', 'rst', 'grid', 'bernstein', 'sum', 'editing', 'degrees', 'tradeoffs', 'normals', 'speed'],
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
      // the selected point's B_l,i(r) B_m,j(s) B_n,k(t) is the largest at the probe: each factor is
      // one of the largest of its row, so every point that ties for the maximum is right
      check: (p, m) => m.weights !== null && m.selected.every((x, a) => x === p.select[a])
        && isLargest(m.weights.r, m.selected[0]) && isLargest(m.weights.s, m.selected[1]) && isLargest(m.weights.t, m.selected[2]),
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
    // every point moved by the same d: the weights add up to 1 (the partition of unity), the teapot moves by d
    { id: 'translate', kind: 'choice', options: ['deform', 'translate', 'near'], answer: 'translate' },
    { id: 'rst-by-hand', kind: 'entry' },
    { id: 'w-by-hand', kind: 'entry' },
    { id: 'land-on', kind: 'target' },
  ],
  live: (m, p, lang) => ({
    rst: m.rst ? formatVector(m.rst, 2, lang) : '—',
    selected: pointName(m.selected),
    selectedRest: formatVector(m.selectedRest, 2, lang),
    weight: m.selectedWeight === null ? '—' : num(m.selectedWeight, lang, 4),
    heaviest: m.heaviest
      ? counted('heaviest', m.heaviest.length, lang).replace('{list}', m.heaviest.map(pointName).join(', '))
      : '—',
    count: counted('count', (m.frame.l + 1) * (m.frame.m + 1) * (m.frame.n + 1), lang),
    moved: counted('moved', m.moves.length, lang),
    ignored: counted('ignored', m.ignored.length, lang),
    ignoredCount: String(m.ignored.length),
    ignoredList: m.ignored.map((mv) => pointName([mv.i, mv.j, mv.k])).join(', '),
    degrees: `l = ${p.l}, m = ${p.m}, n = ${p.n}`,
    shift: m.Xdef ? formatVector(sub(m.Xdef, m.X), 2, lang) : '—',
    centre: formatVector(add(p.X0, [(p.R[0] + p.S[0] + p.T[0]) / 2, (p.R[1] + p.S[1] + p.T[1]) / 2, (p.R[2] + p.S[2] + p.T[2]) / 2]), 2, lang),
  }),
  shortcuts: EDITOR_SHORTCUTS,
  partSlots: [
    'bars-title', 'bars-r', 'bars-s', 'bars-t', 'degree-kept-one', 'degree-kept-other', 'degree-ignored-one', 'degree-ignored-other', 'degree-preset', 'degree-none',
  ],
  entries: () => import('./entries'),
  targets: () => import('./targets'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : une théière dans une boîte de déformation, la grille de ses points de contrôle reliés par des arêtes, le point choisi en orange, le point sondé en violet et son image déformée en rose, et sur demande la théière non déformée en fil de fer. Les points se déplacent à la souris ou au doigt, ou au clavier avec l’éditeur sous la vue.',
    en: '3D view: a teapot inside a deformation box, the grid of its control points joined by edges, the selected point in orange, the probe in violet and its deformed image in pink, and on request the undeformed teapot as a wireframe. Points move with the mouse or a finger, or from the keyboard with the editor below the view.',
  },
  describeView,
});
