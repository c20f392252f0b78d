// Counted phrases (src/kit/plural.ts): the form by each language's plural rule, the count as the
// page writes integers (U+202F between groups in French).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatCount, plural, pluralCategory } from '../../../src/kit/plural';

const moved = {
  fr: { one: '{n} point est déplacé', other: '{n} points sont déplacés' },
  en: { one: '{n} point is moved', other: '{n} points are moved' },
};

describe('plural', () => {
  it('French takes the singular for 0 and 1, English only for 1', () => {
    expect([0, 1, 2, 3].map((n) => plural('fr', n, moved.fr))).toEqual([
      '0 point est déplacé', '1 point est déplacé', '2 points sont déplacés', '3 points sont déplacés',
    ]);
    expect([0, 1, 2].map((n) => plural('en', n, moved.en))).toEqual(['0 points are moved', '1 point is moved', '2 points are moved']);
  });

  it('a zero form, when given, is used for 0 in both languages', () => {
    expect(plural('fr', 0, { ...moved.fr, zero: 'aucun point n’est déplacé' })).toBe('aucun point n’est déplacé');
    expect(plural('en', 0, { ...moved.en, zero: 'no point is moved' })).toBe('no point is moved');
    expect(plural('en', 1, { ...moved.en, zero: 'no point is moved' })).toBe('1 point is moved');
  });

  it('large counts: groups of three with U+202F in French, a comma in English; French millions are plural', () => {
    expect(formatCount('fr', 104000)).toBe('104\u202f000');
    expect(formatCount('en', 104000)).toBe('104,000');
    expect(formatCount('fr', 999)).toBe('999');
    expect(formatCount('fr', -1234567)).toBe('\u22121\u202f234\u202f567');
    expect(plural('fr', 1_000_000, moved.fr)).toBe('1\u202f000\u202f000 points sont déplacés');
    expect(pluralCategory('fr', 1_000_000)).toBe('other');
  });

  it('every count: the singular exactly where the rule says, the count written back readable (fast-check)', () => {
    fc.assert(fc.property(fc.integer({ min: 0, max: 10_000_000 }), (n) => {
      const fr = plural('fr', n, moved.fr), en = plural('en', n, moved.en);
      expect(fr.startsWith(formatCount('fr', n))).toBe(true);
      expect(fr.includes('points')).toBe(n > 1);
      expect(en.includes('points')).toBe(n !== 1);
      expect(Number(formatCount('fr', n).replace(/\u202f/g, ''))).toBe(n);
      expect(Number(formatCount('en', n).replace(/,/g, ''))).toBe(n);
      expect(formatCount('fr', n)).not.toMatch(/[ \u00a0,.]/);
    }));
  });
});
