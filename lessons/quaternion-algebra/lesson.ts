/**
 * The quaternion-algebra lesson (slides "Quaternions : Définition", "Groupe algébrique", "Lois de
 * compositions", and the annex's Python class and test). Two quaternions p and q, scalar first
 * ([q0, q1, q2, q3] = [q0, q⃗] = q0 + q1 i + q2 j + q3 k): Hamilton's rules, the conjugate, the
 * norm, the inverse, p + q, pq and qp side by side with pq − qp = [0, 2 p⃗∧q⃗], the annex's
 * complex-pair product beside Hamilton's, and the annex's printed test reproduced.
 *
 * Panels (`data-matrix` names; every value a flat array, scalar first, or one number):
 * - `p`, `q`           the two quaternions as the controls hold them
 * - `pPlusQ`           p + q = [p0 + q0, p⃗ + q⃗]
 * - `pq`, `qp`         the Hamilton products in both orders
 * - `pqMinusQp`        pq − qp, always [0, 2 p⃗∧q⃗]
 * - `pCrossQ`          p⃗ ∧ q⃗ (three numbers)
 * - `qConj`            q̄ = [q0, −q⃗]
 * - `qNorm`            ‖q‖ (one number)
 * - `qInv`             q⁻¹ = q̄/‖q‖²  (null, shown —, when q = 0)
 * - `qqInv`            q q⁻¹, the check [1, (0, 0, 0)] (null when q = 0)
 * - `pOverQ`           p / q = p q⁻¹, the annex's __div__ (null when q = 0)
 * - `qInvP`            q⁻¹ p, the other order, which p / q is not (null when q = 0)
 * - `complexPair`      pq computed by the annex's pairs: c = a a' − b conj(b'), d = a b' + b conj(a')
 * - `pairGap`          max |complexPair − pq| over the four components
 * - `qpqInv`           q p q⁻¹ from the controls (the annex's rotation; null when q = 0)
 * - `annexQP`, `annexResult`, `annexPoint`, `annexGap`: the annex's test with its own numbers
 *   (Q*P, Q*P*Q⁻¹, its vector part, and the largest gap to the printed digits)
 */
import { norm, toComplexPair } from '../../src/math/quaternion';
import { dot, length } from '../../src/math/vec3';
import type { Quat } from '../../src/math/types';
import { defineLesson } from '../../src/kit/lesson';
import { quaternion } from '../../src/kit/params';
import { formatExponent, formatNumber, formatQuaternion, listSeparator, MINUS } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import { compute, sceneModel } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';

export { compute, sceneModel, type AlgebraModel, type AlgebraSceneModel } from './model';

/** Examples: each one p and q, on the controls' 0.01 grid; its label is the text slot `example-<id>`. */
export const PRESETS: readonly { id: string; p: Quat; q: Quat }[] = [
  { id: 'ij', p: [0, 1, 0, 0], q: [0, 0, 1, 0] },
  { id: 'parallel', p: [1, 0.5, 1, 0], q: [0.5, 1, 2, 0] },
  { id: 'annex', p: [0, 1, 1, 1], q: [0, 0, -0.71, 0.71] },
  { id: 'unit', p: [1, 0.5, 0.5, 1.5], q: [0.6, 0, 0.8, 0] },
  { id: 'zero', p: [1, 0.5, 0.5, 1.5], q: [0, 0, 0, 0] },
];

/** What each example button sets, in one click (tests/unit/lessons/exercises-unsolved.test.ts checks none answers an exercise). */
export const examples = PRESETS.map((x) => ({ id: x.id, patch: { p: x.p, q: x.q } }));

export const params = [
  quaternion('p', { fr: 'p = [p₀, p⃗]', en: 'p = [p₀, p⃗]' }, { min: -2, max: 2, step: 0.01, default: [1, 0.5, 0.5, 1.5], allowZero: true }),
  quaternion('q', { fr: 'q = [q₀, q⃗]', en: 'q = [q₀, q⃗]' }, { min: -2, max: 2, step: 0.01, default: [0.5, -0.5, 1, 0.5], allowZero: true }),
] as const;

const sameQuat = (a: Quat, b: Quat) => a.every((x, k) => x === b[k]);

// ---- short live values for the text -------------------------------------------------------

/** [q0, (q1, q2, q3)] */
export const bracketText = (q: Quat, lang: Lang) => formatQuaternion(q, 2, lang);
/** q0 + q1 i + q2 j + q3 k, zero terms left out. */
export function hamiltonText(q: Quat, lang: Lang): string {
  const parts: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const x = q[k]!;
    if (x === 0) return;
    const mag = formatNumber(Math.abs(x), 2, lang);
    const body = unit && mag === '1' ? unit : `${mag}${unit ? ' ' + unit : ''}`;
    parts.push(parts.length === 0 ? (x < 0 ? MINUS + body : body) : `${x < 0 ? MINUS : '+'} ${body}`);
  });
  return parts.length ? parts.join(' ') : '0';
}
/** The annex's pair of q: a = q0 + q1 i, b = q2 + q3 i. */
export function pairText(q: Quat, lang: Lang): string {
  const { a, b } = toComplexPair(q);
  const z = (re: number, im: number) => `${formatNumber(re, 2, lang)} ${im < 0 ? MINUS : '+'} ${formatNumber(Math.abs(im), 2, lang)} i`;
  return `a = ${z(a.re, a.im)}${listSeparator(lang)}b = ${z(b.re, b.im)}`;
}

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: [
    { id: 'parts' }, { id: 'rules' }, { id: 'group' }, { id: 'divide' }, { id: 'pairs' }, { id: 'annex' }, { id: 'print' }, { id: 'ours' }, { id: 'class' }, { id: 'commute' },
  ],
  compute,
  sceneModel,
  // the words of the examples and of the annex's console (page.ts), and of Hamilton's table (table.ts)
  partSlots: [
    'examples-heading', 'examples-note', 'examples-loaded', 'console-title', 'console-printed', 'console-ours', 'console-gap', 'console-class',
    'example-ij', 'example-parallel', 'example-annex', 'example-unit', 'example-zero',
    'table-title', 'table-hint', 'table-caption', 'table-corner', 'table-neutral', 'table-square', 'table-pair-cycle',
    'table-pair-against', 'table-in-pq', 'table-sum-pq', 'table-sum-qp', 'table-same', 'table-differ',
  ],
  status: (m) => (m.qInv === null ? { kind: 'degenerate', slot: 'status-q-zero' } : m.commute ? { kind: 'info', slot: 'status-commute' } : null),
  statusSlots: ['status-q-zero', 'status-commute'],
  panels: [
    { name: 'p', kind: 'vector', value: (m) => m.p, formula: 'p', steps: [0] },
    { name: 'q', kind: 'vector', value: (m) => m.q, formula: 'q', steps: [0] },
    { name: 'pPlusQ', kind: 'vector', value: (m) => m.sum, formula: 'sum', steps: [1] },
    { name: 'pq', kind: 'vector', value: (m) => m.pq, formula: 'pq', steps: [1, 4, 9] },
    { name: 'qp', kind: 'vector', value: (m) => m.qp, formula: 'qp', steps: [9] },
    { name: 'pqMinusQp', kind: 'vector', value: (m) => m.diff, formula: 'diff', steps: [9] },
    { name: 'pCrossQ', kind: 'vector', value: (m) => m.cross, formula: 'cross', steps: [9] },
    { name: 'qConj', kind: 'vector', value: (m) => m.qConj, formula: 'conj', steps: [2] },
    { name: 'qNorm', kind: 'scalar', value: (m) => m.qNorm, formula: 'norm', steps: [2] },
    { name: 'qInv', kind: 'vector', value: (m) => m.qInv, formula: 'inv', steps: [2] },
    { name: 'qqInv', kind: 'vector', value: (m) => m.qqInv, formula: 'qqInv', steps: [2] },
    { name: 'pOverQ', kind: 'vector', value: (m) => m.pOverQ, formula: 'divide', steps: [3] },
    { name: 'qInvP', kind: 'vector', value: (m) => m.qInvP, formula: 'qInvP', steps: [3] },
    { name: 'complexPair', kind: 'vector', value: (m) => m.complexPair, formula: 'pairs', steps: [4] },
    { name: 'pairGap', kind: 'scalar', value: (m) => m.pairGap, formula: 'pairGap', steps: [4] },
    { name: 'qpqInv', kind: 'vector', value: (m) => m.qpqInv, formula: 'qpqInv', steps: [5] },
    { name: 'annexQP', kind: 'vector', value: (m) => m.annex.qp, formula: 'annexQP', steps: [5] },
    { name: 'annexResult', kind: 'vector', value: (m) => m.annex.result, formula: 'annexResult', steps: [5] },
    { name: 'annexPoint', kind: 'vector', value: (m) => m.annex.point, formula: 'annexPoint', steps: [5] },
    { name: 'annexGap', kind: 'scalar', value: (m) => m.annex.gap, formula: 'annexGap', steps: [7] },
  ],
  formulas,
  prose: ['rules', 'group', 'product', 'commute', 'pairs', 'annex', 'class'],
  exercises: [
    { id: 'ji', kind: 'choice', options: ['k', 'minus-k', 'i', 'minus-one'], answer: 'minus-k' },
    {
      id: 'commute',
      kind: 'state',
      // the default p kept, q changed so that pq = qp with q⃗ ≠ 0: q⃗ must be a multiple of p⃗
      // (the example buttons change p too, so none of them answers this)
      check: (p, m) => sameQuat(p.p, params[0].default) && m.commute && length(m.qVec) > 0,
    },
    {
      id: 'unit',
      kind: 'state',
      // q⁻¹ = q̄ exactly when ‖q‖ = 1; four non-zero components rule out ±1 and the example button
      check: (_p, m) => m.qInv !== null && Math.abs(m.qNorm - 1) < 1e-9 && m.q.every((x) => x !== 0),
    },
    { id: 'difference', kind: 'choice', options: ['zero', 'pure', 'real'], answer: 'pure' },
    { id: 'pq-by-hand', kind: 'entry' },
    { id: 'inverse-by-hand', kind: 'entry' },
  ],
  live: (m, _p, lang) => ({
    pBracket: bracketText(m.p, lang),
    qBracket: bracketText(m.q, lang),
    pHamilton: hamiltonText(m.p, lang),
    qHamilton: hamiltonText(m.q, lang),
    pPair: pairText(m.p, lang),
    qPair: pairText(m.q, lang),
    scalarPart: formatNumber(m.pq[0], 2, lang),
    dot: formatNumber(dot(m.pVec, m.qVec), 2, lang),
    diffGap: formatExponent(m.diffGap, lang),
    pairGap: formatExponent(m.pairGap, lang),
    qqInvGap: formatExponent(m.qqInvGap, lang),
    qNorm2: m.qNorm === 0 ? '0' : formatNumber(m.qNorm * m.qNorm, 4, lang),
    annexGap: formatExponent(m.annex.gap, lang),
    pOverQ: formatQuaternion(m.pOverQ, 2, lang),
    normProduct: `${formatNumber(norm(m.pq), 4, lang)} = ${formatNumber(m.pNorm, 4, lang)} × ${formatNumber(m.qNorm, 4, lang)}`,
  }),
  entries: () => import('./entries'),
  scene: () => import('./scene'),
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D : les parties vectorielles p⃗ et q⃗, leur produit vectoriel p⃗ ∧ q⃗, et les parties vectorielles de pq et de qp, qui diffèrent de 2 p⃗ ∧ q⃗.',
    en: '3D view: the vector parts p⃗ and q⃗, their cross product p⃗ ∧ q⃗, and the vector parts of pq and qp, which differ by 2 p⃗ ∧ q⃗.',
  },
  describeView,
});
