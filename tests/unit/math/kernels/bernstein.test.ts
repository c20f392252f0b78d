import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  binomialRow, fillBernsteinByPowers, fillBernsteinWeights, fillBernsteinWeightsAndDerivatives, fillBernsteinWeightsAndDerivativesAt,
} from '../../../../src/math/kernels/bernstein';
import { bernstein } from '../../../../src/math/ffd';

// The slide's form, B_{n,i}(u) = n!/(i!(n−i)!) uⁱ(1−u)ⁿ⁻ⁱ (ffd.ts's bernstein), and its derivative
// n(B_{n−1,i−1} − B_{n−1,i}), as the independent references.
const dB = (n: number, i: number, u: number) => n * (bernstein(n - 1, i - 1, u) - bernstein(n - 1, i, u));
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const degree = fc.integer({ min: 1, max: 12 });

describe('kernels/bernstein: the weights equal the slide\'s factorial formula', () => {
  it('fillBernsteinWeights and fillBernsteinByPowers give B_{n,i}(u) to 1e-13 (weights are ≤ 1)', () => {
    fc.assert(
      fc.property(degree, unit, (n, u) => {
        const a = new Float64Array(n + 1), b = new Float64Array(n + 1);
        fillBernsteinWeights(a, n, u);
        fillBernsteinByPowers(b, binomialRow(n), n, u);
        for (let i = 0; i <= n; i++) {
          expect(a[i]).toBeCloseTo(bernstein(n, i, u), 13);
          expect(b[i]).toBeCloseTo(bernstein(n, i, u), 13);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('fillBernsteinWeightsAndDerivatives gives B_{n,i} and n(B_{n−1,i−1} − B_{n−1,i}), relative 1e-12 of n', () => {
    fc.assert(
      fc.property(degree, unit, (n, u) => {
        const w = new Float64Array(n + 1), dw = new Float64Array(n + 1);
        fillBernsteinWeightsAndDerivatives(w, dw, n, u);
        for (let i = 0; i <= n; i++) {
          expect(Math.abs(w[i]! - bernstein(n, i, u))).toBeLessThanOrEqual(1e-13);
          expect(Math.abs(dw[i]! - dB(n, i, u))).toBeLessThanOrEqual(1e-12 * n);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('fillBernsteinWeightsAndDerivativesAt writes the very numbers of fillBernsteinWeightsAndDerivatives at its offset, nothing else', () => {
    fc.assert(
      fc.property(degree, unit, fc.integer({ min: 0, max: 7 }), (n, u, o) => {
        const w = new Float64Array(n + 1), dw = new Float64Array(n + 1);
        fillBernsteinWeightsAndDerivatives(w, dw, n, u);
        const T = new Float64Array(o + 2 * (n + 1) + 3).fill(-7);
        fillBernsteinWeightsAndDerivativesAt(T, o, n, u);
        expect(Array.from(T.subarray(o, o + n + 1))).toEqual(Array.from(w));
        expect(Array.from(T.subarray(o + n + 1, o + 2 * n + 2))).toEqual(Array.from(dw));
        for (let q = 0; q < o; q++) expect(T[q]).toBe(-7);
        for (let q = o + 2 * n + 2; q < T.length; q++) expect(T[q]).toBe(-7);
      }),
    );
  });

  it('degenerate ends and degree 1: u = 0 and u = 1 give the unit weights, degree 1 gives 1 − u, u and ∓1', () => {
    for (const n of [1, 2, 3, 8]) {
      const w = new Float64Array(n + 1), dw = new Float64Array(n + 1);
      fillBernsteinWeightsAndDerivatives(w, dw, n, 0);
      expect(Array.from(w)).toEqual([1, ...new Array<number>(n).fill(0)]);
      expect(dw[0]).toBe(-n);
      expect(dw[1]).toBe(n);
      fillBernsteinWeights(w, n, 1);
      expect(Array.from(w)).toEqual([...new Array<number>(n).fill(0), 1]);
    }
    const w = new Float64Array(2), dw = new Float64Array(2);
    fillBernsteinWeightsAndDerivatives(w, dw, 1, 0.3);
    expect(Array.from(w)).toEqual([0.7, 0.3]);
    expect(Array.from(dw)).toEqual([-1, 1]);
  });

  it('binomialRow is Pascal\'s row, exact', () => {
    expect(Array.from(binomialRow(1))).toEqual([1, 1]);
    expect(Array.from(binomialRow(4))).toEqual([1, 4, 6, 4, 1]);
    expect(Array.from(binomialRow(8))).toEqual([1, 8, 28, 56, 70, 56, 28, 8, 1]);
  });
});
