/**
 * The coordinates lesson (slides "Systèmes de coordonnées", "Trièdres directs/indirects",
 * "Coordonnées cartésiennes, sphériques, cylindriques"): one point P, held as its Cartesian
 * coordinates `p = x,y,z` (the one parameter, the canonical value), read in spherical
 * (ρ, θ, φ) and cylindrical (r, θ, z) form; and a triad of axes, the world's (i, j, k) with
 * one axis possibly flipped, direct or indirect by the sign of (i ∧ j) · k.
 *
 * The spherical and cylindrical editors (editors.ts, a page part of main.ts) do not hold values
 * of their own: they convert what the learner types back to p with src/math and set p.
 */
import type { Vec3 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { choice, degrees, vec3 } from '../../src/kit/params';
import { formatDegrees, formatNumber, formatVector, listSeparator } from '../../src/kit/format';
import { compute, type CoordinatesModel, type Flip } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { compute, flippedTriad, type CoordinatesModel, type Flip } from './model';

/** P stays in the box [−5, 5]³. */
const LIMIT = 5;

export const params = [
  vec3('p', { fr: 'P (x, y, z)', en: 'P (x, y, z)' }, { min: -LIMIT, max: LIMIT, step: 0.01, default: [2, 1.5, 2] }),
  choice('flip', { fr: 'Axe retourné du trièdre', en: 'Flipped axis of the triad' }, {
    options: [
      { value: 'none', label: { fr: 'aucun', en: 'none' } },
      { value: 'x', label: { fr: 'i → −i', en: 'i → −i' } },
      { value: 'y', label: { fr: 'j → −j', en: 'j → −j' } },
      { value: 'z', label: { fr: 'k → −k', en: 'k → −k' } },
    ],
    default: 'none',
  }),
] as const;

/** (ρ, θ, φ) as the panel shows them: ρ, then θ and φ in degrees. */
export const sphericalShown = (m: CoordinatesModel): Vec3 => [m.spherical.rho, degrees(m.spherical.theta), degrees(m.spherical.phi)];
/** (r, θ, z) as the panel shows them: θ in degrees. */
export const cylindricalShown = (m: CoordinatesModel): Vec3 => [m.cylindrical.r, degrees(m.cylindrical.theta), m.cylindrical.z];

const near = (a: number, b: number, tol: number) => Math.abs(a - b) <= tol;

const axisNames: Record<Flip, string> = { none: '(i, j, k)', x: '(−i, j, k)', y: '(i, −j, k)', z: '(i, j, −k)' };

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'triads' }, { id: 'cartesian' }, { id: 'spherical' }, { id: 'cylindrical' }],
  compute,
  // the words of the spherical and cylindrical editors (editors.ts)
  partSlots: [
    'editors-heading', 'editors-note', 'editors-spherical', 'editors-cylindrical',
    'editors-sph-rho', 'editors-sph-theta', 'editors-sph-phi', 'editors-cyl-r', 'editors-cyl-theta', 'editors-cyl-z',
  ],
  status: (m) => (m.undefinedAngles === 'origin' ? { kind: 'info', slot: 'at-origin' } : m.undefinedAngles === 'z-axis' ? { kind: 'info', slot: 'on-z-axis' } : null),
  statusSlots: ['at-origin', 'on-z-axis'],
  panels: [
    { name: 'p', kind: 'vector', value: (m) => m.p, formula: 'p', steps: [1] },
    { name: 'spherical', kind: 'vector', value: sphericalShown, formula: 'spherical', steps: [2] },
    { name: 'cylindrical', kind: 'vector', value: cylindricalShown, formula: 'cylindrical', steps: [3] },
    { name: 'triad', kind: 'matrix', value: (m) => m.triadMatrix, formula: 'triad', steps: [0] },
    { name: 'triple', kind: 'scalar', value: (m) => m.triple, formula: 'triple', steps: [0] },
  ],
  formulas,
  prose: ['triads', 'right-hand', 'cartesian', 'spherical', 'cylindrical', 'undefined-angles', 'three-trap'],
  exercises: [
    // the prediction is committed here, before P is moved and the panels show θ and φ
    { id: 'predict', kind: 'choice', options: ['minus90-90', 'plus90-90', 'minus90-0'], answer: 'minus90-90' },
    {
      id: 'minus-y',
      kind: 'state',
      // P on the negative y axis at distance 3: p = (0, −3, 0), i.e. ρ = 3, θ = −90°, φ = 90°
      check: (p) => near(p.p[0], 0, 0.02) && near(p.p[1], -3, 0.02) && near(p.p[2], 0, 0.02),
    },
    { id: 'cyclic', kind: 'choice', options: ['jik', 'ikj', 'jki'], answer: 'jki' },
    {
      id: 'theta-undefined',
      kind: 'state',
      // on the z axis, away from O: x = y = 0, z ≠ 0 (θ is undefined, φ is 0 or 180°)
      check: (_p, m) => m.undefinedAngles === 'z-axis',
    },
    { id: 'rho-from-cyl', kind: 'choice', options: ['sum', 'root', 'product'], answer: 'root' },
    { id: 'cartesian-by-hand', kind: 'entry' },
    { id: 'spherical-by-hand', kind: 'entry' },
  ],
  live: (m, params, lang) => {
    const sep = listSeparator(lang);
    const num = (x: number) => formatNumber(x, 2, lang);
    const deg = (x: number) => formatDegrees(degrees(x), 2, lang);
    return {
      triad: axisNames[params.flip],
      handedness: m.handedness, // the same word in French and English
      triple: num(m.triple),
      p: formatVector(m.p, 2, lang),
      spherical: `(${num(m.spherical.rho)}${sep}${deg(m.spherical.theta)}${sep}${deg(m.spherical.phi)})`,
      cylindrical: `(${num(m.cylindrical.r)}${sep}${deg(m.cylindrical.theta)}${sep}${num(m.cylindrical.z)})`,
    };
  },
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : les axes i, j, k du monde, le point P relié à O, sa projection H sur le plan Oxy, les angles θ (dans Oxy depuis i) et φ (depuis k) dessinés en arcs ; à côté, le trièdre choisi avec la règle de la main droite. On peut faire glisser P.',
    en: '3D view: the world axes i, j, k, the point P joined to O, its projection H on the plane Oxy, the angles θ (in Oxy from i) and φ (from k) drawn as arcs; beside them, the chosen triad with the right-hand rule. P can be dragged.',
  },
  describeView,
});
