/**
 * The pipeline lesson, the course's synthesis: one point P of an object (a house) followed through
 * every stage, OCS → WCS (the object's chain, slide "Matrices homogènes") → CCS (the camera C, slide
 * "Matrice de Caméra") → clip (M_P for d, slide "Matrice de projection", or OpenGL's perspective) →
 * the division by w and the clip test → the viewport's pixels, y down. Under `conv=course|opengl|
 * webgpu` each stage's matrix is the convention's (src/math/pipeline.ts); the step `conv` sets the
 * three side by side, factor by factor, with the same pixel under each.
 */
import { defineLesson } from '../../src/kit/lesson';
import { angle, integer, length, vec3, type ChainField } from '../../src/kit/params';
import { conventionParam } from '../../src/kit/convention';
import { chain } from '../../src/kit/params/chain';
import { formatExponent, formatNumber, formatVector } from '../../src/kit/format';
import { compute, CONVENTIONS, type PipelineModel } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { compute, CONVENTIONS, type ClipSide, type Convention, type PipelineModel, type PipelineParams } from './model';

const coord = (name: 'x' | 'y' | 'z', min: number, max: number, dflt: number): ChainField => ({ name, label: { fr: name, en: name }, min, max, step: 0.1, default: dflt });
const angleField: ChainField = { name: 'a', label: { fr: 'angle', en: 'angle' }, min: -180, max: 180, step: 1, default: 90, wrap: true, unit: '°' };
const axisName = { Rx: 'x', Ry: 'y', Rz: 'z' } as const;

/** The sides a point may leave the view volume by, in the order the clip test tries them (pipeline.ts ClipSide). */
export const OUTSIDE = ['behind', 'left', 'right', 'below', 'above', 'near', 'far'] as const;

export const params = [
  conventionParam(),
  vec3('P', { fr: 'Point P (dans le repère de l’objet, OCS)', en: 'Point P (in the object’s frame, OCS)' }, { min: -2, max: 2, step: 0.01, default: [1, 0, 1] }),
  chain('chain', { fr: 'Placement de l’objet M₁, M₂… (M₁ agit en premier)', en: 'The object’s placement M₁, M₂… (M₁ acts first)' }, {
    ops: [
      { id: 'T', label: { fr: 'translation', en: 'translation' }, fields: [coord('x', -4, 4, 1), coord('y', -4, 4, 0), coord('z', -4, 4, 0)] },
      ...(['Rx', 'Ry', 'Rz'] as const).map((id) => ({ id, label: { fr: `rotation autour de ${axisName[id]}`, en: `rotation about ${axisName[id]}` }, fields: [angleField] })),
      { id: 'S', label: { fr: 'changement d’échelle', en: 'scaling' }, fields: [coord('x', -3, 3, 1), coord('y', -3, 3, 1), coord('z', -3, 3, 1)] },
    ],
    maxLength: 4,
    default: [{ op: 'Rz', args: [30] }, { op: 'T', args: [0.5, -0.5, 0] }],
  }),
  length('rho', { fr: 'ρ (distance de la caméra)', en: 'ρ (the camera’s distance)' }, { min: 2, max: 20, step: 0.1, default: 3.5 }),
  angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 50, wrap: true }),
  angle('phi', { fr: 'φ (angle polaire)', en: 'φ (polar angle)' }, { min: 1, max: 179, step: 1, default: 65 }),
  length('d', { fr: 'd (plan de projection du cours)', en: 'd (the course’s projection plane)' }, { min: 0.2, max: 5, step: 0.1, default: 1 }),
  angle('fovy', { fr: 'Champ vertical f_y', en: 'Vertical field of view f_y' }, { min: 10, max: 150, step: 1, default: 90 }),
  length('near', { fr: 'n (plan proche)', en: 'n (near plane)' }, { min: 0.1, max: 20, step: 0.1, default: 1 }),
  length('far', { fr: 'f (plan lointain)', en: 'f (far plane)' }, { min: 0.5, max: 100, step: 0.5, default: 20 }),
  integer('W', { fr: 'Largeur W (pixels)', en: 'Width W (pixels)' }, { min: 16, max: 3840, default: 640 }),
  integer('H', { fr: 'Hauteur H (pixels)', en: 'Height H (pixels)' }, { min: 16, max: 2160, default: 480 }),
] as const;

const stage = <K extends 'Mobj' | 'C' | 'MP' | 'viewport' | 'P_ocs' | 'P_wcs' | 'P_ccs' | 'P_clip' | 'P_ndc' | 'P_px'>(k: K) => (m: PipelineModel) => m.stages?.[k] ?? null;

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'ocs' }, { id: 'wcs' }, { id: 'ccs' }, { id: 'clip' }, { id: 'ndc' }, { id: 'px' }, { id: 'conv' }, { id: 'same-pixel' }],
  compute,
  status: (m) =>
    m.problem ? { kind: 'degenerate', slot: m.problem } : m.clip && m.clip !== 'inside' ? { kind: 'info', slot: `outside-${m.clip}` } : null,
  statusSlots: ['near-far', ...OUTSIDE.map((s) => `outside-${s}`)],
  panels: [
    { name: 'P_ocs', kind: 'vector', value: stage('P_ocs'), formula: 'P_ocs', steps: [0] },
    { name: 'Mobj', kind: 'matrix', value: stage('Mobj'), formula: 'Mobj', steps: [1], code: true },
    { name: 'P_wcs', kind: 'vector', value: stage('P_wcs'), formula: 'P_wcs', steps: [1] },
    { name: 'C', kind: 'matrix', value: stage('C'), formula: 'C', steps: [2], code: true },
    { name: 'P_ccs', kind: 'vector', value: stage('P_ccs'), formula: 'P_ccs', steps: [2] },
    { name: 'MP', kind: 'matrix', value: stage('MP'), formula: 'MP', steps: [3], code: true },
    { name: 'P_clip', kind: 'vector', value: stage('P_clip'), formula: 'P_clip', steps: [3] },
    { name: 'P_ndc', kind: 'vector', value: stage('P_ndc'), formula: 'P_ndc', steps: [4] },
    // the course's window to [−1, 1]², then [V]: stages.viewport is their product (two panels: each one's entries stay short)
    { name: 'Wd', kind: 'matrix', value: (m) => m.Wd, formula: 'Wd', steps: [4] },
    { name: 'Vp', kind: 'matrix', value: (m) => m.V, formula: 'Vp', steps: [5], code: true },
    { name: 'P_px', kind: 'vector', value: stage('P_px'), formula: 'P_px', steps: [5] },
    { name: 'Mu', kind: 'matrix', value: (m) => m.Mu, formula: 'Mu', steps: [6] },
    { name: 'S', kind: 'matrix', value: (m) => m.S, formula: 'S', steps: [6] },
    { name: 'Y', kind: 'matrix', value: (m) => m.Y, formula: 'Y', steps: [7] },
    { name: 'D', kind: 'matrix', value: (m) => m.D, formula: 'D', steps: [7] },
    // with the camera's factors (presenting, Y and D fill the side at the last step, whose text says the gap)
    { name: 'pixelGap', kind: 'scalar', value: (m) => m.pixelGap, formula: 'pixelGap', steps: [6] },
  ],
  groups: { param: 'conv', panels: { Wd: ['course'] } },
  formulas,
  prose: ['chain', 'clip-test', 'conventions', 'transposed'],
  exercises: [
    { id: 'leave-left', kind: 'state', check: (_p, m) => m.clip === 'left' },
    { id: 'clip-where', kind: 'choice', options: ['ccs', 'clip', 'ndc', 'px'], answer: 'clip' },
    { id: 'which-factor', kind: 'choice', options: ['T', 'Rz', 'Ru', 'Mu'], answer: 'Mu' },
    { id: 'pixel-by-hand', kind: 'entry' },
    { id: 'ndc-by-hand', kind: 'entry' },
  ],
  live: (m, p, lang) => {
    const s = m.stages;
    const v = (x: readonly number[] | null | undefined) => formatVector(x ?? null, 2, lang);
    return {
      Pocs: v(s?.P_ocs.slice(0, 3)),
      Pwcs: v(s?.P_wcs.slice(0, 3)),
      Pccs: v(s?.P_ccs.slice(0, 3)),
      w: s ? formatNumber(s.P_clip[3], 2, lang) : '—',
      Pndc: v(s?.P_ndc),
      px: v(s?.P_px),
      pixelGap: m.pixelGap === null ? '—' : formatExponent(m.pixelGap, lang),
      W: String(p.W),
      H: String(p.H),
      aspect: formatNumber(m.frustum.aspect, 2, lang),
      h: formatNumber(m.d * Math.tan(m.frustum.fovy / 2), 2, lang),
      // the switchboard (step conv): each convention's pixel and depth
      ...Object.fromEntries(CONVENTIONS.flatMap((c) => {
        const t = m.byConvention?.[c];
        return [[`px-${c}`, v(t?.P_px)], [`z-${c}`, t?.P_ndc ? formatNumber(t.P_ndc[2], 2, lang) : '—']];
      })),
      conv: m.conv,
    };
  },
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : à gauche (ou en bas), le monde avec la maison, le point P, la caméra, sa pyramide de vision et le rayon de P à la caméra ; à droite (ou en haut), l’image de la caméra, W × H pixels, où le pixel de P est marqué.',
    en: '3D view: on the left (or at the bottom), the world with the house, the point P, the camera, its viewing pyramid and the ray from P to the camera; on the right (or at the top), the camera’s picture, W × H pixels, with the pixel of P marked.',
  },
  describeView,
});
