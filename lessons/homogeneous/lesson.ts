/**
 * The homogeneous-matrices lesson (slides "Matrices homogènes", "Coordonnées homogènes",
 * "Transposés de vecteurs et produit matriciel", "Matrice Homogène et transformations affines"):
 * a chain M1, M2 … Mn of translations, rotations and scalings that the learner edits and
 * reorders, its product M = Mn … M1 applied to a house, the other order of two factors as a
 * ghost, the row-vector form Pᵀ M1ᵀ … Mnᵀ of the same point, and the blocks [R T; P E] of M,
 * whose last row (P41 P42 P43 E44) the learner may change to see what the projective part does.
 */
import { identity } from '../../src/math/mat4';
import type { Mat4 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import type { Lang } from '../../src/kit/i18n';
import { choice, length, vec3, type ChainField } from '../../src/kit/params';
import { chain } from '../../src/kit/params/chain';
import { formatNumber, formatVector } from '../../src/kit/format';
import { RIDGE_END, W_EPSILON } from './house';
import { compute, sameMatrix, type HomogeneousModel, type HomogeneousParams } from './model';
import { describeView, stepText, subscript } from './view-words';
import formulas from './formulas.ts?tex';

export { W_EPSILON } from './house';
export {
  compute, factorMatrix, type Blocks, type Factor, type Ghost, type HomogeneousModel, type HomogeneousParams, type Problem,
} from './model';

/** The most factors a chain may hold (and the number of M1… panels). */
export const MAX_FACTORS = 5;

// ---- the parameters ---------------------------------------------------------------------------

const coord = (name: 'x' | 'y' | 'z', min: number, max: number, dflt: number): ChainField => ({ name, label: { fr: name, en: name }, min, max, step: 0.1, default: dflt });
const angleField: ChainField = { name: 'a', label: { fr: 'angle', en: 'angle' }, min: -180, max: 180, step: 1, default: 90, wrap: true, unit: '°' };
const axisName = { Rx: 'x', Ry: 'y', Rz: 'z' } as const;

export const params = [
  chain('chain', { fr: 'Transformations M₁, M₂… (M₁ agit en premier)', en: 'Transformations M₁, M₂… (M₁ acts first)' }, {
    ops: [
      { id: 'T', label: { fr: 'translation', en: 'translation' }, fields: [coord('x', -4, 4, 1), coord('y', -4, 4, 0), coord('z', -4, 4, 0)] },
      ...(['Rx', 'Ry', 'Rz'] as const).map((id) => ({ id, label: { fr: `rotation autour de ${axisName[id]}`, en: `rotation about ${axisName[id]}` }, fields: [angleField] })),
      { id: 'S', label: { fr: 'changement d’échelle', en: 'scaling' }, fields: [coord('x', -3, 3, 1), coord('y', -3, 3, 1), coord('z', -3, 3, 1)] },
    ],
    maxLength: MAX_FACTORS,
    // s_x ≠ s_y and s_x ≠ 1: no two neighbours commute (S with Rz would for s_x = s_y, S with T(2, 0, 0) for s_x = 1),
    // so exercise 2 is not answered by choosing a pair for the ghost
    default: [{ op: 'S', args: [1.5, 1, 1.5] }, { op: 'Rz', args: [90] }, { op: 'T', args: [2, 0, 0] }],
  }),
  choice('swap', { fr: 'Fantôme : l’autre ordre de deux facteurs', en: 'Ghost: the other order of two factors' }, {
    options: [
      { value: 'none', label: { fr: 'aucun', en: 'none' } },
      ...[1, 2, 3, 4].map((k) => ({ value: String(k) as '1' | '2' | '3' | '4', label: { fr: `M${k} ↔ M${k + 1}`, en: `M${k} ↔ M${k + 1}` } })),
    ],
    default: '2',
  }),
  vec3('P', { fr: 'Point P (dans le repère de la maison)', en: 'Point P (in the house’s frame)' }, { min: -2, max: 2, step: 0.1, default: RIDGE_END }),
  vec3('proj', { fr: 'Partie projective (P₄₁, P₄₂, P₄₃)', en: 'Projective part (P₄₁, P₄₂, P₄₃)' }, { min: -1, max: 1, step: 0.05, default: [0, 0, 0] }),
  length('E', { fr: 'E₄₄', en: 'E₄₄' }, { min: -2, max: 2, step: 0.05, default: 1 }),
] as const;

// ---- what the page says ------------------------------------------------------------------------

export { stepText } from './view-words';

function ghostText(m: HomogeneousModel, p: HomogeneousParams, lang: Lang): string {
  const fr = lang === 'fr';
  if (p.swap === 'none') return fr ? 'aucun fantôme n’est choisi' : 'no ghost is chosen';
  const k = Number(p.swap);
  if (!m.ghost) return fr ? `il n’y a pas de M${subscript(k + 1)} à échanger avec M${subscript(k)}` : `there is no M${subscript(k + 1)} to swap with M${subscript(k)}`;
  if (m.ghost.same) return fr ? `M${subscript(k)} et M${subscript(k + 1)} commutent : les deux ordres donnent la même matrice` : `M${subscript(k)} and M${subscript(k + 1)} commute: both orders give the same matrix`;
  const w = m.ghost.Pprime[3];
  const at = Math.abs(w) > W_EPSILON ? formatVector([m.ghost.Pprime[0] / w, m.ghost.Pprime[1] / w, m.ghost.Pprime[2] / w], 2, lang) : fr ? 'à l’infini' : 'at infinity';
  return fr ? `avec M${subscript(k)} et M${subscript(k + 1)} échangées, P′ serait en ${at}` : `with M${subscript(k)} and M${subscript(k + 1)} swapped, P′ would be at ${at}`;
}

export const isIdentity = (m: Mat4) => sameMatrix(m, identity());

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [{ id: 'chain' }, { id: 'product' }, { id: 'point' }, { id: 'order' }, { id: 'row' }, { id: 'blocks' }, { id: 'projective' }],
  compute,
  status: (m) =>
    m.problem === 'singular' ? { kind: 'info', slot: 'singular' } : m.problem ? { kind: 'degenerate', slot: m.problem } : null,
  statusSlots: ['point-infinity', 'object-infinity', 'singular'],
  panels: [
    ...Array.from({ length: MAX_FACTORS }, (_, k) => ({
      name: `M${k + 1}`, kind: 'matrix' as const, steps: [0], value: (m: HomogeneousModel) => m.factors[k]?.matrix ?? null,
    })),
    { name: 'M', kind: 'matrix', value: (m) => m.M, formula: 'M', steps: [1, 5, 6], code: true },
    { name: 'P', kind: 'vector', value: (m) => m.P, formula: 'P', steps: [2, 4] },
    { name: 'Pprime', kind: 'vector', value: (m) => m.Pprime, formula: 'Pprime', steps: [2] },
    { name: 'PprimeT', kind: 'vector', value: (m) => m.PprimeT, formula: 'PprimeT', steps: [4] },
  ],
  formulas,
  prose: ['elementary', 'order', 'transposed', 'blocks', 'projective'],
  exercises: [
    { id: 'first', kind: 'choice', options: ['M1', 'M2', 'M3'], answer: 'M1' },
    {
      id: 'commute',
      kind: 'state',
      // a chosen pair whose two orders agree, neither factor being the identity
      check: (p, m) => m.ghost !== null && m.ghost.same && !isIdentity(m.factors[m.ghost.k - 1]!.matrix) && !isIdentity(m.factors[m.ghost.k]!.matrix),
    },
    {
      id: 'double',
      kind: 'state',
      // w' = E44 = 1/2 everywhere: dividing by w' doubles every coordinate
      check: (p) => p.E === 0.5 && p.proj.every((x) => x === 0),
    },
    { id: 'row', kind: 'choice', options: ['M1T', 'MnT'], answer: 'M1T' },
    { id: 'chain-by-hand', kind: 'entry' },
    { id: 'image-by-hand', kind: 'entry' },
  ],
  live: (m, p, lang) => {
    const values: Record<string, string> = {};
    for (let k = 0; k < MAX_FACTORS; k++) values[`M${k + 1}`] = m.factors[k] ? stepText(m.factors[k]!.step, lang) : '';
    const n = m.factors.length;
    values.product = n === 0 ? 'I' : m.factors.map((_, k) => `M${subscript(k + 1)}`).reverse().join(' ');
    values.rowProduct = n === 0 ? 'I' : m.factors.map((_, k) => `M${subscript(k + 1)}ᵀ`).join(' ');
    values.point = m.point ? formatVector(m.point, 2, lang) : lang === 'fr' ? 'à l’infini' : 'at infinity';
    values.w = formatNumber(m.Pprime[3], 2, lang);
    values.ghost = ghostText(m, p, lang);
    values.det = formatNumber(m.determinant, 2, lang);
    values.T = formatVector(m.blocks.T, 2, lang);
    return values;
  },
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : la maison de départ en gris clair, la maison transformée par M en couleurs, en orange transparent le fantôme de l’autre ordre, le point P et son image P′.',
    en: '3D view: the starting house in light grey, the house transformed by M in colour, the ghost of the other order in transparent orange, the point P and its image P′.',
  },
  describeView,
});
