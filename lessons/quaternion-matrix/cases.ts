/**
 * The slide "Conversion Matrice de rotation/Quaternion", one case at a time, for the lesson.
 *
 * `fromMatrix` (src/math/quaternion.ts) picks the largest of Trace(M), M11, M22, M33 and applies
 * that case only. To show WHY the pivot exists, the lesson also needs each case on its own —
 * above all the Trace case applied to a matrix where it is not the largest (a rotation near
 * 180°) — and the case's formulas with the numbers in them. Those are here, pure, no DOM.
 * `caseQuaternion(m, fromMatrix(m).pivot)` is `fromMatrix(m).q` to the last bit (unit-tested):
 * the same formulas, in the same order of operations.
 *
 * Storage: Mat4 column-major, the slide's M_ij is m[(j-1)*4 + (i-1)]; quaternions scalar first.
 */
import { fromAxisAngle, fromMatrix, toMatrix, type MatrixPivot } from '../../src/math/quaternion';
import type { Mat4, Quat, Vec3 } from '../../src/math/types';

export type { MatrixPivot };

/** The slide's four cases, in its order (a tie keeps the earlier one). */
export const CASES: readonly MatrixPivot[] = ['trace', 'M11', 'M22', 'M33'];

/** The entries the four cases read: the 3×3 block, as the slide names them. */
export interface Entries {
  M11: number; M12: number; M13: number;
  M21: number; M22: number; M23: number;
  M31: number; M32: number; M33: number;
  trace: number;
}

export function entries(m: Mat4): Entries {
  const e = {
    M11: m[0]!, M21: m[1]!, M31: m[2]!,
    M12: m[4]!, M22: m[5]!, M32: m[6]!,
    M13: m[8]!, M23: m[9]!, M33: m[10]!,
  };
  return { ...e, trace: e.M11 + e.M22 + e.M33 };
}

/** The four candidates of the slide's max: [Trace(M), M11, M22, M33]. */
export function candidates(m: Mat4): [number, number, number, number] {
  const e = entries(m);
  return [e.trace, e.M11, e.M22, e.M33];
}

/** Index in [q0, q1, q2, q3] of the component a case takes from the square root. */
export const PIVOT_COMPONENT: Readonly<Record<MatrixPivot, 0 | 1 | 2 | 3>> = { trace: 0, M11: 1, M22: 2, M33: 3 };

/** The number under the case's square root: Trace + 1, or 2·Mii − Trace + 1. */
export function radicand(m: Mat4, c: MatrixPivot): number {
  const e = entries(m);
  return c === 'trace' ? e.trace + 1 : 2 * e[c] - e.trace + 1;
}

/**
 * One case of the slide applied to m, whether or not it is the largest:
 * - trace: q0 = ½√(Trace + 1), q1 = (M32 − M23)/4q0, q2 = (M13 − M31)/4q0, q3 = (M21 − M12)/4q0;
 * - M11:   q1 = ½√(2M11 − Trace + 1), q0 = (M32 − M23)/4q1, q2 = (M21 + M12)/4q1, q3 = (M13 + M31)/4q1;
 * - M22:   q2 = ½√(2M22 − Trace + 1), q0 = (M13 − M31)/4q2, q1 = (M21 + M12)/4q2, q3 = (M32 + M23)/4q2;
 * - M33:   q3 = ½√(2M33 − Trace + 1), q0 = (M21 − M12)/4q3, q1 = (M13 + M31)/4q3, q2 = (M32 + M23)/4q3.
 * @returns the quaternion, or null when the case has no answer: its radicand is ≤ 0 (the root is
 *   0 and every other component divides by it: a half-turn for the trace case) or not finite.
 */
export function caseQuaternion(m: Mat4, c: MatrixPivot): Quat | null {
  const { M11, M12, M13, M21, M22, M23, M31, M32, M33, trace } = entries(m);
  let q: Quat;
  if (c === 'trace') {
    const r = trace + 1;
    if (!(r > 0)) return null;
    const q0 = 0.5 * Math.sqrt(r);
    q = [q0, (M32 - M23) / (4 * q0), (M13 - M31) / (4 * q0), (M21 - M12) / (4 * q0)];
  } else if (c === 'M11') {
    const r = 2 * M11 - trace + 1;
    if (!(r > 0)) return null;
    const q1 = 0.5 * Math.sqrt(r);
    q = [(M32 - M23) / (4 * q1), q1, (M21 + M12) / (4 * q1), (M13 + M31) / (4 * q1)];
  } else if (c === 'M22') {
    const r = 2 * M22 - trace + 1;
    if (!(r > 0)) return null;
    const q2 = 0.5 * Math.sqrt(r);
    q = [(M13 - M31) / (4 * q2), (M21 + M12) / (4 * q2), q2, (M32 + M23) / (4 * q2)];
  } else {
    const r = 2 * M33 - trace + 1;
    if (!(r > 0)) return null;
    const q3 = 0.5 * Math.sqrt(r);
    q = [(M21 - M12) / (4 * q3), (M13 + M31) / (4 * q3), (M32 + M23) / (4 * q3), q3];
  }
  return q.every(Number.isFinite) ? q : null;
}

/**
 * The distance between two quaternions as rotations: min(‖a − b‖, ‖a + b‖), since q and −q
 * give the same matrix (the double cover), so a conversion may return either.
 */
export function distanceUpToSign(a: Quat, b: Quat): number {
  const minus = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
  const plus = Math.hypot(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
  return Math.min(minus, plus);
}

/** One formula of a case with its numbers: `q₁ = (M₃₂ − M₂₃) / 4q₀ = (0.8 − (−0.48)) / (4 × 0.8) = 0.4`. */
export interface CaseLine {
  /** Which component, 0..3. */
  readonly component: 0 | 1 | 2 | 3;
  /** The slide's formula, plain Unicode: `(M₃₂ − M₂₃) / 4q₀`. */
  readonly formula: string;
  /** The same with the numbers in: `(0.8 − (−0.48)) / (4 × 0.8)`. */
  readonly numbers: string;
  /** Its value, or null when the case has no answer (radicand ≤ 0). */
  readonly value: number | null;
}

const SUB = ['₀', '₁', '₂', '₃'] as const;
const subscript = (name: string) => name.replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!);

/** How each case writes its three other components: [component, left entry, sign, right entry]. */
const OTHERS: Readonly<Record<MatrixPivot, readonly (readonly [0 | 1 | 2 | 3, keyof Entries, '−' | '+', keyof Entries])[]>> = {
  trace: [[1, 'M32', '−', 'M23'], [2, 'M13', '−', 'M31'], [3, 'M21', '−', 'M12']],
  M11: [[0, 'M32', '−', 'M23'], [2, 'M21', '+', 'M12'], [3, 'M13', '+', 'M31']],
  M22: [[0, 'M13', '−', 'M31'], [1, 'M21', '+', 'M12'], [3, 'M32', '+', 'M23']],
  M33: [[0, 'M21', '−', 'M12'], [1, 'M13', '+', 'M31'], [2, 'M32', '+', 'M23']],
};

/**
 * The four formulas of case `c` with m's numbers substituted, the pivot component first (as the
 * slide lists them). `format` prints a number (the page's precision and minus sign).
 */
export function caseLines(m: Mat4, c: MatrixPivot, format: (x: number) => string): CaseLine[] {
  const e = entries(m);
  const q = caseQuaternion(m, c);
  const p = PIVOT_COMPONENT[c];
  // a negative number goes in parentheses after an operator; judged on its printed text, so a
  // tiny negative printed as 0 is not wrapped
  const paren = (x: number) => {
    const text = format(x);
    return /^[-\u2212]/.test(text) ? `(${text})` : text;
  };
  const root = c === 'trace'
    ? { formula: '½√(Trace + 1)', numbers: `½√(${format(e.trace)} + 1)` }
    : { formula: `½√(2${subscript(c)} − Trace + 1)`, numbers: `½√(2 × ${paren(e[c])} − ${paren(e.trace)} + 1)` };
  const pivotValue = q === null ? null : q[p];
  const lines: CaseLine[] = [{ component: p, formula: root.formula, numbers: root.numbers, value: pivotValue }];
  for (const [k, a, sign, b] of OTHERS[c]) {
    lines.push({
      component: k,
      formula: `(${subscript(a)} ${sign} ${subscript(b)}) / 4q${SUB[p]}`,
      numbers: `(${format(e[a])} ${sign} ${paren(e[b])}) / (4 × ${pivotValue === null ? '0' : paren(pivotValue)})`,
      value: q === null ? null : q[k],
    });
  }
  return lines;
}

/** One row of the half-turn study: θ = 180° − δ about a fixed axis. */
export interface SweepRow {
  /** δ in degrees. */
  readonly delta: number;
  /** The true q0 = cos(θ/2) = sin(δ/2), what the trace case takes a square root for. */
  readonly q0: number | null;
  /** Distance (up to sign) from the Trace case alone to the true q; null where it divides by 0. */
  readonly errTrace: number | null;
  /** The same for the slide's pivot (fromMatrix). */
  readonly errPivot: number | null;
  /** The case the pivot takes there. */
  readonly pivot: MatrixPivot | null;
}

/** δ (degrees) of the study's rows: θ = 170°, 179°, 179.9° … 180°. */
export const SWEEP_DELTAS: readonly number[] = [10, 1, 0.1, 0.01, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 0];

/**
 * The study behind the pivot: for θ = 180° − δ about `axis`, the true q = fromAxisAngle(axis, θ),
 * its matrix M = toMatrix(q), and how far each way back lands from q. The Trace case divides by
 * 4q0 = 4 sin(δ/2), a number it gets from √(Trace + 1) where Trace + 1 = 4q0² is a small
 * difference of numbers near ±1: its rounding error (≈ 10⁻¹⁶) is divided by q0 twice over.
 * @param axis a non-zero axis (the lesson's current one)
 */
export function halfTurnSweep(axis: Vec3): SweepRow[] {
  return SWEEP_DELTAS.map((delta) => {
    const q = fromAxisAngle(axis, Math.PI - (delta / 180) * Math.PI);
    if (q === null) return { delta, q0: null, errTrace: null, errPivot: null, pivot: null };
    const m = toMatrix(q);
    const byTrace = caseQuaternion(m, 'trace');
    const byPivot = fromMatrix(m);
    return {
      delta,
      q0: q[0],
      errTrace: byTrace === null ? null : distanceUpToSign(byTrace, q),
      errPivot: byPivot === null ? null : distanceUpToSign(byPivot.q, q),
      pivot: byPivot?.pivot ?? null,
    };
  });
}
