/**
 * A lesson's parameters in the URL query: read (`parseParams`), written (`serializeParams`), and
 * the kit's own keys (`parseKitOptions`). Each parameter is read, fitted and written by its kind
 * (registry.ts). Pure: takes URLSearchParams or strings and returns data; no DOM.
 *
 * Every value read is valid: finite, inside its range, on its step grid (min + k·step, rounded to
 * the step's decimals, so 29.999999999 is 30), never −0.
 * - A URL value that is missing takes the default silently.
 * - A URL value that is not a valid value (not a number, NaN, Infinity, empty, wrong component
 *   count, a choice not offered, a zero quaternion where none is allowed) takes the default and
 *   yields an 'invalid' notice.
 * - A number outside its range is clamped to it with a 'clamped' notice — except an angle
 *   declared with `wrap`, which is wrapped into its range silently (same angle).
 * - Snapping onto the step grid is silent: it is what the control would do.
 * A composite kind says how it reads its parts (chain.ts, lattice.ts).
 */
import type { ParamSpec, ParamValue, ParamValues, ValueOf } from './kinds';
import { kindOf } from './registry';

/**
 * Why a URL value was not used as given. The DOM layer turns it into a visible, translated
 * message. `given` is the raw text, cut to 40 characters with control and bidi characters
 * replaced: show it as TEXT (textContent), never as HTML.
 */
export interface Notice {
  /** The URL key: a parameter name, or 'lang' / 'present' / 'embed'. */
  readonly param: string;
  /** 'invalid': the default was used; 'clamped': the value was brought into range. */
  readonly kind: 'invalid' | 'clamped';
  readonly given: string;
  /** The value used, in URL syntax (`30`, `0,-1,1`); null when the kit chooses (lang). */
  readonly used: string | null;
}

/** The result of reading a query: valid values for every parameter, and what was fixed. */
export interface ParsedParams<S extends readonly ParamSpec[]> {
  readonly values: ParamValues<S>;
  readonly notices: readonly Notice[];
}

/**
 * Reads one parameter from its URL text. null (the key is absent) gives the default silently;
 * any other text gives a valid value and, when the text was not used as given, a notice.
 */
export function parseParam<P extends ParamSpec>(spec: P, text: string | null): { value: ValueOf<P>; notice: Notice | null } {
  if (text === null) return { value: spec.default as ValueOf<P>, notice: null };
  const kind = kindOf(spec);
  const candidate = kind.read(spec, text);
  const { value, status } = candidate === undefined ? { value: spec.default, status: 'invalid' as const } : kind.fit(spec, candidate);
  const notice: Notice | null =
    status === 'ok' ? null : { param: spec.name, kind: status, given: safeGiven(text), used: kind.write(spec, value as never) };
  return { value: value as ValueOf<P>, notice };
}

/**
 * Reads every parameter from a query (`'?rho=6&theta=30'`, `'rho=6'` or URLSearchParams).
 * Unknown keys are ignored (lang, present and embed are read by `parseKitOptions`); of a repeated
 * key the first occurrence counts. Never throws on any query.
 * @throws RangeError when two declarations share a name (a programming error)
 */
export function parseParams<S extends readonly ParamSpec[]>(specs: S, query: URLSearchParams | string): ParsedParams<S> {
  assertUniqueNames(specs);
  const q = typeof query === 'string' ? new URLSearchParams(query) : query;
  const values: Record<string, ParamValue> = {};
  const notices: Notice[] = [];
  for (const spec of specs) {
    const { value, notice } = parseParam(spec, q.get(spec.name));
    values[spec.name] = value;
    if (notice) notices.push(notice);
  }
  return { values: values as ParamValues<S>, notices };
}

/** A yes/no key of the kit (`present`, `embed`): `1`, `true` or bare is on; `0`, `false` or absent off; anything else off, with a notice. */
function flag(q: URLSearchParams, key: 'present' | 'embed', notices: Notice[]): boolean {
  const text = q.get(key);
  const word = text?.trim().toLowerCase();
  const on = word === '1' || word === 'true' || word === '';
  if (text !== null && !on && word !== '0' && word !== 'false') notices.push({ param: key, kind: 'invalid', given: safeGiven(text), used: '0' });
  return on;
}

/**
 * The kit's own query keys: `lang=fr|en` (case-insensitive; absent or invalid → null, the kit
 * picks), `present=1` (presenting) and `embed=1` (the lesson alone, for an iframe), each also
 * `true` or bare; `0`/`false` or absent → false.
 */
export function parseKitOptions(query: URLSearchParams | string): { lang: 'fr' | 'en' | null; present: boolean; embed: boolean; notices: readonly Notice[] } {
  const q = typeof query === 'string' ? new URLSearchParams(query) : query;
  const notices: Notice[] = [];
  const langText = q.get('lang');
  const langWord = langText?.trim().toLowerCase();
  const lang = langWord === 'fr' || langWord === 'en' ? langWord : null;
  if (langText !== null && lang === null) notices.push({ param: 'lang', kind: 'invalid', given: safeGiven(langText), used: null });
  const present = flag(q, 'present', notices);
  const embed = flag(q, 'embed', notices);
  return { lang, present, embed, notices };
}

/**
 * The query string (without '?') holding every parameter, in declaration order, then
 * `lang`, `present=1` and `embed=1` when given. Numbers are shortest-exact (`30`, `0.25`, no trailing
 * zeros), vectors `x,y,z` with literal commas. Values are fitted by their kind first, so the
 * URL is always valid; for valid values parseParams(serializeParams(v)).values equals v.
 */
export function serializeParams<S extends readonly ParamSpec[]>(
  specs: S,
  values: ParamValues<S>,
  extra: { lang?: 'fr' | 'en' | null; present?: boolean; embed?: boolean } = {},
): string {
  const byName = values as Record<string, ParamValue>;
  const parts = specs.map((s) => {
    const kind = kindOf(s);
    const text = kind.write(s, kind.fit(s, byName[s.name]).value as never);
    return `${s.name}=${kind.encode ? kind.encode(text) : encodeValue(text)}`;
  });
  if (extra.lang) parts.push(`lang=${extra.lang}`);
  if (extra.present) parts.push('present=1');
  if (extra.embed) parts.push('embed=1');
  return parts.join('&');
}

const GIVEN_LENGTH = 40;

function assertUniqueNames(specs: readonly ParamSpec[]): void {
  const seen = new Set<string>();
  for (const s of specs) {
    if (seen.has(s.name)) throw new RangeError(`parameter '${s.name}' is declared twice`);
    seen.add(s.name);
  }
}

// Percent-encodes for a query but keeps the commas of vectors readable (`axis=0,-1,1`).
function encodeValue(text: string): string {
  return encodeURIComponent(text).replace(/%2C/gi, ',');
}

// The raw text as a notice may show it: at most 40 characters (then '…'), with control
// and bidirectional-override characters replaced by U+FFFD so it cannot garble the page.
function safeGiven(text: string): string {
  const chars = Array.from(text.slice(0, 2 * GIVEN_LENGTH + 2));
  const cut = chars.length > GIVEN_LENGTH ? chars.slice(0, GIVEN_LENGTH).join('') + '…' : chars.join('');
  // eslint-disable-next-line no-control-regex -- replacing control characters is the point
  return cut.replace(/[\u0000-\u001f\u007f-\u009f\u200e\u200f\u202a-\u202e\u2066-\u2069]/g, '\ufffd');
}
