/**
 * The lessons' HTML pages, generated from the catalogue at build time, as the home page is:
 * no lesson folder holds an index.html. A lesson is a folder `lessons/<slug>/` with a `lesson.ts`
 * and a `main.ts` (its page's entry); its page is served with the French head (`<html lang>`,
 * `<title>`, `<meta name="description">` from its catalogue entry), and an inline script in the
 * head switches them to English before the first paint when English is the page's language
 * (i18n.ts, `langBootScript`). Runs in Node: the Vite plugin below and the unit tests.
 */
import { existsSync, readdirSync } from 'node:fs';
import { resolve, sep } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { catalogueEntry, type CatalogueEntry } from '../catalogue.ts';
import { langBootScript, languages, type Lang, type PageHead } from '../i18n.ts';
import { ui } from '../ui.ts';
import { LESSON_TITLE_META } from '../dom/lesson-title.ts';

/**
 * Every lesson folder, found on disk, never listed by hand: a folder of `dir` with a
 * `lesson.ts` and a `main.ts`. `LESSONS=camera,look-at` keeps only those (quicker while
 * working on one lesson).
 * @param dir the lessons' folder
 * @param only the slugs to keep (by default from the LESSONS environment variable); all when empty
 * @returns the slugs, sorted
 */
export function discoverLessons(dir: string, only = process.env.LESSONS?.split(',').map((s) => s.trim()).filter(Boolean)): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir, { withFileTypes: true })
    .filter((d) => d.isDirectory() && existsSync(resolve(dir, d.name, 'lesson.ts')) && existsSync(resolve(dir, d.name, 'main.ts')))
    .map((d) => d.name)
    .filter((slug) => !only?.length || only.includes(slug))
    .sort();
}

/** A catalogue summary as plain text (its <sub> marks dropped): a description is no HTML. */
export function plainText(html: string): string {
  return html.replace(/<[^>]*>/g, '');
}

/**
 * A lesson page's title and description in one language: `<lesson> — <site>` and the
 * lesson's summary as plain text, both from the catalogue.
 * @param entry the lesson's catalogue entry
 * @param lang the language
 */
export function lessonHead(entry: CatalogueEntry, lang: Lang): PageHead {
  return { title: `${entry.title[lang]} — ${ui[lang].siteTitle}`, description: plainText(entry.summary[lang]) };
}

const ICON =
  "data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 16 16'%3E%3Cpath d='M2 14V3M2 14h11M2 14l7-5' stroke='%23d1495b' stroke-width='2' fill='none'/%3E%3C/svg%3E";

function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/**
 * A lesson's whole HTML page: the French head, the language boot script (which switches the
 * head to English when English is chosen, then removes itself: the page's DOM holds no inline
 * script, so one that appears was injected), the noscript sentence and the module script of
 * the lesson's `main.ts`; the kit builds the rest. The lesson's title in each language is in a
 * `<meta name="lesson-title" lang>` (read by dom/lesson-title.ts), so the page's JavaScript does
 * not carry the whole catalogue.
 * @param entry the lesson's catalogue entry
 * @returns the page, as Vite is given it (the script path relative to the page)
 */
export function lessonPageHtml(entry: CatalogueEntry): string {
  const heads = Object.fromEntries(languages.map((l) => [l, lessonHead(entry, l)])) as Record<Lang, PageHead>;
  return `<!doctype html>
<html lang="fr">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <meta name="description" content="${escapeHtml(heads.fr.description)}" />
    <meta name="theme-color" content="#14213d" />
    <link rel="icon" href="${ICON}" />
    <title>${escapeHtml(heads.fr.title)}</title>
${languages.map((l) => `    <meta name="${LESSON_TITLE_META}" lang="${l}" content="${escapeHtml(entry.title[l])}" />
`).join('')}    <script>${langBootScript(heads)};document.currentScript.remove()</script>
  </head>
  <body>
    <noscript>Cette leçon a besoin de JavaScript. <span lang="en">This lesson needs JavaScript.</span></noscript>
    <script type="module" src="./main.ts"></script>
  </body>
</html>
`;
}

/** The slug of a lesson page's path (`/lessons/<slug>/` or `…/index.html`), else null. */
function slugOfUrl(pathname: string): string | null {
  return /^\/lessons\/([A-Za-z0-9_-]+)\/(?:index\.html)?$/.exec(pathname)?.[1] ?? null;
}

/**
 * The Rollup inputs of the lesson pages: `lessons/<slug>` → `<root>/lessons/<slug>/index.html`,
 * a file that exists only in `lessonPages`.
 * @param root the project's root
 * @param slugs the lessons to build
 */
export function lessonInputs(root: string, slugs: readonly string[]): Record<string, string> {
  return Object.fromEntries(slugs.map((slug) => [`lessons/${slug}`, resolve(root, 'lessons', slug, 'index.html')]));
}

/**
 * Vite plugin: serves (dev) and emits (build) `lessons/<slug>/index.html` for every lesson
 * `discoverLessons` finds, from its catalogue entry. In a build the page is a virtual module
 * at the path `lessonInputs` gives, so Vite bundles it as it would a file; in dev a middleware
 * answers `/lessons/<slug>/` with the page after Vite's own HTML transforms.
 * @param root the project's root
 */
export function lessonPages(root: string): Plugin {
  const lessonsDir = resolve(root, 'lessons');
  const slugOfId = (id: string): string | null => {
    const prefix = lessonsDir + sep;
    if (!id.startsWith(prefix) || !id.endsWith(`${sep}index.html`)) return null;
    const slug = id.slice(prefix.length, -`${sep}index.html`.length);
    return !slug.includes(sep) && discoverLessons(lessonsDir).includes(slug) ? slug : null;
  };
  return {
    name: 'lesson-pages',
    enforce: 'pre',
    resolveId(id) {
      return slugOfId(id) ? id : null;
    },
    load(id) {
      const slug = slugOfId(id);
      return slug ? lessonPageHtml(catalogueEntry(slug)) : null;
    },
    configureServer(server: ViteDevServer) {
      server.middlewares.use((req, res, next) => {
        const pathname = new URL(req.url ?? '/', 'http://dev').pathname;
        if (/^\/lessons\/[A-Za-z0-9_-]+$/.test(pathname) && discoverLessons(lessonsDir).includes(pathname.slice('/lessons/'.length))) {
          // the page's scripts are relative to its folder: /lessons/<slug> must end with a slash
          res.statusCode = 301;
          res.setHeader('Location', `${pathname}/${(req.url ?? '').slice(pathname.length)}`);
          res.end();
          return;
        }
        const slug = slugOfUrl(pathname);
        if (!slug || !discoverLessons(lessonsDir).includes(slug)) return next();
        server
          .transformIndexHtml(`/lessons/${slug}/index.html`, lessonPageHtml(catalogueEntry(slug)), req.originalUrl)
          .then((html) => {
            res.statusCode = 200;
            res.setHeader('Content-Type', 'text/html; charset=utf-8');
            res.setHeader('Cache-Control', 'no-cache');
            res.end(html);
          })
          .catch(next);
      });
    },
  };
}
