/**
 * The chain kind: an ordered list of steps written `T(1,0,0);Rz(30);S(2,1,1)`: each step an
 * operation the lesson declares and its numbers, each number fitted like a scalar (clamped or
 * wrapped, snapped). A step that cannot be read (unknown operation, wrong count, not a number)
 * or beyond the maximum length is dropped with an 'invalid' notice; a text none of whose steps
 * can be read, or one left with fewer steps than the minimum, takes the default. The empty text
 * is the empty chain. Its range is that of its LENGTH. The facade (../params.ts) does not
 * re-export its builder `chain()`: the lesson that declares a chain imports it from this module,
 * so only its page holds the chain's editor.
 */
import { shortest } from '../format';
import { buildChainControl } from '../dom/chain-control';
import type { Label, ParamKind, Status } from './kind';
import { fitNumber, MAX_NUMBER_TEXT, readNumber } from './numeric';
import { chainOp, chainSpec, type ChainOp, type ChainSpec, type ChainStep } from './chain-spec';
import { checked } from './registry';

export { chainOp, chainSpec, type ChainField, type ChainOp, type ChainSpec, type ChainStep } from './chain-spec';

const OP_ID = /^[A-Za-z][A-Za-z0-9]*$/;
// One chain step as written in the URL: `Rz(30)`, `T(1,0,0)`.
const STEP_TEXT = /^([A-Za-z][A-Za-z0-9]*)\(([^()]*)\)$/;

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

const sameSteps = (a: unknown, b: unknown): boolean =>
  Array.isArray(a) && Array.isArray(b) && a.length === b.length &&
  a.every((s: ChainStep, k) => s.op === (b[k] as ChainStep).op && s.args.length === (b[k] as ChainStep).args.length && s.args.every((x, i) => x === (b[k] as ChainStep).args[i]));

export const chainKind: ParamKind<ChainSpec> = {
  check(spec) {
    if (!(Number.isInteger(spec.min) && Number.isInteger(spec.max) && spec.min >= 0 && spec.max >= Math.max(1, spec.min))) {
      return 'lengths must be integers with 0 ≤ minLength ≤ maxLength and maxLength ≥ 1';
    }
    if (spec.ops.length === 0) return 'a chain needs operations';
    const ids = spec.ops.map((op) => op.id);
    if (ids.some((id) => !OP_ID.test(id))) return 'an operation id is a letter then letters or digits';
    if (new Set(ids).size !== ids.length) return 'operation ids must be distinct';
    for (const op of spec.ops) {
      const names = op.fields.map((f) => f.name);
      if (names.some((n) => !OP_ID.test(n)) || new Set(names).size !== names.length) return `${op.id}: field names are distinct, a letter then letters or digits`;
      for (const f of op.fields) {
        if (!(f.step > 0 && Number.isFinite(f.step))) return `${op.id}.${f.name}: step must be finite and > 0`;
        if (!(Number.isFinite(f.min) && Number.isFinite(f.max) && f.min <= f.max)) return `${op.id}.${f.name}: min and max must be finite with min ≤ max`;
        const fit = fitNumber(f.default, f.min, f.max, f.step, f.wrap ?? false);
        if (fit === null || fit.clamped || fit.value !== f.default) return `${op.id}.${f.name}: default ${f.default} is not a valid value`;
      }
    }
    return null;
  },
  read(spec, text) {
    if (text.length > spec.max * 8 * MAX_NUMBER_TEXT) return undefined;
    // Unreadable steps become steps no op matches, so that `fit` drops them and says so.
    return text
      .split(';')
      .filter((entry) => entry.trim() !== '')
      .map((entry): ChainStep => {
        const m = STEP_TEXT.exec(entry.trim());
        if (!m) return { op: '', args: [] };
        const args = m[2]!.trim() === '' ? [] : m[2]!.split(',').map((x) => readNumber(x) ?? NaN);
        return { op: m[1]!, args };
      });
  },
  fit(spec, value) {
    const invalid = { value: spec.default, status: 'invalid' as const };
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
  },
  write: (_spec, value) => value.map((s) => `${s.op}(${s.args.map((x) => shortest(x)).join(',')})`).join(';'),
  // commas and semicolons stay readable (`chain=T(1,0,0);Rz(30)`; parentheses are never encoded)
  encode: (text) => encodeURIComponent(text).replace(/%2C/gi, ',').replace(/%3B/gi, ';'),
  same: sameSteps,
  labels: (spec, print) => ({
    ...spec,
    ops: Object.freeze(spec.ops.map((op) => Object.freeze({ ...op, label: print(op.label), fields: Object.freeze(op.fields.map((f) => Object.freeze({ ...f, label: print(f.label) }))) }))),
  }),
  control: (spec, ctx) => buildChainControl(spec, ctx, (steps) => chainKind.fit(spec, steps).value),
};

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
  return checked(chainKind, chainSpec(name, label, o));
}
