/**
 * projection's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { perspective, perspective3, project } from '../../src/math/projection';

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
  {
    // P_d = M_P·P_o divided by w = z/d (slides "Calcul de projection sur un axe", "Matrice de
    // projection"): (d·x₀/z, d·y₀/z, d). d is not the page's 3 (its P_d panel has z_d = d), and
    // x₀ ≠ 0 keeps P_d off the z axis (the vanishing point F_z = (0, 0, d_z) panel); z ≠ 4, so the
    // givens are never exercise "image"'s answer (d = 2, P_o = (2, −1, 4))
    id: 'pd-by-hand',
    kind: 'entry',
    quantity: 'Pd',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => ({ d: d.pick([1, 2, 4, 5]), x0: d.pick([-4, -3, -2, -1, 1, 2, 3, 4]), y0: d.int(-4, 4), z: d.pick([2, 5, 8, 10]) }),
    givenSymbols: { d: { symbol: 'd', unit: '' }, x0: { symbol: 'x₀', unit: '' }, y0: { symbol: 'y₀', unit: '' }, z: { symbol: 'z', unit: '' } },
    right: (g) => [...project(perspective(g.d!)!, [g.x0!, g.y0!, g.z!])!],
    // the likely slips (no divide, or z/d for d/z) have no name among the kit's mistakes: the marks say which entries are off
    mistakes: [],
  },
  {
    // the three-axis M_P (slide "Projections sur trois axes"), all three distances finite: never
    // the page's, whose choices keep d_x = d_y = ∞ by default (one click changes one of them)
    id: 'mp3-by-hand',
    kind: 'entry',
    quantity: 'MP3',
    answer: answerSpec('matrix', 16, 0.001, ['homogeneous-scale']),
    given: (d) => ({ dx: d.pick([1, 2, 4, 5]), dy: d.pick([1, 2, 4, 5]), dz: d.pick([2, 4, 5, 10]) }),
    givenSymbols: { dx: { symbol: 'dx', unit: '' }, dy: { symbol: 'dy', unit: '' }, dz: { symbol: 'dz', unit: '' } },
    right: (g) => Array.from(perspective3(g.dx!, g.dy!, g.dz!)!),
    // 1/d_x, 1/d_y, 1/d_z written down the last column instead of along the last row
    mistakes: [generic.transposed],
  },
];
