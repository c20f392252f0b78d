import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { contractInto, contractWithPartials, contractWithPartialsCubicPower, cubicPowerBasis } from '../../../../src/math/kernels/contract';
import { bernstein, bernsteinWeights, weightedVolume } from '../../../../src/math/ffd';

// The slide's sum and its partials written plainly, term by term, as the reference.
const dB = (n: number, i: number, u: number) => n * (bernstein(n - 1, i - 1, u) - bernstein(n - 1, i, u));
function reference(P: Float64Array, l: number, m: number, n: number, r: number, s: number, t: number): number[] {
  const res = new Array<number>(12).fill(0);
  for (let i = 0; i <= l; i++) {
    for (let j = 0; j <= m; j++) {
      for (let k = 0; k <= n; k++) {
        const q = ((i * (m + 1) + j) * (n + 1) + k) * 3;
        const B = [bernstein(l, i, r) * bernstein(m, j, s) * bernstein(n, k, t), dB(l, i, r) * bernstein(m, j, s) * bernstein(n, k, t),
          bernstein(l, i, r) * dB(m, j, s) * bernstein(n, k, t), bernstein(l, i, r) * bernstein(m, j, s) * dB(n, k, t)];
        for (let e = 0; e < 4; e++) for (let c = 0; c < 3; c++) res[3 * e + c]! += B[e]! * P[q + c]!;
      }
    }
  }
  return res;
}
function weightsAndDerivatives(n: number, u: number): [Float64Array, Float64Array] {
  return [bernsteinWeights(n, u), Float64Array.from({ length: n + 1 }, (_, i) => dB(n, i, u))];
}

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const netArb = fc
  .record({ l: fc.integer({ min: 1, max: 4 }), m: fc.integer({ min: 1, max: 4 }), n: fc.integer({ min: 1, max: 4 }) })
  .chain(({ l, m, n }) => fc.record({
    l: fc.constant(l), m: fc.constant(m), n: fc.constant(n),
    P: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: (l + 1) * (m + 1) * (n + 1) * 3, maxLength: (l + 1) * (m + 1) * (n + 1) * 3 }),
    r: unit, s: unit, t: unit,
  }));
// |a − e| ≤ 1e-12 · (the net's size): the scale every entry of the sum and its partials is made of
const scaleOf = (P: ArrayLike<number>) => Math.max(1, ...Array.from(P, Math.abs));

describe('kernels/contract: the contractions equal the slide\'s sum and its partials', () => {
  it('contractInto equals weightedVolume (the slide\'s sum, ffd.ts) to one Float32 rounding of the net', () => {
    fc.assert(
      fc.property(netArb, ({ l, m, n, P, r, s, t }) => {
        const F = Float64Array.from(P);
        const out = new Float32Array(3);
        const wr = bernsteinWeights(l, r), ws = bernsteinWeights(m, s), wt = bernsteinWeights(n, t);
        contractInto(out, 0, F, wr, ws, wt, l, m, n);
        const ref = weightedVolume(F, l, m, n, wr, ws, wt);
        for (let c = 0; c < 3; c++) expect(Math.abs(out[c]! - Math.fround(ref[c]))).toBeLessThanOrEqual(2 ** -23 * scaleOf(P));
      }),
    );
  });

  it('contractWithPartials (any nk, and its unrolled nk = 4) equals the term-by-term sum and partials to 1e-12 of the net', () => {
    fc.assert(
      fc.property(netArb, ({ l, m, n, P, r, s, t }) => {
        const F = Float64Array.from(P);
        const [wr, dwr] = weightsAndDerivatives(l, r), [ws, dws] = weightsAndDerivatives(m, s), [wt, dwt] = weightsAndDerivatives(n, t);
        const res = new Float64Array(12);
        contractWithPartials(res, F, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
        expect(res).toBeCloseToArray(reference(F, l, m, n, r, s, t), 1e-12 * scaleOf(P) * 16);
      }),
      { numRuns: 200 },
    );
  });

  it('contractWithPartialsCubicPower on cubicPowerBasis equals contractWithPartials (n = 3) to 1e-12 of the net', () => {
    fc.assert(
      fc.property(netArb, ({ l, m, P, r, s, t }) => {
        const n = 3, size = (l + 1) * (m + 1) * 4 * 3;
        const F = Float64Array.from(P.slice(0, size).concat(new Array<number>(Math.max(0, size - P.length)).fill(1)));
        const [wr, dwr] = weightsAndDerivatives(l, r), [ws, dws] = weightsAndDerivatives(m, s), [wt, dwt] = weightsAndDerivatives(n, t);
        const a = new Float64Array(12), b = new Float64Array(12), C = new Float64Array(size);
        contractWithPartials(a, F, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, 4);
        cubicPowerBasis(C, F, size / 3);
        contractWithPartialsCubicPower(b, C, wr, dwr, 0, l + 1, ws, dws, m + 1, t);
        expect(b).toBeCloseToArray(a, 1e-12 * scaleOf(F) * 16);
      }),
      { numRuns: 200 },
    );
  });

  it('starts the outer sum at a0 (EFFD\'s folded axis): the terms below a0 are left out', () => {
    const l = 2, m = 1, n = 1;
    const F = Float64Array.from({ length: (l + 1) * (m + 1) * (n + 1) * 3 }, (_, q) => Math.sin(q + 1));
    const [wr, dwr] = weightsAndDerivatives(l, 0.3), [ws, dws] = weightsAndDerivatives(m, 0.6), [wt, dwt] = weightsAndDerivatives(n, 0.2);
    const full = new Float64Array(12), tail = new Float64Array(12);
    contractWithPartials(full, F, wr, dwr, 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    // the net from a = 1 on, as a folded table holds it (the rows of a = 0 dropped)
    contractWithPartials(tail, F.subarray((m + 1) * (n + 1) * 3), wr, dwr, 1, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    const head = new Float64Array(12);
    contractWithPartials(head, F, Float64Array.of(wr[0]!, 0, 0), Float64Array.of(dwr[0]!, 0, 0), 0, l + 1, ws, dws, m + 1, wt, dwt, n + 1);
    expect(Array.from(tail, (x, q) => x + head[q]!)).toBeCloseToArray(full, 1e-14);
  });
});
