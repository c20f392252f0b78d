/**
 * The quaternion-algebra lesson's 3D view in words (lesson.ts `describeView`,
 * src/kit/view-words.ts): the vector parts p⃗ and q⃗, and the arrows the step adds (model.ts SHOWN,
 * the table the scene draws from).
 */
import type { Lang } from '../../src/kit/i18n';
import { formatDegrees, formatVector } from '../../src/kit/format';
import { degrees } from '../../src/kit/params';
import { SHOWN, STEP, type AlgebraModel } from './model';

const WORDS = {
  fr: {
    parts: (p: string, q: string) => `Les parties vectorielles p⃗ = ${p} et q⃗ = ${q}, depuis O`,
    pq: (pq: string) => `, et pq⃗ = ${pq}, la partie vectorielle de pq`,
    qConj: (v: string) => `, et −q⃗ = ${v}, la partie vectorielle de q̄`,
    rotated: (v: string, theta: string) => `, et la partie vectorielle de q p q⁻¹, ${v}, atteinte depuis p⃗ en tournant de ${theta} autour de q⃗`,
    still: ', et q p q⁻¹ = p, car q⃗ = 0',
    commute: (c: string, pq: string, qp: string) => ` ; p⃗ ∧ q⃗ = ${c}, et pq⃗ = ${pq} et qp⃗ = ${qp} sont à 2 p⃗ ∧ q⃗ l’un de l’autre`,
    parallel: ' : p⃗ et q⃗ sont parallèles, donc pq = qp',
  },
  en: {
    parts: (p: string, q: string) => `The vector parts p⃗ = ${p} and q⃗ = ${q}, from O`,
    pq: (pq: string) => `, and pq⃗ = ${pq}, the vector part of pq`,
    qConj: (v: string) => `, and −q⃗ = ${v}, the vector part of q̄`,
    rotated: (v: string, theta: string) => `, and the vector part of q p q⁻¹, ${v}, reached from p⃗ by a turn of ${theta} about q⃗`,
    still: ', and q p q⁻¹ = p, since q⃗ = 0',
    commute: (c: string, pq: string, qp: string) => `; p⃗ ∧ q⃗ = ${c}, and pq⃗ = ${pq} and qp⃗ = ${qp} are 2 p⃗ ∧ q⃗ apart`,
    parallel: ': p⃗ and q⃗ are parallel, so pq = qp',
  },
} as const;

export function describeView(m: AlgebraModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const shown = SHOWN[step] ?? SHOWN[STEP.commute]!;
  const [pq, qp] = [v(m.pq.slice(1)), v(m.qp.slice(1))];
  let text = w.parts(v(m.pVec), v(m.qVec));
  if (shown.includes('qp')) text += w.commute(v(m.cross), pq, qp) + (m.commute ? w.parallel : '');
  else if (shown.includes('pq')) text += w.pq(pq);
  else if (shown.includes('qConj')) text += w.qConj(v(m.qVec.map((x) => -x + 0)));
  else if (shown.includes('rotated') && m.qpqInv) text += m.rotation ? w.rotated(v(m.qpqInv.slice(1)), formatDegrees(degrees(m.rotation.theta), 2, lang)) : w.still;
  return `${text}.`;
}
