/**
 * homogeneous's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Slides "Coordonnées
 * homogènes" and "Transposés de vecteurs et produit matriciel": a chain's product
 * [M] = [M2][M1], and a point's image [P'] = [M2][M1][P].
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import type { Vec3 } from '../../src/math/types';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { product, rotationY, rotationZ, transformPoint, translation } from '../../src/math/mat4';
import { radians } from '../../src/kit/params';

const ANGLES = [30, 45, 60, 90, 120, 180, -30, -45, -60, -90] as const;
/** A small non-zero integer. */
const NONZERO = [-3, -2, -1, 1, 2, 3] as const;

/** [M] = R_z(α)·T(a, b, c): the translation acts first. */
const rzAfterT = (g: Givens, alpha: number) => Array.from(product(rotationZ(alpha), translation(g.a!, g.b!, g.c!)));

/** P' = T(a, b, c)·R_y(α)·P: the rotation acts first. */
const image = (g: Givens, alpha: number, first: 'R' | 'T' = 'R'): number[] => {
  const T = translation(g.a!, g.b!, g.c!), R = rotationY(alpha);
  const p: Vec3 = [g.x!, g.y!, g.z!];
  return [...transformPoint(first === 'R' ? product(T, R) : product(R, T), p)!];
};

export const entries: readonly EntryExerciseSpec[] = [
  {
    // the chain M1 = T(a, b, c), then M2 = R_z(α): [M] = [M2][M1]. c ≠ 0: never the default chain's
    // product without one factor (T(2, 0, 0)·R_z(90°), whose translation has no z)
    id: 'chain-by-hand',
    kind: 'entry',
    quantity: 'M',
    answer: answerSpec('matrix', 16, 0.005),
    given: (d) => ({ a: d.int(-3, 3), b: d.int(-3, 3), c: d.pick(NONZERO), alpha: d.pick(ANGLES) }),
    givenSymbols: { a: { symbol: 'a', unit: '' }, b: { symbol: 'b', unit: '' }, c: { symbol: 'c', unit: '' }, alpha: { symbol: 'α', unit: '°' } },
    right: (g) => rzAfterT(g, radians(g.alpha!)),
    mistakes: [
      { name: 'order', answer: (_r, g) => Array.from(product(translation(g.a!, g.b!, g.c!), rotationZ(radians(g.alpha!)))) },
      generic.transposed,
      generic.inverse,
      { name: 'sign', answer: (_r, g) => rzAfterT(g, -radians(g.alpha!)) },
      { name: 'degrees', answer: (_r, g) => rzAfterT(g, g.alpha!) },
    ],
  },
  {
    // P' = [M2][M1][P] with M1 = R_y(α) first, then M2 = T(a, b, c), in Cartesian coordinates
    id: 'image-by-hand',
    kind: 'entry',
    quantity: 'Pprime',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => ({
      x: d.pick(NONZERO), y: d.int(-2, 2), z: d.pick(NONZERO),
      alpha: d.pick(ANGLES),
      a: d.pick(NONZERO), b: d.int(-2, 2), c: d.int(-2, 2),
    }),
    givenSymbols: {
      x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' },
      alpha: { symbol: 'α', unit: '°' },
      a: { symbol: 'a', unit: '' }, b: { symbol: 'b', unit: '' }, c: { symbol: 'c', unit: '' },
    },
    right: (g) => image(g, radians(g.alpha!)),
    mistakes: [
      { name: 'order', answer: (_r, g) => image(g, radians(g.alpha!), 'T') },
      // R_y's sines are the other way round from R_x's and R_z's: the classic slip
      { name: 'sign', answer: (_r, g) => image(g, -radians(g.alpha!)) },
      { name: 'degrees', answer: (_r, g) => image(g, g.alpha!) },
    ],
  },
];
