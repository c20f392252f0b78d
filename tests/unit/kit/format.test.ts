import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  formatDegrees, formatEntries, formatExponent, formatForInput, formatList, formatNumber, formatQuaternion, formatVector, fullPrecision,
  listSeparator, MINUS, NOT_FINITE, shortest, type Decimals,
} from '../../../src/kit/format';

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

const decimals = fc.constantFrom<Decimals>(2, 4, 6);

describe('formatNumber in a language', () => {
  it('writes a decimal comma in French, a point in English and without a language', () => {
    expect(formatNumber(0.5, 2, 'fr')).toBe('0,50');
    expect(formatNumber(-1.25, 2, 'fr')).toBe('−1,25');
    expect(formatNumber(0.5, 2, 'en')).toBe('0.50');
    expect(formatNumber(0.5, 2)).toBe('0.50');
    expect(formatNumber(1.5e21, 2, 'fr')).toBe('1,5e+21');
  });

  it('writes integers and values rounding to zero the same in both languages', () => {
    for (const lang of ['fr', 'en'] as const) {
      expect(formatNumber(-3, 2, lang)).toBe('−3');
      expect(formatNumber(-0, 2, lang)).toBe('0');
      expect(formatNumber(-0.001, 2, lang)).toBe('0');
      expect(formatNumber(NaN, 2, lang)).toBe(NOT_FINITE);
    }
  });

  const finite = fc.double({ min: -1e15, max: 1e15, noNaN: true });

  it('reads back in English as the number rounded to its decimals', () => {
    fc.assert(fc.property(finite, decimals, (x, d) => {
      const back = Number(formatNumber(x, d, 'en').replace(MINUS, '-'));
      const rounded = Number.isInteger(x) ? x : Number(x.toFixed(d));
      expect(back).toBe(rounded === 0 ? 0 : rounded);
    }));
  });

  it('writes French as English with the point made a comma, and never −0', () => {
    fc.assert(fc.property(fc.double(), decimals, (x, d) => {
      const en = formatNumber(x, d, 'en');
      const fr = formatNumber(x, d, 'fr');
      expect(fr).toBe(en.replace('.', ','));
      expect(en).toBe(formatNumber(x, d));
      for (const s of [en, fr]) expect(s).not.toMatch(/^−0([.,]0*)?$|-/);
      expect(fr).not.toMatch(/\./);
    }));
  });
});

describe('formatEntries: one format per matrix or vector', () => {
  it('writes a matrix of integers plainly', () => {
    expect(formatEntries([1, 0, -0, -6, 42, 1], 4)).toEqual(['1', '0', '0', '−6', '42', '1']);
    expect(formatEntries([1, NaN, -2], 2, 'fr')).toEqual(['1', NOT_FINITE, '−2']);
  });

  it('writes every entry with the same decimals as soon as one is not an integer (−6.0000 beside −4.0000)', () => {
    expect(formatEntries([-6, -3.99999999999, 0, 1e-17, Math.SQRT1_2], 4)).toEqual(['−6.0000', '−4.0000', '0', '0', '0.7071']);
    expect(formatEntries([1, 0.5, -0.004], 2, 'fr')).toEqual(['1,00', '0,50', '0']);
    expect(formatEntries([0.5, Infinity], 2, 'en')).toEqual(['0.50', NOT_FINITE]);
    expect(formatEntries(new Float64Array([2, 0.25]), 6)).toEqual(['2.000000', '0.250000']);
    expect(formatEntries([], 2)).toEqual([]);
  });

  it('gives every non-zero entry of a matrix the same number of decimals, in French a comma', () => {
    const entries = fc.array(fc.oneof(fc.integer({ min: -1000, max: 1000 }), fc.double({ min: -1e6, max: 1e6, noNaN: true })), { minLength: 1, maxLength: 16 });
    fc.assert(fc.property(entries, decimals, (xs, d) => {
      const en = formatEntries(xs, d, 'en');
      const fr = formatEntries(xs, d, 'fr');
      expect(fr).toEqual(en.map((t) => t.replace('.', ',')));
      const places = new Set(en.filter((t) => t !== '0').map((t) => t.split('.')[1]?.length ?? 0));
      expect(places.size).toBeLessThanOrEqual(1);
      if (xs.every(Number.isInteger)) expect(en).toEqual(xs.map((x) => formatNumber(x, d)));
      else if (places.size) expect([...places][0]).toBe(d);
      en.forEach((t, k) => expect(Math.abs(Number(t.replace(MINUS, '-')) - xs[k]!)).toBeLessThanOrEqual(0.5 * 10 ** -d + 1e-9));
    }));
  });
});

describe('lists, vectors, quaternions, angles and small quantities', () => {
  it('separates coordinates with « ; » in French (a narrow no-break space before it) and « , » in English', () => {
    expect(listSeparator('fr')).toBe('\u202f; ');
    expect(listSeparator('en')).toBe(', ');
    expect(formatVector([0.5, -1, 2], 2, 'fr')).toBe('(0,50\u202f; −1\u202f; 2)');
    expect(formatVector([0.5, -1, 2], 2, 'en')).toBe('(0.50, −1, 2)');
    expect(formatVector([-1e-9, 0, Math.SQRT1_2], 4, 'en')).toBe('(0, 0, 0.7071)');
    expect(formatVector(null, 2, 'fr')).toBe(NOT_FINITE);
    expect(formatList([1, 0.25], 2, 'fr')).toBe('1\u202f; 0,25');
    expect(formatList([], 2, 'en')).toBe('');
  });

  it('brackets a quaternion scalar first', () => {
    expect(formatQuaternion([1, 1, 0.5, 0], 2, 'fr')).toBe('[1\u202f; (1\u202f; 0,50\u202f; 0)]');
    expect(formatQuaternion([Math.SQRT1_2, 0, 0, -Math.SQRT1_2], 2, 'en')).toBe('[0.71, (0, 0, −0.71)]');
    expect(formatQuaternion(null, 2, 'en')).toBe(NOT_FINITE);
  });

  it('writes a vector as its coordinates, each read back in English', () => {
    fc.assert(fc.property(fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { maxLength: 5 }), decimals, (v, d) => {
      const en = formatVector(v, d, 'en');
      expect(en.startsWith('(') && en.endsWith(')')).toBe(true);
      const inner = en.slice(1, -1);
      const back = inner === '' ? [] : inner.split(', ').map((s) => Number(s.replace(MINUS, '-')));
      expect(back).toEqual(v.map((x) => Number(formatNumber(x, d).replace(MINUS, '-'))));
      expect(formatVector(v, d, 'fr').split('\u202f; ')).toHaveLength(Math.max(1, v.length));
    }));
  });

  it('writes degrees with their sign', () => {
    expect(formatDegrees(30, 2, 'en')).toBe('30°');
    expect(formatDegrees(-12.5, 2, 'fr')).toBe('−12,50°');
    expect(formatDegrees(NaN, 2, 'fr')).toBe(NOT_FINITE);
  });

  it('writes a small quantity in exponent form with the display minus', () => {
    expect(formatExponent(3.14e-9)).toBe('3.1e−9');
    expect(formatExponent(3.14e-9, 'fr')).toBe('3,1e−9');
    expect(formatExponent(-2.5e-16, 'en')).toBe('−2.5e−16');
    expect(formatExponent(1234)).toBe('1.2e3');
    expect(formatExponent(0, 'fr')).toBe('0');
    expect(formatExponent(-0)).toBe('0');
    expect(formatExponent(null)).toBe(NOT_FINITE);
    expect(formatExponent(Infinity)).toBe(NOT_FINITE);
    fc.assert(fc.property(fc.double({ min: -1e300, max: 1e300, noNaN: true }).filter((x) => x !== 0), (x) => {
      const s = formatExponent(x, 'en');
      expect(s).not.toMatch(/-|\+/);
      const back = Number(s.replaceAll(MINUS, '-'));
      expect(Math.abs(back - x)).toBeLessThanOrEqual(Math.abs(x) * 0.051);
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
