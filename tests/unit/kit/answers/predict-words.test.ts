// Predict mode's words (src/kit/dom/entry-predict.ts): the same keys in French and English, each
// with the placeholder where the other has it, and French as printed (U+202F before ; : ! ?, the ’).
import { describe, expect, it } from 'vitest';
import { predictWords, WRONG_BEFORE_REVEAL } from '../../../../src/kit/dom/entry-predict';

describe('predict mode words', () => {
  it('French and English have the same keys and placeholders', () => {
    expect(Object.keys(predictWords.fr).sort()).toEqual(Object.keys(predictWords.en).sort());
    for (const k of Object.keys(predictWords.fr) as (keyof typeof predictWords.fr)[]) {
      expect(predictWords.fr[k].match(/\{\w+\}/g) ?? [], k).toEqual(predictWords.en[k].match(/\{\w+\}/g) ?? []);
      expect(predictWords.fr[k].length, k).toBeGreaterThan(0);
    }
  });
  it('French: a narrow no-break space before ; : ! ?, never a plain one; the typographic apostrophe', () => {
    for (const [k, text] of Object.entries(predictWords.fr)) {
      expect(text, k).not.toMatch(/[ \u00a0]?(?<!\u202f)[;:!?]/);
      expect(text, k).not.toContain("'");
    }
  });
  it('the reveal waits for two wrong tries, as issue 21 says', () => expect(WRONG_BEFORE_REVEAL).toBe(2));
});
