// The integer kind: the URL text must be an integer; values are clamped into range.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { integerKind, integerSpec } from '../../../../src/kit/params/integer';

const l = integerSpec('l', { fr: 'l', en: 'l' }, { min: 1, max: 5, default: 2 });

describe('integerKind', () => {
  it('reads integers only, clamps, and refuses non-integer bounds', () => {
    expect(['3', '2.5', 'x'].map((t) => integerKind.read(l, t))).toEqual([3, undefined, undefined]);
    expect(integerKind.fit(l, 9)).toEqual({ value: 5, status: 'clamped' });
    expect(integerKind.check({ ...l, max: 4.5 })).toMatch(/integer/);
  });

  it('round-trips', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 5 }), (x) => {
      expect(integerKind.fit(l, integerKind.read(l, integerKind.write(l, x)))).toEqual({ value: x, status: 'ok' });
    }));
  });
});
