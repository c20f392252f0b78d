/**
 * Numbers as the kit shows them: in formula panels (`formatEntries`), in the lessons' text
 * (`formatNumber`, `formatVector`… with a language), in input fields (`formatForInput`) and
 * in the page contract's `data-values` (`fullPrecision`). Pure: no DOM.
 *
 * One rule per language, for every number a reader reads (panels, captions, status, step text,
 * page parts, labels in the 3D view): French writes a decimal comma and separates coordinates
 * with « ; » (`(0,50 ; −1)`, a narrow no-break space before the « ; »), English a decimal point and « , » (`(0.50, −1)`). Why: a French
 * reader is taught and writes 0,5 (the comma is the French decimal mark, ISO 80000-1 allows
 * both), and a page that showed 0.3333 in its matrices but 1,20 in its captions read as two
 * conventions. What is code or data, not read as prose, keeps the point in every language:
 * copy-as-code (src/kit/code-export.ts, valid gl-matrix, GLSL, three.js or NumPy), the
 * `data-values` JSON of the page contract, the URL and the input fields (`formatForInput`,
 * which the browser's number fields parse). Without a language a number is written with a point.
 *
 * A number distinguishes what is exact from what is rounded: an exact integer is printed plainly
 * (`1`), anything else with a fixed number of decimals (`0.50`, `1.00` for 0.9999999). A matrix
 * or vector uses one format for all its entries (`formatEntries`): plain integers when every
 * entry is one, else every entry with the same decimals (`−6.0000` beside `−4.0000`, never `−6`
 * beside `−4.0000`); a zero stays `0` there, as MATLAB's `format short` writes it, so the
 * zeros that give a matrix its shape stand out. The display minus is U+2212 (−), never a hyphen,
 * and never `-0`.
 */
import type { Lang } from './i18n';

/** Decimals a panel may show. */
export type Decimals = 2 | 4 | 6;

/** The display minus sign, U+2212. */
export const MINUS = '\u2212';

/** What a panel shows for NaN or ±Infinity: an em dash, never the text NaN or Infinity. */
export const NOT_FINITE = '\u2014';

/**
 * The number x as a formula panel shows it.
 * - non-finite → `—` (the panel marks the entry; see NOT_FINITE);
 * - an exact integer (0, −0, ±1, 42…) → plainly, `0`, `1`, `−1`, `42` (from 1e21 on, in
 *   JavaScript's exponent form, `1e+21`: every double that large is an integer);
 * - anything else → fixed to `decimals`, `0.50`, `−0.7071`; a value that rounds to zero
 *   at that precision is `0` (never `-0.00` nor `0.00`).
 * @param x the value
 * @param decimals 2, 4 or 6 (default 4)
 * @param lang the language of the text it goes in: `fr` writes a decimal comma (`0,50`);
 *   `en` or none a point
 * @returns display text with a U+2212 minus sign
 */
export function formatNumber(x: number, decimals: Decimals = 4, lang?: Lang): string {
  if (!Number.isFinite(x)) return NOT_FINITE;
  if (Number.isInteger(x)) return inLanguage(withMinus(shortest(x)), lang);
  const fixed = x.toFixed(decimals);
  return Number(fixed) === 0 ? '0' : inLanguage(withMinus(fixed), lang);
}

/**
 * The entries of one matrix or vector as a panel shows them, in one format (see the header):
 * when every finite entry is an exact integer, each as `formatNumber` writes it (`−6`, `0`, `1`);
 * otherwise each finite entry fixed to `decimals` (`−6.0000`, `0.7071`), one that rounds to
 * zero at that precision `0`, and a non-finite one `—`.
 * @param values the entries, in any order (the strings come back in the same order)
 * @param decimals 2, 4 or 6
 * @param lang the page's language: `fr` writes a decimal comma
 * @returns one display text per entry
 */
export function formatEntries(values: ArrayLike<number>, decimals: Decimals, lang?: Lang): string[] {
  // plain loops: every panel formats its entries on every update
  let integers = true;
  for (let k = 0; k < values.length && integers; k++) {
    const x = values[k]!;
    if (Number.isFinite(x) && !Number.isInteger(x)) integers = false;
  }
  const out = new Array<string>(values.length);
  for (let k = 0; k < values.length; k++) {
    const x = values[k]!;
    if (integers) out[k] = formatNumber(x, decimals, lang);
    else if (!Number.isFinite(x)) out[k] = NOT_FINITE;
    else {
      const fixed = x.toFixed(decimals);
      out[k] = Number(fixed) === 0 ? '0' : inLanguage(withMinus(fixed), lang);
    }
  }
  return out;
}

/**
 * What separates the items of a list of numbers in a language: « ; » in French, where the
 * comma is the decimal mark, with the narrow no-break space French prints before it (U+202F,
 * so a line never starts with « ; ») and a plain space after; « , » in English.
 * @param lang the page's language
 */
export function listSeparator(lang: Lang): string {
  return lang === 'fr' ? '\u202f; ' : ', ';
}

/**
 * Numbers as a list in a language, without brackets: `0,50 ; 1` or `0.50, 1`; each as
 * `formatNumber` writes it.
 * @param values the numbers
 * @param decimals 2, 4 or 6
 * @param lang the page's language
 */
export function formatList(values: readonly number[], decimals: Decimals, lang: Lang): string {
  return values.map((x) => formatNumber(x, decimals, lang)).join(listSeparator(lang));
}

/**
 * A vector (or any tuple of coordinates) in parentheses, in a language: `(0,50 ; −1 ; 2)` in
 * French, `(0.50, −1, 2)` in English; null (an undefined vector) is `—`.
 * @param v the coordinates
 * @param decimals 2, 4 or 6
 * @param lang the page's language
 */
export function formatVector(v: readonly number[] | null, decimals: Decimals, lang: Lang): string {
  return v === null ? NOT_FINITE : `(${formatList(v, decimals, lang)})`;
}

/**
 * A quaternion as the slides bracket it, scalar part first: `[q0 ; (q1 ; q2 ; q3)]` in
 * French, `[q0, (q1, q2, q3)]` in English; null is `—`.
 * @param q the quaternion, scalar first
 * @param decimals 2, 4 or 6
 * @param lang the page's language
 */
export function formatQuaternion(q: readonly [number, number, number, number] | null, decimals: Decimals, lang: Lang): string {
  if (q === null) return NOT_FINITE;
  return `[${formatNumber(q[0], decimals, lang)}${listSeparator(lang)}${formatVector(q.slice(1), decimals, lang)}]`;
}

/**
 * An angle in degrees with its sign: `30°`, `12,50°`, `−90°`.
 * @param degrees the angle, in degrees
 * @param decimals 2, 4 or 6
 * @param lang the page's language
 */
export function formatDegrees(degrees: number, decimals: Decimals, lang: Lang): string {
  const text = formatNumber(degrees, decimals, lang);
  return text === NOT_FINITE ? text : `${text}°`;
}

/**
 * A small quantity (a rounding error, a gap between two results) in exponent form with one
 * decimal, `3.1e−9` (`3,1e−9` in French); an exact 0 is `0`, a non-finite or null value `—`.
 * @param x the value
 * @param lang the page's language; none writes a point
 */
export function formatExponent(x: number | null, lang?: Lang): string {
  if (x === null || !Number.isFinite(x)) return NOT_FINITE;
  if (x === 0) return '0';
  const [mantissa, exponent] = x.toExponential(1).split('e') as [string, string];
  const power = exponent.startsWith('+') ? exponent.slice(1) : exponent;
  return inLanguage(withMinus(mantissa), lang) + 'e' + withMinus(power);
}

/**
 * The shortest ASCII decimal text that reads back as exactly x (JavaScript's own
 * shortest round-trip form), with −0 written `0`. Exponent notation appears only
 * where JavaScript uses it (|x| < 1e-6 or ≥ 1e21). Non-finite values give `NaN`,
 * `Infinity`, `-Infinity`: callers that must not emit those check first.
 */
export function shortest(x: number): string {
  return x === 0 ? '0' : String(x);
}

/**
 * The value to put in an `<input>`: ASCII, shortest round-trip (`shortest`), and the
 * empty string for a non-finite value (an empty field rather than the text NaN).
 */
export function formatForInput(x: number): string {
  return Number.isFinite(x) ? shortest(x) : '';
}

/**
 * The value for a `data-values` JSON array: x itself at full precision, −0 as 0, and
 * null for NaN or ±Infinity (JSON has no such numbers; JSON.stringify would write null
 * anyway, this makes it explicit and typed).
 */
export function fullPrecision(x: number): number | null {
  if (!Number.isFinite(x)) return null;
  return x === 0 ? 0 : x;
}

function withMinus(text: string): string {
  return text.startsWith('-') ? MINUS + text.slice(1) : text;
}

/** Fixed-point text with the decimal mark of the language (a comma in French). */
function inLanguage(text: string, lang: Lang | undefined): string {
  return lang === 'fr' ? text.replace('.', ',') : text;
}
