// The home page's "done / total" counts each lesson's exercises from its source at build time
// (src/kit/build/exercise-ids.ts). This reads every lesson as its page runs it (lesson.ts, found
// by the glob: a lesson or an exercise added is covered) and checks the ids and their order agree.
import { describe, expect, it } from 'vitest';
import type { LessonSpec } from '../../../../src/kit/lesson';
import type { ParamSpec } from '../../../../src/kit/params';
import { exerciseIdsOf, lessonExerciseIds } from '../../../../src/kit/build/exercise-ids';
import { readLessonEntries } from '../../../../src/kit/build/lesson-entries';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../../lessons/*/lesson.ts', { eager: true });

describe('exercise ids read from the source, for the home page', () => {
  const found = Object.entries(lessons).map(([path, m]) => ({ slug: /lessons\/([^/]+)\/lesson\.ts$/.exec(path)![1]!, spec: m.default }));

  it('finds every lesson of the catalogue', () => {
    expect(found.map((f) => f.slug).sort()).toEqual(readLessonEntries().map((e) => e.slug).sort());
  });

  it.each(found.map((f) => [f.slug, f.spec] as const))('%s: the same ids, in order, as the lesson runs them', (slug, spec) => {
    const ids = lessonExerciseIds(slug);
    expect(ids).toEqual(spec.exercises.map((e) => e.id));
    expect(ids.length).toBe(spec.exercises.length);
  });

  it('reads an array written in place, with comments, as and satisfies', () => {
    const src = `import { defineLesson } from 'x';
      const other = { exercises: [{ id: 'not-this' }] };
      export default defineLesson({ slug: 's', exercises: [
        // a comment
        { id: 'a', kind: 'state', check: () => false },
        { kind: 'choice', id: "b", options: ['x'], answer: 'x' } as const,
        { id: \`c\`, kind: 'entry' },
      ] satisfies unknown[] });`;
    expect(exerciseIdsOf(src, 'x.ts')).toEqual(['a', 'b', 'c']);
    expect(exerciseIdsOf(`defineLesson({ slug: 's' })`, 'x.ts')).toEqual([]);
  });

  it('refuses, naming the file, what it cannot count', () => {
    expect(() => exerciseIdsOf(`defineLesson({ exercises: list })`, 'lessons/z/lesson.ts')).toThrow(/lessons\/z\/lesson\.ts: .*array written in place/);
    expect(() => exerciseIdsOf(`defineLesson({ exercises: [...more] })`, 'lessons/z/lesson.ts')).toThrow(/exercise 1 .*no literal id/);
    expect(() => exerciseIdsOf(`defineLesson({ exercises: [{ id: name }] })`, 'lessons/z/lesson.ts')).toThrow(/no literal id/);
    expect(() => exerciseIdsOf(`export default {}`, 'lessons/z/lesson.ts')).toThrow(/no defineLesson/);
  });
});
