/**
 * Lesson parameters: declared as data, validated, and mapped to and from the URL query. This is
 * the facade lessons and tests import: the builders (`angle()`, `vec3()`…), `parseParams`,
 * `serializeParams`, `clampValue`; each kind's own rules live in its module under params/
 * (parse, clamp, serialise, compare, control), found through params/registry.ts.
 * Pure: takes URLSearchParams or strings and returns data; no DOM.
 *
 * Units: values are held in INTERFACE units, the numbers the URL and the controls hold —
 * degrees for angles (`?theta=30`). A lesson's compute converts with `radians(deg)`;
 * src/math works in radians.
 *
 * Every value this module returns is valid: finite, inside its range, on its step grid
 * (min + k·step, rounded to the step's decimals, so 29.999999999 is 30), never −0.
 * - A URL value that is missing takes the default silently.
 * - A URL value that is not a valid value (not a number, NaN, Infinity, empty, wrong
 *   component count, a choice not offered, a zero quaternion where none is allowed) takes
 *   the default and yields an 'invalid' notice.
 * - A number outside its range is clamped to it with a 'clamped' notice — except an angle
 *   declared with `wrap`, which is wrapped into its range silently (same angle).
 * - Snapping onto the step grid is silent: it is what the control would do.
 * A bad declaration (default out of range, step ≤ 0, a reserved name) is a programming
 * error and throws when the lesson is loaded.
 *
 * A chain (`chain(...)`) is a list of steps written `T(1,0,0);Rz(30);S(2,1,1)`: each step an
 * operation the lesson declares and its numbers, each number fitted like a scalar (clamped or
 * wrapped, snapped). A step that cannot be read (unknown operation, wrong count, not a number)
 * or beyond the maximum length is dropped with an 'invalid' notice; a text none of whose steps
 * can be read, or one left with fewer steps than the minimum, takes the default. The empty text
 * is the empty chain.
 */
import type { Quat, Vec3 } from '../math/types';
import { angleKind, angleSpec, type AngleSpec } from './params/angle';
import { lengthKind, lengthSpec, type LengthSpec } from './params/length';
import { integerKind, integerSpec, type IntegerSpec } from './params/integer';
import { choiceKind, choiceSpec, type ChoiceOption, type ChoiceSpec } from './params/choice';
import { vec3Kind, vec3Spec, type Vec3Spec } from './params/vec3';
import { quaternionKind, quaternionSpec, type QuaternionSpec } from './params/quaternion';
import { kindOf, registerKind, type KindModules, type ParamSpec } from './params/registry';
import type { Label } from './params/kind';
import { frenchTypography } from './typography';

export type { Label } from './params/kind';
export type { AngleSpec } from './params/angle';
export type { LengthSpec } from './params/length';
export type { IntegerSpec } from './params/integer';
export type { ChoiceOption, ChoiceSpec } from './params/choice';
export type { Vec3Spec } from './params/vec3';
export type { QuaternionSpec } from './params/quaternion';
export type { ChainField, ChainOp, ChainSpec, ChainStep } from './params/chain-spec';
export { chainOp } from './params/chain-spec';
export type { LatticeMove, LatticeMoves, LatticeSpec } from './params/lattice-spec';
export { latticeMoveAt, withLatticeMove } from './params/lattice-spec';
export type { ParamSpec } from './params/registry';

/** The value type of one declaration: number, the choice's union of values, Vec3, Quat or a list of chain steps. */
export type ValueOf<P extends ParamSpec> = P['default'];

/** Any parameter value. */
export type ParamValue = ValueOf<ParamSpec>;

/**
 * The values of a list of declarations, keyed by name and typed per kind:
 * `ParamValues<typeof params>` is e.g. `{ theta: number; mode: 'parallel' | 'perspective'; axis: Vec3 }`.
 */
export type ParamValues<S extends readonly ParamSpec[]> = {
  readonly [P in S[number] as P['name']]: ValueOf<P>;
};

/**
 * Why a URL value was not used as given. The DOM layer turns it into a visible, translated
 * message. `given` is the raw text, cut to 40 characters with control and bidi characters
 * replaced: show it as TEXT (textContent), never as HTML.
 */
export interface Notice {
  /** The URL key: a parameter name, or 'lang' / 'present'. */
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

/** Query keys the kit keeps for itself; no parameter may use them. */
export const RESERVED_NAMES: readonly string[] = ['lang', 'present'];

// ---------------------------------------------------------------------------------------
// Units

/** Degrees to radians: deg / 180 · π (exact for 90, 180, 360…). */
export function radians(deg: number): number {
  return (deg / 180) * Math.PI;
}

/** Radians to degrees: rad / π · 180 (degrees(Math.PI) is exactly 180). */
export function degrees(rad: number): number {
  return (rad / Math.PI) * 180;
}

// ---------------------------------------------------------------------------------------
// Builders: a lesson declares its parameters as data with these.

/**
 * An angle in degrees.
 * @example angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true })
 * @throws RangeError on an invalid declaration
 */
export function angle<N extends string>(
  name: N,
  label: Label,
  o: { min: number; max: number; step: number; default: number; wrap?: boolean },
): AngleSpec<N> {
  return checked(angleKind, angleSpec(name, label, o));
}

/**
 * A length (or any real quantity) with its unit, '' by default.
 * @example length('rho', { fr: 'ρ', en: 'ρ' }, { min: 1, max: 20, step: 0.1, default: 6, unit: 'u' })
 * @throws RangeError on an invalid declaration
 */
export function length<N extends string>(
  name: N,
  label: Label,
  o: { min: number; max: number; step: number; default: number; unit?: string },
): LengthSpec<N> {
  return checked(lengthKind, lengthSpec(name, label, o));
}

/**
 * An integer in [min, max].
 * @example integer('l', { fr: 'degré l', en: 'degree l' }, { min: 1, max: 5, default: 2 })
 * @throws RangeError on an invalid declaration (bounds or default not integers)
 */
export function integer<N extends string>(name: N, label: Label, o: { min: number; max: number; default: number }): IntegerSpec<N> {
  return checked(integerKind, integerSpec(name, label, o));
}

/**
 * One of a set of string values; the value type is the union of the options' values.
 * @example choice('mode', { fr: 'projection', en: 'projection' }, { options: [{ value: 'parallel', label: … }, { value: 'perspective', label: … }], default: 'perspective' })
 * @throws RangeError on no options, duplicate values, or a default not among them
 */
export function choice<N extends string, const V extends string>(
  name: N,
  label: Label,
  o: { options: readonly ChoiceOption<V>[]; default: NoInfer<V> },
): ChoiceSpec<N, V> {
  return checked(choiceKind, choiceSpec<N, V>(name, label, o));
}

/**
 * A 3D vector, `x,y,z` in the URL; min and max are one number for all components or one per component.
 * With `direction: true` (a rotation axis) a vector outside the box is scaled as a whole into it, keeping its direction.
 * @example vec3('axis', { fr: 'axe', en: 'axis' }, { min: -1, max: 1, step: 0.01, default: [0, -1, 1] })
 * @throws RangeError on an invalid declaration
 */
export function vec3<N extends string>(
  name: N,
  label: Label,
  o: { min: number | Vec3; max: number | Vec3; step: number; default: Vec3; direction?: boolean; shown?: readonly [string, string, string] },
): Vec3Spec<N> {
  return checked(vec3Kind, vec3Spec(name, label, o));
}

/**
 * A quaternion q0,q1,q2,q3 (scalar first); min and max for all components or one per component;
 * `allowZero` (default false) says whether 0,0,0,0 is valid.
 * @example quaternion('q', { fr: 'q', en: 'q' }, { min: -1, max: 1, step: 0.01, default: [1, 0, 0, 0] })
 * @throws RangeError on an invalid declaration (including a zero default when zero is not allowed)
 */
export function quaternion<N extends string>(
  name: N,
  label: Label,
  o: { min: number | Quat; max: number | Quat; step: number; default: Quat; allowZero?: boolean },
): QuaternionSpec<N> {
  return checked(quaternionKind, quaternionSpec(name, label, o));
}

// The builders of the kinds only some lessons use, `chain()` and `lattice()`, are in their kind's
// module (params/chain.ts, params/lattice.ts), which a lesson imports itself: so only its page
// holds that kind's control.

// ---------------------------------------------------------------------------------------
// Values

/** The default value of every parameter. */
export function defaults<S extends readonly ParamSpec[]>(specs: S): ParamValues<S> {
  return Object.fromEntries(specs.map((s) => [s.name, s.default])) as ParamValues<S>;
}

/**
 * The valid value nearest to `value`, for the controls: clamped (or wrapped, for a wrapping
 * angle) into range, snapped onto the step grid, −0 made 0; a value with no valid reading
 * (NaN, a wrong-length vector, an unknown choice, a forbidden zero quaternion) gives the default.
 */
export function clampValue<P extends ParamSpec>(spec: P, value: ValueOf<P>): ValueOf<P> {
  return kindOf(spec).fit(spec, value).value as ValueOf<P>;
}

/** Whether two values of the parameter are the same value, by its kind's rule (no text made). */
export function sameParamValue<P extends ParamSpec>(spec: P, a: ValueOf<P>, b: ValueOf<P>): boolean {
  return a === b || kindOf(spec).same(a, b);
}

/** Whether value equals the parameter's default (component by component for vectors). */
export function isDefault<P extends ParamSpec>(spec: P, value: ValueOf<P>): boolean {
  return kindOf(spec).same(spec.default, value);
}

/** The value in URL syntax: `30`, `0.5`, `0,-1,1`, `perspective` (not percent-encoded). */
export function paramToString<P extends ParamSpec>(spec: P, value: ValueOf<P>): string {
  return kindOf(spec).write(spec, value);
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
 * Unknown keys are ignored (lang and present are read by `parseKitOptions`); of a repeated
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

/**
 * The kit's own query keys: `lang=fr|en` (case-insensitive; absent or invalid → null, the kit
 * picks) and `present=1` (also `true` or a bare `present`; `0`/`false` or absent → false).
 */
export function parseKitOptions(query: URLSearchParams | string): { lang: 'fr' | 'en' | null; present: boolean; notices: readonly Notice[] } {
  const q = typeof query === 'string' ? new URLSearchParams(query) : query;
  const notices: Notice[] = [];
  const langText = q.get('lang');
  const langWord = langText?.trim().toLowerCase();
  const lang = langWord === 'fr' || langWord === 'en' ? langWord : null;
  if (langText !== null && lang === null) notices.push({ param: 'lang', kind: 'invalid', given: safeGiven(langText), used: null });
  const presentText = q.get('present');
  const presentWord = presentText?.trim().toLowerCase();
  const present = presentWord === '1' || presentWord === 'true' || presentWord === '';
  if (presentText !== null && !present && presentWord !== '0' && presentWord !== 'false') {
    notices.push({ param: 'present', kind: 'invalid', given: safeGiven(presentText), used: '0' });
  }
  return { lang, present, notices };
}

/**
 * The query string (without '?') holding every parameter, in declaration order, then
 * `lang` and `present=1` when given. Numbers are shortest-exact (`30`, `0.25`, no trailing
 * zeros), vectors `x,y,z` with literal commas. Values are passed through `clampValue` first,
 * so the URL is always valid; for valid values parseParams(serializeParams(v)).values equals v.
 */
export function serializeParams<S extends readonly ParamSpec[]>(
  specs: S,
  values: ParamValues<S>,
  extra: { lang?: 'fr' | 'en' | null; present?: boolean } = {},
): string {
  const byName = values as Record<string, ParamValue>;
  const parts = specs.map((s) => {
    const kind = kindOf(s);
    const text = kind.write(s, kind.fit(s, byName[s.name]).value as never);
    return `${s.name}=${kind.encode ? kind.encode(text) : encodeValue(text)}`;
  });
  if (extra.lang) parts.push(`lang=${extra.lang}`);
  if (extra.present) parts.push('present=1');
  return parts.join('&');
}

// ---------------------------------------------------------------------------------------
// Internals

const NAME = /^[A-Za-z][A-Za-z0-9_]*$/;
const GIVEN_LENGTH = 40;

function fail(spec: ParamSpec, why: string): never {
  throw new RangeError(`parameter '${spec.name}': ${why}`);
}

/**
 * A declaration as a builder returns it: its kind's module registered, the declaration validated
 * (its name here, the rest by its kind) and frozen. For the builders outside this file.
 * @throws RangeError on an invalid declaration
 */
export function checked<P extends ParamSpec>(module: KindModules[P['kind']], spec: P): P {
  registerKind(spec.kind, module);
  if (!NAME.test(spec.name)) fail(spec, 'a name is a letter then letters, digits or _');
  if (RESERVED_NAMES.includes(spec.name)) fail(spec, 'the name is reserved by the kit');
  const kind = kindOf(spec);
  const problem = kind.check(spec);
  if (problem) fail(spec, problem);
  const { value, status } = kind.fit(spec, spec.default);
  if (status !== 'ok' || !kind.same(value, spec.default)) {
    fail(spec, `default ${kind.write(spec, spec.default as never)} is not a valid value (out of range, off the step grid, or not allowed)`);
  }
  return Object.freeze(printedLabels(spec));
}

/** A label as printed: its French with the French typography (typography.ts), so lessons type plain text. */
const printed = (label: Label): Label => ({ ...label, fr: frenchTypography(label.fr) });

/** The declaration with every label it shows (its own, its options', a chain's operations' and fields') as printed. */
function printedLabels<P extends ParamSpec>(spec: P): P {
  const out: Record<string, unknown> = { ...spec, label: printed(spec.label) };
  if ('options' in spec) out.options = spec.options.map((o) => ({ ...o, label: printed(o.label) }));
  if ('ops' in spec) out.ops = spec.ops.map((op) => ({ ...op, label: printed(op.label), fields: op.fields.map((f) => ({ ...f, label: printed(f.label) })) }));
  return out as P;
}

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
