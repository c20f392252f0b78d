/**
 * camera's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { cameraFactors, cameraMatrix } from '../../src/math/camera';
import { product, rotationZ } from '../../src/math/mat4';
import { radians } from '../../src/kit/params';

const cameraOf = (g: Givens) => Array.from(cameraMatrix(g.rho!, radians(g.theta!), radians(g.phi!)));
/** The slide's first [R_z], the motion R_z(θ − π/2) (θ read in radians for the 'degrees' slip). */
const placementRz = (theta: number) => Array.from(rotationZ(theta - Math.PI / 2));

export const entries: readonly EntryExerciseSpec[] = [
  {
    // C by hand from ρ, θ, φ (slide "Matrice de Caméra"); the givens are never the page's defaults
    id: 'camera-by-hand',
    kind: 'entry',
    quantity: 'C',
    answer: answerSpec('matrix', 16, 0.005),
    given: (d) => ({ rho: d.int(2, 7), theta: d.pick([0, 30, 45, 60, 90, 120, 180, -90]), phi: d.pick([30, 45, 90, 120]) }),
    givenSymbols: { rho: { symbol: 'ρ', unit: '' }, theta: { symbol: 'θ', unit: '°' }, phi: { symbol: 'φ', unit: '°' } },
    right: cameraOf,
    mistakes: [
      generic.transposed,
      generic.inverse,
      {
        name: 'order',
        answer: (_r, g) => {
          const f = cameraFactors(g.rho!, radians(g.theta!), radians(g.phi!));
          return Array.from(product(f.T, f.Rz, f.Ru, f.Mu));
        },
      },
      { name: 'sign', answer: (_r, g) => Array.from(cameraMatrix(g.rho!, -radians(g.theta!), radians(g.phi!))) },
      { name: 'degrees', answer: (_r, g) => Array.from(cameraMatrix(g.rho!, g.theta!, g.phi!)) },
    ],
    // predict: the camera placed at ρ, θ, φ; C, the product that equals it and the convention's view (C itself, or S·C·Y⁻¹,
    // read off in a moment) hidden (the factors stay: they are the way there)
    predict: { panels: ['C', 'MuRuRzT', 'View'], params: (g) => ({ rho: g.rho, theta: g.theta, phi: g.phi }) },
  },
  {
    // the factor [R_z] as the slide "Rotation autour de l'axe k de WCS" writes it first, R_z(θ − π/2);
    // not θ = 90° (the identity) nor 150° (the page's R_z(π/2 − θ) at its default θ = 30°, one
    // click away at 149° and 151°)
    id: 'rz-by-hand',
    kind: 'entry',
    quantity: 'Rz',
    answer: answerSpec('matrix', 16, 0.005),
    given: (d) => ({ theta: d.pick([0, 30, 45, 60, 120, 135, 180, -30, -45, -60, -90, -120]) }),
    givenSymbols: { theta: { symbol: 'θ', unit: '°' } },
    right: (g) => placementRz(radians(g.theta!)),
    mistakes: [
      // the "transformation inverse" form, R_z(π/2 − θ), the one the page multiplies (for a rotation, also its transpose)
      generic.inverse,
      { name: 'degrees', answer: (_r, g) => placementRz(g.theta!) },
    ],
  },
];
