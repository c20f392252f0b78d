/**
 * The look-at lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): the type
 * of what `compute` returns, the camera lesson's position for the same eye, and `compute`
 * itself, pure (it runs in Node).
 */
import { lookAtFrame, lookAtFrameFixed, lookAtMatrix } from '../../src/math/camera';
import { cartesianToSpherical, tripleProduct } from '../../src/math/coordinates';
import { frameMatrix } from '../../src/math/frames';
import { invert, multiply, scaling, transformPoint } from '../../src/math/mat4';
import { viewMatrix, zUpToYUp, type Convention } from '../../src/math/pipeline';
import { dot, normalize, sub } from '../../src/math/vec3';
import type { Mat4, Vec3 } from '../../src/math/types';
import { degrees } from '../../src/kit/params';

/** The spherical position that opens the camera lesson at the same place (its parameters' grid). */
export interface CameraLink {
  /** ρ, θ, φ of eye − target, in the camera lesson's units and steps (0.1; 1°; 1°). */
  readonly rho: number;
  readonly theta: number;
  readonly phi: number;
  /** ρ had to be brought into the camera lesson's range [1, 20]. */
  readonly clamped: boolean;
  /** The target is not O: the camera lesson (which always aims at O) gets the eye relative to the target. */
  readonly relative: boolean;
  /** `rho=…&theta=…&phi=…` */
  readonly query: string;
}

export interface LookAtModel {
  eye: Vec3;
  target: Vec3;
  /** target − eye, the vector CO′ before it is normalised. */
  sight: Vec3;
  /** The viewing direction CO′/‖CO′‖; null when eye = target. */
  N: Vec3 | null;
  /** The slide's U = N∧k/‖N∧k‖; null when N ∥ k (or N is undefined). */
  U: Vec3 | null;
  /** The slide's V = N∧U/‖N∧U‖ (points down). */
  V: Vec3 | null;
  /** (U ∧ V)·N of the slide's frame: +1, right-handed (direct). */
  handedness: number | null;
  /** The fix V = U∧N (points up), as in the camera lesson's closed form. */
  Vfix: Vec3 | null;
  /** (U ∧ Vfix)·N: −1, left-handed (indirect), like the camera lesson's frame. */
  handednessFix: number | null;
  /** The slide's frame as a camera matrix: rows U, V, N, translation −R·C (frameMatrix). */
  Cslide: Mat4 | null;
  /** lookAtMatrix(eye, target): rows U, Vfix, N; the camera lesson's convention. */
  C: Mat4 | null;
  /**
   * C⁻¹·Cslide: the world motion that the slide's frame adds to the fixed camera (Cslide = C·W).
   * It is the mirror in the plane through C spanned by U and N, so the slide's picture is the
   * fixed camera's picture of the mirrored world: upside down.
   */
  mirror: Mat4 | null;
  /** 'same-point': eye = target, no N; 'down'/'up': N ∥ k, U undefined; null otherwise. */
  degenerate: 'same-point' | 'down' | 'up' | null;
  /** The camera lesson's ρ, θ, φ for the same position of the eye relative to the target. */
  camera: CameraLink;
  /**
   * The slide "Calcul du plan de caméra (U, V)": this page is its case 2 (N chosen, towards O′);
   * case 1 from the same eye looks at O instead, N = CO/‖CO‖ (null when C = O).
   */
  defaultN: Vec3 | null;
  /** The angle between the chosen N and the default one, in degrees (null when either is undefined). */
  angleToDefault: number | null;
  /** The convention the page compares with (`conv`): the slides' by default. */
  conv: Convention;
  /** diag(1, 1, −1, 1): OpenGL's and WebGPU's camera looks down −z, the course's along +N. */
  S: Mat4;
  /** The annex's z-up → y-up swap `xyz_to_zxy`, (x, y, z) → (y, z, x) (pipeline.ts `zUpToYUp`). */
  Y: Mat4;
  /** The eye and the aimed point in the y-up world, Y·C and Y·O′: what gl-matrix's lookAt is given. */
  eyeGL: Vec3;
  targetGL: Vec3;
  /** The convention's view matrix (C for the course; S·C·Y⁻¹ for opengl and webgpu); null with C. */
  View: Mat4 | null;
}

/** The camera lesson's parameter ranges (lessons/camera/lesson.ts): ρ ∈ [1, 20] step 0.1, θ ∈ [−180, 180], φ ∈ [0, 180], steps 1°. */
const CAMERA_RHO = { min: 1, max: 20 };

/** ρ, θ, φ of eye − target on the camera lesson's grid, and its query. */
export function cameraLink(eye: Vec3, target: Vec3): CameraLink {
  const s = cartesianToSpherical(sub(eye, target));
  const rawRho = Math.round(s.rho * 10) / 10;
  const rho = Math.min(CAMERA_RHO.max, Math.max(CAMERA_RHO.min, rawRho));
  const theta = Math.round(degrees(s.theta)) + 0;
  const phi = Math.round(degrees(s.phi)) + 0;
  const relative = target.some((x) => x !== 0);
  return { rho, theta, phi, clamped: rho !== rawRho, relative, query: `rho=${rho}&theta=${theta}&phi=${phi}` };
}

export function compute(p: { eye: Vec3; target: Vec3; conv?: Convention }): LookAtModel {
  const { eye, target } = p;
  const conv = p.conv ?? 'course';
  const Y = zUpToYUp();
  const sight = sub(target, eye);
  const slide = lookAtFrame(sight);
  const fixed = lookAtFrameFixed(sight);
  const C = lookAtMatrix(eye, target);
  // the same normalisation lookAtFrame applies; defined even when U is not (N ∥ k)
  const N = normalize(sight);
  const Cslide = slide ? frameMatrix(slide.U, slide.V, slide.N, eye) : null;
  const Cinv = C ? invert(C) : null;
  let degenerate: LookAtModel['degenerate'] = null;
  if (N === null) degenerate = 'same-point';
  else if (slide === null) degenerate = N[2] < 0 ? 'down' : 'up';
  const defaultN = normalize(sub([0, 0, 0], eye));
  const angleToDefault = N && defaultN ? (Math.acos(Math.min(1, Math.max(-1, dot(N, defaultN)))) * 180) / Math.PI : null;
  return {
    eye, target, sight, N,
    U: slide?.U ?? null,
    V: slide?.V ?? null,
    handedness: slide ? tripleProduct(slide.U, slide.V, slide.N) : null,
    Vfix: fixed?.V ?? null,
    handednessFix: fixed ? tripleProduct(fixed.U, fixed.V, fixed.N) : null,
    Cslide, C,
    mirror: Cinv && Cslide ? multiply(Cinv, Cslide) : null,
    degenerate,
    camera: cameraLink(eye, target),
    defaultN, angleToDefault,
    conv, S: scaling(1, 1, -1), Y,
    // Y is a rotation: never a w = 0
    eyeGL: transformPoint(Y, eye)!, targetGL: transformPoint(Y, target)!,
    View: C && viewMatrix(C, conv),
  };
}
