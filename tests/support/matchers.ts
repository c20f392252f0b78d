/**
 * Custom matchers whose failure messages name the entry and both values, never
 * "expected false to be true". Registered for every unit test by vitest.config.ts.
 *
 *   expect(actual).toBeCloseToArray(expected, 1e-12)       // absolute tolerance per entry
 *   expect(actual).toBeCloseToArray(expected, { rel: 1e-12 }) // |a−e| ≤ rel·max(1, |e|)
 */
import { expect } from 'vitest';

type Tolerance = number | { abs?: number; rel?: number };
type Numeric = ArrayLike<number> | readonly (readonly number[])[];

function flatten(v: unknown): number[] | null {
  if (typeof v === 'number') return [v];
  if (v == null || typeof v !== 'object' || typeof (v as ArrayLike<unknown>).length !== 'number') return null;
  const out: number[] = [];
  for (const x of Array.from(v as ArrayLike<unknown>)) {
    const f = flatten(x);
    if (f === null) return null;
    out.push(...f);
  }
  return out;
}

function fmt(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

expect.extend({
  toBeCloseToArray(received: unknown, expected: Numeric, tol: Tolerance = 1e-12) {
    const a = flatten(received);
    const e = flatten(expected);
    const abs = typeof tol === 'number' ? tol : (tol.abs ?? 0);
    const rel = typeof tol === 'number' ? 0 : (tol.rel ?? 0);
    if (a === null) return { pass: false, message: () => `expected an array of numbers, received ${this.utils.printReceived(received)}` };
    if (e === null) return { pass: false, message: () => `expected value is not an array of numbers` };
    if (a.length !== e.length) {
      return { pass: false, message: () => `length ${a.length} ≠ expected length ${e.length}: received ${JSON.stringify(a)}, expected ${JSON.stringify(e)}` };
    }
    let worst = -1;
    let worstDiff = 0;
    for (let k = 0; k < a.length; k++) {
      const d = Math.abs(a[k]! - e[k]!);
      const allowed = Math.max(abs, rel * Math.max(1, Math.abs(e[k]!)));
      const bad = !(d <= allowed) || Number.isNaN(a[k]!) !== Number.isNaN(e[k]!);
      if (bad && (worst < 0 || !(d <= worstDiff))) {
        worst = k;
        worstDiff = d;
      }
    }
    const pass = worst < 0;
    return {
      pass,
      message: () =>
        pass
          ? `expected ${JSON.stringify(a)} not to be close to ${JSON.stringify(e)}`
          : `entry [${worst}]: received ${fmt(a[worst]!)}, expected ${fmt(e[worst]!)} (|diff| = ${worstDiff}, tolerance abs ${abs} rel ${rel})\n` +
            `  received ${JSON.stringify(a)}\n  expected ${JSON.stringify(e)}`,
    };
  },
});

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- an augmentation must repeat vitest's own `<T = any>`
  interface Matchers<T = any> {
    /** Every entry of received (nested arrays and typed arrays are flattened) is within tolerance of expected's. */
    toBeCloseToArray(expected: Numeric, tol?: Tolerance): T;
  }
}
