/**
 * Vite plugin: the build stops on a lesson whose text lacks a slot its page reads (or that does not
 * say its 3D view in words, `describeView`). The slots a
 * lesson's text must have come from its declaration (`requiredSlots` in ../lesson.ts: intro,
 * its prose, steps, panels, exercises, status and parts), so each built lesson's `lesson.ts` is
 * loaded in Node through Vite's module runner and its two texts are checked with `textProblems`:
 * every message names the file and the slot, e.g.
 * `lessons/camera/text.fr.md: missing slot "intro" (add "<!-- slot: intro -->")`.
 * Nothing is typeset here (the build does that, and names a formula's error): a text is only its
 * slots' names, and `formulas.ts?tex` the module's data as written.
 */
import { readFileSync } from 'node:fs';
import { relative, resolve } from 'node:path';
import { runnerImport, type Plugin } from 'vite';
import { discoverLessons } from './lesson-pages.ts';
import { splitLessonText } from './markdown.ts';
import { lessonSlug } from './lesson-slug.ts';

const ID = 'virtual:lesson-text-check';
/** The project's root: the runner resolves the kit and three.js from here. */
const ROOT = resolve(import.meta.dirname, '../../..');

/**
 * The code of the module the runner loads: each lesson's declaration, checked against its texts.
 * @param lessonsDir the lessons' folder
 * @param slugs the lessons to check
 */
export function textCheckModule(lessonsDir: string, slugs: readonly string[]): string {
  const lessons = slugs.map((slug, k) => `import l${k} from ${JSON.stringify(resolve(lessonsDir, slug, 'lesson.ts'))};`);
  const list = slugs.map((slug, k) => `[${JSON.stringify(slug)}, l${k}]`).join(', ');
  return `${lessons.join('\n')}
import { textProblems } from ${JSON.stringify(resolve(import.meta.dirname, '../lesson.ts'))};
const problems = [];
for (const [slug, spec] of [${list}]) {
  if (spec.slug !== slug) problems.push(\`lessons/\${slug}/lesson.ts: its slug is "\${spec.slug}", not its folder's name "\${slug}"\`);
  else if (typeof spec.describeView !== 'function') problems.push(\`lessons/\${slug}/lesson.ts: no describeView, its 3D view in words (lessons/README.md)\`);
  else problems.push(...textProblems(spec, (await spec.text.fr()).default, (await spec.text.en()).default));
}
export default problems;
`;
}

/** What the check reads of `text.<lang>.md` (its slots, named, empty) and of `formulas.ts?tex` (the module as written). */
function slotNamesOnly(): Plugin {
  return {
    name: 'lesson-text-check-slots',
    enforce: 'pre',
    load(id) {
      const [file, query] = id.split('?');
      if (!file) return null;
      if (file.endsWith('.md') && query === undefined) {
        const slots = Object.fromEntries(splitLessonText(readFileSync(file, 'utf8'), relative(ROOT, file)).map(([slot]) => [slot, '']));
        return `export default ${JSON.stringify({ slots })};`;
      }
      return query === 'tex' ? `export { default } from ${JSON.stringify(file)};` : null;
    },
  };
}

/**
 * What keeps these lessons' texts from being shown, as the build reports it.
 * @param lessonsDir the lessons' folder
 * @param slugs the lessons to check
 * @returns one message per missing slot (empty when all is well)
 */
export async function lessonTextProblems(lessonsDir: string, slugs: readonly string[]): Promise<string[]> {
  if (slugs.length === 0) return [];
  const source: Plugin = {
    name: 'lesson-text-check-source',
    resolveId: (id) => (id === ID ? '\0' + ID : null),
    load: (id) => (id === '\0' + ID ? textCheckModule(lessonsDir, slugs) : null),
  };
  const { module } = await runnerImport<{ default: string[] }>(ID, { root: ROOT, logLevel: 'error', plugins: [lessonSlug(), slotNamesOnly(), source] });
  return module.default;
}

/**
 * The plugin: the check starts with the build and runs beside it; the build ends with its error.
 * @param root the project's root
 */
export function lessonTextCheck(root: string): Plugin {
  let pending: Promise<string[]> = Promise.resolve([]);
  return {
    name: 'lesson-text-check',
    apply: 'build',
    buildStart() {
      const lessonsDir = resolve(root, 'lessons');
      pending = lessonTextProblems(lessonsDir, discoverLessons(lessonsDir)).catch((e: unknown) => [`lesson text check: ${(e as Error).message}`]);
    },
    async buildEnd() {
      const problems = await pending;
      if (problems.length) this.error(`lesson text:\n  ${problems.join('\n  ')}`);
    },
  };
}
