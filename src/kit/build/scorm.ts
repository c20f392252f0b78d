/**
 * SCORM 2004 (4th edition) packages of the build, for an LMS (Moodle, Canvas, SCORM Cloud…):
 * `scorm/<slug>.zip` for each lesson (one SCO) and `scorm/course.zip` for the whole course (every
 * lesson one SCO, one item each), written by `npm run build` after the site itself.
 * - A package is the site's own files in the build's layout (`lessons/<slug>/index.html`,
 *   `assets/…`), so the pages' relative addresses (`base: './'`) work unchanged, with its
 *   `imsmanifest.xml` at the root.
 * - A lesson's files are found from the bundle's graph (`lessonFiles`): its page, what the page
 *   references (entry, preloaded chunks, CSS, fonts), every chunk those import, statically or
 *   lazily (the other language's words, the scene, the entry exercises), every file of the bundle
 *   a chunk names in its code (its text and formulas as JSON, the scene worker), and the fonts
 *   its CSS names; never a chunk of another lesson (the scene worker imports every lesson's scene
 *   module lazily: only this lesson's is kept).
 * - A packaged page differs from the site's in two ways (`packagedPage`): it is marked
 *   `data-package="scorm"` on its `<html>` (the page then registers no service worker, whose
 *   script and precache are the site's, not the package's: ../offline-later.ts), and it links no
 *   web manifest (an installable site is no part of an LMS's course).
 * Zipped with fflate. Runs in Node.
 */
import { readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, posix, resolve, sep } from 'node:path';
import { zipSync, type Zippable } from 'fflate';
import type { Plugin } from 'vite';
import { catalogue } from '../catalogue.ts';
import { MANIFEST_FILE } from './offline.ts';

/** What `lessonFiles` reads of the bundle: Rollup's output chunks and assets, by file name. */
export type BundleFile =
  | { readonly type: 'chunk'; readonly fileName: string; readonly code: string; readonly imports: readonly string[]; readonly dynamicImports: readonly string[]; readonly moduleIds: readonly string[]; readonly viteMetadata?: { readonly importedCss: ReadonlySet<string>; readonly importedAssets: ReadonlySet<string> } }
  | { readonly type: 'asset'; readonly fileName: string; readonly source: string | Uint8Array };
export type Bundle = Readonly<Record<string, BundleFile>>;

/** The folder of the packages in the build. */
export const SCORM_DIR = 'scorm';
/** The course's package, beside the lessons' (`scorm/course.zip`). */
export const COURSE_PACKAGE = 'course';
/** The query a package's item launches its lesson with (the lesson alone: no site header or footer). */
export const LAUNCH_PARAMETERS = '?embed=1';

/** A lesson page's file in the build. */
export const lessonPage = (slug: string): string => `lessons/${slug}/index.html`;

/** The lesson a module belongs to (its id is under `<root>/lessons/<slug>/`), else null. */
function lessonOfModule(id: string, lessonsDir: string): string | null {
  const path = id.replace(/\\/g, '/');
  const at = path.indexOf(lessonsDir);
  if (at < 0) return null;
  return /^([A-Za-z0-9_-]+)\//.exec(path.slice(at + lessonsDir.length))?.[1] ?? null;
}

/** The addresses an HTML page or a stylesheet references (src, href, url()): relative ones only. */
function references(text: string, css: boolean): string[] {
  const re = css ? /url\(\s*(['"]?)([^'")]+)\1\s*\)/g : /\s(?:src|href)="([^"]+)"/g;
  return [...text.matchAll(re)].map((m) => (css ? m[2]! : m[1]!)).filter((u) => !/^(?:[a-z][a-z0-9+.-]*:|\/\/|#)/i.test(u));
}

/** A relative address from the file `from`, as a file name of the bundle (query and fragment dropped). */
function resolveFrom(from: string, address: string): string {
  return posix.normalize(posix.join(posix.dirname(from), address.replace(/[?#].*$/, '')));
}

/**
 * The file a name with a hash placeholder stands for (Rolldown leaves `scene-worker-!~{00f}~.js`
 * in a chunk's `imports` for a chunk named by `import.meta.ROLLUP_FILE_URL_…`): the one file of
 * the bundle the name matches with any hash in place of the placeholder, else null.
 */
function placeholderOf(name: string, names: readonly string[]): string | null {
  if (!/!~\{[0-9a-z]+\}~/.test(name)) return null;
  const pattern = new RegExp(`^${name.split(/!~\{[0-9a-z]+\}~/).map((part) => part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')).join('[A-Za-z0-9_-]+')}$`);
  const found = names.filter((n) => pattern.test(n));
  return found.length === 1 ? found[0]! : null;
}

/**
 * Every file a lesson's page needs, from the bundle's graph, the page first, then sorted.
 * @param bundle the build's output
 * @param slug the lesson
 * @param lessonsDir how a lesson's modules' ids begin: `/lessons/` (any module id under a
 *   `…/lessons/<slug>/` folder is that lesson's)
 * @throws when the page is not in the bundle, or a file it references is not
 */
export function lessonFiles(bundle: Bundle, slug: string, lessonsDir = '/lessons/'): string[] {
  const page = lessonPage(slug);
  const html = bundle[page];
  if (!html || html.type !== 'asset') throw new Error(`scorm: no page ${page} in the bundle`);
  const names = Object.keys(bundle);
  const foreign = (file: BundleFile) =>
    file.type === 'chunk' && file.moduleIds.some((id) => lessonOfModule(id, lessonsDir) !== null) && !file.moduleIds.some((id) => lessonOfModule(id, lessonsDir) === slug);
  const kept = new Set<string>([page]);
  const queue: string[] = [];
  const add = (named: string, from: string) => {
    const name = bundle[named] ? named : placeholderOf(named, names);
    const file = name === null ? undefined : bundle[name];
    if (!file || name === null) throw new Error(`scorm: ${from} references ${named}, not in the bundle`);
    if (kept.has(name) || foreign(file)) return;
    kept.add(name);
    queue.push(name);
  };
  for (const address of references(String(html.source), false)) {
    const name = resolveFrom(page, address);
    if (name !== MANIFEST_FILE) add(name, page); // the packaged page links no manifest (packagedPage)
  }
  while (queue.length) {
    const name = queue.shift()!;
    const file = bundle[name]!;
    if (file.type === 'chunk') {
      for (const n of [...file.imports, ...file.dynamicImports, ...(file.viteMetadata?.importedCss ?? []), ...(file.viteMetadata?.importedAssets ?? [])]) add(n, name);
      // what the code names by address (import.meta.ROLLUP_FILE_URL_…: the texts, the worker)
      for (const n of names) if (n !== name && file.code.includes(posix.basename(n)) && !foreign(bundle[n]!)) add(n, name);
    } else if (name.endsWith('.css')) {
      for (const address of references(String(file.source), true)) add(resolveFrom(name, address), name);
    }
  }
  return [page, ...[...kept].filter((n) => n !== page).sort()];
}

/** A lesson page as packaged: marked `data-package="scorm"`, its web manifest's link dropped. */
export function packagedPage(html: string): string {
  const marked = html.replace(/<html(\s|>)/, '<html data-package="scorm"$1');
  if (marked === html) throw new Error('scorm: a lesson page with no <html> tag');
  return marked.replace(/\s*<link rel="manifest"[^>]*>/g, '');
}

/** A lesson in a package: its slug, its title and its files (the launch page first). */
export interface PackagedLesson {
  readonly slug: string;
  readonly title: string;
  readonly files: readonly string[];
}

const xml = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** The item's and the resource's identifiers of a lesson (XML IDs: a slug is letters, digits and hyphens). */
export const itemId = (slug: string): string => `item-${slug}`;
export const resourceId = (slug: string): string => `sco-${slug}`;

/**
 * A package's `imsmanifest.xml`, SCORM 2004 4th edition: the IMS content packaging namespace
 * with ADL's (adlcp, adlseq, adlnav) and IMS simple sequencing's, metadata schema "ADL SCORM"
 * version "2004 4th Edition", one organization with one item per lesson (launched with
 * `?embed=1`), and one resource per lesson, a SCO, whose href is the lesson's page and which
 * lists every file of the lesson. The course's organization lets the learner go through the
 * lessons in order or choose one (controlMode flow and choice).
 * @param id the package's identifier (an XML ID)
 * @param title the organization's title
 * @param lessons the lessons, in the course's order
 */
export function manifestXml(id: string, title: string, lessons: readonly PackagedLesson[]): string {
  const items = lessons.map((l) => `      <item identifier="${itemId(l.slug)}" identifierref="${resourceId(l.slug)}" parameters="${xml(LAUNCH_PARAMETERS)}">\n        <title>${xml(l.title)}</title>\n      </item>\n`).join('');
  const resources = lessons
    .map((l) => `    <resource identifier="${resourceId(l.slug)}" type="webcontent" adlcp:scormType="sco" href="${xml(l.files[0]!)}">\n${l.files.map((f) => `      <file href="${xml(f)}"/>\n`).join('')}    </resource>\n`)
    .join('');
  const sequencing = lessons.length > 1 ? `      <imsss:sequencing>\n        <imsss:controlMode choice="true" flow="true"/>\n      </imsss:sequencing>\n` : '';
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(id)}" version="1"
  xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
  <organizations default="org">
    <organization identifier="org">
      <title>${xml(title)}</title>
${items}${sequencing}    </organization>
  </organizations>
  <resources>
${resources}  </resources>
</manifest>
`;
}

/**
 * A package as a zip: the manifest and every file of its lessons, read from the build
 * (`read`), a lesson's page as `packagedPage` makes it.
 */
export function packageZip(manifest: string, lessons: readonly PackagedLesson[], read: (file: string) => Uint8Array): Uint8Array {
  const files: Zippable = { 'imsmanifest.xml': new TextEncoder().encode(manifest) };
  const pages = new Set(lessons.map((l) => lessonPage(l.slug)));
  for (const l of lessons)
    for (const f of l.files) {
      if (f in files) continue;
      const data = read(f);
      // fonts and images are compressed already: stored as they are
      files[f] = pages.has(f) ? new TextEncoder().encode(packagedPage(new TextDecoder().decode(data))) : [data, { level: /\.(woff2?|png)$/.test(f) ? 0 : 9 }];
    }
  return zipSync(files, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
}

/** The course's title in its package (the lessons' titles are in French, as the site opens). */
export const COURSE_TITLE = 'Transformations 3D — cours interactif';

/**
 * Vite plugin (build only): once the build is written, `scorm/<slug>.zip` for each lesson page
 * of the bundle and `scorm/course.zip` for all, in the catalogue's order.
 * @param root the project's root
 */
export function scormPackages(root: string): Plugin {
  let outDir = '';
  return {
    name: 'scorm-packages',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    writeBundle: {
      order: 'post',
      sequential: true,
      handler(_options, bundle) {
        const lessonsDir = `${resolve(root, 'lessons').split(sep).join('/')}/`;
        const slugs = Object.keys(bundle).map((f) => /^lessons\/([A-Za-z0-9_-]+)\/index\.html$/.exec(f)?.[1]).filter((s): s is string => !!s);
        const lessons = catalogue
          .filter((entry) => slugs.includes(entry.slug))
          .map((entry) => ({ slug: entry.slug, title: entry.title.fr, files: lessonFiles(bundle as unknown as Bundle, entry.slug, lessonsDir) }));
        const read = (f: string) => readFileSync(resolve(outDir, f));
        const write = (name: string, zip: Uint8Array) => {
          const file = resolve(outDir, SCORM_DIR, `${name}.zip`);
          mkdirSync(dirname(file), { recursive: true });
          writeFileSync(file, zip);
        };
        for (const l of lessons) write(l.slug, packageZip(manifestXml(`transformations-${l.slug}`, l.title, [l]), [l], read));
        if (lessons.length) write(COURSE_PACKAGE, packageZip(manifestXml('transformations-course', COURSE_TITLE, lessons), lessons, read));
      },
    },
  };
}
