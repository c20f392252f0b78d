/**
 * The homogeneous-matrices lesson (slides "Matrices homogènes", "Coordonnées homogènes",
 * "Transposés de vecteurs et produit matriciel", "Matrice Homogène et transformations affines"):
 * a chain M1, M2 … Mn of translations, rotations and scalings that the learner edits and
 * reorders, its product M = Mn … M1 applied to a house, the other order of two factors as a
 * ghost, the row-vector form Pᵀ M1ᵀ … Mnᵀ of the same point, and the blocks [R T; P E] of M,
 * whose last row (P41 P42 P43 E44) the learner may change to see what the projective part does.
 */
import { determinant, identity, product, rotationX, rotationY, rotationZ, scaling, transformHomogeneous, transpose, translation } from '../../src/math/mat4';
export { W_EPSILON } from './house';
import { fromBlocks } from '../../src/math/projection';
import type { Mat3, Mat4, Vec3, Vec4 } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import type { Lang } from '../../src/kit/i18n';
import { choice, length, radians, vec3, type ChainField, type ChainStep } from '../../src/kit/params';
import { chain } from '../../src/kit/params/chain';
import { formatNumber, formatVector } from '../../src/kit/format';
import { oneSign, RIDGE_END, W_EPSILON, wOver } from './house';
import formulas from './formulas.ts?tex';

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

export interface HomogeneousParams {
  readonly chain: readonly ChainStep[];
  readonly swap: 'none' | '1' | '2' | '3' | '4';
  readonly P: Vec3;
  readonly proj: Vec3;
  readonly E: number;
}

// ---- the model -------------------------------------------------------------------------------

export interface Factor {
  readonly step: ChainStep;
  /** The elementary matrix, from src/math. */
  readonly matrix: Mat4;
}

/** The blocks of the slide "Matrice Homogène et transformations affines". */
export interface Blocks {
  /** R11 … R33: rotations, scalings (the linear part). */
  readonly R: Mat3;
  /** T14, T24, T34: the translation. */
  readonly T: Vec3;
  /** P41, P42, P43: the projective part. */
  readonly P: Vec3;
  /** E44. */
  readonly E: number;
}

/** The ghost: the same chain with Mk and Mk+1 swapped. */
export interface Ghost {
  readonly k: number;
  readonly M: Mat4;
  readonly Pprime: Vec4;
  /** The two orders give the same matrix (the two factors commute). */
  readonly same: boolean;
  /** w' keeps one strict sign over the house: it can be drawn. */
  readonly drawable: boolean;
}

export type Problem = 'point-infinity' | 'object-infinity' | 'singular';

export interface HomogeneousModel {
  readonly factors: readonly Factor[];
  /** Mn … M1, multiplied out (an affine matrix: last row 0 0 0 1). */
  readonly product: Mat4;
  /** The matrix applied: the product's R and T with the learner's last row, [R T; P E]. */
  readonly M: Mat4;
  readonly blocks: Blocks;
  /** The last row is 0 0 0 1: M is the product, an affine transformation. */
  readonly affine: boolean;
  /** M1, M2·M1, … Mn…M1 with the same last row: the house after each factor. */
  readonly stages: readonly Mat4[];
  /** The probe point (x, y, z, 1). */
  readonly P: Vec4;
  /** M·P = (x', y', z', w'). */
  readonly Pprime: Vec4;
  /** M1ᵀ M2ᵀ … Mnᵀ, with the projective part in its last column: Mᵀ. */
  readonly MT: Mat4;
  /** Pᵀ·Mᵀ = Pᵀ M1ᵀ … Mnᵀ, a row: the same four numbers as M·P. */
  readonly PprimeT: Vec4;
  /** P' in Cartesian coordinates (divided by w'), or null when w' = 0. */
  readonly point: Vec3 | null;
  readonly ghost: Ghost | null;
  /** The smallest and largest w' over the house's corners. */
  readonly wRange: readonly [number, number];
  readonly determinant: number;
  readonly problem: Problem | null;
}

/** The elementary matrix of one step (angles in degrees in the step, radians in src/math). */
export function factorMatrix(step: ChainStep): Mat4 {
  const [a = 0, b = 0, c = 0] = step.args;
  switch (step.op) {
    case 'T':
      return translation(a, b, c);
    case 'Rx':
      return rotationX(radians(a));
    case 'Ry':
      return rotationY(radians(a));
    case 'Rz':
      return rotationZ(radians(a));
    case 'S':
      return scaling(a, b, c);
    default:
      throw new RangeError(`unknown step ${step.op}`);
  }
}

/** The product's R and T under the learner's last row: fromBlocks(R, T, P, E) (slide's [R T; P E]). */
function withLastRow(affine: Mat4, proj: Vec3, E: number): { M: Mat4; blocks: Blocks } {
  const R = new Float64Array([affine[0]!, affine[1]!, affine[2]!, affine[4]!, affine[5]!, affine[6]!, affine[8]!, affine[9]!, affine[10]!]);
  const T: Vec3 = [affine[12]!, affine[13]!, affine[14]!];
  return { M: fromBlocks(R, T, proj, E), blocks: { R, T, P: proj, E } };
}

/** Mn … M1 (the first step acts first, so it is written last). */
const chainProduct = (ms: readonly Mat4[]): Mat4 => (ms.length ? product(...[...ms].reverse()) : identity());

const sameMatrix = (a: Mat4, b: Mat4) => a.every((x, k) => Math.abs(x - b[k]!) <= 1e-12 * Math.max(1, Math.abs(x)));

export function compute(p: HomogeneousParams): HomogeneousModel {
  const factors = p.chain.map((step) => ({ step, matrix: factorMatrix(step) }));
  const ms = factors.map((f) => f.matrix);
  const prod = chainProduct(ms);
  const { M, blocks } = withLastRow(prod, p.proj, p.E);
  const stages = ms.map((_, k) => withLastRow(chainProduct(ms.slice(0, k + 1)), p.proj, p.E).M);
  const P: Vec4 = [p.P[0], p.P[1], p.P[2], 1];
  const Pprime = transformHomogeneous(M, P);

  // The row-vector form as the slide writes it: Mᵀ = M1ᵀ M2ᵀ … Mnᵀ; the last row of M is the
  // last column of Mᵀ, where the projective part goes. Then Pᵀ·Mᵀ, a row times a matrix.
  const MT = ms.length ? product(...ms.map(transpose)) : identity();
  for (let j = 0; j < 3; j++) MT[12 + j] = p.proj[j]!;
  MT[15] = p.E;
  const PprimeT = transformHomogeneous(transpose(MT), P);

  const w = Pprime[3];
  const point: Vec3 | null = Math.abs(w) > W_EPSILON ? [Pprime[0] / w, Pprime[1] / w, Pprime[2] / w] : null;
  const wRange = wOver(M);

  let ghost: Ghost | null = null;
  const k = p.swap === 'none' ? 0 : Number(p.swap);
  if (k >= 1 && k + 1 <= ms.length) {
    const swapped = ms.map((m, j) => (j === k - 1 ? ms[k]! : j === k ? ms[k - 1]! : m));
    const g = withLastRow(chainProduct(swapped), p.proj, p.E).M;
    ghost = { k, M: g, Pprime: transformHomogeneous(g, P), same: sameMatrix(g, M), drawable: oneSign(wOver(g)) };
  }

  const det = determinant(M);
  const problem: Problem | null = point === null ? 'point-infinity' : !oneSign(wRange) ? 'object-infinity' : Math.abs(det) < 1e-12 ? 'singular' : null;
  return {
    factors, product: prod, M, blocks,
    affine: p.proj.every((x) => x === 0) && p.E === 1,
    stages, P, Pprime, MT, PprimeT, point, ghost, wRange, determinant: det, problem,
  };
}

// ---- what the page says ------------------------------------------------------------------------


/** A step as the page writes it: T(2, 0, 0), Rz(90°), S(1.5, 1, 1.5). */
export function stepText(step: ChainStep, lang: Lang): string {
  return step.op === 'T' || step.op === 'S' ? `${step.op}${formatVector(step.args, 2, lang)}` : `${step.op}(${formatNumber(step.args[0]!, 2, lang)}°)`;
}

const subscript = (k: number) => String(k).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!);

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
  slug: 'homogeneous',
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
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : la maison de départ en gris clair, la maison transformée par M en couleurs, en orange transparent le fantôme de l’autre ordre, le point P et son image P′.',
    en: '3D view: the starting house in light grey, the house transformed by M in colour, the ghost of the other order in transparent orange, the point P and its image P′.',
  },
});
