/**
 * The camera lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): the types
 * of what `compute` returns and `compute` itself, pure (it runs in Node), from ρ, θ, φ in degrees.
 */
import { cameraFactors, cameraMatrix, cameraPlane, cameraPosition, type CameraFrame } from '../../src/math/camera';
import { product, scaling } from '../../src/math/mat4';
import { viewMatrix, zUpToYUp, type Convention } from '../../src/math/pipeline';
import { cross, dot } from '../../src/math/vec3';
import type { Mat4, Vec3 } from '../../src/math/types';
import { radians } from '../../src/kit/params';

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
  /** The convention the page compares with (`conv`): the slides' by default. */
  conv: Convention;
  /** diag(1, 1, −1, 1): OpenGL's and WebGPU's camera looks down −z, the course's along +N. */
  S: Mat4;
  /** The annex's z-up → y-up swap `xyz_to_zxy`, (x, y, z) → (y, z, x) (pipeline.ts `zUpToYUp`). */
  Y: Mat4;
  /** The convention's view matrix: C itself for the course; S·C·Y⁻¹ for opengl and webgpu (the same for both). */
  View: Mat4;
}

export const rowsOf = (m: Mat4): Vec3[] => [0, 1, 2].map((i) => [m[i]!, m[4 + i]!, m[8 + i]!] as Vec3);

/** The frame whose axes are the rows of the partial frame change M (its 3×3 block), placed at `origin`. */
function frameOf(m: Mat4, origin: Vec3): Frame {
  const [U, V, N] = rowsOf(m) as [Vec3, Vec3, Vec3];
  return { U, V, N, origin };
}

export function compute(p: { rho: number; theta: number; phi: number; conv?: Convention }): CameraModel {
  const conv = p.conv ?? 'course';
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
    conv, S: scaling(1, 1, -1), Y: zUpToYUp(), View: viewMatrix(C, conv),
  };
}
