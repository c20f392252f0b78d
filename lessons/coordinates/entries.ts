/**
 * coordinates' entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Slide "Coordonnées
 * cartésiennes, sphériques, cylindriques": a point from its spherical coordinates, and back.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import type { Vec3 } from '../../src/math/types';
import { answerSpec } from '../../src/kit/answers/check';
import { cartesianToSpherical, sphericalToCartesian } from '../../src/math/coordinates';
import { radians } from '../../src/kit/params';

const deg = (r: number) => (r * 180) / Math.PI;

/**
 * Points whose spherical angles are ones a student knows (multiples of 45°), θ never 180° (the
 * panel's range ]−180°, 180°] would make −180° wrong for no good reason), none on the z axis
 * (θ undefined): on an axis of Oxy (z = 0 or ±r, φ = 90°, 45° or 135°), or on a diagonal (z = 0).
 */
const POINTS: readonly Vec3[] = [
  ...([[1, 0], [0, 1], [0, -1]] as const)
    .flatMap(([x, y]) => [2, 3].flatMap((a) => [0, a, -a].map((z) => [a * x, a * y, z] as Vec3)))
    // not (0, −3, 0): the answer of the exercises "predict" and "minus-y"
    .filter(([x, y, z]) => !(x === 0 && y === -3 && z === 0)),
  ...([[1, 1], [-1, 1], [1, -1], [-1, -1]] as const).flatMap(([x, y]) => [1, 2].map((a) => [a * x, a * y, 0] as Vec3)),
];

const sphericalOf = (g: Givens): number[] => {
  const s = cartesianToSpherical([g.x!, g.y!, g.z!]);
  return [s.rho, deg(s.theta), deg(s.phi)];
};

export const entries: readonly EntryExerciseSpec[] = [
  {
    // P = ρ(sin φ cos θ, sin φ sin θ, cos φ) from ρ, θ, φ in degrees
    id: 'cartesian-by-hand',
    kind: 'entry',
    quantity: 'p',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => {
      const rho = d.int(2, 6), theta = d.pick([0, 30, 45, 60, 90, 120, 135, 180, -30, -45, -90, -120]), phi = d.pick([30, 45, 60, 90, 120, 135]);
      // not P = (0, −3, 0), the answer of the exercises "predict" and "minus-y"
      return { rho, theta, phi: rho === 3 && theta === -90 && phi === 90 ? 45 : phi };
    },
    givenSymbols: { rho: { symbol: 'ρ', unit: '' }, theta: { symbol: 'θ', unit: '°' }, phi: { symbol: 'φ', unit: '°' } },
    right: (g) => [...sphericalToCartesian(g.rho!, radians(g.theta!), radians(g.phi!))],
    mistakes: [
      // the calculator left in radians
      { name: 'degrees', answer: (_r, g) => [...sphericalToCartesian(g.rho!, g.theta!, g.phi!)] },
    ],
  },
  {
    // (ρ, θ, φ) from (x, y, z): ρ = √(x²+y²+z²), θ = atan2(y, x), φ = atan2(√(x²+y²), z)
    id: 'spherical-by-hand',
    kind: 'entry',
    quantity: 'spherical',
    answer: answerSpec('vector', 3, 0.01),
    given: (d) => {
      const [x, y, z] = d.pick(POINTS);
      return { x, y, z };
    },
    givenSymbols: { x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' } },
    right: sphericalOf,
    mistakes: [
      // θ turned the other way (from i away from j): the predict exercise's θ = +90° for −j
      { name: 'sign', answer: (r) => [r[0]!, -r[1]!, r[2]!] },
    ],
  },
];
