/**
 * One point through the whole pipeline (issue 22, the "synthèse"): object (OCS) → world (WCS) →
 * camera (CCS) → projection (clip) → division by w (NDC) → viewport (pixels), under three
 * conventions, so a student sees which factor changes from the course's matrices to OpenGL's
 * and WebGPU's, and that the point lands on the same pixel under each.
 *
 * - `course`: the slides'. The world is z-up; C = [M_u][R_u][R_z][T] (camera.ts) looks along +N
 *   (a point in front has z_c > 0, left-handed rows U, V, N); M_P for d (projection.ts) sends P to
 *   the plane z = d, P_d = (d·x/z, d·y/z, d). The screen is a window on that plane, of half-height
 *   h = d·tan(fovy/2) and half-width aspect·h; the course has no depth range, so near and far are
 *   tested on z_c itself.
 * - `opengl` (three.js, OpenGL, gl-matrix): the world is y-up, by the annex's `xyz_to_zxy`
 *   (x, y, z) → (y, z, x) (`zUpToYUp`); the camera looks down −z: view = S·C·Y⁻¹ with
 *   S = diag(1, 1, −1, 1) (camera.ts `openGLView`); the projection is `gluPerspective`'s (fovy,
 *   aspect, near, far), NDC z in [−1, 1].
 * - `webgpu` (also Direct3D, Vulkan, Metal): as opengl, but NDC z in [0, 1]: the projection is
 *   D·P_gl with D the depth remap z' = (z + w)/2 (`depthRemap`).
 * The viewport is the same for all: NDC → pixels, x to the right, y DOWN as screens count:
 * p_x = (x + 1)/2·W, p_y = (1 − y)/2·H (pixel centres at half-integers).
 *
 * Traps, written where they bite:
 * - gl-matrix's and three.js's matrices are column-major like ours; "transposed next to
 *   three.js" comes from reading the stored array as rows (row-vector code, P·M, reads Mᵀ).
 * - The y flip is in the viewport, not in the projection: NDC y is up, pixel y is down.
 * - A point behind the camera has w < 0: dividing by w flips it into the picture. The clip test
 *   is made on the homogeneous point, before the division, as the GPU does.
 *
 * Storage: Mat4 column-major, column vectors (types.ts). Angles in radians. Pure.
 */
import { multiply, transformHomogeneous } from './mat4';
import { openGLView } from './camera';
import { perspective } from './projection';
import type { Mat4, Vec3, Vec4 } from './types';

export type Convention = 'course' | 'opengl' | 'webgpu';
export const CONVENTIONS: readonly Convention[] = ['course', 'opengl', 'webgpu'];

/** The view volume a projection keeps: vertical field of view, aspect (width / height), near and far distances. */
export interface Frustum {
  /** Vertical field of view (radians, 0 < fovy < π). */
  readonly fovy: number;
  /** Width / height of the picture (> 0). */
  readonly aspect: number;
  /** Distances to the near and far planes along the viewing direction (0 < near < far). */
  readonly near: number;
  readonly far: number;
}

const mat = (rows: readonly (readonly number[])[]): Mat4 => {
  const m = new Float64Array(16);
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) m[c * 4 + r] = rows[r]![c]!;
  return m;
};

/**
 * The annex's change of world, "OpenGL WCS point conversion" (`xyz_to_zxy`): the course's z-up
 * point (x, y, z) written in OpenGL's y-up world as (y, z, x). A rotation (a cyclic permutation,
 * det +1): the course's k becomes OpenGL's up (0, 1, 0).
 * @returns Y with Y·(x, y, z, 1) = (y, z, x, 1)
 */
export function zUpToYUp(): Mat4 {
  return mat([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]]);
}

/**
 * The view matrix of a convention for the course's camera matrix C (camera.ts): C itself for
 * `course`; S·C·Y⁻¹ for `opengl` and `webgpu` (the world turned y-up by `zUpToYUp`, then the
 * depth axis negated: three.js's camera looks down −z). Equal to gl-matrix's
 * `lookAt(Y·eye, Y·target, (0, 1, 0))` for C built by the look-at slide.
 * @param c the course's camera matrix (WCS → CCS, rows U, V, N)
 * @param convention whose view matrix
 */
export function viewMatrix(c: Mat4, convention: Convention): Mat4 {
  if (convention === 'course') return Float64Array.from(c);
  // Y⁻¹ = Yᵀ: (y, z, x) back to (x, y, z)
  const yInverse = mat([[0, 0, 1, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]);
  return multiply(openGLView(c), yInverse);
}

/**
 * OpenGL's perspective (`gluPerspective`, gl-matrix `mat4.perspective`, three.js
 * `Matrix4.makePerspective`): the frustum to the cube [−1, 1]³, camera looking down −z.
 *   [f/a 0 0 0; 0 f 0 0; 0 0 (n+f)/(n−f) 2nf/(n−f); 0 0 −1 0], f = 1/tan(fovy/2)
 * Beyond the slides (which use M_P for d).
 * @returns a new Mat4
 * @throws on a frustum that is not one (fovy outside (0, π), aspect ≤ 0, not 0 < near < far)
 */
export function perspectiveGL(f: Frustum): Mat4 {
  checkFrustum(f);
  const t = 1 / Math.tan(f.fovy / 2);
  const nf = 1 / (f.near - f.far);
  return mat([[t / f.aspect, 0, 0, 0], [0, t, 0, 0], [0, 0, (f.near + f.far) * nf, 2 * f.near * f.far * nf], [0, 0, -1, 0]]);
}

/**
 * The depth remap from OpenGL's NDC z in [−1, 1] to WebGPU's [0, 1]: z' = (z + w)/2, w' = w.
 *   D = [1 0 0 0; 0 1 0 0; 0 0 ½ ½; 0 0 0 1]
 * Beyond the slides.
 */
export function depthRemap(): Mat4 {
  return mat([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0.5, 0.5], [0, 0, 0, 1]]);
}

/**
 * WebGPU's perspective (gl-matrix `mat4.perspectiveZO`): D·perspectiveGL, NDC z in [0, 1].
 *   [f/a 0 0 0; 0 f 0 0; 0 0 far/(n−f) nf/(n−f); 0 0 −1 0]
 * Beyond the slides.
 * @throws as `perspectiveGL`
 */
export function perspectiveZO(f: Frustum): Mat4 {
  return multiply(depthRemap(), perspectiveGL(f));
}

/**
 * The projection matrix of a convention: the slide's M_P for d (`course`), `perspectiveGL`
 * (`opengl`), `perspectiveZO` (`webgpu`).
 * @param d the course's image plane distance (used by `course` only)
 * @throws as `perspectiveGL`, or for `course` when d is 0 or not finite
 */
export function projectionMatrix(convention: Convention, d: number, f: Frustum): Mat4 {
  checkFrustum(f);
  if (convention === 'course') {
    const mp = perspective(d);
    if (!mp) throw new Error(`the course's M_P needs a finite d ≠ 0, got ${d}`);
    return mp;
  }
  return convention === 'opengl' ? perspectiveGL(f) : perspectiveZO(f);
}

/**
 * The viewport: NDC (x, y) in [−1, 1]² to pixels of a W × H picture, y down as screens count:
 *   [W/2 0 0 W/2; 0 −H/2 0 H/2; 0 0 1 0; 0 0 0 1]   (z kept as it is)
 * For `course`, whose P_d lies on the plane z = d, the window of half-height h = d·tan(fovy/2)
 * and half-width aspect·h is first brought to [−1, 1]² (diag(1/(aspect·h), 1/h, 1, 1)).
 * @param width W in pixels (> 0)
 * @param height H in pixels (> 0)
 */
export function viewportMatrix(width: number, height: number, convention: Convention = 'opengl', d = 1, f?: Frustum): Mat4 {
  if (!(width > 0) || !(height > 0) || !Number.isFinite(width) || !Number.isFinite(height)) throw new Error(`a viewport needs W, H > 0, got ${width} × ${height}`);
  const v = mat([[width / 2, 0, 0, width / 2], [0, -height / 2, 0, height / 2], [0, 0, 1, 0], [0, 0, 0, 1]]);
  if (convention !== 'course') return v;
  if (!f) throw new Error("the course's viewport needs the frustum (its window on the plane z = d)");
  const h = Math.abs(d) * Math.tan(f.fovy / 2);
  return multiply(v, mat([[1 / (f.aspect * h), 0, 0, 0], [0, 1 / h, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]));
}

/** Where a point stands against the view volume, tested on the homogeneous point before the division (as the GPU clips). */
export type ClipSide = 'inside' | 'behind' | 'left' | 'right' | 'below' | 'above' | 'near' | 'far';

/** Every stage of one point: the matrices of the convention and the point in each frame. */
export interface PipelineStages {
  readonly convention: Convention;
  /** OCS → the convention's world (the object's placement; for opengl/webgpu then Y, the world y-up). */
  readonly Mobj: Mat4;
  /** World → camera: the convention's view matrix. */
  readonly C: Mat4;
  readonly MP: Mat4;
  /** NDC (or, for course, P_d) → pixels. */
  readonly viewport: Mat4;
  readonly P_ocs: Vec4;
  readonly P_wcs: Vec4;
  readonly P_ccs: Vec4;
  /** MP·P_ccs, the homogeneous point before the division. */
  readonly P_clip: Vec4;
  /** P_clip / w (course: P_d on the plane z = d), or null when w = 0. */
  readonly P_ndc: Vec3 | null;
  /** The pixel (x right, y down, from the picture's top-left corner), or null when w = 0. */
  readonly P_px: readonly [number, number] | null;
  /** Inside the view volume, or the first side it leaves by (in ClipSide's order). */
  readonly clip: ClipSide;
}

export interface PipelineInput {
  /** P as the object stores it (OCS). */
  readonly point: Vec3;
  /** The object's placement in the course's z-up world (OCS → WCS), e.g. a chain's product. */
  readonly object: Mat4;
  /** The course's camera matrix C (WCS → CCS), camera.ts. */
  readonly camera: Mat4;
  /** The course's image plane distance for M_P (> 0). */
  readonly d: number;
  readonly frustum: Frustum;
  readonly width: number;
  readonly height: number;
}

/**
 * One point through every stage under a convention.
 * @param input the point, the object's placement, the course's camera, d, the frustum and the picture's size
 * @param convention whose matrices
 * @throws on a frustum or viewport that is not one, or d ≤ 0 or not finite
 */
export function pipeline(input: PipelineInput, convention: Convention): PipelineStages {
  const { frustum: f, d } = input;
  if (!(d > 0) || !Number.isFinite(d)) throw new Error(`d must be finite and > 0, got ${d}`);
  const world = convention === 'course' ? Float64Array.from(input.object) : multiply(zUpToYUp(), input.object);
  const C = viewMatrix(input.camera, convention);
  const MP = projectionMatrix(convention, d, f);
  const viewport = viewportMatrix(input.width, input.height, convention, d, f);
  const P_ocs: Vec4 = [input.point[0], input.point[1], input.point[2], 1];
  const P_wcs = transformHomogeneous(world, P_ocs);
  const P_ccs = transformHomogeneous(C, P_wcs);
  const P_clip = transformHomogeneous(MP, P_ccs);
  const w = P_clip[3];
  const P_ndc: Vec3 | null = w === 0 ? null : [P_clip[0] / w, P_clip[1] / w, P_clip[2] / w];
  const px = P_ndc ? transformHomogeneous(viewport, [P_ndc[0], P_ndc[1], P_ndc[2], 1]) : null;
  return {
    convention, Mobj: world, C, MP, viewport, P_ocs, P_wcs, P_ccs, P_clip, P_ndc,
    P_px: px ? [px[0], px[1]] : null,
    clip: clipSide(convention, P_ccs, P_clip, d, f),
  };
}

/**
 * The clip test. opengl: −w ≤ x, y, z ≤ w; webgpu: −w ≤ x, y ≤ w and 0 ≤ z ≤ w; both need w > 0
 * (in front of the camera). course: z_c > 0, then the window (|x| ≤ aspect·h·w, |y| ≤ h·w with
 * w = z_c/d: the same pyramid) and near ≤ z_c ≤ far. The three agree on every point (a test).
 */
function clipSide(convention: Convention, ccs: Vec4, clip: Vec4, d: number, f: Frustum): ClipSide {
  const [x, y, z, w] = clip;
  if (convention === 'course') {
    const zc = ccs[2] / ccs[3];
    if (!(zc > 0)) return 'behind';
    const h = d * Math.tan(f.fovy / 2);
    if (x < -f.aspect * h * w) return 'left';
    if (x > f.aspect * h * w) return 'right';
    if (y < -h * w) return 'below';
    if (y > h * w) return 'above';
    if (zc < f.near) return 'near';
    return zc > f.far ? 'far' : 'inside';
  }
  if (!(w > 0)) return 'behind';
  if (x < -w) return 'left';
  if (x > w) return 'right';
  if (y < -w) return 'below';
  if (y > w) return 'above';
  if (z < (convention === 'webgpu' ? 0 : -w)) return 'near';
  return z > w ? 'far' : 'inside';
}

function checkFrustum(f: Frustum): void {
  const ok = f.fovy > 0 && f.fovy < Math.PI && f.aspect > 0 && Number.isFinite(f.aspect) && f.near > 0 && f.far > f.near && Number.isFinite(f.far);
  if (!ok) throw new Error(`not a frustum: fovy ${f.fovy}, aspect ${f.aspect}, near ${f.near}, far ${f.far}`);
}
