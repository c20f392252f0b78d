/**
 * Vite plugin: `import.meta.lessonSlug` in a module of `lessons/<slug>/` becomes that folder's
 * name, as a string. A lesson's declaration writes `slug: import.meta.lessonSlug`, so the slug
 * is written nowhere but in the folder's name and a copied folder is a new lesson. Used by the
 * build, the dev server, the unit tests (vitest.config.ts) and the build's text check.
 * Outside a lesson's folder there is no slug: the expression is left as written (undefined at
 * run time), since this file and its tests name it too.
 */
import type { Plugin } from 'vite';

const TOKEN = /\bimport\.meta\.lessonSlug\b/g;
const LESSON_FILE = /[\\/]lessons[\\/]([^\\/]+)[\\/][^\\/]+\.[cm]?[jt]s$/;

/**
 * The slug of a lesson's module, from its path.
 * @param id a module's id (its file path, perhaps with a query)
 * @returns the folder's name, or null outside `lessons/<slug>/`
 */
export function lessonSlugOf(id: string): string | null {
  const file = id.split('?')[0] ?? '';
  return LESSON_FILE.exec(file)?.[1] ?? null;
}

/**
 * Put the folder's name in place of `import.meta.lessonSlug`.
 * @param code the module's source
 * @param id its id
 * @returns the new source, or null when the module is not a lesson's or does not use it
 */
export function replaceLessonSlug(code: string, id: string): string | null {
  const slug = lessonSlugOf(id);
  if (slug === null || !TOKEN.test(code)) return null;
  TOKEN.lastIndex = 0;
  return code.replace(TOKEN, JSON.stringify(slug));
}

/** The plugin. */
export function lessonSlug(): Plugin {
  return {
    name: 'lesson-slug',
    enforce: 'pre',
    transform(code, id) {
      const out = replaceLessonSlug(code, id);
      return out === null ? null : { code: out, map: null };
    },
  };
}
