/**
 * quaternion-rotation's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { conjugate, fromAxisAngle, rotatePoint } from '../../src/math/quaternion';

/** The exercise's axes: small integers (normalised in the answer); not k, q₂'s default axis (its panel would answer). */
const AXES: readonly (readonly [number, number, number])[] = [[1, 0, 1], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 1, 1], [1, 1, 1]];
const quaternionOf = (g: Givens, theta: number) => Array.from(fromAxisAngle([g.ax!, g.ay!, g.az!], theta) ?? [1, 0, 0, 0]);

/**
 * p′ = q p q⁻¹'s rotations: an axis of the world with a quarter or a half turn, or the diagonal
 * (1, 1, 1) with a third of a turn (which permutes the coordinates): every entry of q, and of p′, by hand.
 */
const TURNS: readonly { axis: readonly [number, number, number]; angles: readonly number[] }[] = [
  { axis: [1, 0, 0], angles: [90, -90, 180] },
  { axis: [0, 1, 0], angles: [90, -90, 180] },
  { axis: [0, 0, 1], angles: [90, -90, 180] },
  { axis: [1, 1, 1], angles: [120, 240] },
];
const rotated = (g: Givens, theta: number) =>
  Array.from(rotatePoint(fromAxisAngle([g.ax!, g.ay!, g.az!], theta) ?? [1, 0, 0, 0], [g.px!, g.py!, g.pz!])!);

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
  {
    // p′ = q p q⁻¹ (slide "Résultat de la rotation"), p = [0, p⃗]: the point turned, by hand
    id: 'rotate-by-hand',
    kind: 'entry',
    quantity: "p'",
    answer: answerSpec('vector', 3, 0.002),
    given: (d) => {
      const { axis, angles } = d.pick(TURNS);
      const theta = d.pick(angles);
      // a point off the axis (it moves), not the lesson's default (1, 1, 1)
      for (let tries = 0; tries < 64; tries++) {
        const p = [d.int(-2, 2), d.int(-2, 2), d.int(-2, 2)] as const;
        const along = p[0] * axis[1] - p[1] * axis[0] || p[1] * axis[2] - p[2] * axis[1] || p[2] * axis[0] - p[0] * axis[2];
        if (along !== 0 && !(p[0] === 1 && p[1] === 1 && p[2] === 1)) return { ax: axis[0], ay: axis[1], az: axis[2], theta, px: p[0], py: p[1], pz: p[2] };
      }
      return { ax: axis[0], ay: axis[1], az: axis[2], theta, px: 2, py: -1, pz: 0 };
    },
    givenSymbols: {
      ax: { symbol: 'u_x', unit: '' }, ay: { symbol: 'u_y', unit: '' }, az: { symbol: 'u_z', unit: '' }, theta: { symbol: 'θ', unit: '°' },
      px: { symbol: 'x', unit: '' }, py: { symbol: 'y', unit: '' }, pz: { symbol: 'z', unit: '' },
    },
    right: (g) => rotated(g, (g.theta! * Math.PI) / 180),
    mistakes: [
      // q⁻¹ p q: the rotation the other way
      { name: 'inverse', answer: (_r, g) => rotated(g, (-g.theta! * Math.PI) / 180) },
      // q written with θ instead of θ/2: p turned through 2θ
      { name: 'half-angle', answer: (_r, g) => rotated(g, (2 * g.theta! * Math.PI) / 180) },
    ],
  },
];
