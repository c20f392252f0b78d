// Numbers typed as written: either decimal mark, nothing guessed, the field's text read back exactly.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { formatDecimalField, parseDecimal } from '../../../src/kit/decimal';

describe('parseDecimal', () => {
  it('reads either decimal mark, signs (−, -, +), and the shapes a student types', () => {
    const read: [string, number][] = [
      ['0,5', 0.5], ['0.5', 0.5], ['-0,3', -0.3], ['−0,3', -0.3], ['+2', 2], ['1,25', 1.25], ['125', 125],
      [',5', 0.5], ['5,', 5], ['-,5', -0.5], ['  0,5 ', 0.5], ['\u202f3\u00a0', 3], ['1e3', 1000], ['2,5E-1', 0.25], ['−1e−2', -0.01], ['00,50', 0.5],
    ];
    for (const [text, x] of read) expect(parseDecimal(text), text).toBe(x);
  });

  it('refuses what it cannot read without guessing: nothing, a lone sign or mark, two marks, thousands, letters', () => {
    for (const text of ['', ' ', '-', ',', '.', '1,2,3', '1.2.3', '1,000.5', '1 000', '0,5°', 'abc', '1e', '1e3.5', '--1', '0x10', 'Infinity', 'NaN', '1e999']) {
      expect(parseDecimal(text), JSON.stringify(text)).toBeNull();
    }
  });

  it('reads back what a field shows, in both languages, exactly', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.constantFrom('fr' as const, 'en' as const), (x, lang) => {
        const shown = formatDecimalField(x, lang);
        expect(parseDecimal(shown)).toBe(x === 0 ? 0 : x);
        if (lang === 'fr') expect(shown).not.toContain('.');
        else expect(shown).not.toContain(',');
      }),
    );
  });
});

describe('formatDecimalField', () => {
  it('writes the page’s decimal mark', () => {
    expect(formatDecimalField(-0.5, 'fr')).toBe('-0,5');
    expect(formatDecimalField(-0.5, 'en')).toBe('-0.5');
    expect(formatDecimalField(30, 'fr')).toBe('30');
    expect(formatDecimalField(NaN, 'fr')).toBe('');
  });
});
