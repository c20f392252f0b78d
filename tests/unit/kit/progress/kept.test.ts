// A typed answer put back after a reload (progress.ts keptTexts): only the last answer, only for
// the same seed and the same givens, only when it splits into the exercise's number of fields.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { emptyProgress, keptTexts, recordOutcome } from '../../../../src/kit/progress/progress';
import type { OutcomeDetail } from '../../../../src/kit/exercises';

const outcome = (over: Partial<OutcomeDetail> = {}): OutcomeDetail => ({
  lesson: 'camera', exercises: ['flip', 'camera-by-hand'], exercise: 'camera-by-hand', kind: 'entry', right: false,
  response: '1;0;0;2', quantity: 'C', answerKind: 'vector', seed: 'td3', given: { rho: 4, theta: 30 }, ...over,
});

describe('keptTexts', () => {
  it('gives the last answer’s texts for the same seed and givens', () => {
    let p = recordOutcome(emptyProgress(), outcome({ response: '9;9;9;9' }), 1);
    p = recordOutcome(p, outcome(), 2);
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 4, theta: 30 }, 4)).toEqual(['1', '0', '0', '2']);
  });
  it('gives nothing for another seed, other givens, another exercise or lesson, or another number of fields', () => {
    const p = recordOutcome(emptyProgress(), outcome(), 1);
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td4', { rho: 4, theta: 30 }, 4)).toBeNull();
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 5, theta: 30 }, 4)).toBeNull();
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 4 }, 4)).toBeNull();
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 4, theta: 30, phi: 1 }, 4)).toBeNull();
    expect(keptTexts(p, 'camera', 'rz-by-hand', 'td3', { rho: 4, theta: 30 }, 4)).toBeNull();
    expect(keptTexts(p, 'frames', 'camera-by-hand', 'td3', { rho: 4, theta: 30 }, 4)).toBeNull();
    expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 4, theta: 30 }, 16)).toBeNull();
    // a choice or a state kept without a seed is never an entry's answer
    const c = recordOutcome(emptyProgress(), outcome({ kind: 'choice', response: 'Mu', seed: undefined, given: undefined }), 1);
    expect(keptTexts(c, 'camera', 'camera-by-hand', 'td3', { rho: 4, theta: 30 }, 1)).toBeNull();
  });
  it('gives back, box by box, what was typed (any texts without ";")', () => {
    fc.assert(fc.property(fc.array(fc.string().filter((t) => !t.includes(';') && t.trim() === t), { minLength: 1, maxLength: 16 }), (texts) => {
      const p = recordOutcome(emptyProgress(), outcome({ response: texts.join(';') }), 1);
      if (texts.join(';').length > 500) return; // longer responses are clipped when kept
      expect(keptTexts(p, 'camera', 'camera-by-hand', 'td3', { rho: 4, theta: 30 }, texts.length)).toEqual(texts);
    }));
  });
});
