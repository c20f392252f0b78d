/**
 * frames' entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Slide "Transformation
 * de repères": an object frame turned by α about k (U = (cos α, sin α, 0), V = (−sin α, cos α, 0),
 * N = k) at the origin O = (a, b, c); its world → object matrix [C], and a point read in it.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import type { Mat4, Vec3 } from '../../src/math/types';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { frameMatrix, frameToWorld } from '../../src/math/frames';
import { product, transformPoint, translation } from '../../src/math/mat4';
import { radians } from '../../src/kit/params';

const ANGLES = [30, 45, 60, 90, 120, 135, 180, -30, -45, -60, -90, -120] as const;
const NONZERO = [-3, -2, -1, 1, 2, 3] as const;

/** The frame turned by `alpha` (radians) about k: U, V, N in world components. */
function axes(alpha: number): [Vec3, Vec3, Vec3] {
  const c = Math.cos(alpha), s = Math.sin(alpha);
  return [[c, s, 0], [-s, c, 0], [0, 0, 1]];
}
const origin = (g: Givens): Vec3 => [g.a!, g.b!, g.c!];
const worldToObject = (g: Givens, alpha: number): Mat4 => frameMatrix(...axes(alpha), origin(g));
/** The rotation block alone (rows U, V, N), no translation. */
const rotationBlock = (alpha: number): Mat4 => frameMatrix(...axes(alpha), [0, 0, 0]);
/** [T_{−O}] then [R] the wrong way round: [T_{−O}][R], whose last column is −O. */
const otherOrder = (g: Givens): Mat4 => product(translation(-g.a!, -g.b!, -g.c!), rotationBlock(radians(g.alpha!)));

const point = (g: Givens): Vec3 => [g.x!, g.y!, g.z!];
const applied = (m: Mat4, g: Givens) => [...transformPoint(m, point(g))!];

export const entries: readonly EntryExerciseSpec[] = [
  {
    // [C] = [R][T_{−O}]: rows U, V, N and last column −R·O (slide "Transformation de repères")
    id: 'frame-matrix-by-hand',
    kind: 'entry',
    quantity: 'C',
    answer: answerSpec('matrix', 16, 0.005),
    given: (d) => ({ alpha: d.pick(ANGLES), a: d.pick(NONZERO), b: d.int(-3, 3), c: d.int(-2, 2) }),
    givenSymbols: { alpha: { symbol: 'α', unit: '°' }, a: { symbol: 'a', unit: '' }, b: { symbol: 'b', unit: '' }, c: { symbol: 'c', unit: '' } },
    right: (g) => Array.from(worldToObject(g, radians(g.alpha!))),
    mistakes: [
      // the object → world matrix: columns U, V, N and O
      generic.inverse,
      { name: 'order', answer: (_r, g) => Array.from(otherOrder(g)) },
      generic.transposed,
      // U = (cos α, −sin α, 0): the frame turned the other way
      { name: 'sign', answer: (_r, g) => Array.from(worldToObject(g, -radians(g.alpha!))) },
      { name: 'degrees', answer: (_r, g) => Array.from(worldToObject(g, g.alpha!)) },
    ],
  },
  {
    // P_OCS = (U·OP, V·OP, N·OP) for the same kind of frame; P − O has a horizontal part and a
    // height n ∉ {0, 1, 2}, so the answer is never a world axis (the "world" preset's U, V, N
    // panels) nor the page's P = (1, 1, 2) (its P and, in the world preset, P_OCS panels)
    id: 'frame-point-by-hand',
    kind: 'entry',
    quantity: 'pObject',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => {
      const a = d.int(-3, 3), b = d.int(-3, 3), c = d.int(-2, 2);
      const [dx, dy] = d.pick([[1, 0], [0, 1], [-1, 0], [0, -1], [1, 1], [2, 1], [1, -2], [-2, 1], [2, 0], [0, 2], [-1, -1]] as const);
      return { alpha: d.pick(ANGLES), a, b, c, x: a + dx, y: b + dy, z: c + d.pick([-2, -1, 3]) };
    },
    givenSymbols: {
      alpha: { symbol: 'α', unit: '°' },
      a: { symbol: 'a', unit: '' }, b: { symbol: 'b', unit: '' }, c: { symbol: 'c', unit: '' },
      x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' },
    },
    right: (g) => applied(worldToObject(g, radians(g.alpha!)), g),
    mistakes: [
      // O + x U + y V + z N: the object → world change applied to P
      { name: 'inverse', answer: (_r, g) => applied(frameToWorld(...axes(radians(g.alpha!)), origin(g)), g) },
      { name: 'order', answer: (_r, g) => applied(otherOrder(g), g) },
      { name: 'sign', answer: (_r, g) => applied(worldToObject(g, -radians(g.alpha!)), g) },
      { name: 'degrees', answer: (_r, g) => applied(worldToObject(g, g.alpha!), g) },
    ],
  },
];
