/**
 * look-at's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Slide "Choix de
 * direction de visée": from the eye C and the aimed point O′, N = CO′/‖CO′‖ (the viewing
 * direction, as in the lesson), U = N∧k/‖N∧k‖ and the slide's V = N∧U/‖N∧U‖.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import type { Vec3 } from '../../src/math/types';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { lookAtFrame } from '../../src/math/camera';

/**
 * Sights CO′ whose length is a whole number (3 or 5) and whose horizontal part is not zero (U is
 * defined) nor along −i (U = j: the answer of the lesson's first exercise); none horizontal, so V
 * is not simply −k.
 */
const SIGHTS: readonly Vec3[] = [
  [-2, -1, -2], [1, -2, -2], [-2, 2, -1], [2, 1, -2], [-1, -2, 2], [2, -2, 1], [0, -3, -4], [4, 0, -3], [0, 4, -3], [-2, -2, -1],
];

/** The eye C and the aimed point O′: O′ with small integers, C = O′ − CO′. */
function eyeAndTarget(d: { int(from: number, to: number): number; pick<T>(values: readonly T[]): T }) {
  const tx = d.int(-2, 2), ty = d.int(-2, 2), tz = d.int(-1, 1);
  const [sx, sy, sz] = d.pick(SIGHTS);
  return { cx: tx - sx, cy: ty - sy, cz: tz - sz, tx, ty, tz };
}
const frameOf = (g: Givens) => lookAtFrame([g.tx! - g.cx!, g.ty! - g.cy!, g.tz! - g.cz!])!;

const givenSymbols = {
  cx: { symbol: 'C₁', unit: '' }, cy: { symbol: 'C₂', unit: '' }, cz: { symbol: 'C₃', unit: '' },
  tx: { symbol: 'O′₁', unit: '' }, ty: { symbol: 'O′₂', unit: '' }, tz: { symbol: 'O′₃', unit: '' },
};

export const entries: readonly EntryExerciseSpec[] = [
  {
    id: 'u-by-hand',
    kind: 'entry',
    quantity: 'U',
    answer: answerSpec('vector', 3, 0.005),
    given: eyeAndTarget,
    givenSymbols,
    right: (g) => [...frameOf(g).U],
    // k∧N instead of N∧k, or N read as O′C (the slide's notation): the opposite U
    mistakes: [generic.negated],
  },
  {
    id: 'v-by-hand',
    kind: 'entry',
    quantity: 'V',
    answer: answerSpec('vector', 3, 0.005),
    given: eyeAndTarget,
    givenSymbols,
    right: (g) => [...frameOf(g).V],
    // U∧N, the lesson's fix (V up), instead of the slide's N∧U
    mistakes: [generic.negated],
  },
];
