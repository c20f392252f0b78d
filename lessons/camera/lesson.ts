/**
 * The camera lesson (slides "Matrice de caméra : direction de visée par défaut" to "Matrice de
 * Caméra"): ρ, θ, φ place the camera on a sphere around O, looking at O; C = Mu·Ru·Rz·T, stepped
 * one factor at a time, against the closed form.
 */
import { cameraFactors, cameraMatrix, cameraPlane, cameraPosition, type CameraFrame } from '../../src/math/camera';
import { product } from '../../src/math/mat4';
import { cross, dot } from '../../src/math/vec3';
import type { Mat4, Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { angle, length, radians } from '../../src/kit/params';
import { formatExponent, formatNumber, formatVector } from '../../src/kit/format';
import formulas from './formulas.ts?tex';

export interface Frame {
  U: Vec3;
  V: Vec3;
  N: Vec3;
  origin: Vec3;
}

export interface CameraModel {
  position: Vec3;
  T: Mat4;
  Rz: Mat4;
  Ru: Mat4;
  Mu: Mat4;
  /** Mu·Ru·Rz·T, multiplied out. */
  product: Mat4;
  /** The slide's closed form. */
  C: Mat4;
  /** The largest |product − C| over the 16 entries: rounding only. */
  maxDiff: number;
  /**
   * The frame at each step: WCS, then after T, Rz·T, Ru·Rz·T, Mu·Ru·Rz·T, and the rows U, V, N of
   * the closed form C (the last two equal to rounding).
   */
  stepFrames: Frame[];
  /** (U ∧ V) · N: −1 for the slide's left-handed camera frame. */
  handedness: number;
  /** φ = 0 or φ = 180°: the camera looks straight down or up, N ∥ k. */
  pole: 'north' | 'south' | null;
  /** The slide "Calcul du plan de caméra (U, V)", case 1 (N = CO/‖CO‖): null at the poles, where N ∧ k = 0. */
  plane: CameraFrame | null;
  /** The largest gap between the plane's U, V, N and the rows of C (null at the poles): rounding only. */
  planeGap: number | null;
}

export const params = [
  length('rho', { fr: 'ρ (distance)', en: 'ρ (distance)' }, { min: 1, max: 20, step: 0.1, default: 8, unit: '' }),
  angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  angle('phi', { fr: 'φ (angle polaire)', en: 'φ (polar angle)' }, { min: 0, max: 180, step: 1, default: 60 }),
] as const;

const rowsOf = (m: Mat4): Vec3[] => [0, 1, 2].map((i) => [m[i]!, m[4 + i]!, m[8 + i]!] as Vec3);

/** The frame whose axes are the rows of the partial frame change M (its 3×3 block), placed at `origin`. */
function frameOf(m: Mat4, origin: Vec3): Frame {
  const [U, V, N] = rowsOf(m) as [Vec3, Vec3, Vec3];
  return { U, V, N, origin };
}

export function compute(p: { rho: number; theta: number; phi: number }): CameraModel {
  const theta = radians(p.theta);
  const phi = radians(p.phi);
  const position = cameraPosition(p.rho, theta, phi);
  const { T, Rz, Ru, Mu } = cameraFactors(p.rho, theta, phi);
  const prod = product(Mu, Ru, Rz, T);
  const C = cameraMatrix(p.rho, theta, phi);
  let maxDiff = 0;
  for (let k = 0; k < 16; k++) maxDiff = Math.max(maxDiff, Math.abs(prod[k]! - C[k]!));
  const world: Frame = { U: [1, 0, 0], V: [0, 1, 0], N: [0, 0, 1], origin: [0, 0, 0] };
  const stepFrames = [world, frameOf(T, position), frameOf(product(Rz, T), position), frameOf(product(Ru, Rz, T), position), frameOf(prod, position), frameOf(C, position)];
  const [U, V, N] = rowsOf(C) as [Vec3, Vec3, Vec3];
  const plane = cameraPlane(position);
  const planeGap = plane && Math.max(...[...plane.U, ...plane.V, ...plane.N].map((x, k) => Math.abs(x - [...U, ...V, ...N][k]!)));
  return {
    position, T, Rz, Ru, Mu, product: prod, C, maxDiff, stepFrames,
    handedness: dot(cross(U, V), N),
    pole: p.phi === 0 ? 'north' : p.phi === 180 ? 'south' : null,
    plane, planeGap,
  };
}

export default defineLesson({
  slug: 'camera',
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
    { name: 'MuRuRzT', kind: 'matrix', value: (m) => m.product, formula: 'product', steps: [4], code: true },
    { name: 'C', kind: 'matrix', value: (m) => m.C, formula: 'C', steps: [5], code: true },
    { name: 'maxDiff', kind: 'scalar', value: (m) => m.maxDiff, formula: 'maxDiff', steps: [5] },
    // the slide "Calcul du plan de caméra (U, V)", case 1, before the factors
    { name: 'N', kind: 'vector', value: (m) => m.plane?.N ?? null, formula: 'planeN', steps: [0] },
    { name: 'U', kind: 'vector', value: (m) => m.plane?.U ?? null, formula: 'planeU', steps: [0] },
    { name: 'V', kind: 'vector', value: (m) => m.plane?.V ?? null, formula: 'planeV', steps: [0] },
  ],
  formulas,
  prose: ['plane', 'factors', 'handedness', 'three-mapping', 'poles'],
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
  ],
  live: (m, _p, lang) => ({
    position: formatVector(m.position, 2, lang),
    U: formatVector(rowsOf(m.C)[0]!, 2, lang),
    handedness: formatNumber(m.handedness, 2, lang),
    maxDiff: formatExponent(m.maxDiff, lang),
    planeN: formatVector(m.plane?.N ?? null, 2, lang),
    planeGap: formatExponent(m.planeGap, lang),
  }),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : la scène vue de l’extérieur avec la caméra, son repère U, V, N et sa pyramide de vision ; en médaillon, l’image vue par la caméra.',
    en: '3D view: the scene from outside with the camera, its U, V, N frame and its viewing pyramid; inset, the picture the camera sees.',
  },
});
