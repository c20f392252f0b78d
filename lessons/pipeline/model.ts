/**
 * The pipeline lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): one point
 * P of an object followed OCS → WCS → CCS → clip → NDC → pixels (src/math/pipeline.ts) under the
 * chosen convention, and under the other two beside it (the same pixel, a test). Pure; angles in
 * degrees in the parameters, radians from here on.
 */
import { pipeline, CONVENTIONS, zUpToYUp, depthRemap, viewportMatrix, type ClipSide, type Convention, type Frustum, type PipelineStages } from '../../src/math/pipeline';
import { cameraFactors, cameraMatrix, cameraPosition } from '../../src/math/camera';
import { invert, transformPoint } from '../../src/math/mat4';
import type { Mat4, Vec3 } from '../../src/math/types';
import { radians, type ChainStep } from '../../src/kit/params';
import { chainMatrix } from '../../src/kit/chain-matrix';

export type { ClipSide, Convention } from '../../src/math/pipeline';
export { CONVENTIONS } from '../../src/math/pipeline';

export interface PipelineParams {
  /** P as the object stores it (OCS). */
  readonly P: readonly [number, number, number];
  /** The object's placement, a chain M1 … Mn (M1 acts first). */
  readonly chain: readonly ChainStep[];
  readonly rho: number;
  /** Degrees. */
  readonly theta: number;
  /** Degrees. */
  readonly phi: number;
  /** The course's image plane distance (M_P for d). */
  readonly d: number;
  /** Vertical field of view, degrees. */
  readonly fovy: number;
  readonly near: number;
  readonly far: number;
  /** The picture's size in pixels. */
  readonly W: number;
  readonly H: number;
  readonly conv: Convention;
}

/** What keeps the pipeline from being computed: near not in front of far. */
export type PipelineProblem = 'near-far';

export interface PipelineModel {
  readonly conv: Convention;
  /** Every stage under the chosen convention (null when the frustum is not one). */
  readonly stages: PipelineStages | null;
  /** The same point under each convention, for the switchboard (null as `stages`). */
  readonly byConvention: Readonly<Record<Convention, PipelineStages>> | null;
  /** The largest gap between the three conventions' pixels, in pixels: rounding only. */
  readonly pixelGap: number | null;
  /** The object's placement in the course's z-up world (what the 3D view draws). */
  readonly object: Mat4;
  /** The course's camera matrix C (WCS → CCS, rows U, V, N). */
  readonly camera: Mat4;
  /** The course's last camera factor, M_u = diag(−1, 1, 1, 1) (camera.ts). */
  readonly Mu: Mat4;
  /** three.js's depth flip S = diag(1, 1, −1, 1): its camera looks down −z. */
  readonly S: Mat4;
  /** The annex's z-up → y-up swap (x, y, z) → (y, z, x). */
  readonly Y: Mat4;
  /** WebGPU's depth remap z' = (z + w)/2. */
  readonly D: Mat4;
  /** NDC to pixels, [V] (the same under every convention; y down). */
  readonly V: Mat4;
  /**
   * The course's window on z = d brought to [−1, 1]²: diag(1/(a·h), 1/h, 1, 1), h = d·tan(f_y/2)
   * (null under opengl and webgpu, whose NDC are already there). stages.viewport = V·Wd for the course.
   */
  readonly Wd: Mat4 | null;
  readonly cameraPosition: Vec3;
  readonly frustum: Frustum;
  readonly d: number;
  readonly width: number;
  readonly height: number;
  /** P in the course's world (what the view marks). */
  readonly pointWorld: Vec3;
  /** Where the ray from P to the camera's centre crosses the course's image plane z_c = d, in the world (null when P is not in front). */
  readonly onImagePlane: Vec3 | null;
  /** Inside the view volume, or the side P leaves it by (null as `stages`). */
  readonly clip: ClipSide | null;
  readonly problem: PipelineProblem | null;
}

const diag = (a: number, b: number, c: number, e: number): Mat4 => Float64Array.from([a, 0, 0, 0, 0, b, 0, 0, 0, 0, c, 0, 0, 0, 0, e]);

const windowOf = (d: number, f: Frustum): Mat4 => {
  const h = d * Math.tan(f.fovy / 2);
  return diag(1 / (f.aspect * h), 1 / h, 1, 1);
};

export function compute(p: PipelineParams): PipelineModel {
  const theta = radians(p.theta), phi = radians(p.phi);
  const object = chainMatrix(p.chain);
  const camera = cameraMatrix(p.rho, theta, phi);
  const position = cameraPosition(p.rho, theta, phi);
  const frustum: Frustum = { fovy: radians(p.fovy), aspect: p.W / p.H, near: p.near, far: p.far };
  const point: Vec3 = [p.P[0], p.P[1], p.P[2]];
  const pointWorld = transformPoint(object, point) ?? point;
  const problem: PipelineProblem | null = p.near < p.far ? null : 'near-far';
  let byConvention: Record<Convention, PipelineStages> | null = null;
  if (!problem) {
    const input = { point, object, camera, d: p.d, frustum, width: p.W, height: p.H };
    byConvention = { course: pipeline(input, 'course'), opengl: pipeline(input, 'opengl'), webgpu: pipeline(input, 'webgpu') };
  }
  const stages = byConvention?.[p.conv] ?? null;
  let pixelGap: number | null = null;
  if (byConvention) {
    const px = CONVENTIONS.map((c) => byConvention![c].P_px);
    if (px.every((q) => q !== null)) pixelGap = Math.max(...px.map((q) => Math.hypot(q![0] - px[0]![0], q![1] - px[0]![1])));
  }
  // the course's P_d, back in the world: C⁻¹ · (d·x/z, d·y/z, d)
  const course = byConvention?.course;
  const Pd = course && course.P_ccs[2] > 0 ? course.P_ndc : null;
  const back = invert(camera);
  const onImagePlane = Pd && back ? transformPoint(back, Pd) : null;
  return {
    conv: p.conv, stages, byConvention, pixelGap, object, camera,
    Mu: cameraFactors(p.rho, theta, phi).Mu, S: diag(1, 1, -1, 1), Y: zUpToYUp(), D: depthRemap(),
    V: viewportMatrix(p.W, p.H),
    Wd: p.conv === 'course' ? windowOf(p.d, frustum) : null,
    cameraPosition: position, frustum, d: p.d, width: p.W, height: p.H,
    pointWorld, onImagePlane, clip: stages?.clip ?? null, problem,
  };
}
