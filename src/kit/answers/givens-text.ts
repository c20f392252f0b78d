/**
 * An entry exercise's givens as the page writes them under its question (dom/entry-exercise.ts)
 * and the guide's answer key does (src/guide/answer-key.ts): each given's symbol, its value in the
 * page's language (a decimal comma in French) and its unit, in the order of `givenSymbols`. Pure.
 */
import type { EntryExerciseSpec, Givens } from '../exercises';
import type { Lang } from '../i18n';
import { formatNumber } from '../format';

export function givensText(ex: Pick<EntryExerciseSpec, 'givenSymbols'>, given: Givens, lang: Lang): string {
  const sep = lang === 'fr' ? '\u202f; ' : ', ';
  return Object.entries(ex.givenSymbols)
    .map(([k, { symbol, unit }]) => `${symbol} = ${formatNumber(given[k] ?? NaN, 4, lang)}${unit}`)
    .join(sep);
}
