// The length kind: clamped into range, snapped onto its grid, written shortest.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { lengthKind, lengthSpec } from '../../../../src/kit/params/length';

const rho = lengthSpec('rho', { fr: 'ρ', en: 'ρ' }, { min: 1, max: 20, step: 0.1, default: 6, unit: 'u' });

describe('lengthKind', () => {
  it('clamps, snaps without rounding noise, and never gives −0', () => {
    expect(lengthKind.fit(rho, 25)).toEqual({ value: 20, status: 'clamped' });
    expect(lengthKind.fit(rho, 2.99999999)).toEqual({ value: 3, status: 'ok' });
    expect(lengthKind.fit(lengthSpec('x', { fr: 'x', en: 'x' }, { min: -1, max: 1, step: 0.5, default: 0 }), -0.1).value).toBe(0);
    expect(Object.is(lengthKind.fit(lengthSpec('x', { fr: 'x', en: 'x' }, { min: -1, max: 1, step: 0.5, default: 0 }), -0.1).value, -0)).toBe(false);
  });

  it('round-trips every valid value through its URL text', () => {
    fc.assert(fc.property(fc.integer({ min: 10, max: 200 }), (k) => {
      const value = k / 10;
      expect(lengthKind.fit(rho, lengthKind.read(rho, lengthKind.write(rho, value)))).toEqual({ value, status: 'ok' });
    }));
  });
});
