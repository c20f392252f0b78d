/**
 * The frames lesson (slides "Transformation de repères", "Repères usuels : WCS, OCS, CCS",
 * "Repère orthonormé"): an object frame (U, V, N, O) given by its world components, the matrix
 * [C] whose rows are U, V, N (the slide's c_ij) and whose last column is −R·O, a point P read in
 * the world (WCS), in the object frame (OCS) and in a camera frame (CCS, the camera lesson's
 * closed form). The axes may be anything: the page says what breaks when they are not
 * orthonormal.
 */
import type { Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, vec3 } from '../../src/kit/params';
import { formatList, formatNumber, formatVector } from '../../src/kit/format';
import { matchingPreset, PRESETS, type PresetName } from './presets';
import { compute, type FramesModel } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { compute, shapeOf, type FramesModel, type Shape } from './model';

const AXIS = { min: -2, max: 2, step: 0.01 } as const;
const POINT = { min: -4, max: 4, step: 0.1 } as const;

const presetLabels = {
  world: { fr: 'le monde (identité)', en: 'the world (identity)' },
  object: { fr: 'objet orthonormé', en: 'orthonormal object' },
  camera: { fr: 'la caméra (CCS)', en: 'the camera (CCS)' },
  skewed: { fr: 'axes non orthogonaux', en: 'skewed axes' },
  scaled: { fr: 'axes non unitaires', en: 'scaled axes' },
  custom: { fr: 'le vôtre', en: 'your own' },
} as const;

export const params = [
  choice('preset', { fr: 'Repère de départ', en: 'Start from' }, {
    options: (['world', 'object', 'camera', 'skewed', 'scaled', 'custom'] as const).map((value) => ({ value, label: presetLabels[value] })),
    default: 'object',
  }),
  vec3('U', { fr: 'U (c₁₁, c₁₂, c₁₃)', en: 'U (c₁₁, c₁₂, c₁₃)' }, { ...AXIS, default: PRESETS.object.U }),
  vec3('V', { fr: 'V (c₂₁, c₂₂, c₂₃)', en: 'V (c₂₁, c₂₂, c₂₃)' }, { ...AXIS, default: PRESETS.object.V }),
  vec3('N', { fr: 'N (c₃₁, c₃₂, c₃₃)', en: 'N (c₃₁, c₃₂, c₃₃)' }, { ...AXIS, default: PRESETS.object.N }),
  vec3('origin', { fr: 'origine O de l’objet', en: 'object origin O' }, { ...POINT, default: PRESETS.object.origin }),
  vec3('p', { fr: 'point P (dans le monde)', en: 'point P (in the world)' }, { ...POINT, default: [1, 1, 2] }),
] as const;

/** The status slot: what holds and what breaks, for the current triad. */
export function statusSlot(m: FramesModel): string {
  if (m.shape === 'flat') return 'status-flat';
  return `status-${m.shape}-${m.ortho.handedness}`;
}

const VECTORS = ['U', 'V', 'N', 'origin'] as const;

/** How many of U, V, N are still those of the "orthonormal object" preset. */
function keptFromObject(p: { U: Vec3; V: Vec3; N: Vec3 }): number {
  const o = PRESETS.object;
  return (['U', 'V', 'N'] as const).filter((k) => p[k].every((x, i) => x === o[k][i])).length;
}

/**
 * The "Start from" choice and the four vectors kept in step: picking a preset writes its U, V,
 * N and origin; editing a vector selects the preset it now equals, or "your own". At load the
 * URL's vectors win; a URL naming a preset but no vectors (`?preset=skewed`) opens on that preset.
 */
export function derivePreset(changed: ReadonlySet<string>, p: { preset: string; U: Vec3; V: Vec3; N: Vec3; origin: Vec3 }): Record<string, unknown> | null {
  if (VECTORS.some((v) => changed.has(v))) return { preset: matchingPreset(p) ?? 'custom' };
  if (changed.has('preset') && p.preset !== 'custom') return { ...PRESETS[p.preset as PresetName] };
  return null;
}

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'wcs' }, { id: 'ocs' }, { id: 'matrix' }, { id: 'coordinates' }, { id: 'ccs' }, { id: 'orthonormal' }, { id: 'inverse' }, { id: 'transpose' }],
  compute: (p) => compute(p),
  derive: derivePreset,
  status: (m) => ({ kind: m.shape === 'flat' ? 'degenerate' : 'info', slot: statusSlot(m) }),
  statusSlots: [
    'status-orthonormal-direct', 'status-orthonormal-indirect', 'status-scaled-direct', 'status-scaled-indirect',
    'status-skewed-direct', 'status-skewed-indirect', 'status-flat',
  ],
  panels: [
    { name: 'C', kind: 'matrix', value: (m) => m.C, formula: 'C', steps: [2], code: true },
    { name: 'pWorld', kind: 'vector', value: (m) => m.pWorld, formula: 'pWorld', steps: [0] },
    { name: 'pObject', kind: 'vector', value: (m) => m.pObject, formula: 'pObject', steps: [3] },
    { name: 'pCamera', kind: 'vector', value: (m) => m.pCamera, formula: 'pCamera', steps: [4] },
    { name: 'RRt', kind: 'matrix', value: (m) => m.RRt, formula: 'RRt', steps: [5] },
    { name: 'det', kind: 'scalar', value: (m) => m.det, formula: 'det', steps: [5] },
    { name: 'Cinv', kind: 'matrix', value: (m) => m.Cinv, formula: 'Cinv', steps: [6], code: true },
    { name: 'pBack', kind: 'vector', value: (m) => m.pBack, formula: 'pBack', steps: [3, 7] },
    // the frame itself, last: the controls above already show these numbers
    { name: 'U', kind: 'vector', value: (m) => m.U, formula: 'U', steps: [1] },
    { name: 'V', kind: 'vector', value: (m) => m.V, formula: 'V', steps: [1] },
    { name: 'N', kind: 'vector', value: (m) => m.N, formula: 'N', steps: [1] },
    { name: 'origin', kind: 'vector', value: (m) => m.origin, formula: 'origin', steps: [1] },
  ],
  formulas,
  prose: ['frames', 'matrix', 'camera', 'inverse', 'breaks'],
  exercises: [
    {
      id: 'unit-u',
      kind: 'state',
      // P = O + U in an orthonormal frame reads (1, 0, 0) in the OCS
      check: (_p, m) => m.shape === 'orthonormal' && Math.abs(m.pObject[0] - 1) < 1e-6 && Math.abs(m.pObject[1]) < 1e-6 && Math.abs(m.pObject[2]) < 1e-6,
    },
    {
      id: 'left-handed',
      kind: 'state',
      // as asked: the object frame with ONE of U, V, N changed (the camera preset is indirect too, but that is not the exercise)
      check: (p, m) => m.shape === 'orthonormal' && m.ortho.handedness === 'indirect' && keptFromObject(p) === 2,
    },
    { id: 'inverse', kind: 'choice', options: ['same', 'transpose', 'negated', 'none'], answer: 'transpose' },
    { id: 'frame-matrix-by-hand', kind: 'entry' },
    { id: 'frame-point-by-hand', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    pObject: formatVector(m.pObject, 2, lang),
    pBack: formatVector(m.pBack, 2, lang),
    backError: formatNumber(m.backError, 2, lang),
    distWorld: formatNumber(m.distWorld, 2, lang),
    distObject: formatNumber(m.distObject, 2, lang),
    norms: formatList(m.ortho.norms, 2, lang),
    dots: formatList([m.ortho.dots.UV, m.ortho.dots.UN, m.ortho.dots.VN], 2, lang),
    det: formatNumber(m.det, 2, lang),
    cameraPosition: formatVector(m.camera.position, 2, lang),
  }),
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : le repère du monde i, j, k, le repère de l’objet U, V, N à son origine O avec l’objet, la caméra et son repère, et le point P avec ses coordonnées lues le long des axes de l’objet.',
    en: '3D view: the world frame i, j, k, the object frame U, V, N at its origin O with the object, the camera and its frame, and the point P with its coordinates read along the object’s axes.',
  },
  describeView,
});
