/**
 * The projection lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): the
 * distances d_x, d_y, d_z, what `compute` reads and returns, the picture plane, and `compute`
 * itself, pure (it runs in Node), on the grid of cubes of grid.ts.
 */
import { parallel, perspective, perspective3, projectSteps, vanishingPoint } from '../../src/math/projection';
import { cross, dot, normalize, scale, sub } from '../../src/math/vec3';
import { depthRemap, perspectiveGL, perspectiveZO, type Convention, type Frustum } from '../../src/math/pipeline';
import { scaling, transformHomogeneous } from '../../src/math/mat4';
import type { Mat4, Vec3, Vec4 } from '../../src/math/types';
import { GRID } from './grid';

/** Half the side of the square drawn on the plane z = d (scene.ts): the window the conventions' frustum goes through. */
export const PLANE_HALF = 3;
/**
 * The far distance of the conventions' frustum (beyond the slides, which have none): past the
 * probe's largest z (8), so that far never cuts it.
 */
export const FAR = 10;

/**
 * The frustum that matches the lesson's picture, for the conventions (beyond the slides): the
 * pyramid from O through the square drawn on z = d, cut at near = d (the plane itself) and FAR:
 * fovy = 2·atan(PLANE_HALF/d), aspect 1. Then NDC x, y = P_d's (x_d, y_d) / PLANE_HALF.
 */
export function lessonFrustum(d: number): Frustum {
  return { fovy: 2 * Math.atan(PLANE_HALF / d), aspect: 1, near: d, far: FAR };
}

/** The values offered for d_x, d_y, d_z; `inf` is ∞ (no vanishing point on that axis). */
export const DISTANCES = ['1', '2', '4', 'inf'] as const;
export type Distance = (typeof DISTANCES)[number];

/** A distance choice as a number: `inf` is Infinity. */
export const distanceValue = (d: Distance): number => (d === 'inf' ? Infinity : Number(d));

/** The picture plane of a projection: its points X satisfy n·X = 1 (perspective) or z = 0 (parallel). */
export interface PicturePlane {
  /** The unit normal, pointing away from the centre O. */
  readonly normal: Vec3;
  /** The foot of the perpendicular from O (the principal point); the origin of the picture coordinates. */
  readonly centre: Vec3;
  /** The picture's right and up directions, in the plane; (e1, e2, normal) is direct. */
  readonly e1: Vec3;
  readonly e2: Vec3;
}

export interface VanishingPoint {
  readonly axis: 0 | 1 | 2;
  /** In space: on the picture plane, e.g. (d_x, 0, 0). */
  readonly point: Vec3;
  /** In the picture's coordinates (along e1, e2). */
  readonly uv: readonly [number, number];
}

/** The cube grid through the picture matrix. */
export interface Picture {
  readonly plane: PicturePlane;
  /** Each grid segment's image in space (on the plane) and in picture coordinates [u1, v1, u2, v2]. */
  readonly segments: readonly { axis: 0 | 1 | 2; from: Vec3; to: Vec3; uv: readonly [number, number, number, number] }[];
  /** One per axis that has one. */
  readonly vanishing: readonly VanishingPoint[];
}

export type Mode = 'perspective' | 'parallel';

export interface ProjectionModel {
  mode: Mode;
  d: number;
  /** The slide's M_P for this d. */
  MP: Mat4;
  /** The parallel projection onto z = 0 along k. */
  Mpar: Mat4;
  /** The one-axis matrix the probe goes through: M_P (perspective) or Mpar (parallel). */
  M: Mat4;
  /** The probe P_o = (x_0, y_0, z, 1) in homogeneous coordinates. */
  Po: Vec4;
  /** M·P_o = (x', y', z', w), before the divide. */
  Ph: Vec4;
  w: number;
  /** (x'/w, y'/w, z'/w): the image P_d; null when w = 0. */
  Pd: Vec3 | null;
  /** Thalès: P the foot of P_o on the axis (0, 0, z), Q the foot of P_d (0, 0, d). */
  foot: Vec3;
  Q: Vec3;
  /** The three distances as numbers (Infinity for ∞). */
  distances: Vec3;
  /** The three-axis M_P (never null: the choices are non-zero). */
  MP3: Mat4;
  /** The matrix the cube grid goes through: MP3 (perspective) or Mpar (parallel). */
  pictureMatrix: Mat4;
  /** The vanishing points of the lines along i, j, k under the picture matrix (null: none). */
  F: readonly [Vec3 | null, Vec3 | null, Vec3 | null];
  /** The projected grid; null when every point goes to infinity (perspective with d_x = d_y = d_z = ∞). */
  picture: Picture | null;
  /** What the page must announce. */
  degenerate: 'w-zero' | 'all-infinite' | null;
  /** The probe is behind the centre (z < 0, perspective): its image is turned over through O. */
  behind: boolean;
  /** The convention the page compares M_P with (`conv`): the slides' by default. */
  conv: Convention;
  /** The frustum of `lessonFrustum(d)`: its fovy in radians, aspect 1, near d, far FAR. */
  frustum: Frustum;
  /** diag(1, 1, −1, 1): the lesson's frame (z forward, as the course's camera) to OpenGL's eye frame (looking down −z). */
  S: Mat4;
  /** OpenGL's perspective for the frustum (pipeline.ts `perspectiveGL`): NDC z in [−1, 1]. */
  MPgl: Mat4;
  /** The depth remap z′ = (z + w)/2 (`depthRemap`). */
  D: Mat4;
  /** WebGPU's perspective D·MPgl (`perspectiveZO`): NDC z in [0, 1]. */
  MPzo: Mat4;
  /** The probe in clip coordinates under the convention: MPgl·S·P_o (opengl, and the course's hidden panels) or MPzo·S·P_o (webgpu). */
  Pclip: Vec4;
  /** Pclip / w, the probe's NDC; null when w = 0 (the probe in the centre's plane z = 0). */
  Pndc: Vec3 | null;
}

/** What `compute` reads. */
export type ProjectionParams = { mode: Mode; d: number; p: Vec3; dx: Distance; dy: Distance; dz: Distance; conv?: Convention };

const AXES: readonly Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/** Row 4 of a projection matrix, (M41, M42, M43): the normal n of its picture plane n·X = 1. */
const lastRow = (m: Mat4): Vec3 => [m[3]!, m[7]!, m[11]!];

/**
 * The picture plane of M: z = 0 for the parallel projection; n·X = 1 with n = (M41, M42, M43)
 * for a perspective one (an image X/w has w = n·X, so n·(X/w) = 1). Its picture axes: e2 the
 * world's k seen in the plane (j when the plane is horizontal), e1 = e2 ∧ n, so that the plane
 * z = d gets e1 = i, e2 = j and picture coordinates (x_d, y_d), as on the slide.
 */
export function picturePlane(m: Mat4, mode: Mode): PicturePlane | null {
  if (mode === 'parallel') return { normal: [0, 0, 1], centre: [0, 0, 0], e1: [1, 0, 0], e2: [0, 1, 0] };
  const n = lastRow(m);
  const normal = normalize(n);
  if (normal === null) return null;
  const inPlane = (a: Vec3) => sub(a, scale(normal, dot(a, normal)));
  const e2 = normalize(inPlane([0, 0, 1])) ?? normalize(inPlane([0, 1, 0]))!;
  return { normal, centre: scale(n, 1 / dot(n, n)), e1: cross(e2, normal), e2 };
}

/** Picture coordinates of a point X of the plane: ((X − c)·e1, (X − c)·e2). */
const toPicture = (plane: PicturePlane, x: Vec3): [number, number] => {
  const r = sub(x, plane.centre);
  return [dot(r, plane.e1), dot(r, plane.e2)];
};

/** The cube grid through m, onto its picture plane; null when the grid has no image. */
export function projectGrid(m: Mat4, mode: Mode): Picture | null {
  const plane = picturePlane(m, mode);
  if (plane === null) return null;
  const segments: Picture['segments'][number][] = [];
  for (const s of GRID) {
    const a = projectSteps(m, s.from).divided;
    const b = projectSteps(m, s.to).divided;
    if (a === null || b === null) return null;
    segments.push({ axis: s.axis, from: a, to: b, uv: [...toPicture(plane, a), ...toPicture(plane, b)] });
  }
  const vanishing: VanishingPoint[] = [];
  AXES.forEach((u, axis) => {
    const point = vanishingPoint(m, u);
    if (point) vanishing.push({ axis: axis as 0 | 1 | 2, point, uv: toPicture(plane, point) });
  });
  return { plane, segments, vanishing };
}

export function compute(p: ProjectionParams): ProjectionModel {
  const MP = perspective(p.d)!; // d ≥ 0.5: never null
  const Mpar = parallel();
  const M = p.mode === 'perspective' ? MP : Mpar;
  const Po: Vec4 = [p.p[0], p.p[1], p.p[2], 1];
  const { homogeneous: Ph, divided: Pd } = projectSteps(M, p.p);
  const distances: Vec3 = [distanceValue(p.dx), distanceValue(p.dy), distanceValue(p.dz)];
  const MP3 = perspective3(...distances)!; // the choices are never 0
  const pictureMatrix = p.mode === 'perspective' ? MP3 : Mpar;
  const F = AXES.map((u) => vanishingPoint(pictureMatrix, u)) as unknown as ProjectionModel['F'];
  const picture = projectGrid(pictureMatrix, p.mode);
  const conv = p.conv ?? 'course';
  const frustum = lessonFrustum(p.d);
  const S = scaling(1, 1, -1);
  const MPgl = perspectiveGL(frustum);
  const MPzo = perspectiveZO(frustum);
  const Pclip = transformHomogeneous(conv === 'webgpu' ? MPzo : MPgl, transformHomogeneous(S, Po));
  const wc = Pclip[3];
  return {
    mode: p.mode, d: p.d, MP, Mpar, M, Po, Ph, w: Ph[3], Pd,
    foot: [0, 0, p.p[2]],
    Q: [0, 0, p.mode === 'perspective' ? p.d : 0],
    distances, MP3, pictureMatrix, F, picture,
    degenerate: Pd === null ? 'w-zero' : picture === null ? 'all-infinite' : null,
    behind: p.mode === 'perspective' && p.p[2] < 0,
    conv, frustum, S, MPgl, D: depthRemap(), MPzo, Pclip,
    Pndc: wc === 0 ? null : [Pclip[0] / wc, Pclip[1] / wc, Pclip[2] / wc],
  };
}
