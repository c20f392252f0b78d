import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatForInput, formatNumber, fullPrecision, MINUS, NOT_FINITE, shortest } from '../../../src/kit/format';

describe('formatNumber', () => {
  // [x, decimals, shown]
  const cases: [number, 2 | 4 | 6, string][] = [
    [0, 4, '0'],
    [-0, 4, '0'],
    [1, 2, '1'],
    [-1, 6, '−1'],
    [42, 4, '42'],
    [-180, 2, '−180'],
    [2 ** 53, 2, '9007199254740992'],
    [1e20, 2, '100000000000000000000'],
    [1e21, 2, '1e+21'],
    [-1e300, 2, '−1e+300'],
    [0.5, 2, '0.50'],
    [0.5, 6, '0.500000'],
    [-0.5, 4, '−0.5000'],
    [Math.SQRT1_2, 4, '0.7071'],
    [-Math.SQRT1_2, 2, '−0.71'],
    [Math.PI, 6, '3.141593'],
    [1 - 1e-12, 4, '1.0000'], // nearly 1 is not shown as the exact 1
    [-1 + 1e-12, 2, '−1.00'],
    [1.5, 2, '1.50'],
    [6.123233995736766e-17, 4, '0'], // cos(π/2): rounds to zero, shown 0
    [-6.123233995736766e-17, 4, '0'], // never -0.0000
    [-0.004, 2, '0'],
    [-0.005000001, 2, '−0.01'],
    [1e-7, 6, '0'],
    [NaN, 4, '—'],
    [Infinity, 4, '—'],
    [-Infinity, 2, '—'],
  ];
  it.each(cases)('%s at %i decimals is %j', (x, d, shown) => {
    expect(formatNumber(x, d)).toBe(shown);
  });

  it('defaults to 4 decimals', () => {
    expect(formatNumber(0.25)).toBe('0.2500');
  });

  it('never shows NaN, Infinity, a hyphen-minus or a negative zero', () => {
    fc.assert(fc.property(fc.double(), fc.constantFrom(2, 4, 6), (x, d) => {
      const s = formatNumber(x, d as 2 | 4 | 6);
      expect(s).not.toMatch(/NaN|Infinity|-/);
      if (Math.abs(x) < 1e21) expect(s).not.toMatch(/e/);
      expect(s).not.toMatch(/^−0(\.0*)?$/);
      if (!Number.isFinite(x)) expect(s).toBe(NOT_FINITE);
    }));
  });

  it('shows a value within half a unit of its last decimal', () => {
    fc.assert(fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.constantFrom(2, 4, 6), (x, d) => {
      const shown = Number(formatNumber(x, d as 2 | 4 | 6).replace(MINUS, '-'));
      expect(Math.abs(shown - x)).toBeLessThanOrEqual(0.5 * 10 ** -d + 1e-9);
    }));
  });

  it('shows a non-integer with exactly the asked decimals', () => {
    fc.assert(fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }).filter((x) => !Number.isInteger(x)), fc.constantFrom(2, 4, 6), (x, d) => {
      const s = formatNumber(x, d as 2 | 4 | 6);
      if (s !== '0') expect(s.split('.')[1]).toHaveLength(d);
    }));
  });
});

describe('formatForInput and shortest', () => {
  it('writes ASCII, shortest round-trip, with −0 as 0', () => {
    expect(formatForInput(0.1 + 0.2)).toBe('0.30000000000000004');
    expect(formatForInput(30)).toBe('30');
    expect(formatForInput(-0.5)).toBe('-0.5');
    expect(formatForInput(-0)).toBe('0');
    expect(formatForInput(1e-7)).toBe('1e-7');
    expect(formatForInput(NaN)).toBe('');
    expect(formatForInput(Infinity)).toBe('');
    expect(shortest(-0)).toBe('0');
  });

  it('reads back exactly', () => {
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
      expect(Number(formatForInput(x))).toBe(x === 0 ? 0 : x);
    }));
  });
});

describe('fullPrecision', () => {
  it('keeps every digit, makes −0 0 and non-finite null (JSON-safe)', () => {
    expect(fullPrecision(Math.PI)).toBe(Math.PI);
    expect(Object.is(fullPrecision(-0), 0)).toBe(true);
    expect(fullPrecision(NaN)).toBeNull();
    expect(fullPrecision(-Infinity)).toBeNull();
    fc.assert(fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
      expect(JSON.parse(JSON.stringify(fullPrecision(x)))).toBe(x === 0 ? 0 : x);
    }));
  });
});
