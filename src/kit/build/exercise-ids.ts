/**
 * A lesson's exercise ids, read from its lesson.ts at build time, so the home page can show each
 * lesson's "done / total" without loading the lessons (src/home/render.ts). A lesson module
 * cannot run in the Vite config (it imports the kit, its text and formulas through Vite's
 * transforms), so its source is parsed with TypeScript and the `exercises` array of its
 * `defineLesson({ … })` read: each element an object literal with a literal `id`. A unit test
 * (tests/unit/kit/exercise-ids.test.ts) checks that this equals every lesson's
 * `exercises.map((e) => e.id)`, as the page runs it, so the count cannot drift.
 */
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import ts from 'typescript';
import { LESSONS_DIR } from './lesson-entries.ts';

const unwrap = (e: ts.Expression): ts.Expression =>
  ts.isParenthesizedExpression(e) || ts.isAsExpression(e) || ts.isSatisfiesExpression(e) ? unwrap(e.expression) : e;

const propName = (p: ts.ObjectLiteralElementLike): string | null =>
  p.name && (ts.isIdentifier(p.name) || ts.isStringLiteral(p.name)) ? p.name.text : null;

/**
 * The exercise ids of a lesson's source.
 * @param source lesson.ts's TypeScript
 * @param file its name in messages
 * @throws Error naming the file when there is no `defineLesson({ …, exercises: [ … ] })` or an exercise's id is not written as a literal
 */
export function exerciseIdsOf(source: string, file: string): string[] {
  const sf = ts.createSourceFile(file, source, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
  let found: ts.ArrayLiteralExpression | null = null;
  const visit = (node: ts.Node): void => {
    if (found) return;
    if (ts.isCallExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === 'defineLesson' && node.arguments[0]) {
      const arg = unwrap(node.arguments[0]);
      if (ts.isObjectLiteralExpression(arg)) {
        const prop = arg.properties.find((p) => propName(p) === 'exercises');
        if (prop && ts.isPropertyAssignment(prop)) {
          const value = unwrap(prop.initializer);
          if (!ts.isArrayLiteralExpression(value)) throw new Error(`${file}: defineLesson's exercises must be an array written in place (the home page counts them from the source: src/kit/build/exercise-ids.ts)`);
          found = value;
          return;
        }
        if (!prop) {
          found = ts.factory.createArrayLiteralExpression([]);
          return;
        }
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(sf);
  if (!found) throw new Error(`${file}: no defineLesson({ … }) found (src/kit/build/exercise-ids.ts)`);
  return (found as ts.ArrayLiteralExpression).elements.map((el, k) => {
    const e = unwrap(el as ts.Expression);
    const id = ts.isObjectLiteralExpression(e) ? e.properties.find((p) => propName(p) === 'id') : undefined;
    const value = id && ts.isPropertyAssignment(id) ? unwrap(id.initializer) : undefined;
    if (!value || !(ts.isStringLiteral(value) || ts.isNoSubstitutionTemplateLiteral(value))) {
      throw new Error(`${file}: exercise ${k + 1} of defineLesson's exercises has no literal id (write { id: '…', kind: … } in place: the home page counts the exercises from the source, src/kit/build/exercise-ids.ts)`);
    }
    return value.text;
  });
}

/** A lesson folder's exercise ids (none when it has no lesson.ts yet). */
export function lessonExerciseIds(slug: string, dir = LESSONS_DIR): string[] {
  const path = resolve(dir, slug, 'lesson.ts');
  return existsSync(path) ? exerciseIdsOf(readFileSync(path, 'utf8'), `lessons/${slug}/lesson.ts`) : [];
}
