// Predict mode's words (src/kit/dom/entry-predict.ts): the same keys in French and English, each
// with the placeholder where the other has it, and French as printed (U+202F before ; : ! ?, the ’).
import { describe, expect, it } from 'vitest';
import { listOf, predictWords, WRONG_BEFORE_REVEAL } from '../../../../src/kit/dom/entry-predict';

/** Every text of a language's words (a note's two forms each). */
const textsOf = (w: (typeof predictWords)['fr']): [string, string][] =>
  Object.entries(w).flatMap(([k, v]: [string, string | readonly string[]]) => (typeof v === 'string' ? [[k, v] as [string, string]] : v.map((t, n) => [`${k}[${n}]`, t] as [string, string])));

describe('predict mode words', () => {
  it('French and English have the same keys and placeholders', () => {
    const fr = textsOf(predictWords.fr), en = new Map(textsOf(predictWords.en));
    expect(fr.map(([k]) => k).sort()).toEqual([...en.keys()].sort());
    for (const [k, t] of fr) {
      expect(t.match(/\{\w+\}/g) ?? [], k).toEqual(en.get(k)!.match(/\{\w+\}/g) ?? []);
      expect(t.trim().length, k).toBeGreaterThan(0);
    }
  });
  it('French: a narrow no-break space before ; : ! ?, never a plain one; the typographic apostrophe', () => {
    for (const [k, text] of textsOf(predictWords.fr)) {
      expect(text, k).not.toMatch(/[ \u00a0]?(?<!\u202f)[;:!?]/);
      expect(text, k).not.toContain("'");
    }
  });
  it('lists names in words: one, two, three', () => {
    expect(listOf(['C'], ' and ')).toBe('C');
    expect(listOf(['C', 'MuRuRzT'], ' et ')).toBe('C et MuRuRzT');
    expect(listOf(['A', 'B', 'C'], ' and ')).toBe('A, B and C');
  });
  it('the reveal waits for two wrong tries, as issue 21 says', () => expect(WRONG_BEFORE_REVEAL).toBe(2));
});
