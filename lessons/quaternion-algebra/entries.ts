/**
 * quaternion-algebra's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import type { Draw } from '../../src/kit/answers/seed';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { inverse, mul } from '../../src/math/quaternion';
import type { Quat } from '../../src/math/types';

/** Small integers, so every product can be written by hand (the page's controls hold decimals: its panels never show these). */
const SMALL = [-2, -1, 0, 1, 2] as const;
const SCALAR = [-1, 1, 2] as const;
const drawQuat = (d: Draw): Quat => [d.pick(SCALAR), d.pick(SMALL), d.pick(SMALL), d.pick(SMALL)];
const quatOf = (g: Givens, name: 'p' | 'q'): Quat => [g[`${name}0`]!, g[`${name}1`]!, g[`${name}2`]!, g[`${name}3`]!];
const symbols = (name: 'p' | 'q') => Object.fromEntries([0, 1, 2, 3].map((k) => [`${name}${k}`, { symbol: `${name}${'₀₁₂₃'[k]}`, unit: '' }]));
const givensOf = (name: 'p' | 'q', x: Quat): Givens => Object.fromEntries(x.map((v, k) => [`${name}${k}`, v]));

/**
 * p and q with p⃗ ∧ q⃗ ≠ 0 (so pq ≠ qp: the order mistake can be told from the right answer), and
 * pq with a non-zero scalar and a non-zero vector part (never 1, k or a pure quaternion that an
 * example button shows). Redrawn until they are: deterministic for a seed.
 */
function drawPair(d: Draw): Givens {
  for (let tries = 0; tries < 64; tries++) {
    const p = drawQuat(d);
    const q = drawQuat(d);
    const cross = [p[2] * q[3] - p[3] * q[2], p[3] * q[1] - p[1] * q[3], p[1] * q[2] - p[2] * q[1]];
    const pq = mul(p, q);
    if (cross.some((c) => c !== 0) && pq[0] !== 0 && pq.slice(1).some((c) => c !== 0)) return { ...givensOf('p', p), ...givensOf('q', q) };
  }
  return { ...givensOf('p', [1, 2, 0, -1]), ...givensOf('q', [2, 1, -1, 1]) };
}

export const entries: readonly EntryExerciseSpec[] = [
  {
    // Hamilton's product (slide "Lois de compositions"): pq = [p0q0 − p⃗·q⃗, q0p⃗ + p0q⃗ + p⃗∧q⃗]
    id: 'pq-by-hand',
    kind: 'entry',
    quantity: 'pq',
    answer: answerSpec('quaternion', 4, 0.002),
    given: drawPair,
    givenSymbols: { ...symbols('p'), ...symbols('q') },
    right: (g) => Array.from(mul(quatOf(g, 'p'), quatOf(g, 'q'))),
    // qp: the product the other way, which flips the sign of p⃗∧q⃗
    mistakes: [{ name: 'order', answer: (_r, g) => Array.from(mul(quatOf(g, 'q'), quatOf(g, 'p'))) }],
  },
  {
    // the inverse (slide "Groupe algébrique"): q⁻¹ = q̄/‖q‖², q̄ = [q0, −q⃗]
    id: 'inverse-by-hand',
    kind: 'entry',
    quantity: 'qInv',
    answer: answerSpec('quaternion', 4, 0.002),
    given: (d) => {
      // q⃗ ≠ 0: not a real number, whose inverse is only 1/q0
      for (let tries = 0; tries < 64; tries++) {
        const q = drawQuat(d);
        if (q[1] !== 0 || q[2] !== 0 || q[3] !== 0) return givensOf('q', q);
      }
      return givensOf('q', [1, 1, -1, 2]);
    },
    givenSymbols: symbols('q'),
    right: (g) => Array.from(inverse(quatOf(g, 'q')) ?? [1, 0, 0, 0]),
    // −q⁻¹ = [−q0, q⃗]/‖q‖²: the scalar negated instead of the vector part
    mistakes: [generic.negated],
  },
];
