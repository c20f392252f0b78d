/**
 * Vite plugin: `virtual:lesson-scenes`, the 3D view's worker's list of scene modules
 * (src/runtime/worker.ts), made of the lessons the build has (`discoverLessons`, so
 * `LESSONS=camera` builds camera's scene chunk and no other): a lesson's slug → a function that
 * imports its `scene.ts`, each its own chunk, so the worker loads only the one it is given.
 */
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin } from 'vite';
import { discoverLessons } from './lesson-pages.ts';

const ID = 'virtual:lesson-scenes';

/**
 * The module's code for these lessons.
 * @param slugs the lessons built that have a scene.ts
 */
export function lessonScenesModule(slugs: readonly string[]): string {
  const lines = slugs.map((slug) => `  ${JSON.stringify(slug)}: () => import(${JSON.stringify(`/lessons/${slug}/scene.ts`)}),`);
  return `export default {\n${lines.join('\n')}\n};\n`;
}

/**
 * The lessons of `discoverLessons` that have a scene module.
 * @param lessonsDir the lessons' folder
 */
export function sceneLessons(lessonsDir: string): string[] {
  return discoverLessons(lessonsDir).filter((slug) => existsSync(resolve(lessonsDir, slug, 'scene.ts')));
}

/** @param root the project's root */
export function lessonScenes(root: string): Plugin {
  const lessonsDir = resolve(root, 'lessons');
  return {
    name: 'lesson-scenes',
    resolveId: (source) => (source === ID ? '\0' + ID : null),
    load: (id) => (id === '\0' + ID ? lessonScenesModule(sceneLessons(lessonsDir)) : null),
  };
}
