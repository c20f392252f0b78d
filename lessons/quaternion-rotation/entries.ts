/**
 * quaternion-rotation's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { conjugate, fromAxisAngle } from '../../src/math/quaternion';

/** The exercise's axes: small integers (normalised in the answer); not k, q₂'s default axis (its panel would answer). */
const AXES: readonly (readonly [number, number, number])[] = [[1, 0, 1], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 1, 1], [1, 1, 1]];
const quaternionOf = (g: Givens, theta: number) => Array.from(fromAxisAngle([g.ax!, g.ay!, g.az!], theta) ?? [1, 0, 0, 0]);

export const entries: readonly EntryExerciseSpec[] = [
  {
    // q from an axis and an angle (slide "Quaternions et rotations"): q = [cos(θ/2), sin(θ/2) u]; q and −q both right
    id: 'q-by-hand',
    kind: 'entry',
    quantity: 'q',
    answer: answerSpec('quaternion', 4, 0.002, ['quaternion-sign']),
    given: (d) => {
      const [ax, ay, az] = d.pick(AXES);
      return { ax, ay, az, theta: d.pick([60, 90, 120, 180, 270]) };
    },
    givenSymbols: { ax: { symbol: 'u_x', unit: '' }, ay: { symbol: 'u_y', unit: '' }, az: { symbol: 'u_z', unit: '' }, theta: { symbol: 'θ', unit: '°' } },
    right: (g) => quaternionOf(g, (g.theta! * Math.PI) / 180),
    mistakes: [
      { name: 'half-angle', answer: (_r, g) => quaternionOf(g, (2 * g.theta! * Math.PI) / 180) },
      { name: 'half-angle', answer: (_r, g) => quaternionOf(g, (g.theta! * Math.PI) / 360) },
      { name: 'degrees', answer: (_r, g) => quaternionOf(g, g.theta!) },
      // −q is no mistake here (q ≡ −q), so 'negated' is not listed
      { name: 'inverse', answer: (r) => Array.from(conjugate(r as [number, number, number, number])) },
    ],
    // predict: part 1 with the givens' axis and angle; q hidden, and slerp's q_a (q₁ too: shown only in part 10, hidden anyway)
    predict: { panels: ['q', 'qa'], params: (g) => ({ section: 'rotate', axis: [g.ax, g.ay, g.az], angle: g.theta }) },
  },
];
