/**
 * The camera lesson (slides "Matrice de caméra : direction de visée par défaut" to "Matrice de
 * Caméra"): ρ, θ, φ place the camera on a sphere around O, looking at O; C = Mu·Ru·Rz·T, stepped
 * one factor at a time, against the closed form.
 */
import { defineLesson } from '../../src/kit/lesson';
import { angle, length } from '../../src/kit/params';
import { conventionParam, OTHER_CONVENTIONS } from '../../src/kit/convention';
import { formatExponent, formatNumber, formatVector } from '../../src/kit/format';
import { compute, rowsOf } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';



export { compute, type CameraModel, type Frame } from './model';

export const params = [
  length('rho', { fr: 'ρ (distance)', en: 'ρ (distance)' }, { min: 1, max: 20, step: 0.1, default: 8, unit: '' }),
  angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  angle('phi', { fr: 'φ (angle polaire)', en: 'φ (polar angle)' }, { min: 0, max: 180, step: 1, default: 60 }),
  conventionParam(),
] as const;

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'wcs' }, { id: 'T' }, { id: 'Rz' }, { id: 'Ru' }, { id: 'Mu' }, { id: 'C' }],
  compute,
  status: (m) => (m.pole ? { kind: 'info', slot: `pole-${m.pole}` } : null),
  statusSlots: ['pole-north', 'pole-south'],
  panels: [
    { name: 'T', kind: 'matrix', value: (m) => m.T, formula: 'T', steps: [1], code: true },
    { name: 'Rz', kind: 'matrix', value: (m) => m.Rz, formula: 'Rz', steps: [2], code: true },
    { name: 'Ru', kind: 'matrix', value: (m) => m.Ru, formula: 'Ru', steps: [3], code: true },
    { name: 'Mu', kind: 'matrix', value: (m) => m.Mu, formula: 'Mu', steps: [4], code: true },
    // conv=opengl|webgpu (beyond the slides): the factors that change (groups below). Presenting, S is shown
    // beside M_u (the axis each convention flips), Y with the world frame (whose up it changes), View beside C
    { name: 'S', kind: 'matrix', value: (m) => m.S, formula: 'S', steps: [4] },
    { name: 'MuRuRzT', kind: 'matrix', value: (m) => m.product, formula: 'product', steps: [4], code: true },
    { name: 'C', kind: 'matrix', value: (m) => m.C, formula: 'C', steps: [5], code: true },
    { name: 'maxDiff', kind: 'scalar', value: (m) => m.maxDiff, formula: 'maxDiff', steps: [5] },
    { name: 'View', kind: 'matrix', value: (m) => m.View, formula: 'View', steps: [5], code: true },
    // the slide "Calcul du plan de caméra (U, V)", case 1, before the factors
    { name: 'N', kind: 'vector', value: (m) => m.plane?.N ?? null, formula: 'planeN', steps: [0] },
    { name: 'U', kind: 'vector', value: (m) => m.plane?.U ?? null, formula: 'planeU', steps: [0] },
    { name: 'V', kind: 'vector', value: (m) => m.plane?.V ?? null, formula: 'planeV', steps: [0] },
    { name: 'Y', kind: 'matrix', value: (m) => m.Y, formula: 'Y', steps: [0] },
  ],
  // the convention's factors and their text are shown only when a convention other than the course's is chosen
  groups: {
    param: 'conv',
    // under opengl/webgpu View takes maxDiff's place beside C (presenting, the three would not fit at 1280×720)
    panels: { S: OTHER_CONVENTIONS, Y: OTHER_CONVENTIONS, View: OTHER_CONVENTIONS, maxDiff: ['course'] },
    prose: { conventions: OTHER_CONVENTIONS },
  },
  formulas,
  prose: ['plane', 'factors', 'handedness', 'three-mapping', 'conventions', 'poles'],
  exercises: [
    {
      id: 'look-minus-x',
      kind: 'state',
      // N = third row of C = (−sinφ cosθ, −sinφ sinθ, −cosφ): along −x when θ = 0, φ = 90°
      check: (_p, m) => Math.abs(m.C[2]! + 1) < 1e-3 && Math.abs(m.C[6]!) < 1e-3 && Math.abs(m.C[10]!) < 1e-3,
    },
    { id: 'flip', kind: 'choice', options: ['T', 'Rz', 'Ru', 'Mu'], answer: 'Mu' },
    {
      id: 'straight-down',
      kind: 'state',
      // φ = 0 (N = −k) with U = (−sinθ, cosθ, 0) = j, i.e. θ = 0
      check: (p, m) => p.phi === 0 && Math.abs(m.C[4]! - 1) < 1e-3,
    },
    { id: 'camera-by-hand', kind: 'entry' },
    { id: 'rz-by-hand', kind: 'entry' },
    { id: 'match-view', kind: 'target' },
  ],
  live: (m, _p, lang) => ({
    position: formatVector(m.position, 2, lang),
    U: formatVector(rowsOf(m.C)[0]!, 2, lang),
    handedness: formatNumber(m.handedness, 2, lang),
    maxDiff: formatExponent(m.maxDiff, lang),
    planeN: formatVector(m.plane?.N ?? null, 2, lang),
    planeGap: formatExponent(m.planeGap, lang),
  }),
  entries: () => import('./entries'),
  targets: () => import('./targets'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : la scène vue de l’extérieur avec la caméra, son repère U, V, N et sa pyramide de vision ; en médaillon, l’image vue par la caméra.',
    en: '3D view: the scene from outside with the camera, its U, V, N frame and its viewing pyramid; inset, the picture the camera sees.',
  },
  describeView,
});
