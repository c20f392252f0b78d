// The answer kinds, one module each (src/kit/answers/kinds/): the sizes each takes, its fields'
// names and reading order (a permutation of the value's indices), the equivalences it allows
// and refuses, and that an equivalence only ever widens what is accepted.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ANSWER_KINDS, answerSpec, checkAnswer, entryNames, readingOrder, type AnswerKind } from '../../../../src/kit/answers/check';

const sizes: Record<AnswerKind, number[]> = { number: [1], vector: [2, 3, 4], quaternion: [4], matrix: [9, 16] };

describe('answer kinds', () => {
  for (const [kind, ok] of Object.entries(sizes) as [AnswerKind, number[]][]) {
    it(`${kind}: takes ${ok.join(', ')} entries, and nothing else from 0 to 20`, () => {
      for (let n = 0; n <= 20; n++) expect(ANSWER_KINDS[kind].fits(n), `${n}`).toBe(ok.includes(n));
    });
    it(`${kind}: one unique field name per entry, and a reading order that is a permutation`, () => {
      for (const n of ok) {
        const spec = answerSpec(kind, n, 0);
        const names = entryNames(spec);
        expect(names).toHaveLength(n);
        expect(new Set(names).size).toBe(n);
        expect([...readingOrder(spec)].sort((a, b) => a - b)).toEqual(Array.from({ length: n }, (_, i) => i));
      }
    });
  }

  it('the matrix fields are read row by row: the first row is e11 e12 e13 (e14)', () => {
    const spec = answerSpec('matrix', 16, 0);
    const names = entryNames(spec);
    expect(readingOrder(spec).slice(0, 4).map((i) => names[i])).toEqual(['e11', 'e12', 'e13', 'e14']);
  });

  it('refuses an equivalence that is not its kind’s', () => {
    expect(() => answerSpec('number', 1, 0, ['homogeneous-scale'])).toThrow(/no equivalence of a number/);
    expect(() => answerSpec('quaternion', 4, 0, ['homogeneous-scale'])).toThrow();
    expect(() => answerSpec('vector', 3, 0, ['quaternion-sign'])).toThrow();
    expect(() => answerSpec('matrix', 9, 0, ['angle-2pi'])).toThrow();
  });

  it('a homogeneous point is right up to a non-zero factor, not up to zero', () => {
    const spec = answerSpec('vector', 4, 1e-9, ['homogeneous-scale']);
    expect(checkAnswer(spec, [1, 2, 3, 1], [2, 4, 6, 2]).right).toBe(true);
    expect(checkAnswer(spec, [1, 2, 3, 1], [-0.5, -1, -1.5, -0.5]).right).toBe(true);
    expect(checkAnswer(spec, [1, 2, 3, 1], [0, 0, 0, 0]).right).toBe(false);
    expect(checkAnswer(answerSpec('vector', 4, 1e-9), [1, 2, 3, 1], [2, 4, 6, 2]).right).toBe(false);
  });

  it('an equivalence only widens: what is right without it is right with it, with no more entries off', () => {
    const cases: [AnswerKind, number, Parameters<typeof answerSpec>[3]][] = [
      ['number', 1, ['angle-360']], ['number', 1, ['angle-2pi']], ['vector', 4, ['homogeneous-scale']],
      ['quaternion', 4, ['quaternion-sign']], ['matrix', 16, ['homogeneous-scale']], ['matrix', 9, ['homogeneous-scale']],
    ];
    for (const [kind, n, eq] of cases) {
      fc.assert(
        fc.property(fc.array(fc.integer({ min: -5, max: 5 }), { minLength: n, maxLength: n }), fc.array(fc.integer({ min: -5, max: 5 }), { minLength: n, maxLength: n }), (right, typed) => {
          const plain = checkAnswer(answerSpec(kind, n, 1e-9), right, typed);
          const wide = checkAnswer(answerSpec(kind, n, 1e-9, eq), right, typed);
          if (plain.right) expect(wide.right).toBe(true);
          expect(wide.wrong.filter(Boolean).length).toBeLessThanOrEqual(plain.wrong.filter(Boolean).length);
        }),
        { numRuns: 200 },
      );
    }
  });
});
