// Progress (src/kit/progress/progress.ts): the schema read strictly, round trips, outcomes
// recorded, merges that lose nothing, the cards' counts, imports refused with a reason.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  PROGRESS_SCHEMA, PROGRESS_VERSION, doneIds, emptyProgress, parseProgress, readProgress, recordOutcome, serialiseProgress,
  type ExerciseProgress, type LessonProgress, type Progress,
} from '../../../../src/kit/progress/progress';
import { IMPORT_MAX_BYTES, lessonCount, mergeProgress, progressSize, readImport } from '../../../../src/kit/progress/merge';
import type { OutcomeDetail } from '../../../../src/kit/exercises';

const name = fc.oneof(fc.constantFrom('camera', 'ffd', 'flip', 'q-by-hand', 'a_1', 'constructor', 'toString'), fc.stringMatching(/^[A-Za-z0-9_-]{1,12}$/));
const givens = fc.dictionary(name, fc.double({ noNaN: true, noDefaultInfinity: true }).map((x) => (Object.is(x, -0) ? 0 : x)), { maxKeys: 4 });
const last = fc.record(
  { right: fc.boolean(), response: fc.string({ maxLength: 40 }), at: fc.nat(), seed: fc.stringMatching(/^[A-Za-z0-9_-]{1,32}$/), given: givens },
  { requiredKeys: ['right', 'response', 'at'] },
);
const exercise: fc.Arbitrary<ExerciseProgress> = fc
  .record({ done: fc.boolean(), attempts: fc.integer({ min: 1, max: 1000 }), last })
  .map((e) => ({ ...e, done: e.done || e.last.right }));
const lesson: fc.Arbitrary<LessonProgress> = fc.record({ ids: fc.uniqueArray(name, { maxLength: 8 }), exercises: fc.dictionary(name, exercise, { maxKeys: 6 }) });
export const progress: fc.Arbitrary<Progress> = fc.dictionary(name, lesson, { maxKeys: 5 }).map((lessons) => ({ schema: PROGRESS_SCHEMA, version: PROGRESS_VERSION, lessons }));

const outcome = (o: Partial<OutcomeDetail> = {}): OutcomeDetail => ({
  lesson: 'camera', exercises: ['look-minus-x', 'flip', 'straight-down', 'camera-by-hand'], exercise: 'flip', kind: 'choice', right: false, response: 'T', ...o,
});

describe('progress: the schema', () => {
  it('parse(serialise(p)) = p for any progress', () => {
    fc.assert(fc.property(progress, (p) => {
      const back = parseProgress(serialiseProgress(p));
      expect(back).toEqual({ ok: true, progress: p });
      // and the text is stable: serialising what was read gives the same text
      if (back.ok) expect(serialiseProgress(back.progress)).toBe(serialiseProgress(p));
    }));
  });

  it('any string gives a progress of this schema or a reason, never a throw', () => {
    const texts = fc.oneof(fc.string(), fc.json(), progress.map(serialiseProgress).chain((t) => fc.nat(t.length).map((k) => t.slice(0, k) + t.slice(k + 1))));
    fc.assert(fc.property(texts, (t) => {
      const r = parseProgress(t);
      if (r.ok) expect(readProgress(JSON.parse(serialiseProgress(r.progress)))).toEqual(r);
      else expect(['json', 'schema', 'version', 'shape']).toContain(r.why);
    }), { numRuns: 500 });
  });

  it('any JSON value mutated from a valid one is read or refused, and what is read is valid', () => {
    fc.assert(fc.property(progress, fc.anything(), fc.nat(), (p, junk, k) => {
      // put junk in one place of the tree
      const v = JSON.parse(serialiseProgress(p)) as Record<string, unknown>;
      const paths: ((x: unknown) => void)[] = [(x) => (v.version = x), (x) => (v.lessons = x)];
      for (const l of Object.values(v.lessons as Record<string, Record<string, unknown>>)) {
        paths.push((x) => (l.ids = x), (x) => (l.exercises = x));
        for (const e of Object.values(l.exercises as Record<string, Record<string, unknown>>)) paths.push((x) => (e.attempts = x), (x) => (e.last = x), (x) => ((e.last as Record<string, unknown>).given = x));
      }
      paths[k % paths.length]!(junk);
      let text: string;
      try {
        text = JSON.stringify(v);
      } catch {
        return; // junk JSON cannot hold (a bigint)
      }
      if (text === undefined) return;
      const r = parseProgress(text);
      if (r.ok) expect(parseProgress(serialiseProgress(r.progress))).toEqual(r);
    }), { numRuns: 300 });
  });

  it('says why a text is not one', () => {
    expect(parseProgress('{')).toEqual({ ok: false, why: 'json' });
    expect(parseProgress('null')).toEqual({ ok: false, why: 'schema' });
    expect(parseProgress('{"lessons":{}}')).toEqual({ ok: false, why: 'schema' });
    expect(parseProgress(JSON.stringify({ schema: PROGRESS_SCHEMA, version: 2, lessons: {} }))).toEqual({ ok: false, why: 'version' });
    expect(parseProgress(JSON.stringify({ schema: PROGRESS_SCHEMA, version: '1', lessons: {} }))).toEqual({ ok: false, why: 'version' });
    const good = serialiseProgress(recordOutcome(emptyProgress(), outcome(), 5));
    expect(parseProgress(good).ok).toBe(true);
    // one field of the wrong kind anywhere, an extra field, a right last answer not counted as done
    expect(parseProgress(good.replace('"attempts": 1', '"attempts": "1"'))).toEqual({ ok: false, why: 'shape' });
    expect(parseProgress(good.replace('"attempts": 1', '"attempts": 0'))).toEqual({ ok: false, why: 'shape' });
    expect(parseProgress(good.replace('"response": "T"', '"response": "T", "extra": 1'))).toEqual({ ok: false, why: 'shape' });
    expect(parseProgress(good.replace('"right": false', '"right": true'))).toEqual({ ok: false, why: 'shape' });
    expect(parseProgress(good.replace('"flip": {', '"__proto__": {'))).toEqual({ ok: false, why: 'shape' });
    expect(parseProgress(good.replace('"camera": {', '"a b": {'))).toEqual({ ok: false, why: 'shape' });
  });
});

describe('progress: recording outcomes', () => {
  it('counts attempts, keeps done once right, and the last answer with its verdict', () => {
    let p = recordOutcome(emptyProgress(), outcome({ response: 'T' }), 10);
    p = recordOutcome(p, outcome({ right: true, response: 'Mu' }), 20);
    p = recordOutcome(p, outcome({ response: 'Rz' }), 30);
    expect(p.lessons.camera!.exercises.flip).toEqual({ done: true, attempts: 3, last: { right: false, response: 'Rz', at: 30 } });
    expect(p.lessons.camera!.ids).toEqual(['look-minus-x', 'flip', 'straight-down', 'camera-by-hand']);
    expect(lessonCount(p, 'camera', p.lessons.camera!.ids)).toEqual({ done: 1, total: 4 });
  });

  it('keeps an entry exercise’s seed and givens with its answer', () => {
    const p = recordOutcome(emptyProgress(), outcome({ exercise: 'camera-by-hand', kind: 'entry', right: true, response: '1;0;0', quantity: 'C', answerKind: 'matrix', seed: 'td3', given: { rho: 6, theta: 30, phi: 60 } }), 7);
    expect(p.lessons.camera!.exercises['camera-by-hand']!.last).toEqual({ right: true, response: '1;0;0', at: 7, seed: 'td3', given: { rho: 6, theta: 30, phi: 60 } });
    expect(parseProgress(serialiseProgress(p))).toEqual({ ok: true, progress: p });
  });

  it('whatever is told, the record stays one this schema reads', () => {
    const told = fc.record({
      lesson: fc.oneof(name, fc.string()), exercises: fc.array(fc.oneof(name, fc.string()), { maxLength: 6 }), exercise: fc.oneof(name, fc.string()),
      kind: fc.constantFrom('state' as const, 'choice' as const, 'entry' as const), right: fc.boolean(), response: fc.string({ maxLength: 800 }),
      seed: fc.option(fc.string(), { nil: undefined }), given: fc.option(fc.dictionary(fc.string(), fc.double()), { nil: undefined }),
    });
    fc.assert(fc.property(fc.array(fc.tuple(told, fc.nat())), (list) => {
      let p = emptyProgress();
      for (const [o, at] of list) p = recordOutcome(p, o as OutcomeDetail, at);
      expect(parseProgress(serialiseProgress(p))).toEqual({ ok: true, progress: p });
    }), { numRuns: 200 });
  });

  it('counts only the lesson’s exercises of now, and none of another lesson', () => {
    let p = recordOutcome(emptyProgress(), outcome({ right: true, response: 'Mu' }), 1);
    p = recordOutcome(p, outcome({ exercise: 'gone', right: true, response: 'x' }), 2);
    expect(lessonCount(p, 'camera', ['flip', 'other'])).toEqual({ done: 1, total: 2 });
    expect(lessonCount(p, 'ffd', ['a', 'b', 'c'])).toEqual({ done: 0, total: 3 });
    expect(lessonCount(p, 'constructor', ['a'])).toEqual({ done: 0, total: 1 });
    expect(doneIds(p, 'camera').sort()).toEqual(['flip', 'gone']);
    expect(progressSize(p)).toEqual({ lessons: 1, done: 2 });
  });
});

describe('progress: merging (an import)', () => {
  it('is commutative, associative and idempotent', () => {
    fc.assert(fc.property(progress, progress, progress, (a, b, c) => {
      expect(mergeProgress(a, b)).toEqual(mergeProgress(b, a));
      expect(mergeProgress(mergeProgress(a, b), c)).toEqual(mergeProgress(a, mergeProgress(b, c)));
      expect(mergeProgress(mergeProgress(a, b), b)).toEqual(mergeProgress(a, b));
    }), { numRuns: 200 });
  });

  it('loses nothing: every exercise done in either is done, attempts never go down, the later answer is kept', () => {
    fc.assert(fc.property(progress, progress, (a, b) => {
      const m = mergeProgress(a, b);
      expect(parseProgress(serialiseProgress(m)).ok).toBe(true);
      for (const side of [a, b]) {
        for (const [slug, l] of Object.entries(side.lessons)) {
          for (const [id, e] of Object.entries(l.exercises)) {
            const got = m.lessons[slug]!.exercises[id]!;
            if (e.done) expect(got.done).toBe(true);
            expect(got.attempts).toBeGreaterThanOrEqual(e.attempts);
            expect(got.last.at).toBeGreaterThanOrEqual(e.last.at);
          }
        }
      }
    }));
  });

  it('with an empty progress is the same progress', () => {
    fc.assert(fc.property(progress, (p) => {
      expect(JSON.parse(serialiseProgress(mergeProgress(p, emptyProgress())))).toEqual(JSON.parse(serialiseProgress(p)));
    }));
  });
});

describe('progress: an imported file', () => {
  it('is refused when too large, not JSON, not ours, of another version or damaged', () => {
    const good = serialiseProgress(recordOutcome(emptyProgress(), outcome(), 5));
    expect(readImport(good, good.length).ok).toBe(true);
    expect(readImport(good, IMPORT_MAX_BYTES + 1)).toEqual({ ok: false, why: 'size' });
    expect(readImport('hello', 5)).toEqual({ ok: false, why: 'json' });
    expect(readImport('{"a":1}', 7)).toEqual({ ok: false, why: 'schema' });
    expect(readImport(good.replace('"version": 1', '"version": 9'), good.length)).toEqual({ ok: false, why: 'version' });
    expect(readImport(good.replace('"done": false', '"done": 0'), good.length)).toEqual({ ok: false, why: 'shape' });
  });
});
