/**
 * The quaternion ⇄ matrix lesson (slides "Conversion Quaternion/Matrice de rotation" and
 * "Conversion Matrice de rotation/Quaternion").
 *
 * The learner gives a rotation in one of four ways — a quaternion, an axis and an angle, pitch /
 * yaw / roll, or a 3×3 matrix typed column by column — and sees both conversions:
 * q → M in the slide's general form (M44 = ‖q‖², so a non-unit q gives ‖q‖² times the rotation),
 * and M → q by the slide's four cases, the largest of Trace(M), M11, M22, M33 chosen as pivot.
 * The round trip gives q or −q (the double cover), and near 180° the Trace case alone loses its
 * digits: the page measures it against the true q.
 *
 * Conventions: quaternions scalar first [q0, q1, q2, q3]; Mat4 column-major (the slide's M_ij is
 * m[(j-1)*4 + (i-1)]); column vectors P' = M P; z-up world; degrees in the interface.
 * The typed matrix is three vec3 parameters, its COLUMNS c1 = M·i, c2 = M·j, c3 = M·k (the kit
 * has no 9-number kind; columns are the images of the axes the 3D view draws, and their order
 * c1, c2, c3 is the column-major order of the memory).
 */
import type { MatrixPivot } from '../../src/math/quaternion';
import { defineLesson } from '../../src/kit/lesson';
import { angle, choice, quaternion, vec3 } from '../../src/kit/params';
import { formatDegrees, formatExponent, formatNumber, MINUS } from '../../src/kit/format';
import { compute, sceneModel, TRACE_LOSS, type Mode, type QuaternionMatrixModel } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';


export {
  compute, matrixFromColumns, orthonormality, sceneModel, TRACE_LOSS, TYPED_TOLERANCE,
  type Mode, type Params, type Problem, type QuaternionMatrixModel, type QuaternionMatrixSceneModel,
} from './model';

const degreeLabel = (fr: string, en: string) => ({ fr, en });

export const params = [
  choice('mode', { fr: 'Donner la rotation par', en: 'Give the rotation as' }, {
    options: [
      { value: 'quaternion', label: { fr: 'un quaternion q', en: 'a quaternion q' } },
      { value: 'axis', label: { fr: 'un axe et un angle', en: 'an axis and an angle' } },
      { value: 'euler', label: { fr: 'tangage, lacet, roulis', en: 'pitch, yaw, roll' } },
      { value: 'matrix', label: { fr: 'une matrice 3×3', en: 'a 3×3 matrix' } },
    ],
    default: 'quaternion',
  }),
  quaternion('q', { fr: 'Quaternion q', en: 'Quaternion q' }, { min: -2, max: 2, step: 0.001, default: [0.9, -0.3, 0.1, 0.3], allowZero: true }),
  // an axis is a direction: any non-zero vector, normalised by fromAxisAngle; one outside ±2 is scaled into it whole (axis=1,6,6 → 0.33,2,2), never clamped per component.
  // The default, 170° about (0, 1, 2), is near a half-turn (the Trace case already loses digits) with
  // |q₃| > |q₂| > 0: no tie between M22 and M33, and a positive pivot, so switching to this mode
  // answers neither exercise 1 (−q) nor 3 (the M22 case); the annex's half-turn is ?axis=0,-1,1&theta=180
  vec3('axis', { fr: 'Axe de rotation', en: 'Rotation axis' }, { min: -2, max: 2, step: 0.01, default: [0, 1, 2], direction: true }),
  angle('theta', degreeLabel('θ (angle autour de l’axe)', 'θ (angle about the axis)'), { min: -360, max: 360, step: 0.01, default: 170 }),
  angle('pitch', degreeLabel('Tangage (autour de j)', 'Pitch (about j)'), { min: -180, max: 180, step: 0.1, default: 30, wrap: true }),
  angle('yaw', degreeLabel('Lacet (autour de k)', 'Yaw (about k)'), { min: -180, max: 180, step: 0.1, default: 45, wrap: true }),
  angle('roll', degreeLabel('Roulis (autour de i)', 'Roll (about i)'), { min: -180, max: 180, step: 0.1, default: 20, wrap: true }),
  vec3('c1', { fr: 'Colonne 1 de M : M·i = (M11, M21, M31)', en: 'Column 1 of M: M·i = (M11, M21, M31)' }, { min: -2, max: 2, step: 0.0001, default: [0, 1, 0] }),
  vec3('c2', { fr: 'Colonne 2 de M : M·j = (M12, M22, M32)', en: 'Column 2 of M: M·j = (M12, M22, M32)' }, { min: -2, max: 2, step: 0.0001, default: [0, 0, 1] }),
  vec3('c3', { fr: 'Colonne 3 de M : M·k = (M13, M23, M33)', en: 'Column 3 of M: M·k = (M13, M23, M33)' }, { min: -2, max: 2, step: 0.0001, default: [1, 0, 0] }),
] as const;

/** Which parameters each mode reads (the page shows only those). */
export const MODE_PARAMS: Readonly<Record<Mode, readonly string[]>> = {
  quaternion: ['q'],
  axis: ['axis', 'theta'],
  euler: ['pitch', 'yaw', 'roll'],
  matrix: ['c1', 'c2', 'c3'],
};

export const STATUS_SLOTS = ['status-zero-q', 'status-zero-axis', 'status-not-orthonormal', 'status-mirror', 'status-non-unit', 'status-half-turn'] as const;

export function status(m: QuaternionMatrixModel): { kind: 'degenerate' | 'info'; slot: string } | null {
  if (m.problem) return { kind: 'degenerate', slot: `status-${m.problem}` };
  if (m.mode === 'quaternion' && m.normSq !== null && Math.abs(m.normSq - 1) > 1e-12) return { kind: 'info', slot: 'status-non-unit' };
  if (m.mode !== 'matrix' && (m.qTrace === null || (m.errTrace ?? 0) > TRACE_LOSS)) return { kind: 'info', slot: 'status-half-turn' };
  if (m.mode === 'matrix' && m.qTrace === null) return { kind: 'info', slot: 'status-half-turn' };
  return null;
}

/** A small number in exponent form, `3.1e−9` (`3,1e−9` in French); exact 0 is `0` (the kit's `formatExponent`). */
export const formatError = formatExponent;

const PIVOT_TEXT: Readonly<Record<MatrixPivot, string>> = { trace: 'Trace(M)', M11: 'M₁₁', M22: 'M₂₂', M33: 'M₃₃' };
export const pivotText = (p: MatrixPivot | null) => (p ? PIVOT_TEXT[p] : '—');

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'q' }, { id: 'M' }, { id: 'rotation' }, { id: 'pivot' }, { id: 'back' }, { id: 'sign' }, { id: 'precision' }, { id: 'study' }],
  compute,
  sceneModel,
  // only the active input mode's controls are shown
  groups: { param: 'mode', params: Object.fromEntries(Object.entries(MODE_PARAMS).flatMap(([mode, names]) => names.map((n) => [n, [mode]]))) },
  status,
  statusSlots: STATUS_SLOTS,
  // the words of the "case taken" card (card.ts)
  partSlots: [
    'card-title', 'card-max', 'card-none', 'card-no-answer', 'card-back', 'card-back-matrix', 'card-plus', 'card-minus',
    'card-study', 'card-caption', 'card-col-delta', 'card-col-q0', 'card-col-trace', 'card-col-pivot', 'card-col-case',
  ],
  panels: [
    { name: 'q', kind: 'vector', value: (m) => m.q, formula: 'q', steps: [0] },
    { name: 'qBack', kind: 'vector', value: (m) => m.qBack, formula: 'qBack', steps: [5] },
    { name: 'M', kind: 'matrix', value: (m) => m.M, formula: 'M', steps: [1], code: true },
    { name: 'pivot', kind: 'vector', value: (m) => m.candidates, formula: 'pivot', steps: [3] },
    { name: 'qTrace', kind: 'vector', value: (m) => m.qTrace, formula: 'qTrace', steps: [6] },
    { name: 'errTrace', kind: 'scalar', value: (m) => m.errTrace, formula: 'errTrace', steps: [6] },
    { name: 'errPivot', kind: 'scalar', value: (m) => m.errPivot, formula: 'errPivot', steps: [6] },
    // M is a rotation: its columns orthonormal, det 1 (a typed matrix may be neither: the matrix mode)
    { name: 'det', kind: 'scalar', value: (m) => m.det, formula: 'det', steps: [2] },
    { name: 'orthoError', kind: 'scalar', value: (m) => m.orthoError, formula: 'orthoError', steps: [2] },
  ],
  formulas,
  prose: ['general-form', 'four-cases', 'double-cover', 'precision', 'conventions'],
  exercises: [
    // the pivot component of qBack is always positive, so −q comes back when q has it negative
    { id: 'minus-q', kind: 'state', check: (_p, m) => m.sign === -1 },
    { id: 'half-turn-k', kind: 'choice', options: ['trace', 'M11', 'M22', 'M33'], answer: 'M33' },
    { id: 'pivot-M22', kind: 'state', check: (_p, m) => m.problem === null && m.pivot === 'M22' },
    { id: 'scale', kind: 'choice', options: ['one', 'two', 'four'], answer: 'four' },
    { id: 'm-by-hand', kind: 'entry' },
    { id: 'q-from-m', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    normSq: m.normSq === null ? '—' : formatNumber(m.normSq, 4, lang),
    sign: m.sign === null ? '—' : m.sign === 1 ? '+q' : `${MINUS}q`,
    pivot: pivotText(m.pivot),
    errTrace: formatExponent(m.errTrace, lang),
    errPivot: formatExponent(m.errPivot, lang),
    roundTrip: formatExponent(m.roundTrip, lang),
    angle: m.angle === null ? '—' : formatDegrees((m.angle * 180) / Math.PI, 2, lang),
  }),
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : les axes i, j, k du monde, les colonnes de M (les images M·i, M·j, M·k), la théière tournée par M et l’axe du quaternion avec son angle.',
    en: '3D view: the world axes i, j, k, the columns of M (the images M·i, M·j, M·k), the teapot turned by M, and the quaternion’s axis with its angle.',
  },
  describeView,
});
