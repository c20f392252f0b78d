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
import { fromAxisAngle, fromMatrix, fromPitchYawRoll, isRotationMatrix, normalize, toAxisAngle, toMatrix, vectorPart, type MatrixPivot } from '../../src/math/quaternion';
import type { Mat4, Quat, Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { angle, choice, quaternion, radians, vec3 } from '../../src/kit/params';
import { formatDegrees, formatExponent, formatNumber, MINUS } from '../../src/kit/format';
import { candidates, caseQuaternion, distanceUpToSign, halfTurnSweep, type SweepRow } from './cases';
import formulas from './formulas.ts?tex';

export type Mode = 'quaternion' | 'axis' | 'euler' | 'matrix';

/** Why there is no rotation: a zero quaternion, a zero axis, a typed matrix that is not a rotation. */
export type Problem = 'zero-q' | 'zero-axis' | 'not-orthonormal' | 'mirror';

/**
 * A typed matrix counts as a rotation when RᵀR = I and det R = 1 within this: entries typed to
 * four decimals (cos 30° as 0.866) are off by up to 5·10⁻⁵, which leaves RᵀR − I near 10⁻⁴.
 */
export const TYPED_TOLERANCE = 1e-3;

/** Above this, the Trace case alone is called inaccurate (the pivot stays near 10⁻¹⁶). */
export const TRACE_LOSS = 1e-12;

export interface QuaternionMatrixModel {
  mode: Mode;
  problem: Problem | null;
  /** The quaternion in play: the one given (any length), or in matrix mode the one found. */
  q: Quat | null;
  /** ‖q‖² = the general form's M44. */
  normSq: number | null;
  /** q/‖q‖, the rotation as a unit quaternion, sign as given (the truth the errors are measured against). */
  unit: Quat | null;
  /** The slide's general form of q (4×4); in matrix mode the typed matrix with M44 = 1. */
  M: Mat4;
  /** M/M44: the rotation, M44 = 1, what the second slide reads; null when M44 = 0. */
  R: Mat4 | null;
  /** [Trace(M), M11, M22, M33] of R. */
  candidates: [number, number, number, number] | null;
  /** The case the slide takes: the largest candidate (ties: the earlier). */
  pivot: MatrixPivot | null;
  /** M → q by the slide's four cases (fromMatrix). */
  qBack: Quat | null;
  /** qBack = sign · q/‖q‖ (quaternion, axis and Euler modes). */
  sign: 1 | -1 | null;
  /**
   * The round trip's gap: q modes, min(‖qBack − q̂‖, ‖qBack + q̂‖); matrix mode, the largest
   * |toMatrix(qBack) − M| over the 3×3 block.
   */
  roundTrip: number | null;
  /** The Trace case alone, whatever the pivot (null where it divides by zero). */
  qTrace: Quat | null;
  /** Distance up to sign from qTrace, and from qBack, to q̂ (q modes only: the truth is known). */
  errTrace: number | null;
  errPivot: number | null;
  /** det R and max |RᵀR − I|: a rotation has 1 and 0. */
  det: number | null;
  orthoError: number | null;
  /** The unit quaternion the 3D view turns by (q̂, or qBack normalised in matrix mode). */
  rotation: Quat | null;
  /** Axis (unit) and angle (radians, in [0, 2π]) of `rotation` as given (q and −q differ here). */
  axis: Vec3 | null;
  angle: number | null;
  /** qBack's vector part, the arrow the 3D view draws beside q's. */
  backVector: Vec3 | null;
  /** The half-turn study about the current axis (θ = 180° − δ); empty without a rotation. */
  sweep: SweepRow[];
}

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

export interface Params {
  mode: Mode;
  q: Quat;
  axis: Vec3;
  theta: number;
  pitch: number;
  yaw: number;
  roll: number;
  c1: Vec3;
  c2: Vec3;
  c3: Vec3;
}

/** The homogeneous matrix whose 3×3 block has columns c1, c2, c3 (M44 = 1). */
export function matrixFromColumns(c1: Vec3, c2: Vec3, c3: Vec3): Mat4 {
  const m = new Float64Array(16);
  m.set(c1, 0);
  m.set(c2, 4);
  m.set(c3, 8);
  m[15] = 1;
  return m;
}

/** det of the 3×3 block and the largest |RᵀR − I| entry. */
export function orthonormality(m: Mat4): { det: number; orthoError: number } {
  const c = [0, 4, 8].map((o) => [m[o]!, m[o + 1]!, m[o + 2]!] as Vec3);
  let orthoError = 0;
  for (let a = 0; a < 3; a++) {
    for (let b = 0; b < 3; b++) {
      const d = c[a]![0] * c[b]![0] + c[a]![1] * c[b]![1] + c[a]![2] * c[b]![2];
      orthoError = Math.max(orthoError, Math.abs(d - (a === b ? 1 : 0)));
    }
  }
  const [x, y, z] = c as [Vec3, Vec3, Vec3];
  const det = x[0] * (y[1] * z[2] - y[2] * z[1]) - y[0] * (x[1] * z[2] - x[2] * z[1]) + z[0] * (x[1] * y[2] - x[2] * y[1]);
  return { det, orthoError };
}

/** The quaternion a quaternion, axis-angle or Euler input gives (null: no rotation). */
function inputQuaternion(p: Params): Quat | null {
  switch (p.mode) {
    case 'quaternion':
      return p.q.every((x) => x === 0) ? null : p.q;
    case 'axis':
      return fromAxisAngle(p.axis, radians(p.theta));
    case 'euler':
      return fromPitchYawRoll(radians(p.pitch), radians(p.yaw), radians(p.roll));
    default:
      return null;
  }
}

export function compute(p: Params): QuaternionMatrixModel {
  const fromTyped = p.mode === 'matrix';
  let M: Mat4;
  let R: Mat4 | null;
  let q: Quat | null;
  let problem: Problem | null = null;
  if (fromTyped) {
    M = matrixFromColumns(p.c1, p.c2, p.c3);
    R = M;
    q = null;
    if (!isRotationMatrix(M, TYPED_TOLERANCE)) {
      problem = orthonormality(M).orthoError > TYPED_TOLERANCE ? 'not-orthonormal' : 'mirror';
    }
  } else {
    q = inputQuaternion(p);
    if (q === null) problem = p.mode === 'axis' ? 'zero-axis' : 'zero-q';
    // the zero quaternion's general form is the zero matrix (M44 = 0): shown as it is
    M = toMatrix(q ?? [0, 0, 0, 0]);
    R = null;
    if (q !== null) {
      R = M.map((x) => x / M[15]!);
      R[15] = 1;
    }
  }

  const { det, orthoError } = R ? orthonormality(R) : { det: null, orthoError: null };
  const back = R && problem === null ? fromMatrix(R) : null;
  const qBack = back?.q ?? null;
  if (fromTyped) q = qBack;
  const unit = q ? normalize(q) : null;
  const known = !fromTyped && unit !== null;
  const qTrace = R && problem === null ? caseQuaternion(R, 'trace') : null;

  let sign: 1 | -1 | null = null;
  let roundTrip: number | null = null;
  if (qBack && unit) {
    if (known) {
      sign = qBack[0] * unit[0] + qBack[1] * unit[1] + qBack[2] * unit[2] + qBack[3] * unit[3] >= 0 ? 1 : -1;
      roundTrip = distanceUpToSign(qBack, unit);
    } else {
      const again = toMatrix(qBack);
      roundTrip = 0;
      for (const k of [0, 1, 2, 4, 5, 6, 8, 9, 10]) roundTrip = Math.max(roundTrip, Math.abs(again[k]! - M[k]!));
    }
  }

  const rotation = problem === null ? unit : null;
  const axisAngle = rotation ? toAxisAngle(rotation) : null;
  // the study's axis: the one typed in axis mode (even where sin(θ/2) = 0 hides it), else q's
  const studyAxis = p.mode === 'axis' && problem === null ? p.axis : (axisAngle?.axis ?? null);
  return {
    mode: p.mode,
    problem,
    q,
    normSq: q ? q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] : fromTyped ? null : 0,
    unit,
    M,
    R,
    candidates: R ? candidates(R) : null,
    pivot: back?.pivot ?? null,
    qBack,
    sign,
    roundTrip,
    qTrace,
    errTrace: known && qTrace ? distanceUpToSign(qTrace, unit) : null,
    errPivot: known && qBack ? distanceUpToSign(qBack, unit) : null,
    det,
    orthoError,
    rotation,
    axis: axisAngle?.axis ?? null,
    angle: axisAngle?.theta ?? null,
    backVector: qBack ? vectorPart(qBack) : null,
    sweep: problem === null && studyAxis ? halfTurnSweep(studyAxis) : [],
  };
}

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

/** What the scene reads (the study table, the candidates and the typed matrix stay on the page). */
export type QuaternionMatrixSceneModel = Pick<QuaternionMatrixModel, 'R' | 'rotation' | 'pivot' | 'axis' | 'angle' | 'backVector' | 'sign'>;

export const sceneModel = (m: QuaternionMatrixModel): QuaternionMatrixSceneModel => ({
  R: m.R, rotation: m.rotation, pivot: m.pivot, axis: m.axis, angle: m.angle, backVector: m.backVector, sign: m.sign,
});

export default defineLesson({
  slug: 'quaternion-matrix',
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
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : les axes i, j, k du monde, les colonnes de M (les images M·i, M·j, M·k), la théière tournée par M et l’axe du quaternion avec son angle.',
    en: '3D view: the world axes i, j, k, the columns of M (the images M·i, M·j, M·k), the teapot turned by M, and the quaternion’s axis with its angle.',
  },
});
