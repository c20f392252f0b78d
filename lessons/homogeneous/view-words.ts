/**
 * The homogeneous lesson's words made in TypeScript: a factor as the page writes it (`stepText`),
 * and the 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): the house under the
 * chain, the probe and its image, the ghost of the other order, and what the step adds (the house
 * after each factor at the first step; T and the columns of R at the blocks step).
 */
import type { Lang } from '../../src/kit/i18n';
import { formatNumber, formatVector } from '../../src/kit/format';
import type { ChainStep } from '../../src/kit/params';
import { W_EPSILON } from './house';
import type { HomogeneousModel } from './model';

/** The steps the picture changes at (steps: chain, product, point, order, row, blocks, projective), as the scene draws them. */
const STEP = { chain: 0, blocks: 5 } as const;

/** A step as the page writes it: T(2, 0, 0), Rz(90°), S(1.5, 1, 1.5). */
export function stepText(step: ChainStep, lang: Lang): string {
  return step.op === 'T' || step.op === 'S' ? `${step.op}${formatVector(step.args, 2, lang)}` : `${step.op}(${formatNumber(step.args[0]!, 2, lang)}°)`;
}

/** k in subscript digits: M₁, M₁₂. */
export const subscript = (k: number) => String(k).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!);

const WORDS = {
  fr: {
    then: ', puis ',
    none: 'aucune transformation (M = I)',
    house: (chain: string, projective: string) => `La maison transformée par ${chain}${projective}, en couleurs, à côté de la maison de départ en gris`,
    projective: (row: string) => ` avec la dernière ligne ${row}`,
    point: (P: string, image: string) => ` ; P en ${P} a pour image P′ en ${image}.`,
    infinity: 'l’infini',
    ghost: (a: string, b: string, at: string) => ` Le fantôme orange échange ${a} et ${b} : P′ y serait en ${at}.`,
    same: (a: string, b: string) => ` ${a} et ${b} commutent : les deux ordres donnent la même maison, sans fantôme.`,
    lost: (a: string, b: string) => ` Le fantôme qui échange ${a} et ${b} passe par l’infini et n’est pas dessiné.`,
    stages: ' La maison est aussi dessinée après chaque facteur, numérotée.',
    blocks: (T: string) => ` T = ${T} est dessiné depuis O, et R·i, R·j, R·k au bout de T.`,
    w: (a: string, b: string) => ` Sur la maison, w′ va de ${a} à ${b}.`,
    singular: ' det M = 0 : la maison est aplatie.',
  },
  en: {
    then: ', then ',
    none: 'no transformation (M = I)',
    house: (chain: string, projective: string) => `The house transformed by ${chain}${projective}, in colour, beside the starting house in grey`,
    projective: (row: string) => ` with the last row ${row}`,
    point: (P: string, image: string) => `; P at ${P} goes to P′ at ${image}.`,
    infinity: 'infinity',
    ghost: (a: string, b: string, at: string) => ` The orange ghost swaps ${a} and ${b}: there P′ would be at ${at}.`,
    same: (a: string, b: string) => ` ${a} and ${b} commute: both orders give the same house, and no ghost.`,
    lost: (a: string, b: string) => ` The ghost that swaps ${a} and ${b} goes through infinity and is not drawn.`,
    stages: ' The house is also drawn after each factor, numbered.',
    blocks: (T: string) => ` T = ${T} is drawn from O, and R·i, R·j, R·k at its tip.`,
    w: (a: string, b: string) => ` Over the house, w′ goes from ${a} to ${b}.`,
    singular: ' det M = 0: the house is flattened.',
  },
} as const;

export function describeView(m: HomogeneousModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const chain = m.factors.length ? m.factors.map((f) => stepText(f.step, lang)).join(w.then) : w.none;
  const { P: row, E } = m.blocks;
  let text = w.house(chain, m.affine ? '' : w.projective(v([...row, E]))) + w.point(v(m.P.slice(0, 3)), m.point ? v(m.point) : w.infinity);
  const g = m.ghost;
  if (g) {
    const [a, b] = [`M${subscript(g.k)}`, `M${subscript(g.k + 1)}`];
    const gw = g.Pprime[3];
    if (g.same) text += w.same(a, b);
    else if (!g.drawable || Math.abs(gw) <= W_EPSILON) text += w.lost(a, b);
    else text += w.ghost(a, b, v([g.Pprime[0] / gw, g.Pprime[1] / gw, g.Pprime[2] / gw]));
  }
  if (m.problem === 'singular') text += w.singular;
  else if (step === STEP.chain && m.factors.length > 1) text += w.stages;
  else if (step === STEP.blocks && m.affine) text += w.blocks(v(m.blocks.T));
  else if (!m.affine) text += w.w(formatNumber(m.wRange[0], 2, lang), formatNumber(m.wRange[1], 2, lang));
  return text;
}
