// The angle kind: read, fit (clamp or wrap, snap), write; round trips through the URL text.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleKind, angleSpec } from '../../../../src/kit/params/angle';

const wrapped = angleSpec('theta', { fr: 'θ', en: 'θ' }, { min: -180, max: 180, step: 1, default: 30, wrap: true });
const clamped = angleSpec('phi', { fr: 'φ', en: 'φ' }, { min: 0, max: 180, step: 0.5, default: 60 });

describe('angleKind', () => {
  it('wraps a wrapping angle silently and clamps the others with a status', () => {
    expect(angleKind.fit(wrapped, 190)).toEqual({ value: -170, status: 'ok' });
    expect(angleKind.fit(clamped, 190)).toEqual({ value: 180, status: 'clamped' });
    expect(angleKind.fit(clamped, 30.26)).toEqual({ value: 30.5, status: 'ok' });
    expect(angleKind.fit(clamped, NaN)).toEqual({ value: 60, status: 'invalid' });
  });

  it('reads only plain numbers', () => {
    expect(['30', ' 30 ', '1e1', '0x10', 'Infinity', '', 'abc'].map((t) => angleKind.read(clamped, t))).toEqual([30, 30, 10, undefined, undefined, undefined, undefined]);
  });

  it('write then read then fit gives the same valid value', () => {
    fc.assert(fc.property(fc.double({ min: -1e4, max: 1e4, noNaN: true }), (x) => {
      const { value } = angleKind.fit(wrapped, x);
      expect(angleKind.fit(wrapped, angleKind.read(wrapped, angleKind.write(wrapped, value)))).toEqual({ value, status: 'ok' });
    }));
  });

  it('refuses a bad range or step', () => {
    expect(angleKind.check({ ...clamped, step: 0 })).toMatch(/step/);
    expect(angleKind.check({ ...clamped, min: 5, max: 1 })).toMatch(/min/);
    expect(angleKind.check(clamped)).toBeNull();
  });
});
