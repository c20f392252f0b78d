/**
 * The projection lesson (slides "Projections" to "Projections sur trois axes"): a probe point
 * P_o projected from the centre O onto the plane z = d (Thalès, x_d = d·x_0/z), the matrix M_P,
 * the homogeneous w and the divide step by step; then the three-axis matrix with d_x, d_y, d_z
 * (∞ allowed) applied to a grid of cubes, with its one, two or three vanishing points.
 *
 * The distances d_x, d_y, d_z are choices whose URL values are numbers or `inf` (`dx=inf`): the
 * kit's numeric parameters are finite, and a choice keeps the URL readable.
 */
import { GRID } from './grid';
import { parallel, perspective, perspective3, projectSteps, vanishingPoint } from '../../src/math/projection';
import { cross, dot, normalize, scale, sub } from '../../src/math/vec3';
import type { Mat4, Vec3, Vec4 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, length, vec3 } from '../../src/kit/params';
import { formatNumber } from '../../src/kit/format';
import formulas from './formulas.ts?tex';

/** The values offered for d_x, d_y, d_z; `inf` is ∞ (no vanishing point on that axis). */
export const DISTANCES = ['1', '2', '4', 'inf'] as const;
export type Distance = (typeof DISTANCES)[number];

/** A distance choice as a number: `inf` is Infinity. */
export const distanceValue = (d: Distance): number => (d === 'inf' ? Infinity : Number(d));

// The grid of cubes lives in grid.ts: the scene (in a worker) uses it without this file's text.
export { GRID, GRID_LINES, type GridSegment } from './grid';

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
}

const distanceOptions = DISTANCES.map((v) => ({ value: v, label: { fr: v === 'inf' ? '∞' : v, en: v === 'inf' ? '∞' : v } }));
function distance<N extends string>(name: N, axis: string, def: Distance) {
  return choice(name, { fr: `d${axis} (point de fuite sur ${axis})`, en: `d${axis} (vanishing point on ${axis})` }, { options: distanceOptions, default: def });
}

export const params = [
  choice('mode', { fr: 'Type de projection', en: 'Type of projection' }, {
    options: [
      { value: 'perspective', label: { fr: 'perspective', en: 'perspective' } },
      { value: 'parallel', label: { fr: 'parallèle', en: 'parallel' } },
    ],
    default: 'perspective',
  }),
  length('d', { fr: 'd (distance au plan de projection)', en: 'd (distance to the projection plane)' }, { min: 0.5, max: 6, step: 0.1, default: 3 }),
  vec3('p', { fr: 'Point Pₒ (x₀, y₀, z)', en: 'Point Pₒ (x₀, y₀, z)' }, { min: [-4, -4, -3], max: [4, 4, 8], step: 0.1, default: [2, 1.5, 5] }),
  distance('dx', 'x', 'inf'),
  distance('dy', 'y', 'inf'),
  distance('dz', 'z', '2'),
] as const;

type Params = { mode: Mode; d: number; p: Vec3; dx: Distance; dy: Distance; dz: Distance };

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

export function compute(p: Params): ProjectionModel {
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
  return {
    mode: p.mode, d: p.d, MP, Mpar, M, Po, Ph, w: Ph[3], Pd,
    foot: [0, 0, p.p[2]],
    Q: [0, 0, p.mode === 'perspective' ? p.d : 0],
    distances, MP3, pictureMatrix, F, picture,
    degenerate: Pd === null ? 'w-zero' : picture === null ? 'all-infinite' : null,
    behind: p.mode === 'perspective' && p.p[2] < 0,
  };
}

const same = (a: Mat4, b: Mat4) => a.every((x, k) => Math.abs(x - b[k]!) < 1e-12);
const near = (a: readonly number[] | null, b: readonly number[], eps = 1e-9) => a !== null && a.every((x, k) => Math.abs(x - b[k]!) < eps);

export default defineLesson({
  slug: 'projection',
  params,
  steps: [{ id: 'types' }, { id: 'thales' }, { id: 'axis' }, { id: 'matrix' }, { id: 'divide' }, { id: 'three' }, { id: 'vanishing' }],
  compute,
  status: (m) =>
    m.degenerate ? { kind: 'degenerate', slot: m.degenerate } : m.behind ? { kind: 'info', slot: 'behind' } : null,
  statusSlots: ['w-zero', 'all-infinite', 'behind'],
  // the words of the xOz figure under the view (diagram.ts)
  partSlots: ['diagram-perspective', 'diagram-parallel', 'diagram-title'],
  panels: [
    { name: 'Mpar', kind: 'matrix', value: (m) => m.Mpar, formula: 'Mpar', steps: [0] },
    { name: 'MP', kind: 'matrix', value: (m) => m.MP, formula: 'MP', steps: [3], code: true },
    { name: 'Po', kind: 'vector', value: (m) => m.Po, formula: 'Po', steps: [1] },
    { name: 'Ph', kind: 'vector', value: (m) => m.Ph, formula: 'Ph', steps: [3] },
    // w, P_h's last entry, and the divide by it: the step after the matrix's
    { name: 'w', kind: 'scalar', value: (m) => m.w, formula: 'w', steps: [4] },
    { name: 'Pd', kind: 'vector', value: (m) => m.Pd, formula: 'Pd', steps: [2, 4] },
    { name: 'MP3', kind: 'matrix', value: (m) => m.MP3, formula: 'MP3', steps: [5], code: true },
    { name: 'Fx', kind: 'vector', value: (m) => m.F[0], formula: 'Fx', steps: [6] },
    { name: 'Fy', kind: 'vector', value: (m) => m.F[1], formula: 'Fy', steps: [6] },
    { name: 'Fz', kind: 'vector', value: (m) => m.F[2], formula: 'Fz', steps: [6] },
  ],
  formulas,
  prose: ['types', 'thales', 'matrix', 'three-axes', 'infinity'],
  exercises: [
    {
      id: 'image',
      kind: 'state',
      // d = 2, z = 4: x_d = 2·x_0/4 = 1 and y_d = −0.5 give x_0 = 2, y_0 = −1
      check: (p, m) => p.mode === 'perspective' && p.p[2] === 4 && near(m.Pd, [1, -0.5, 2]),
    },
    { id: 'w', kind: 'choice', options: ['one', 'z', 'z-over-d', 'd-over-z'], answer: 'z-over-d' },
    {
      id: 'two-points',
      kind: 'state',
      // vanishing points on x and y only: d_x, d_y finite, d_z = ∞, in perspective
      check: (p, m) => p.mode === 'perspective' && m.F[0] !== null && m.F[1] !== null && m.F[2] === null,
    },
    {
      id: 'same-matrix',
      kind: 'state',
      // M_P(∞, ∞, d_z) is M_P(d) exactly when d = d_z
      check: (_p, m) => same(m.MP3, m.MP),
    },
  ],
  live: (m, _p, lang) => ({
    xd: m.Pd ? formatNumber(m.Pd[0], 2, lang) : '—',
    yd: m.Pd ? formatNumber(m.Pd[1], 2, lang) : '—',
    w: formatNumber(m.w, 2, lang),
    count: String(m.F.filter((f) => f !== null).length),
  }),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : à gauche (ou en haut), le centre O, le plan z = d, le point Pₒ, son image Pd et les triangles semblables de Thalès, avec la grille de cubes et son image ; à droite (ou en bas), l’image de la grille sur le plan de projection, avec ses points de fuite.',
    en: '3D view: on the left (or at the top), the centre O, the plane z = d, the point Pₒ, its image Pd and the similar triangles of Thales, with the grid of cubes and its image; on the right (or at the bottom), the picture of the grid on the projection plane, with its vanishing points.',
  },
});
