/**
 * The look-at lesson (slide "Choix de direction de visée"): the camera sits at an eye point C and
 * aims at a chosen point O′. N is the viewing direction, U = N∧k/‖N∧k‖ and V = N∧U/‖N∧U‖ exactly
 * as the slide writes them; that frame is right-handed with V pointing down, so beside it the page
 * shows the fix V = U∧N, which gives the camera lesson's left-handed frame and matrix.
 *
 * Conventions (DESIGN.md "Where the slides disagree"): N goes FROM the eye TO the aimed point
 * (N = CO′/‖CO′‖, the default case's CO read with O′ for O); the slide writes O′C, which reads the
 * other way. Mat4 column-major, column vectors, P_c = C·P_w, z-up world.
 */
import { handedness } from '../../src/math/coordinates';
import { defineLesson } from '../../src/kit/lesson';
import { vec3 } from '../../src/kit/params';
import { conventionParam, OTHER_CONVENTIONS } from '../../src/kit/convention';
import { formatDegrees, formatNumber, formatVector } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import { compute, type LookAtModel } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { cameraLink, compute, type CameraLink, type LookAtModel } from './model';

// The eye box and the target box keep ‖eye − target‖ ≤ 11√3 ≈ 19.05, inside the camera lesson's ρ ≤ 20.
export const params = [
  vec3('eye', { fr: 'Œil C (position de la caméra)', en: 'Eye C (camera position)' }, { min: -8, max: 8, step: 0.1, default: [6, 3.5, 4] }),
  vec3('target', { fr: 'Point visé O′', en: 'Aimed point O′' }, { min: -3, max: 3, step: 0.1, default: [0, 0, 0] }),
  conventionParam(),
] as const;

/** The address of the camera lesson at this position, from this lesson's folder. */
export function cameraHref(model: LookAtModel, lang: Lang): string {
  // the convention chosen here goes along (the default, the course's, is left out of the URL)
  return `../camera/?${model.camera.query}&lang=${lang}${model.conv === 'course' ? '' : `&conv=${model.conv}`}`;
}

const DASH = '—';
const handednessWord = (h: 'direct' | 'indirect' | null, lang: Lang) =>
  h === null ? DASH : lang === 'fr' ? (h === 'direct' ? 'direct' : 'indirect') : h === 'direct' ? 'right-handed (direct)' : 'left-handed (indirect)';

/** The sentence under the link to the camera lesson: what it opens, and what differs. */
function cameraNote(m: LookAtModel, lang: Lang): string {
  const { rho, theta, phi, clamped, relative } = m.camera;
  // as the page prints numbers: a decimal comma and no-break spaces before « : » and « ; » in French
  const n = (x: number) => (lang === 'fr' ? String(x).replace('.', ',').replace('-', '\u2212') : String(x).replace('-', '\u2212'));
  const list = lang === 'fr' ? '\u202f; ' : ', '; // a French decimal comma cannot also separate the values
  const parts = [`ρ = ${n(rho)}${list}θ = ${n(theta)}°${list}φ = ${n(phi)}°`];
  if (relative) {
    parts.push(lang === 'fr'
      ? 'la leçon sur la caméra vise toujours O\u202f: elle s’ouvre avec l’œil placé par rapport au point visé (C − O′)'
      : 'the camera lesson always aims at O: it opens with the eye placed relative to the aimed point (C − O′)');
  }
  if (clamped) parts.push(lang === 'fr' ? 'ρ est ramené dans [1\u202f; 20], l’intervalle de cette leçon' : 'ρ is brought into [1, 20], that lesson’s range');
  return parts.join(lang === 'fr' ? '\u202f; ' : '; ');
}

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'N' }, { id: 'U' }, { id: 'V' }, { id: 'Cslide' }, { id: 'fix' }, { id: 'C' }],
  compute,
  status: (m) => (m.degenerate ? { kind: 'degenerate', slot: `degenerate-${m.degenerate}` } : null),
  statusSlots: ['degenerate-same-point', 'degenerate-down', 'degenerate-up'],
  panels: [
    { name: 'N', kind: 'vector', value: (m) => m.N, formula: 'N', steps: [0] },
    // conv=opengl|webgpu (beyond the slides): what changes for gl-matrix's lookAt in a y-up world (groups below).
    // Presenting, Y and lookAt's arguments (the eye and the aimed point, y-up) are shown with N, S with the fix (the
    // other way to a direct frame), View with C
    { name: 'Y', kind: 'matrix', value: (m) => m.Y, formula: 'Y', steps: [0] },
    { name: 'eyeGL', kind: 'vector', value: (m) => m.eyeGL, formula: 'eyeGL', steps: [0] },
    { name: 'targetGL', kind: 'vector', value: (m) => m.targetGL, formula: 'targetGL', steps: [0] },
    { name: 'U', kind: 'vector', value: (m) => m.U, formula: 'U', steps: [1] },
    { name: 'V', kind: 'vector', value: (m) => m.V, formula: 'V', steps: [2] },
    { name: 'UVN', kind: 'scalar', value: (m) => m.handedness, formula: 'UVN', steps: [2] },
    { name: 'Cslide', kind: 'matrix', value: (m) => m.Cslide, formula: 'Cslide', steps: [3], code: true },
    { name: 'Vfix', kind: 'vector', value: (m) => m.Vfix, formula: 'Vfix', steps: [4] },
    { name: 'UVNfix', kind: 'scalar', value: (m) => m.handednessFix, formula: 'UVNfix', steps: [4] },
    { name: 'S', kind: 'matrix', value: (m) => m.S, formula: 'S', steps: [4] },
    { name: 'C', kind: 'matrix', value: (m) => m.C, formula: 'C', steps: [5], code: true },
    { name: 'View', kind: 'matrix', value: (m) => m.View, formula: 'View', steps: [5], code: true },
  ],
  // the convention's factors and their text are shown only when a convention other than the course's is chosen
  groups: {
    param: 'conv',
    panels: Object.fromEntries(['S', 'Y', 'eyeGL', 'targetGL', 'View'].map((name) => [name, OTHER_CONVENTIONS])),
    prose: { conventions: OTHER_CONVENTIONS },
  },
  formulas,
  prose: ['slide', 'notation', 'handedness', 'picture', 'fix', 'degenerate', 'camera-link', 'plane-cases', 'conventions'],
  exercises: [
    {
      id: 'right-is-j',
      kind: 'state',
      // U = N∧k/‖N∧k‖ = (N_y, −N_x, 0)/‖…‖ is j exactly when N_y = 0 and N_x < 0: looking along −i (tilted or not)
      check: (_p, m) => m.U !== null && Math.abs(m.U[0]) < 1e-3 && Math.abs(m.U[1] - 1) < 1e-3,
    },
    { id: 'slide-hand', kind: 'choice', options: ['direct', 'indirect', 'depends'], answer: 'direct' },
    { id: 'picture', kind: 'choice', options: ['same', 'flipped', 'rotated'], answer: 'flipped' },
    {
      id: 'break-it',
      kind: 'state',
      // eye straight above the aimed point: N = −k, N∧k = 0
      check: (_p, m) => m.degenerate === 'down',
    },
    { id: 'u-by-hand', kind: 'entry' },
    { id: 'v-by-hand', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    eye: formatVector(m.eye, 2, lang),
    target: formatVector(m.target, 2, lang),
    N: formatVector(m.N, 2, lang),
    defaultN: formatVector(m.defaultN, 2, lang),
    angleToDefault: m.angleToDefault === null ? DASH : formatDegrees(m.angleToDefault, 2, lang),
    U: formatVector(m.U, 2, lang),
    V: formatVector(m.V, 2, lang),
    Vfix: formatVector(m.Vfix, 2, lang),
    uvn: m.handedness === null ? DASH : formatNumber(m.handedness, 2, lang),
    hand: handednessWord(m.U && m.V && m.N ? handedness(m.U, m.V, m.N) : null, lang),
    handFix: handednessWord(m.U && m.Vfix && m.N ? handedness(m.U, m.Vfix, m.N) : null, lang),
    cameraNote: cameraNote(m, lang),
    eyeGL: formatVector(m.eyeGL, 2, lang),
    targetGL: formatVector(m.targetGL, 2, lang),
  }),
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  // N ∥ k and C = O′ are drawn as what they are (N without U, the ring of horizontal directions, no picture)
  degenerateScene: 'current',
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : la théière, l’œil C et le point visé O′ (déplaçables à la souris ou au doigt), les vecteurs N, U, V de la diapositive et V corrigé ; en médaillons, l’image que donne le repère de la diapositive (à gauche, à l’envers) et celle du repère corrigé (à droite).',
    en: '3D view: the teapot, the eye C and the aimed point O′ (draggable with a mouse or a finger), the slide’s N, U, V and the fixed V; inset, the picture the slide’s frame gives (left, upside down) and the fixed frame’s (right).',
  },
  describeView,
});
