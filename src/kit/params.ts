/**
 * Lesson parameters: declared as data, validated, and mapped to and from the URL query.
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
import { shortest } from './format';

/** A text in both languages of the site. */
export interface Label {
  readonly fr: string;
  readonly en: string;
}

interface SpecBase<N extends string> {
  /** The URL key and the control's `name` attribute. */
  readonly name: N;
  readonly label: Label;
}

/** An angle in DEGREES (in the URL and the controls); optionally wrapped instead of clamped. */
export interface AngleSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'angle';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Out-of-range values wrap into [min, max] (modulo max − min) instead of being clamped. */
  readonly wrap: boolean;
  readonly default: number;
}

/** A length or any real quantity with a range, a step and a unit to print ('' or 'u'). */
export interface LengthSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'length';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly unit: string;
  readonly default: number;
}

/** An integer in [min, max] (a lattice degree, a number of steps). */
export interface IntegerSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'integer';
  readonly min: number;
  readonly max: number;
  readonly default: number;
}

/** One option of a choice: the URL value and its label. */
export interface ChoiceOption<V extends string = string> {
  readonly value: V;
  readonly label: Label;
}

/** One of a fixed set of string values (`?mode=perspective`). */
export interface ChoiceSpec<N extends string = string, V extends string = string> extends SpecBase<N> {
  readonly kind: 'choice';
  readonly options: readonly ChoiceOption<V>[];
  readonly default: V;
}

/** A 3D vector written `x,y,z` in the URL, with a range per component and one step. */
export interface Vec3Spec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'vec3';
  readonly min: Vec3;
  readonly max: Vec3;
  readonly step: number;
  readonly default: Vec3;
}

/** A quaternion written `q0,q1,q2,q3` (scalar first, as on the slides). */
export interface QuaternionSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'quaternion';
  readonly min: Quat;
  readonly max: Quat;
  readonly step: number;
  /** Whether 0,0,0,0 is a valid value (false: it is 'invalid' and gets the default). */
  readonly allowZero: boolean;
  readonly default: Quat;
}

/** One number of a chain step (`x` of a translation, `θ` of a rotation), fitted like a scalar. */
export interface ChainField {
  /** Short name, also the end of the control's `name` (`chain-2-x`). */
  readonly name: string;
  readonly label: Label;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The value a new step starts with. */
  readonly default: number;
  /** Out-of-range values wrap into [min, max] instead of being clamped (angles). */
  readonly wrap?: boolean;
  /** Printed after the field ('°' for degrees); default none. */
  readonly unit?: string;
}

/** One kind of step a chain may hold, written `<id>(<field>,<field>…)` in the URL: `T(1,0,0)`, `Rz(30)`. */
export interface ChainOp {
  /** A letter then letters or digits, case-sensitive: `T`, `Rz`, `S`. */
  readonly id: string;
  readonly label: Label;
  readonly fields: readonly ChainField[];
}

/** One step of a chain's value: its operation's id and its numbers, in the order of the op's fields. */
export interface ChainStep {
  readonly op: string;
  readonly args: readonly number[];
}

/**
 * An ordered list of steps (a chain of transformations M1, M2…), written `T(1,0,0);Rz(30)` in
 * the URL. The value is a frozen array of `ChainStep`. Its range is that of its LENGTH.
 */
export interface ChainSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'chain';
  readonly ops: readonly ChainOp[];
  /** The fewest steps (0 allows the empty chain). */
  readonly min: number;
  /** The most steps. */
  readonly max: number;
  /** What a step is called on screen, followed by its 1-based index: 'M' gives M1, M2… */
  readonly prefix: string;
  readonly default: readonly ChainStep[];
}

/** Any parameter declaration, discriminated by `kind`. */
export type ParamSpec = AngleSpec | LengthSpec | IntegerSpec | ChoiceSpec | Vec3Spec | QuaternionSpec | ChainSpec;

/** The value type of one declaration: number, the choice's union of values, Vec3, Quat or a list of chain steps. */
export type ValueOf<P extends ParamSpec> = P extends ChoiceSpec<string, infer V>
  ? V
  : P extends Vec3Spec
    ? Vec3
    : P extends QuaternionSpec
      ? Quat
      : P extends ChainSpec
        ? readonly ChainStep[]
        : number;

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
  return checked({ kind: 'angle', name, label, min: o.min, max: o.max, step: o.step, wrap: o.wrap ?? false, default: o.default });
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
  return checked({ kind: 'length', name, label, min: o.min, max: o.max, step: o.step, unit: o.unit ?? '', default: o.default });
}

/**
 * An integer in [min, max].
 * @example integer('l', { fr: 'degré l', en: 'degree l' }, { min: 1, max: 5, default: 2 })
 * @throws RangeError on an invalid declaration (bounds or default not integers)
 */
export function integer<N extends string>(name: N, label: Label, o: { min: number; max: number; default: number }): IntegerSpec<N> {
  return checked({ kind: 'integer', name, label, min: o.min, max: o.max, default: o.default });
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
  const options = Object.freeze(o.options.map((opt) => Object.freeze({ value: opt.value, label: opt.label })));
  return checked({ kind: 'choice', name, label, options, default: o.default });
}

/**
 * A 3D vector, `x,y,z` in the URL; min and max are one number for all components or one per component.
 * @example vec3('axis', { fr: 'axe', en: 'axis' }, { min: -1, max: 1, step: 0.01, default: [0, -1, 1] })
 * @throws RangeError on an invalid declaration
 */
export function vec3<N extends string>(
  name: N,
  label: Label,
  o: { min: number | Vec3; max: number | Vec3; step: number; default: Vec3 },
): Vec3Spec<N> {
  return checked({
    kind: 'vec3', name, label, step: o.step,
    min: perComponent(o.min, 3) as Vec3, max: perComponent(o.max, 3) as Vec3, default: Object.freeze([...o.default]) as Vec3,
  });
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
  return checked({
    kind: 'quaternion', name, label, step: o.step, allowZero: o.allowZero ?? false,
    min: perComponent(o.min, 4) as Quat, max: perComponent(o.max, 4) as Quat, default: Object.freeze([...o.default]) as Quat,
  });
}

/**
 * A chain of steps: a list the learner edits (adds, removes, reorders), `T(1,0,0);Rz(30)` in the URL.
 * @example chain('chain', { fr: 'Transformations', en: 'Transformations' }, {
 *   ops: [{ id: 'T', label: …, fields: [{ name: 'x', label: …, min: -5, max: 5, step: 0.1, default: 0 }, …] }, …],
 *   maxLength: 5, default: [{ op: 'T', args: [1, 0, 0] }] })
 * @throws RangeError on an invalid declaration (no ops, duplicate or malformed ids, a bad field,
 *   lengths not integers with 0 ≤ minLength ≤ maxLength and maxLength ≥ 1, a default that is not a valid chain)
 */
export function chain<N extends string>(
  name: N,
  label: Label,
  o: { ops: readonly ChainOp[]; maxLength: number; minLength?: number; default: readonly ChainStep[]; prefix?: string },
): ChainSpec<N> {
  const ops = Object.freeze(
    o.ops.map((op) => Object.freeze({ id: op.id, label: op.label, fields: Object.freeze(op.fields.map((f) => Object.freeze({ ...f }))) })),
  );
  const steps = Object.freeze(o.default.map((st) => Object.freeze({ op: st.op, args: Object.freeze([...st.args]) })));
  return checked({ kind: 'chain', name, label, ops, min: o.minLength ?? 0, max: o.maxLength, prefix: o.prefix ?? 'M', default: steps });
}

/** The declaration of a chain step's operation, or undefined for an id the chain does not offer. */
export function chainOp(spec: ChainSpec, id: string): ChainOp | undefined {
  return spec.ops.find((op) => op.id === id);
}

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
  return normalize(spec, value).value as ValueOf<P>;
}

/** Whether value equals the parameter's default (component by component for vectors). */
export function isDefault<P extends ParamSpec>(spec: P, value: ValueOf<P>): boolean {
  return sameValue(spec.default, value);
}

/** The value in URL syntax: `30`, `0.5`, `0,-1,1`, `perspective` (not percent-encoded). */
export function paramToString<P extends ParamSpec>(spec: P, value: ValueOf<P>): string {
  return writeValue(value);
}

/**
 * Reads one parameter from its URL text. null (the key is absent) gives the default silently;
 * any other text gives a valid value and, when the text was not used as given, a notice.
 */
export function parseParam<P extends ParamSpec>(spec: P, text: string | null): { value: ValueOf<P>; notice: Notice | null } {
  if (text === null) return { value: spec.default as ValueOf<P>, notice: null };
  const candidate = readText(spec, text);
  const { value, status } = candidate === undefined ? { value: spec.default, status: 'invalid' as const } : normalize(spec, candidate);
  const notice: Notice | null =
    status === 'ok' ? null : { param: spec.name, kind: status, given: safeGiven(text), used: writeValue(value) };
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
  const parts = specs.map((s) => `${s.name}=${encodeValue(writeValue(normalize(s, byName[s.name]).value), s.kind === 'chain')}`);
  if (extra.lang) parts.push(`lang=${extra.lang}`);
  if (extra.present) parts.push('present=1');
  return parts.join('&');
}

// ---------------------------------------------------------------------------------------
// Internals

type Status = 'ok' | 'clamped' | 'invalid';

const NAME = /^[A-Za-z][A-Za-z0-9_]*$/;
const OP_ID = /^[A-Za-z][A-Za-z0-9]*$/;
// One chain step as written in the URL: `Rz(30)`, `T(1,0,0)`.
const STEP_TEXT = /^([A-Za-z][A-Za-z0-9]*)\(([^()]*)\)$/;
// A plain decimal or exponent number; no hex, no 'Infinity', no empty string (Number('') is 0).
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
const MAX_NUMBER_TEXT = 100;
const GIVEN_LENGTH = 40;

function perComponent(x: number | readonly number[], n: number): readonly number[] {
  return Object.freeze(typeof x === 'number' ? Array<number>(n).fill(x) : [...x]);
}

function fail(spec: ParamSpec, why: string): never {
  throw new RangeError(`parameter '${spec.name}': ${why}`);
}

// Validates a declaration and freezes it.
function checked<P extends ParamSpec>(spec: P): P {
  if (!NAME.test(spec.name)) fail(spec, 'a name is a letter then letters, digits or _');
  if (RESERVED_NAMES.includes(spec.name)) fail(spec, 'the name is reserved by the kit');
  if (spec.kind === 'choice') {
    const values = spec.options.map((o) => o.value);
    if (values.length === 0) fail(spec, 'a choice needs options');
    if (values.some((v) => v === '')) fail(spec, 'an option value may not be empty');
    if (new Set(values).size !== values.length) fail(spec, 'option values must be distinct');
  } else if (spec.kind === 'chain') {
    if (!(Number.isInteger(spec.min) && Number.isInteger(spec.max) && spec.min >= 0 && spec.max >= Math.max(1, spec.min))) {
      fail(spec, 'lengths must be integers with 0 ≤ minLength ≤ maxLength and maxLength ≥ 1');
    }
    if (spec.ops.length === 0) fail(spec, 'a chain needs operations');
    const ids = spec.ops.map((op) => op.id);
    if (ids.some((id) => !OP_ID.test(id))) fail(spec, 'an operation id is a letter then letters or digits');
    if (new Set(ids).size !== ids.length) fail(spec, 'operation ids must be distinct');
    for (const op of spec.ops) {
      const names = op.fields.map((f) => f.name);
      if (names.some((n) => !OP_ID.test(n)) || new Set(names).size !== names.length) fail(spec, `${op.id}: field names are distinct, a letter then letters or digits`);
      for (const f of op.fields) {
        if (!(f.step > 0 && Number.isFinite(f.step))) fail(spec, `${op.id}.${f.name}: step must be finite and > 0`);
        if (!(Number.isFinite(f.min) && Number.isFinite(f.max) && f.min <= f.max)) fail(spec, `${op.id}.${f.name}: min and max must be finite with min ≤ max`);
        const fit = fitNumber(f.default, f.min, f.max, f.step, f.wrap ?? false);
        if (fit === null || fit.clamped || fit.value !== f.default) fail(spec, `${op.id}.${f.name}: default ${f.default} is not a valid value`);
      }
    }
  } else {
    const step = spec.kind === 'integer' ? 1 : spec.step;
    if (!(step > 0 && Number.isFinite(step))) fail(spec, 'step must be finite and > 0');
    const mins: readonly number[] = typeof spec.min === 'number' ? [spec.min] : spec.min;
    const maxs: readonly number[] = typeof spec.max === 'number' ? [spec.max] : spec.max;
    if (mins.some((m, k) => !(Number.isFinite(m) && Number.isFinite(maxs[k]!) && m <= maxs[k]!))) {
      fail(spec, 'min and max must be finite with min ≤ max');
    }
    if (spec.kind === 'integer' && !(Number.isInteger(spec.min) && Number.isInteger(spec.max))) {
      fail(spec, 'integer bounds must be integers');
    }
  }
  const { value, status } = normalize(spec, spec.default);
  if (status !== 'ok' || !sameValue(value, spec.default)) {
    fail(spec, `default ${writeValue(spec.default)} is not a valid value (out of range, off the step grid, or not allowed)`);
  }
  return Object.freeze(spec);
}

function assertUniqueNames(specs: readonly ParamSpec[]): void {
  const seen = new Set<string>();
  for (const s of specs) {
    if (seen.has(s.name)) throw new RangeError(`parameter '${s.name}' is declared twice`);
    seen.add(s.name);
  }
}

// URL text -> a candidate value, or undefined when the text is not a value of this kind.
function readText(spec: ParamSpec, text: string): ParamValue | undefined {
  switch (spec.kind) {
    case 'choice':
      return spec.options.some((o) => o.value === text) ? text : undefined;
    case 'chain': {
      if (text.length > spec.max * 8 * MAX_NUMBER_TEXT) return undefined;
      // Unreadable steps become steps no op matches, so that `normalize` drops them and says so.
      return text
        .split(';')
        .filter((entry) => entry.trim() !== '')
        .map((entry): ChainStep => {
          const m = STEP_TEXT.exec(entry.trim());
          if (!m) return { op: '', args: [] };
          const args = m[2]!.trim() === '' ? [] : m[2]!.split(',').map((x) => readNumber(x) ?? NaN);
          return { op: m[1]!, args };
        });
    }
    case 'vec3':
    case 'quaternion': {
      const size = spec.kind === 'vec3' ? 3 : 4;
      if (text.length > size * MAX_NUMBER_TEXT) return undefined;
      const parts = text.split(',');
      if (parts.length !== size) return undefined;
      const xs = parts.map(readNumber);
      return xs.every((x) => x !== undefined) ? (xs as unknown as Vec3 | Quat) : undefined;
    }
    case 'integer': {
      const x = readNumber(text);
      return x !== undefined && Number.isInteger(x) ? x : undefined;
    }
    default:
      return readNumber(text);
  }
}

function readNumber(text: string): number | undefined {
  const t = text.trim(); // a '+' in a query decodes to a space
  if (t.length > MAX_NUMBER_TEXT || !NUMBER.test(t)) return undefined;
  const x = Number(t);
  return Number.isFinite(x) ? x : undefined;
}

// A candidate value of any provenance -> the valid value and how it was obtained.
function normalize(spec: ParamSpec, value: unknown): { value: ParamValue; status: Status } {
  const invalid = { value: spec.default, status: 'invalid' as const };
  switch (spec.kind) {
    case 'choice':
      return spec.options.some((o) => o.value === value) ? { value: value as string, status: 'ok' } : invalid;
    case 'chain': {
      if (!Array.isArray(value)) return invalid;
      const steps: ChainStep[] = [];
      let status: Status = 'ok';
      for (const entry of value as unknown[]) {
        const fitted = fitChainStep(spec, entry);
        if (fitted === null || steps.length >= spec.max) {
          status = 'invalid';
          continue;
        }
        if (fitted.clamped && status === 'ok') status = 'clamped';
        steps.push(fitted.step);
      }
      if ((value.length > 0 && steps.length === 0) || steps.length < spec.min) return invalid;
      return { value: Object.freeze(steps), status };
    }
    case 'vec3':
    case 'quaternion': {
      const size = spec.kind === 'vec3' ? 3 : 4;
      if (!Array.isArray(value) || value.length !== size) return invalid;
      const parts = value.map((x, k) => fitNumber(x, spec.min[k]!, spec.max[k]!, spec.step, false));
      if (parts.some((p) => p === null)) return invalid;
      const xs = parts.map((p) => p!.value);
      if (spec.kind === 'quaternion' && !spec.allowZero && xs.every((x) => x === 0)) return invalid;
      return { value: xs as unknown as Vec3 | Quat, status: parts.some((p) => p!.clamped) ? 'clamped' : 'ok' };
    }
    default: {
      const step = spec.kind === 'integer' ? 1 : spec.step;
      const fit = fitNumber(value, spec.min, spec.max, step, spec.kind === 'angle' && spec.wrap);
      return fit === null ? invalid : { value: fit.value, status: fit.clamped ? 'clamped' : 'ok' };
    }
  }
}

// A number brought into [min, max] (clamped or wrapped) and onto the grid min + k·step.
function fitNumber(given: unknown, min: number, max: number, step: number, wrap: boolean): { value: number; clamped: boolean } | null {
  if (typeof given !== 'number' || !Number.isFinite(given)) return null;
  let x = given;
  let clamped = false;
  if (x < min || x > max) {
    if (wrap && max > min) {
      const period = max - min;
      x = min + (((x - min) % period) + period) % period;
    } else {
      x = Math.min(max, Math.max(min, x));
      clamped = true;
    }
  }
  return { value: snap(x, min, max, step), clamped };
}

// One step of a chain brought onto its op's ranges and grids, or null when it is not a step of this chain.
function fitChainStep(spec: ChainSpec, entry: unknown): { step: ChainStep; clamped: boolean } | null {
  if (typeof entry !== 'object' || entry === null) return null;
  const { op, args } = entry as { op?: unknown; args?: unknown };
  const decl = typeof op === 'string' ? chainOp(spec, op) : undefined;
  if (!decl || !Array.isArray(args) || args.length !== decl.fields.length) return null;
  const fits = decl.fields.map((f, k) => fitNumber(args[k], f.min, f.max, f.step, f.wrap ?? false));
  if (fits.some((f) => f === null)) return null;
  return { step: Object.freeze({ op: decl.id, args: Object.freeze(fits.map((f) => f!.value)) }), clamped: fits.some((f) => f!.clamped) };
}

// Nearest grid value min + k·step not above max, rounded to the grid's decimals (so no
// 29.999999999), −0 made 0.
function snap(x: number, min: number, max: number, step: number): number {
  const top = Math.floor((max - min) / step + 1e-9);
  const k = Math.min(top, Math.max(0, Math.round((x - min) / step)));
  const decimals = Math.min(100, Math.max(decimalsOf(step), decimalsOf(min)));
  return Number((min + k * step).toFixed(decimals)) + 0;
}

// Digits after the decimal point in the shortest form of x (1e-7 → 7, 0.25 → 2, 30 → 0).
function decimalsOf(x: number): number {
  const [mantissa, exponent = '0'] = String(Math.abs(x)).split('e');
  const fraction = mantissa!.split('.')[1]?.length ?? 0;
  return Math.max(0, fraction - Number(exponent));
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, k) => sameValue(x, b[k]));
  if (isChainStep(a) && isChainStep(b)) return a.op === b.op && sameValue(a.args, b.args);
  return a === b;
}

function isChainStep(x: unknown): x is ChainStep {
  return typeof x === 'object' && x !== null && !Array.isArray(x) && 'op' in x && 'args' in x;
}

function writeValue(value: unknown): string {
  if (typeof value === 'number') return shortest(value);
  if (Array.isArray(value)) {
    // a chain: `T(1,0,0);Rz(30)` (the empty chain: ''); a vector or quaternion: `0,-1,1`
    if (value.every(isChainStep)) return value.map((s) => `${s.op}(${s.args.map((x) => shortest(x)).join(',')})`).join(';');
    return value.map((x: number) => shortest(x)).join(',');
  }
  return String(value);
}

// Percent-encodes for a query but keeps the commas of vectors readable (`axis=0,-1,1`), and
// for a chain its semicolons (`chain=T(1,0,0);Rz(30)`; parentheses are never encoded).
function encodeValue(text: string, chain = false): string {
  const encoded = encodeURIComponent(text).replace(/%2C/gi, ',');
  return chain ? encoded.replace(/%3B/gi, ';') : encoded;
}

// The raw text as a notice may show it: at most 40 characters (then '…'), with control
// and bidirectional-override characters replaced by U+FFFD so it cannot garble the page.
function safeGiven(text: string): string {
  const chars = Array.from(text.slice(0, 2 * GIVEN_LENGTH + 2));
  const cut = chars.length > GIVEN_LENGTH ? chars.slice(0, GIVEN_LENGTH).join('') + '…' : chars.join('');
  return cut.replace(/[\u0000-\u001f\u007f-\u009f\u200e\u200f\u202a-\u202e\u2066-\u2069]/g, '\ufffd');
}
