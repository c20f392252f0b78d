// Diagnosis: the mistake a wrong answer matches, named; checked against gl-matrix for the generic ones.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3, mat4 } from 'gl-matrix';
import { answerSpec } from '../../../../src/kit/answers/check';
import { diagnose, generic, inverseOf, MISTAKES, transposedOf, type Mistake } from '../../../../src/kit/answers/mistakes';
import { answerWords } from '../../../../src/kit/answers/words';
import { formWords } from '../../../../src/kit/answers/form-words';
import { multiply, rotationZ, translation } from '../../../../src/math/mat4';
import { frenchTypographyFaults } from '../../../../src/kit/typography';

const finite = fc.double({ min: -10, max: 10, noNaN: true });

describe('the generic mistakes', () => {
  it('transpose and inverse equal gl-matrix’s (column-major both)', () => {
    fc.assert(
      fc.property(fc.array(finite, { minLength: 16, maxLength: 16 }), fc.array(finite, { minLength: 9, maxLength: 9 }), (m4, m3) => {
        expect(transposedOf(m4)).toEqual(Array.from(mat4.transpose(new Float64Array(16) as unknown as mat4, new Float64Array(m4) as unknown as mat4)));
        expect(transposedOf(m3)).toEqual(Array.from(mat3.transpose(new Float64Array(9) as unknown as mat3, new Float64Array(m3) as unknown as mat3)));
        const inv = mat4.invert(new Float64Array(16) as unknown as mat4, new Float64Array(m4) as unknown as mat4);
        const ours = inverseOf(m4);
        if (inv === null || ours === null) return;
        // only well-conditioned ones: both inverses are then close
        if (Math.max(...ours.map(Math.abs)) > 1e3) return;
        ours.forEach((x, i) => expect(x).toBeCloseTo(inv[i]!, 6));
      }),
    );
    expect(inverseOf(Array(16).fill(0))).toBeNull();
  });
});

describe('diagnose', () => {
  // the slide's R_z(θ) T(x, y, z) (homogeneous lesson): the mistakes an exercise on it lists
  type Given = { theta: number; x: number; y: number; z: number };
  const rightOf = (g: Given) => Array.from(multiply(rotationZ(g.theta), translation(g.x, g.y, g.z)));
  const mistakes: Mistake<Given>[] = [
    generic.transposed as Mistake<Given>,
    generic.inverse as Mistake<Given>,
    { name: 'order', answer: (_, g) => Array.from(multiply(translation(g.x, g.y, g.z), rotationZ(g.theta))) },
    { name: 'sign', answer: (_, g) => Array.from(multiply(rotationZ(-g.theta), translation(g.x, g.y, g.z))) },
    { name: 'degrees', answer: (_, g) => Array.from(multiply(rotationZ((g.theta * 180) / Math.PI), translation(g.x, g.y, g.z))) },
    generic.negated as Mistake<Given>,
  ];
  const spec = answerSpec('matrix', 16, 1e-3);
  const given = fc.record({
    theta: fc.constantFrom(30, 45, 60, 120).map((d) => (d * Math.PI) / 180),
    x: fc.integer({ min: 1, max: 4 }),
    y: fc.integer({ min: 1, max: 4 }),
    z: fc.integer({ min: 1, max: 4 }),
  });

  it('names each listed mistake from the answer it gives, and none for the right answer', () => {
    fc.assert(
      fc.property(given, (g) => {
        const right = rightOf(g);
        expect(diagnose(spec, right, right, mistakes, g)).toBeNull();
        for (const m of mistakes) {
          const wrong = m.answer(right, g)!;
          expect(diagnose(spec, right, wrong, mistakes, g), m.name).toBe(m.name);
        }
      }),
    );
  });

  it('names nothing for an answer that is wrong in another way', () => {
    fc.assert(
      fc.property(given, fc.integer({ min: 0, max: 15 }), (g, k) => {
        const typed = rightOf(g).map((x, i) => (i === k ? x + 0.5 : x));
        expect(diagnose(spec, rightOf(g), typed, mistakes, g)).toBeNull();
      }),
    );
  });

  it('skips a mistake that gives the right answer itself (a symmetric matrix’s transpose)', () => {
    const sym = [2, 1, 0, 1, 3, 0, 0, 0, 1];
    const s3 = answerSpec('matrix', 9, 1e-6);
    const negated = sym.map((x) => -x);
    expect(diagnose(s3, sym, negated, [generic.transposed, generic.negated], null)).toBe('negated');
    expect(diagnose(s3, sym, sym, [generic.transposed], null)).toBeNull();
  });

  it('uses the exercise’s equivalences: −q is no mistake when q ≡ −q', () => {
    const q = [0.5, 0.5, 0.5, 0.5];
    expect(diagnose(answerSpec('quaternion', 4, 1e-6, ['quaternion-sign']), q, q.map((x) => -x), [generic.negated], null)).toBeNull();
    expect(diagnose(answerSpec('quaternion', 4, 1e-6), q, q.map((x) => -x), [generic.negated], null)).toBe('negated');
  });
});

describe('the words', () => {
  it('say every mistake and every field error in both languages, French as printed', () => {
    for (const lang of ['fr', 'en'] as const) {
      const w = answerWords[lang];
      expect(Object.keys(w.mistakes).sort()).toEqual([...MISTAKES].sort());
      for (const text of [...Object.values(w.mistakes), ...Object.values(w.fieldErrors), w.right, w.wrong, w.entriesOff(1), w.entriesOff(3), w.emptyFields(2)]) {
        expect(text.length).toBeGreaterThan(3);
        if (lang === 'fr') expect(frenchTypographyFaults(text), text).toEqual([]);
      }
    }
    expect(Object.keys(answerWords.fr.fieldErrors).sort()).toEqual(Object.keys(answerWords.en.fieldErrors).sort());
    expect(Object.keys(formWords.fr).sort()).toEqual(Object.keys(formWords.en).sort());
    for (const text of Object.values(formWords.fr)) expect(frenchTypographyFaults(text), text).toEqual([]);
  });
});
