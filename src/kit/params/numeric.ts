/**
 * What the numeric kinds (angle, length, number, integer, vec3, quaternion, and the numbers inside
 * a chain or a lattice) share: reading a number from the URL, fitting it into a range and onto a
 * step grid, writing it shortest-exact, and the parts of a scalar or vector kind that only its
 * shape tells apart. Pure: no DOM.
 */
import { shortest } from '../format';
import type { ParamKind, SpecBase } from './kind';

// A plain decimal or exponent number; no hex, no 'Infinity', no empty string (Number('') is 0).
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
/** The longest number text read from a URL. */
export const MAX_NUMBER_TEXT = 100;

/** A number as the URL writes it, or undefined. */
export function readNumber(text: string): number | undefined {
  const t = text.trim(); // a '+' in a query decodes to a space
  if (t.length > MAX_NUMBER_TEXT || !NUMBER.test(t)) return undefined;
  const x = Number(t);
  return Number.isFinite(x) ? x : undefined;
}

/** A number brought into [min, max] (clamped, or wrapped modulo max − min) and onto the grid min + k·step; null for a non-number. */
export function fitNumber(given: unknown, min: number, max: number, step: number, wrap: boolean): { value: number; clamped: boolean } | null {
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

// Nearest grid value min + k·step not above max, rounded to the grid's decimals (so no
// 29.999999999), −0 made 0.
function snap(x: number, min: number, max: number, step: number): number {
  const top = Math.floor((max - min) / step + 1e-9);
  const k = Math.min(top, Math.max(0, Math.round((x - min) / step)));
  const decimals = Math.min(100, Math.max(knownDecimals(step), knownDecimals(min)));
  return Number((min + k * step).toFixed(decimals)) + 0;
}

// A spec's few steps and bounds, each read once (a lattice's value is dozens of numbers snapped per update).
const decimalsKnown = new Map<number, number>();
function knownDecimals(x: number): number {
  let d = decimalsKnown.get(x);
  if (d === undefined) {
    d = decimalsOf(x);
    if (decimalsKnown.size < 256) decimalsKnown.set(x, d);
  }
  return d;
}

// Digits after the decimal point in the shortest form of x (1e-7 → 7, 0.25 → 2, 30 → 0).
function decimalsOf(x: number): number {
  const [mantissa, exponent = '0'] = String(Math.abs(x)).split('e');
  const fraction = mantissa!.split('.')[1]?.length ?? 0;
  return Math.max(0, fraction - Number(exponent));
}

/** What is wrong with a range and step (finite, min ≤ max, step > 0), or null. */
export function rangeProblem(mins: readonly number[], maxs: readonly number[], step: number): string | null {
  if (!(step > 0 && Number.isFinite(step))) return 'step must be finite and > 0';
  if (mins.some((m, k) => !(Number.isFinite(m) && Number.isFinite(maxs[k]!) && m <= maxs[k]!))) return 'min and max must be finite with min ≤ max';
  return null;
}

/** A scalar kind (angle, length, integer): its range, step and whether it wraps. */
export interface ScalarShape {
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly wrap: boolean;
}

/** The parts of a scalar kind that only its shape tells apart. */
export function scalarKind<S extends SpecBase & { readonly default: number }>(shape: (spec: S) => ScalarShape): Omit<ParamKind<S>, 'control'> {
  return {
    check(spec) {
      const r = shape(spec);
      return rangeProblem([r.min], [r.max], r.step);
    },
    read: (_spec, text) => readNumber(text),
    fit(spec, value) {
      const r = shape(spec);
      const fit = fitNumber(value, r.min, r.max, r.step, r.wrap);
      return fit === null ? { value: spec.default, status: 'invalid' } : { value: fit.value, status: fit.clamped ? 'clamped' : 'ok' };
    },
    write: (_spec, value) => shortest(value),
    same: (a, b) => a === b,
  };
}

/** The parts of a fixed-size vector kind (vec3, quaternion); `allowed` may refuse a fitted vector (a zero quaternion). */
export function vectorKind<S extends SpecBase & { readonly default: readonly number[]; readonly min: readonly number[]; readonly max: readonly number[]; readonly step: number }>(
  size: number,
  allowed: (spec: S, xs: readonly number[]) => boolean = () => true,
): Omit<ParamKind<S>, 'control'> {
  return {
    check: (spec) => rangeProblem(spec.min, spec.max, spec.step),
    read(_spec, text) {
      if (text.length > size * MAX_NUMBER_TEXT) return undefined;
      const parts = text.split(',');
      if (parts.length !== size) return undefined;
      const xs = parts.map(readNumber);
      return xs.every((x) => x !== undefined) ? xs : undefined;
    },
    fit(spec, value) {
      const invalid = { value: spec.default, status: 'invalid' as const };
      if (!Array.isArray(value) || value.length !== size) return invalid;
      const parts = value.map((x, k) => fitNumber(x, spec.min[k]!, spec.max[k]!, spec.step, false));
      if (parts.some((p) => p === null)) return invalid;
      const xs = parts.map((p) => p!.value);
      if (!allowed(spec, xs)) return invalid;
      return { value: xs as unknown as S['default'], status: parts.some((p) => p!.clamped) ? 'clamped' : 'ok' };
    },
    write: (_spec, value) => value.map((x) => shortest(x)).join(','),
    same: (a, b) => Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, k) => x === b[k]),
  };
}

/** One number or one per component, frozen. */
export function perComponent(x: number | readonly number[], n: number): readonly number[] {
  return Object.freeze(typeof x === 'number' ? Array<number>(n).fill(x) : [...x]);
}
