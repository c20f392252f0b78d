/**
 * quaternion-matrix's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { conjugate, fromMatrix, toMatrix } from '../../src/math/quaternion';
import type { Quat } from '../../src/math/types';

/**
 * Unit quaternions with decimal entries, so M can be computed by hand; not ±(½, ½, ½, ½), the
 * matrix mode's default M (the page would show the answer).
 */
const UNIT_QUATERNIONS: readonly (readonly [number, number, number, number])[] = [
  [0.5, 0.5, 0.5, -0.5], [0.5, -0.5, 0.5, -0.5], [0, 0.6, 0.8, 0], [0.8, 0, 0, 0.6], [0.6, 0, 0.8, 0], [0, 0, 0.8, -0.6], [0.5, 0.5, -0.5, 0.5],
];
/** M's rotation block (3×3, column-major), the 4×4 of the slide without its last row and column. */
const rotationBlock = (q: readonly number[]) => {
  const m = toMatrix(q as [number, number, number, number]);
  return [m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]!, m[9]!, m[10]!];
};

/**
 * The rotations of the matrix → quaternion exercise: each of the slide's four cases is taken by
 * some (Trace: the first three; M11, M22, M33: three each), every entry of M a decimal or 0, ±1,
 * and none of them the exercise above’s quaternions, ±(½, ½, ½, ½) (the matrix mode’s default) or
 * the half-turn about k (exercise 2 asks its case).
 */
const CASE_QUATERNIONS: readonly Quat[] = [
  [Math.SQRT1_2, Math.SQRT1_2, 0, 0], [0.8, 0, 0.6, 0], [0.5, -0.5, -0.5, -0.5],
  [0.6, 0.8, 0, 0], [0, 0.8, 0.6, 0], [0, 1, 0, 0],
  [0, 0, 1, 0], [0, 0, 0.8, 0.6], [0, -0.6, 0.8, 0],
  [0, 0, 0.6, 0.8], [0.6, 0, 0, 0.8], [0, 0.6, 0, 0.8],
];
/** The slide's entry names of a 3×3 block, row by row, and their indices in a column-major Mat4. */
const ENTRY_KEYS = ['M11', 'M12', 'M13', 'M21', 'M22', 'M23', 'M31', 'M32', 'M33'] as const;
const mat4Index = (key: string) => (Number(key[2]) - 1) * 4 + (Number(key[1]) - 1);
/** The givens as the slide's homogeneous M (M44 = 1), converted by the slide's four cases. */
const quaternionOfGivens = (g: Givens): Quat => {
  const m = new Float64Array(16);
  for (const k of ENTRY_KEYS) m[mat4Index(k)] = g[k]!;
  m[15] = 1;
  return fromMatrix(m)?.q ?? [1, 0, 0, 0];
};

export const entries: readonly EntryExerciseSpec[] = [
  {
    // M from a unit q (slide "Conversion Quaternion/Matrice de rotation"): its 3×3 rotation block
    id: 'm-by-hand',
    kind: 'entry',
    quantity: 'M',
    answer: answerSpec('matrix', 9, 0.002),
    given: (d) => {
      const [q0, q1, q2, q3] = d.pick(UNIT_QUATERNIONS);
      return { q0, q1, q2, q3 };
    },
    givenSymbols: { q0: { symbol: 'q₀', unit: '' }, q1: { symbol: 'q₁', unit: '' }, q2: { symbol: 'q₂', unit: '' }, q3: { symbol: 'q₃', unit: '' } },
    right: (g) => rotationBlock([g.q0!, g.q1!, g.q2!, g.q3!]),
    mistakes: [generic.transposed],
  },
  {
    // q from M (slide "Conversion Matrice de rotation/Quaternion"): the largest of Trace(M), M11, M22, M33 picks the case; q and −q both right
    id: 'q-from-m',
    kind: 'entry',
    quantity: 'q',
    answer: answerSpec('quaternion', 4, 0.002, ['quaternion-sign']),
    given: (d) => {
      const m = toMatrix(d.pick(CASE_QUATERNIONS));
      // rounded so that 0 is 0 (not −1e−17) in data-given and beside the question
      return Object.fromEntries(ENTRY_KEYS.map((k) => [k, Math.round(m[mat4Index(k)]! * 1e12) / 1e12 + 0]));
    },
    givenSymbols: Object.fromEntries(ENTRY_KEYS.map((k) => [k, { symbol: `M${'₀₁₂₃'[Number(k[1])]}${'₀₁₂₃'[Number(k[2])]}`, unit: '' }])),
    right: (g) => Array.from(quaternionOfGivens(g)),
    // the differences taken the other way (M23 − M32 for M32 − M23…): q̄ = q⁻¹, the rotation the other way
    mistakes: [{ name: 'inverse', answer: (r) => Array.from(conjugate(r as Quat)) }],
  },
];
