import { describe, expect, it } from 'vitest';

describe('toBeCloseToArray', () => {
  it('passes within tolerance, flattening nested and typed arrays', () => {
    expect(new Float64Array([1, 2, 3])).toBeCloseToArray([1, 2, 3 + 1e-13]);
    expect([[1, 0], [0, 1]]).toBeCloseToArray([1, 0, 0, 1]);
    expect([1e6]).toBeCloseToArray([1e6 + 1e-7], { rel: 1e-12 });
  });
  it('names the entry and both values when it fails', () => {
    expect(() => expect([1, 2]).toBeCloseToArray([1, 2.5])).toThrow(/entry \[1\]: received 2, expected 2.5/);
    expect(() => expect([1, 2]).toBeCloseToArray([1, 2, 3])).toThrow(/length 2 ≠ expected length 3/);
    expect(() => expect([NaN]).toBeCloseToArray([0])).toThrow(/entry \[0\]: received NaN/);
  });
});
