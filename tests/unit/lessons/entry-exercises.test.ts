// Every lesson's entry exercises (found by the glob), for 100 seeds: the right answer typed as a
// French student writes it (decimal commas, 4 decimals) is right, in any order the fields are
// filled; each listed mistake's answer, typed the same way, is wrong and named (by itself, or by a
// mistake listed before it that gives the same numbers); an unreadable field gives no verdict.
import { describe, expect, it } from 'vitest';
import type { LessonEntries, LessonSpec } from '../../../src/kit/lesson';
import type { EntryExerciseSpec } from '../../../src/kit/exercises';
import type { ParamSpec } from '../../../src/kit/params';
import { checkAnswer } from '../../../src/kit/answers/check';
import { feedbackText, judge } from '../../../src/kit/answers/judge';
import { seededGivens } from '../../../src/kit/answers/seed';
import { answerWords } from '../../../src/kit/answers/words';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });
const entryModules = import.meta.glob<LessonEntries>('../../../lessons/*/entries.ts', { eager: true });
const entryModuleOf = (lessonPath: string) => entryModules[lessonPath.replace('/lesson.ts', '/entries.ts')];
const entries: { slug: string; e: EntryExerciseSpec }[] = Object.entries(lessons).flatMap(([path, m]) => (entryModuleOf(path)?.entries ?? []).map((e) => ({ slug: m.default.slug, e })));
const french = (x: number) => x.toFixed(4).replace('.', ',').replace('-', '−');

describe('entry exercises', () => {
  it('every lesson has at least two entry exercises, 24 or more in all (issue 21)', () => {
    for (const m of Object.values(lessons)) expect(entries.filter(({ slug }) => slug === m.default.slug).length, m.default.slug).toBeGreaterThanOrEqual(2);
    expect(entries.length).toBeGreaterThanOrEqual(24);
  });

  it('a lesson lists exactly the entry exercises of its entries module, which it loads', async () => {
    for (const [path, m] of Object.entries(lessons)) {
      const listed = m.default.exercises.filter((e) => e.kind === 'entry').map((e) => e.id);
      const module = entryModuleOf(path);
      expect(module?.entries.map((e) => e.id) ?? [], m.default.slug).toEqual(listed);
      if (module) {
        expect(m.default.entries, `${m.default.slug}: LessonSpec.entries`).toBeTypeOf('function');
        expect((await m.default.entries!()).entries, m.default.slug).toBe(module.entries);
      }
      const ids = module?.entries.map((e) => e.id) ?? [];
      expect(new Set(ids).size, `${m.default.slug}: ids unique`).toBe(ids.length);
    }
  });

  it('there are entry exercises in camera (C), quaternion-rotation (q), quaternion-matrix (M) and projection (MP)', () => {
    const asked = new Set(entries.map(({ slug, e }) => `${slug}:${e.quantity}`));
    for (const q of ['camera:C', 'quaternion-rotation:q', 'quaternion-matrix:M', 'projection:MP']) expect(asked).toContain(q);
  });

  for (const { slug, e } of entries) {
    it(`${slug} ${e.id}: right answers are right, listed mistakes named, for 100 seeds`, () => {
      const named = new Set<string>();
      for (let k = 0; k < 100; k++) {
        const g = seededGivens(`s${k}`, e.id, e.given);
        for (const key of Object.keys(e.givenSymbols)) expect(Number.isFinite(g[key]), `${key} drawn`).toBe(true);
        const right = e.right(g);
        const r = judge(e, g, right.map(french));
        expect(r.kind === 'judged' && r.right, `seed s${k}, ${JSON.stringify(g)}`).toBe(true);
        for (const m of e.mistakes) {
          const wrong = m.answer(right, g);
          if (!wrong || checkAnswer(e.answer, right, wrong).right) continue;
          const w = judge(e, g, wrong.map(french));
          expect(w.kind === 'judged' && !w.right, `${m.name}, seed s${k}`).toBe(true);
          if (w.kind !== 'judged') continue;
          expect(w.mistake, `${m.name}, seed s${k}`).not.toBeNull();
          const namedAs = e.mistakes.find((x) => x.name === w.mistake)!;
          // named by itself or by an earlier mistake that gives the same answer
          if (w.mistake !== m.name) expect(e.mistakes.indexOf(namedAs)).toBeLessThan(e.mistakes.indexOf(m));
          named.add(w.mistake!);
        }
      }
      // over 100 seeds, every listed mistake is named at least once
      for (const m of e.mistakes) expect(named, m.name).toContain(m.name);
    });
  }
});

describe('judge and its words', () => {
  const camera = entries.find(({ e }) => e.quantity === 'C')!.e;
  const g = seededGivens('td3', camera.id, camera.given);
  it('gives no verdict when a field cannot be read, names it in reading order, and counts the empty ones', () => {
    const texts = camera.right(g).map(french);
    texts[4] = 'abc'; // value index 4 is e12 (row 1, column 2)
    texts[1] = '1,2,3'; // e21
    texts[2] = '';
    const r = judge(camera, g, texts);
    expect(r.kind).toBe('unread');
    const lines = feedbackText(r, 'fr', (i) => `case ${i}`, (f, err) => `${f} : ${err}`, [0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15]);
    expect(lines[0]).toMatch(/^Case 4 : Nom inconnu/);
    expect(lines[1]).toMatch(/^Case 1 : Illisible/);
    expect(lines[2]).toBe(answerWords.fr.emptyFields(1));
    expect(lines).toHaveLength(3);
    // a lone empty field is named
    const one = camera.right(g).map(french);
    one[0] = ' ';
    expect(feedbackText(judge(camera, g, one), 'en', (i) => `box ${i}`, (f, err) => `${f}: ${err}`)).toEqual(['Box 0: Empty field.']);
  });
  it('says a recognised mistake in words and counts the entries off, never their values', () => {
    const right = camera.right(g);
    const transposed = [0, 1, 2, 3].flatMap((c) => [0, 1, 2, 3].map((r) => right[r * 4 + c]!));
    const r = judge(camera, g, transposed.map(french));
    const en = feedbackText(r, 'en', String, (f, err) => `${f}: ${err}`);
    expect(en[0]).toBe('Not yet.');
    expect(en[1]).toContain('transpose');
    expect(en.join(' ')).toMatch(/\d+ entries are off/);
    for (const x of right) if (Math.abs(x) > 0.01 && !Number.isInteger(x)) expect(en.join(' ')).not.toContain(x.toFixed(3));
  });
});
