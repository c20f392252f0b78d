/**
 * The EFFD lesson (slides "EFFD : Extended Free Form Deformation", "On fait coïncider les points
 * de contrôle"): Coquillart's cylindrical lattice around a vase or a cylinder, l = 8 angles,
 * m = 2 steps out, n = 3 levels up. The slides merge control points: the faces r = 0 and r = 1
 * (P_ljk = P_0jk, closing the ring) and the nodes on the axis (P_i00 = P_i'00, P_i0n = P_i'0n;
 * here every level of the axis, Coquillart's choice, see src/math/effd.ts). The learner moves
 * handles (a drag in the view, the editor's buttons, presets, the URL `P`), sees the selected
 * point's twins move with it, and the same moves tried on a box lattice beside it.
 *
 * Geometry, merges, presets and the box mapping are in lattice.ts, the model, `compute` and what
 * the scene reads of it in model.ts (both shared with the scene).
 */
import { EDITOR_SHORTCUTS } from '../../src/kit/lattice-keys';
import { defineLesson } from '../../src/kit/lesson';
import { choice, length, vec3 } from '../../src/kit/params';
import { lattice } from '../../src/kit/params/lattice';
import { formatNumber, formatVector } from '../../src/kit/format';
import { canonicalMoves, HEIGHT, L, M, N, PRESETS, presetMoves, RADIUS, sameMoves } from './lattice';
import { compute, DEFAULTS, sceneModel, type EffdParams } from './model';
import { DRAG_CONSTRAINTS, type DragConstraint } from '../../src/three/drag-constraints';
import { describeView, movedText, nodeName, twinsText } from './view-words';
import formulas from './formulas.ts?tex';

export { L, M, N, RADIUS, HEIGHT } from './lattice';
export { compute, DEFAULTS, moveOf, sceneModel, type EffdModel, type EffdParams, type EffdSceneModel } from './model';

const OPTIONS_PRESET = [
  { value: 'none', label: { fr: 'aucun point déplacé', en: 'no point moved' } },
  { value: 'bulge', label: { fr: 'renflement', en: 'bulge' } },
  { value: 'pinch', label: { fr: 'pincement', en: 'pinch' } },
  { value: 'twist', label: { fr: 'torsion', en: 'twist' } },
  { value: 'lean', label: { fr: 'inclinaison', en: 'lean' } },
  { value: 'custom', label: { fr: 'à la main', en: 'by hand' } },
] as const;

export const params = [
  choice('object', { fr: 'Objet', en: 'Object' }, {
    options: [{ value: 'vase', label: { fr: 'vase', en: 'vase' } }, { value: 'cylinder', label: { fr: 'cylindre', en: 'cylinder' } }],
    default: 'vase',
  }),
  choice('preset', { fr: 'Préréglage', en: 'Preset' }, { options: OPTIONS_PRESET, default: DEFAULTS.preset }),
  length('amount', { fr: 'Intensité a', en: 'Amount a' }, { min: -1, max: 1, step: 0.01, default: DEFAULTS.amount }),
  lattice('P', { fr: 'Points de contrôle déplacés P', en: 'Moved control points P' }, {
    maxIndex: [L, M, N], range: 2, step: 0.001, default: DEFAULTS.P,
  }),
  vec3('select', { fr: 'Point choisi (i, j, k)', en: 'Selected point (i, j, k)' }, { min: [0, 0, 0], max: [L, M, N], step: 1, default: DEFAULTS.select, shown: ['i', 'j', 'k'] }),
  choice('constraint', { fr: 'Glisser', en: 'Drag' }, {
    options: DRAG_CONSTRAINTS.map((c) => ({
      value: c,
      label: c === 'view' ? { fr: 'face à la vue', en: 'facing the view' } : c.length === 1
        ? { fr: `le long de ${c}`, en: `along ${c}` }
        : { fr: `dans le plan ${c}`, en: `in the ${c} plane` },
    })) as { value: DragConstraint; label: { fr: string; en: string } }[],
    default: DEFAULTS.constraint,
  }),
  vec3('probe', { fr: 'Point sondé X', en: 'Probe X' }, { min: [-RADIUS, -RADIUS, 0], max: [RADIUS, RADIUS, HEIGHT], step: 0.01, default: DEFAULTS.probe }),
  choice('sum', { fr: 'Somme', en: 'Sum' }, {
    options: [{ value: 'moves', label: { fr: 'X + Σ B ΔP', en: 'X + Σ B ΔP' } }, { value: 'slide', label: { fr: 'Σ B P (telle quelle)', en: 'Σ B P (as written)' } }],
    default: 'moves',
  }),
  choice('mesh', { fr: 'Maillage', en: 'Mesh' }, {
    options: [{ value: 'default', label: { fr: 'léger', en: 'light' } }, { value: 'dense', label: { fr: 'dense (100\u202f000 sommets)', en: 'dense (100,000 vertices)' } }],
    default: 'default',
  }),
  choice('undeformed', { fr: 'Objet non déformé', en: 'Undeformed object' }, {
    options: [
      { value: 'hide', label: { fr: 'caché', en: 'hidden' } },
      { value: 'show', label: { fr: 'montré en fil de fer', en: 'shown as a wireframe' } },
    ],
    default: DEFAULTS.undeformed,
  }),
] as const;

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

/** The steps, in order: a panel names the steps that explain it by their ids. */
export const STEPS = [{ id: 'lattice' }, { id: 'seam' }, { id: 'axis' }, { id: 'sum' }, { id: 'box' }] as const;
export const stepOf = (id: (typeof STEPS)[number]['id']): number => STEPS.findIndex((s) => s.id === id);

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: STEPS,
  compute,
  sceneModel,
  derive,
  groups: { param: 'preset', params: { amount: PRESETS.filter((x) => x !== 'none') } },
  status: (m) => (m.inside ? null : { kind: 'info', slot: 'probe-outside' }),
  statusSlots: ['probe-outside'],
  panels: [
    { name: 'rst', kind: 'vector', value: (m) => m.rst, formula: 'rst', steps: [stepOf('lattice')] },
    { name: 'Psel', kind: 'vector', value: (m) => m.Psel, formula: 'Psel', steps: [stepOf('seam'), stepOf('axis')] },
    { name: 'dPsel', kind: 'vector', value: (m) => m.dPsel, formula: 'dPsel', steps: [stepOf('seam'), stepOf('axis')] },
    // at the box step too: the two probes together, EFFD's and the box lattice's, to compare
    { name: 'Xdef', kind: 'vector', value: (m) => m.Xdef, formula: 'Xdef', steps: [stepOf('sum'), stepOf('box')] },
    { name: 'Xbox', kind: 'vector', value: (m) => m.Xbox, formula: 'Xbox', steps: [stepOf('box')] },
  ],
  formulas,
  prose: ['lattice', 'seam', 'axis', 'sum', 'ring', 'box', 'drag', 'types', 'tradeoffs', 'further'],
  exercises: [
    // predictions, then a way to try them (in the answer): the top of the axis lifted (a dome, weight (1 − s)² t³)…
    { id: 'dome', kind: 'choice', options: ['block', 'dome', 'tear'], answer: 'dome' },
    // …a seam twin pushed (one point under two names: no crack, the move stored under (0, j, k))…
    { id: 'seam', kind: 'choice', options: ['crack', 'nothing', 'both'], answer: 'both' },
    { id: 'handles', kind: 'choice', options: ['108', '96', '68'], answer: '68' },
    // …and the amount doubled (X_def − X = Σ B ΔP is linear in the moves)
    { id: 'double', kind: 'choice', options: ['same', 'double', 'more'], answer: 'double' },
    { id: 'handles-by-hand', kind: 'entry' },
    { id: 'cylinder-by-hand', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    selected: nodeName(m.select),
    twinsOf: twinsText(m, lang),
    moved: movedText(m, lang),
    gap: formatNumber(Math.hypot(m.Xdef[0] - m.Xbox[0], m.Xdef[1] - m.Xbox[1], m.Xdef[2] - m.Xbox[2]), 2, lang),
    rst: formatVector(m.rst, 2, lang),
  }),
  shortcuts: EDITOR_SHORTCUTS,
  partSlots: ['twins-title'],
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D en deux moitiés (côte à côte, ou l’une au-dessus de l’autre quand la vue est plus haute que large) : à gauche (en haut), le vase dans la grille cylindrique de l’EFFD, ses points de contrôle et le point choisi avec ses jumeaux ; à droite (en bas), le même vase déformé par une grille parallélépipédique 4 × 4 × 4 qui reçoit les mêmes déplacements ; sur demande, le vase non déformé en fil de fer dans les deux moitiés.',
    en: '3D view in two halves (side by side, or one above the other when the view is taller than wide): on the left (top), the vase in the EFFD’s cylindrical lattice, its control points and the selected point with its twins; on the right (bottom), the same vase deformed by a 4 × 4 × 4 box lattice given the same moves; on request, the undeformed vase as a wireframe in both halves.',
  },
  describeView,
});
