/**
 * Counted phrases in the page's language: « 1 point est déplacé », « 3 points sont déplacés »,
 * "1 point is moved", "3 points are moved". A lesson gives each form of its phrase with `{n}`
 * where the count goes; the form is chosen by the language's plural rule (Intl.PluralRules:
 * in French 0 and 1 take the singular, in English only 1) and the count is written as the
 * page writes integers (« 104 000 » with a narrow no-break space U+202F in French, "104,000"
 * in English). Pure; no DOM.
 */
import type { Lang } from './i18n';

/** The forms of one phrase; `{n}` is replaced by the count. `zero` (optional) is used for 0 in every language: « aucun point ». */
export interface PluralForms {
  readonly one: string;
  readonly other: string;
  readonly zero?: string;
}

const rules: Partial<Record<Lang, Intl.PluralRules>> = {};
const groupings: Partial<Record<Lang, Intl.NumberFormat>> = {};

/** The language's plural category of n: 'one' or 'other' (French's 'many', for millions, counts as 'other'). */
export function pluralCategory(lang: Lang, n: number): 'one' | 'other' {
  const rule = (rules[lang] ??= new Intl.PluralRules(lang));
  return rule.select(n) === 'one' ? 'one' : 'other';
}

/**
 * An integer count as the page writes it: groups of three digits, separated by U+202F in
 * French (« 104 000 ») and by a comma in English ("104,000"); a minus sign U+2212.
 */
export function formatCount(lang: Lang, n: number): string {
  const format = (groupings[lang] ??= new Intl.NumberFormat(lang === 'fr' ? 'fr-FR' : 'en-GB', { maximumFractionDigits: 0, useGrouping: true }));
  // French groups with U+202F in current ICU and with U+00A0 in older ones: always the narrow one
  const text = format.format(n).replace('-', '\u2212');
  return lang === 'fr' ? text.replace(/[ \u00a0\u202f]/g, '\u202f') : text;
}

/**
 * The phrase for n in this language.
 * @example plural('fr', 1, { one: '{n} point est déplacé', other: '{n} points sont déplacés' }) // « 1 point est déplacé »
 * @param lang the page's language
 * @param n the count (an integer)
 * @param forms the phrase's forms in that language
 */
export function plural(lang: Lang, n: number, forms: PluralForms): string {
  const form = n === 0 && forms.zero !== undefined ? forms.zero : forms[pluralCategory(lang, n)];
  return form.replace(/\{n\}/g, formatCount(lang, n));
}
