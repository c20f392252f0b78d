/**
 * The lessons' own files the site's lists are made of, read from their folders in Node (the
 * Vite config, the unit tests, the browser tests' runner): `lessons/<slug>/entry.ts`, the
 * lesson's catalogue entry, and `lessons/<slug>/thumbnail.svg`, its drawing on the home page.
 * An entry is data: a default export of plain values, importing nothing but types, so it is
 * read here by transpiling it with TypeScript and running the result with no `require` (Node 20
 * runs no TypeScript, and the Vite config, which needs the catalogue, is not run through Vite's
 * transforms: `import.meta.glob` does not exist there).
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { runInNewContext } from 'node:vm';
import ts from 'typescript';

/** The lessons' folder of this checkout. */
export const LESSONS_DIR = resolve(import.meta.dirname, '../../../lessons');

/** One lesson folder's entry.ts: its slug (the folder's name), the file, and what it exports by default. */
export interface FoundEntry {
  readonly slug: string;
  /** The file as a path from the project's root, for messages: `lessons/<slug>/entry.ts`. */
  readonly file: string;
  readonly data: unknown;
}

/**
 * Evaluate an entry.ts's source: its default export, as plain JSON-like data.
 * @param source the file's TypeScript
 * @param file its name in messages
 * @throws Error naming the file when it imports a value, fails to run or exports nothing
 */
export function evaluateEntry(source: string, file: string): unknown {
  const js = ts.transpileModule(source, { compilerOptions: { module: ts.ModuleKind.CommonJS, target: ts.ScriptTarget.ES2022 }, fileName: file }).outputText;
  const module = { exports: {} as Record<string, unknown> };
  const require = (name: string) => {
    throw new Error(`${file}: an entry is data and imports nothing but types (it imports "${name}"; write \`import type\`)`);
  };
  runInNewContext(js, { module, exports: module.exports, require }, { filename: file });
  if (!('default' in module.exports)) throw new Error(`${file}: no default export (export default { part, order, title, summary, slides } satisfies LessonEntry)`);
  // values made in another context: copied into this one's plain objects and arrays
  return JSON.parse(JSON.stringify(module.exports.default)) as unknown;
}

/**
 * Every lesson folder's entry.ts, whatever LESSONS says (a lesson the build leaves out is still
 * listed, as "in preparation").
 * @param dir the lessons' folder
 * @returns the entries found, by slug
 */
export function readLessonEntries(dir = LESSONS_DIR): FoundEntry[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir, { withFileTypes: true })
    .filter((d) => d.isDirectory() && existsSync(resolve(dir, d.name, 'entry.ts')))
    .map((d) => d.name)
    .sort()
    .map((slug) => {
      const file = `lessons/${slug}/entry.ts`;
      return { slug, file, data: evaluateEntry(readFileSync(resolve(dir, slug, 'entry.ts'), 'utf8'), file) };
    });
}

/**
 * A lesson's home-page drawing: the content of `lessons/<slug>/thumbnail.svg`, one
 * `<svg viewBox="0 0 120 80">` element drawn with the classes of src/home/home.css.
 * @param slug the lesson
 * @param dir the lessons' folder
 * @returns what is inside its <svg> element, the white space between tags dropped
 * @throws Error naming the file to add when it is missing, or what is wrong with it
 */
export function readThumbnail(slug: string, dir = LESSONS_DIR): string {
  const file = `lessons/${slug}/thumbnail.svg`;
  const path = resolve(dir, slug, 'thumbnail.svg');
  if (!existsSync(path)) {
    throw new Error(`${file}: missing. Every lesson draws its home-page card there: one <svg viewBox="0 0 120 80"> element (lessons/README.md, "thumbnail.svg")`);
  }
  const svg = readFileSync(path, 'utf8');
  const inner = /^\s*(?:<\?xml[^>]*\?>\s*)?<svg\b[^>]*\bviewBox="0 0 120 80"[^>]*>([\s\S]*)<\/svg>\s*$/.exec(svg)?.[1];
  if (inner === undefined) throw new Error(`${file}: must be one <svg viewBox="0 0 120 80"> element and nothing else`);
  if (/<(script|style|foreignObject)\b|\bon[a-z]+\s*=/i.test(inner)) throw new Error(`${file}: a drawing only (no script, style, foreignObject or event attribute): the home page's stylesheet colours it`);
  const drawing = inner.replace(/<!--[\s\S]*?-->/g, '').replace(/>\s+</g, '><').trim();
  if (!drawing) throw new Error(`${file}: the drawing is empty`);
  return drawing;
}
