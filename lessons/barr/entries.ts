/**
 * barr's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { linearProfile, taperJacobian, twistJacobian, type Profile } from '../../src/math/barr';
import { cofactor3, transformVec3, transpose3 } from '../../src/math/mat3';
import type { Vec3 } from '../../src/math/types';
import { radians } from '../../src/kit/params';

const pointOf = (g: Givens): Vec3 => [g.x!, g.y!, g.z!];

/**
 * The twist θ(z) = a·z (the linear profile, a in degrees per unit as the page's slider), at heights
 * where θ is a multiple of 45°; x and y never the page's probe's (0.15, −0.5).
 */
const TWIST_RATES = [90, -90, 180] as const;
const HEIGHTS = [0.5, 1, 1.5] as const;
const COORDINATES = [-1, -0.5, 0.5, 1] as const;
/** The twist's J at P for the profile θ (radians; θ′ in radians per unit). */
const twistJ = (g: Givens, theta: Profile) => Array.from(twistJacobian(pointOf(g), theta));

/**
 * Points on a face of the bar with that face's outward normal: the sides 0, 2, 4, 6 (planes x = ±0.5,
 * y = ±0.5; their half-width is 0.5·tan 22.5° ≈ 0.207) and the top z = 2 (off its centre).
 */
const FACES: readonly { n: Vec3; at: (u: number, z: number) => Vec3 }[] = [
  { n: [1, 0, 0], at: (u, z) => [0.5, u, z] },
  { n: [0, 1, 0], at: (u, z) => [u, 0.5, z] },
  { n: [-1, 0, 0], at: (u, z) => [-0.5, u, z] },
  { n: [0, -1, 0], at: (u, z) => [u, -0.5, z] },
  { n: [0, 0, 1], at: (u) => [u, u === 0 ? 0.25 : -0.25, 2] },
];
/** The taper r(z) = 1 + a·z: never the page's default a = 0.3, and r > 0 on the whole bar. */
const TAPER_RATES = [0.25, 0.5, 1, -0.25] as const;
const taperJcof = (g: Givens) => cofactor3(taperJacobian(pointOf(g), linearProfile(1, g.a!)));
const normalOf = (g: Givens): Vec3 => [g.nx!, g.ny!, g.nz!];

export const entries: readonly EntryExerciseSpec[] = [
  {
    // the twist's Jacobian at P (slide "Calcul de normales après torsion autour de l'axe O_z")
    id: 'j-by-hand',
    kind: 'entry',
    quantity: 'J',
    answer: answerSpec('matrix', 9, 0.005),
    given: (d) => ({ a: d.pick(TWIST_RATES), x: d.pick(COORDINATES), y: d.pick(COORDINATES), z: d.pick(HEIGHTS) }),
    givenSymbols: { a: { symbol: 'a', unit: '°' }, x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' } },
    right: (g) => twistJ(g, linearProfile(0, radians(g.a!))),
    mistakes: [
      generic.transposed,
      // θ′ left in degrees per unit (a), θ itself in radians
      { name: 'degrees', answer: (_r, g) => twistJ(g, { f: (z) => radians(g.a!) * z, df: () => g.a! }) },
      // the twist turned the other way: θ = −a·z (every sine, and θ′, of the other sign)
      { name: 'sign', answer: (_r, g) => twistJ(g, linearProfile(0, -radians(g.a!))) },
    ],
  },
  {
    // the normal after a taper (slide "Calcul de la normale au point déformé"): N = det(J)·ᵗ[J⁻¹] n = [J̃] n
    id: 'n-by-hand',
    kind: 'entry',
    quantity: 'N',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => {
      const face = d.pick(FACES);
      const [x, y, z] = face.at(d.pick([-0.2, 0, 0.2]), d.pick(HEIGHTS));
      return { a: d.pick(TAPER_RATES), x, y, z, nx: face.n[0], ny: face.n[1], nz: face.n[2] };
    },
    givenSymbols: {
      a: { symbol: 'a', unit: '' }, x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' },
      nx: { symbol: 'n_x', unit: '' }, ny: { symbol: 'n_y', unit: '' }, nz: { symbol: 'n_z', unit: '' },
    },
    right: (g) => Array.from(transformVec3(taperJcof(g), normalOf(g))),
    mistakes: [
      // ᵗ forgotten: det(J)·J⁻¹ n (on a side face, that is also the naive J n)
      { name: 'transposed', answer: (_r, g) => Array.from(transformVec3(transpose3(taperJcof(g)), normalOf(g))) },
      // the inward normal
      generic.negated,
    ],
  },
];
