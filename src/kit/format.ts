/**
 * Numbers as the kit shows them: in formula panels (`formatNumber`), in input fields
 * (`formatForInput`) and in the page contract's `data-values` (`fullPrecision`).
 * Pure: no DOM.
 *
 * A panel distinguishes what is exact from what is rounded: an exact 0, ±1 or integer is
 * printed plainly (`1`), anything else with a fixed number of decimals (`0.50`, `1.00` for
 * 0.9999999). The display minus is U+2212 (−), never a hyphen, and never `-0`.
 */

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
 * @returns display text with a U+2212 minus sign
 */
export function formatNumber(x: number, decimals: Decimals = 4): string {
  if (!Number.isFinite(x)) return NOT_FINITE;
  if (Number.isInteger(x)) return withMinus(shortest(x));
  const fixed = x.toFixed(decimals);
  return Number(fixed) === 0 ? '0' : withMinus(fixed);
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
