// Typed answers checked by value, with the equivalences the maths allows, marked entry by entry.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { answerSpec, checkAnswer, entryNames, readingOrder } from '../../../../src/kit/answers/check';
import { at, fromRows } from '../../../../src/math/mat4';

const finite = fc.double({ min: -100, max: 100, noNaN: true });
const vec = (n: number) => fc.array(finite, { minLength: n, maxLength: n });

describe('answerSpec', () => {
  it('refuses sizes that do not fit the kind and misplaced equivalences', () => {
    expect(() => answerSpec('matrix', 12, 1e-3)).toThrow(/12 entries/);
    expect(() => answerSpec('quaternion', 3, 1e-3)).toThrow();
    expect(() => answerSpec('vector', 5, 1e-3)).toThrow();
    expect(() => answerSpec('number', 2, 1e-3)).toThrow();
    expect(() => answerSpec('number', 1, -1)).toThrow(/tolerance/);
    expect(() => answerSpec('number', 1, Number.NaN)).toThrow(/tolerance/);
    expect(() => answerSpec('vector', 3, 1e-3, ['angle-360'])).toThrow(/angle/);
    expect(() => answerSpec('matrix', 16, 1e-3, ['quaternion-sign'])).toThrow(/quaternion/);
    expect(answerSpec('matrix', 9, 0).size).toBe(9);
  });
});

describe('entryNames', () => {
  it('names a matrix entry by row then column as the slide writes it, over column-major values (e12 is row 1, column 2)', () => {
    const spec = answerSpec('matrix', 16, 0);
    const names = entryNames(spec);
    const m = fromRows([[11, 12, 13, 14], [21, 22, 23, 24], [31, 32, 33, 34], [41, 42, 43, 44]]);
    names.forEach((name, i) => expect(`e${m[i]}`).toBe(name));
    expect(names[4]).toBe('e12');
    expect(at(m, 1, 2)).toBe(12);
    expect(readingOrder(spec).map((i) => names[i])).toEqual(['e11', 'e12', 'e13', 'e14', 'e21', 'e22', 'e23', 'e24', 'e31', 'e32', 'e33', 'e34', 'e41', 'e42', 'e43', 'e44']);
    expect(entryNames(answerSpec('matrix', 9, 0)).slice(0, 4)).toEqual(['e11', 'e21', 'e31', 'e12']);
    expect(entryNames(answerSpec('quaternion', 4, 0))).toEqual(['e1', 'e2', 'e3', 'e4']);
  });
});

describe('checkAnswer', () => {
  it('accepts the right answer and anything within the tolerance, entry by entry', () => {
    fc.assert(
      fc.property(vec(16), fc.array(fc.double({ min: -0.99, max: 0.99, noNaN: true }), { minLength: 16, maxLength: 16 }), (right, noise) => {
        const spec = answerSpec('matrix', 16, 1e-3);
        expect(checkAnswer(spec, right, right)).toEqual({ right: true, wrong: Array(16).fill(false) });
        expect(checkAnswer(spec, right, right.map((x, i) => x + noise[i]! * 1e-3)).right).toBe(true);
      }),
    );
  });

  it('marks exactly the entries off by more than the tolerance, and says nothing of their values', () => {
    fc.assert(
      fc.property(vec(9), fc.uniqueArray(fc.integer({ min: 0, max: 8 }), { minLength: 1, maxLength: 9 }), fc.double({ min: 0.01, max: 10, noNaN: true }), (right, off, d) => {
        const typed = right.map((x, i) => (off.includes(i) ? x + d : x));
        const c = checkAnswer(answerSpec('matrix', 9, 1e-3), right, typed);
        expect(c.right).toBe(false);
        expect(c.wrong.map((w, i) => (w ? i : -1)).filter((i) => i >= 0).sort()).toEqual([...off].sort());
        expect(Object.keys(c).sort()).toEqual(['right', 'wrong']);
      }),
    );
  });

  it('takes q and −q as one rotation only when the exercise says so', () => {
    fc.assert(
      fc.property(vec(4).filter((q) => q.some((x) => Math.abs(x) > 0.01)), (q) => {
        const neg = q.map((x) => -x);
        expect(checkAnswer(answerSpec('quaternion', 4, 1e-3, ['quaternion-sign']), q, neg).right).toBe(true);
        expect(checkAnswer(answerSpec('quaternion', 4, 1e-3), q, neg).right).toBe(false);
        // one entry off, after the sign: the mark is on that entry only
        const oneOff = neg.map((x, i) => (i === 2 ? x + 1 : x));
        expect(checkAnswer(answerSpec('quaternion', 4, 1e-3, ['quaternion-sign']), q, oneOff).wrong).toEqual([false, false, true, false]);
      }),
    );
  });

  it('takes a homogeneous matrix up to a non-zero factor, never the zero matrix', () => {
    fc.assert(
      fc.property(vec(16).filter((m) => m.some((x) => Math.abs(x) > 1)), fc.double({ min: 0.1, max: 10, noNaN: true }), fc.boolean(), (m, s, flip) => {
        const k = flip ? -s : s;
        const spec = answerSpec('matrix', 16, 1e-6, ['homogeneous-scale']);
        expect(checkAnswer(spec, m, m.map((x) => x * k)).right).toBe(true);
        expect(checkAnswer(answerSpec('matrix', 16, 1e-6), m, m.map((x) => x * 2)).right).toBe(false);
        expect(checkAnswer(spec, m, Array(16).fill(0)).right).toBe(false);
      }),
    );
  });

  it('takes an angle up to whole turns, in degrees or radians', () => {
    const deg = answerSpec('number', 1, 0.01, ['angle-360']);
    expect(checkAnswer(deg, [30], [390]).right).toBe(true);
    expect(checkAnswer(deg, [30], [-330]).right).toBe(true);
    expect(checkAnswer(deg, [30], [30 + 720.005]).right).toBe(true);
    expect(checkAnswer(deg, [30], [210]).right).toBe(false);
    expect(checkAnswer(deg, [179.999], [-180]).right).toBe(true);
    expect(checkAnswer(answerSpec('number', 1, 0.01), [30], [390]).right).toBe(false);
    const rad = answerSpec('number', 1, 1e-6, ['angle-2pi']);
    expect(checkAnswer(rad, [Math.PI / 6], [Math.PI / 6 - 4 * Math.PI]).right).toBe(true);
    expect(checkAnswer(rad, [Math.PI / 6], [Math.PI / 6 + Math.PI]).right).toBe(false);
  });

  it('refuses arrays of the wrong length', () => {
    expect(() => checkAnswer(answerSpec('vector', 3, 0), [1, 2, 3], [1, 2])).toThrow(/3 entries/);
  });
});
