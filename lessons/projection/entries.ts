/**
 * projection's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { perspective } from '../../src/math/projection';

const perspectiveOf = (d: number) => Array.from(perspective(d) ?? new Float64Array(16));

export const entries: readonly EntryExerciseSpec[] = [
  {
    // M_P for a distance d (slide "Matrice de projection"), up to a non-zero factor (a homogeneous matrix)
    id: 'mp-by-hand',
    kind: 'entry',
    quantity: 'MP',
    answer: answerSpec('matrix', 16, 0.001, ['homogeneous-scale']),
    // not the page's default d = 3 nor a three-axis distance (1, 2, 4): its M_P panel would answer
    given: (d) => ({ d: d.pick([5, 8, 10, 20]) }),
    givenSymbols: { d: { symbol: 'd', unit: '' } },
    right: (g) => perspectiveOf(g.d!),
    mistakes: [generic.transposed, { name: 'sign', answer: (_r, g) => perspectiveOf(-g.d!) }],
  },
];
