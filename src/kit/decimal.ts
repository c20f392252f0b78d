/**
 * Numbers typed as written (DESIGN.md, "What every page exposes"; issue 18): a number field reads
 * the page's decimal mark and the other one, so a French student's `0,5` is 0.5 (a browser's
 * `type="number"` field read it as 5, silently), and what it cannot read is refused with a
 * message, never changed. Pure: no DOM.
 *
 * A field shows its value with the page's mark (`0,5` on a French page, `0.5` on an English one),
 * as the page's text writes it. Thousands separators are never read (`1 000`, `1,000.5` are
 * refused, not guessed): in a field a comma is a decimal mark, in either language.
 */
import type { Lang } from './i18n';
import { formatForInput } from './format';

// an optional sign (the hyphen, the plus, or U+2212 as the page prints minus), digits with at most
// one decimal mark (either one), an optional exponent
const DECIMAL = /^([+\-\u2212]?)(\d*)(?:[.,](\d*))?(?:[eE]([+\-\u2212]?\d+))?$/;

/**
 * The number a learner typed, or null when the text is not one.
 * @param text what the field holds (spaces around it are ignored; no-break spaces too)
 * @returns the number, or null for an empty text, a lone sign or mark, two marks, letters…
 */
export function parseDecimal(text: string): number | null {
  const t = text.replace(/^[\s\u00a0\u202f]+|[\s\u00a0\u202f]+$/g, '');
  const m = DECIMAL.exec(t);
  if (!m) return null;
  const [, sign, whole = '', fraction = '', exponent] = m;
  if (whole === '' && fraction === '') return null;
  const minus = sign === '-' || sign === '\u2212';
  const x = Number(`${minus ? '-' : ''}${whole || '0'}.${fraction || '0'}${exponent === undefined ? '' : `e${exponent.replace('\u2212', '-')}`}`);
  return Number.isFinite(x) ? x : null;
}

/**
 * A value as a field shows it: shortest round trip (`formatForInput`) with the page's decimal mark.
 * `parseDecimal` reads it back exactly.
 */
export function formatDecimalField(x: number, lang: Lang): string {
  const s = formatForInput(x);
  return lang === 'fr' ? s.replace('.', ',') : s;
}
