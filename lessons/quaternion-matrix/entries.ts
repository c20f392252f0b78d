/**
 * quaternion-matrix's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { toMatrix } from '../../src/math/quaternion';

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
];
