/**
 * The quaternion ⇄ matrix lesson's model, shared by the page (lesson.ts) and the worker
 * (scene.ts): what `compute` reads and returns, what the scene reads of it, the tolerances, and
 * `compute` itself, pure (it runs in Node), with the slide's four cases of cases.ts.
 */
import { fromAxisAngle, fromMatrix, fromPitchYawRoll, isRotationMatrix, normalize, toAxisAngle, toMatrix, vectorPart, type MatrixPivot } from '../../src/math/quaternion';
import type { Mat4, Quat, Vec3 } from '../../src/math/types';
import { radians } from '../../src/kit/params';
import { candidates, caseQuaternion, distanceUpToSign, halfTurnSweep, type SweepRow } from './cases';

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

/** What the scene reads (the study table, the candidates and the typed matrix stay on the page). */
export type QuaternionMatrixSceneModel = Pick<QuaternionMatrixModel, 'R' | 'rotation' | 'pivot' | 'axis' | 'angle' | 'backVector' | 'sign'>;

export const sceneModel = (m: QuaternionMatrixModel): QuaternionMatrixSceneModel => ({
  R: m.R, rotation: m.rotation, pivot: m.pivot, axis: m.axis, angle: m.angle, backVector: m.backVector, sign: m.sign,
});
