/**
 * The projection lesson (slides "Projections" to "Projections sur trois axes"): a probe point
 * P_o projected from the centre O onto the plane z = d (Thalès, x_d = d·x_0/z), the matrix M_P,
 * the homogeneous w and the divide step by step; then the three-axis matrix with d_x, d_y, d_z
 * (∞ allowed) applied to a grid of cubes, with its one, two or three vanishing points.
 *
 * The distances d_x, d_y, d_z are choices whose URL values are numbers or `inf` (`dx=inf`): the
 * kit's numeric parameters are finite, and a choice keeps the URL readable.
 */
import type { Mat4 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, length, vec3 } from '../../src/kit/params';
import { formatDegrees, formatNumber, formatVector } from '../../src/kit/format';
import { conventionParam, OTHER_CONVENTIONS } from '../../src/kit/convention';
import { compute, DISTANCES, type Distance } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';



export {
  compute, DISTANCES, distanceValue, FAR, lessonFrustum, picturePlane, PLANE_HALF, projectGrid,
  type Distance, type Mode, type Picture, type PicturePlane, type ProjectionModel, type ProjectionParams, type VanishingPoint,
} from './model';

// The grid of cubes lives in grid.ts: the scene (in a worker) uses it without this file's text.
export { GRID, GRID_LINES, type GridSegment } from './grid';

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
  conventionParam(),
] as const;

const same = (a: Mat4, b: Mat4) => a.every((x, k) => Math.abs(x - b[k]!) < 1e-12);
const near = (a: readonly number[] | null, b: readonly number[], eps = 1e-9) => a !== null && a.every((x, k) => Math.abs(x - b[k]!) < eps);

export default defineLesson({
  slug: import.meta.lessonSlug,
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
    // conv=opengl|webgpu (beyond the slides): OpenGL's and WebGPU's perspective beside M_P, and the probe's NDC beside P_d (groups below).
    // Presenting, S is shown with P_o (the way the centre looks), the perspectives with M_P, the depth remap with the NDC
    { name: 'MPgl', kind: 'matrix', value: (m) => m.MPgl, formula: 'MPgl', steps: [3], code: true },
    { name: 'D', kind: 'matrix', value: (m) => m.D, formula: 'D', steps: [4] },
    { name: 'MPzo', kind: 'matrix', value: (m) => m.MPzo, formula: 'MPzo', steps: [3], code: true },
    { name: 'Po', kind: 'vector', value: (m) => m.Po, formula: 'Po', steps: [1] },
    { name: 'S', kind: 'matrix', value: (m) => m.S, formula: 'S', steps: [1] },
    { name: 'Ph', kind: 'vector', value: (m) => m.Ph, formula: 'Ph', steps: [3] },
    { name: 'Pclip', kind: 'vector', value: (m) => m.Pclip, formula: 'Pclip', steps: [4] },
    // w, P_h's last entry, and the divide by it: the step after the matrix's
    { name: 'w', kind: 'scalar', value: (m) => m.w, formula: 'w', steps: [4] },
    { name: 'Pd', kind: 'vector', value: (m) => m.Pd, formula: 'Pd', steps: [2, 4] },
    { name: 'Pndc', kind: 'vector', value: (m) => m.Pndc, formula: 'Pndc', steps: [4] },
    { name: 'MP3', kind: 'matrix', value: (m) => m.MP3, formula: 'MP3', steps: [5], code: true },
    { name: 'Fx', kind: 'vector', value: (m) => m.F[0], formula: 'Fx', steps: [6] },
    { name: 'Fy', kind: 'vector', value: (m) => m.F[1], formula: 'Fy', steps: [6] },
    { name: 'Fz', kind: 'vector', value: (m) => m.F[2], formula: 'Fz', steps: [6] },
  ],
  // the conventions' matrices and their text are shown only when a convention other than the course's is chosen
  groups: {
    param: 'conv',
    // each convention's own perspective: OpenGL's, or WebGPU's D·P_GL with its factor D (MPzo's formula writes P_GL out)
    panels: { S: OTHER_CONVENTIONS, MPgl: ['opengl'], D: ['webgpu'], MPzo: ['webgpu'], Pclip: OTHER_CONVENTIONS, Pndc: OTHER_CONVENTIONS },
    prose: { conventions: OTHER_CONVENTIONS },
  },
  formulas,
  prose: ['types', 'thales', 'matrix', 'conventions', 'three-axes', 'infinity'],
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
    { id: 'mp-by-hand', kind: 'entry' },
    { id: 'pd-by-hand', kind: 'entry' },
    { id: 'mp3-by-hand', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    xd: m.Pd ? formatNumber(m.Pd[0], 2, lang) : '—',
    yd: m.Pd ? formatNumber(m.Pd[1], 2, lang) : '—',
    w: formatNumber(m.w, 2, lang),
    count: String(m.F.filter((f) => f !== null).length),
    fovy: formatDegrees((m.frustum.fovy * 180) / Math.PI, 2, lang),
    near: formatNumber(m.frustum.near, 2, lang),
    far: formatNumber(m.frustum.far, 2, lang),
    Pndc: formatVector(m.Pndc, 2, lang),
    Pd: formatVector(m.Pd, 2, lang),
  }),
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : à gauche (ou en haut), le centre O, le plan z = d, le point Pₒ, son image Pd et les triangles semblables de Thalès, avec la grille de cubes et son image ; à droite (ou en bas), l’image de la grille sur le plan de projection, avec ses points de fuite.',
    en: '3D view: on the left (or at the top), the centre O, the plane z = d, the point Pₒ, its image Pd and the similar triangles of Thales, with the grid of cubes and its image; on the right (or at the bottom), the picture of the grid on the projection plane, with its vanishing points.',
  },
  describeView,
});
