import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { lessonText } from './src/kit/build/vite-plugin.ts';
import { lessonSlug } from './src/kit/build/lesson-slug.ts';
import { contentSecurityPolicy } from './src/kit/build/csp.ts';
import { discoverLessons, lessonInputs, lessonPages } from './src/kit/build/lesson-pages.ts';
import { lessonScenes } from './src/kit/build/lesson-scenes.ts';
import { lessonTextCheck } from './src/kit/build/text-check.ts';
import { renderHome } from './src/home/render.ts';
import { renderCourse } from './src/course/render.ts';
import { courseHeads } from './src/course/content.ts';
import { renderGuide } from './src/guide/render.ts';
import { guideHeads } from './src/guide/content.ts';
import { langBootScript } from './src/kit/i18n.ts';
import { precache, webApp } from './src/kit/build/offline.ts';
import { scormPackages } from './src/kit/build/scorm.ts';

const root = import.meta.dirname;
// Every lesson folder (a lesson.ts and a main.ts), found on disk; LESSONS=camera,look-at keeps those.
const lessons = discoverLessons(resolve(root, 'lessons'));

/** The home page is rendered here, in both languages, so it shows at once and nothing moves. */
function homePage(): Plugin {
  return {
    name: 'home-page',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('<!--home:content-->')) return html;
        const built = discoverLessons(resolve(root, 'lessons'));
        return html
          .replace('<!--home:lang-boot-->', `<script>${langBootScript()}</script>`)
          .replace('<!--home:content-->', renderHome('fr', built) + renderHome('en', built));
      },
    },
  };
}

/** The course page (course/index.html) likewise: its head and both languages of its content. */
function coursePage(): Plugin {
  const escape = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
  return {
    name: 'course-page',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('<!--course:content-->')) return html;
        const built = discoverLessons(resolve(root, 'lessons'));
        return html
          .replace('<!--course:title-->', escape(courseHeads.fr.title))
          .replace('<!--course:description-->', escape(courseHeads.fr.description))
          .replace('<!--course:lang-boot-->', `<script>${langBootScript(courseHeads)};document.currentScript.remove()</script>`)
          .replace('<!--course:content-->', renderCourse('fr', built) + renderCourse('en', built));
      },
    },
  };
}

/** The instructors' guide (guide/index.html) likewise: its head and both languages of its text (src/guide/). */
function guidePage(): Plugin {
  const escape = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
  return {
    name: 'guide-page',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('<!--guide:content-->')) return html;
        const built = discoverLessons(resolve(root, 'lessons'));
        return html
          .replace('<!--guide:title-->', escape(guideHeads.fr.title))
          .replace('<!--guide:description-->', escape(guideHeads.fr.description))
          .replace('<!--guide:lang-boot-->', `<script>${langBootScript(guideHeads)};document.currentScript.remove()</script>`)
          .replace('<!--guide:content-->', () => renderGuide('fr', built) + renderGuide('en', built));
      },
    },
    // the guide's text is read from disk by renderGuide: a change reloads the page in dev
    configureServer(server) {
      server.watcher.add([resolve(root, 'src/guide/text.fr.md'), resolve(root, 'src/guide/text.en.md')]);
      server.watcher.on('change', (file) => {
        if (/src[\\/]guide[\\/]text\.(fr|en)\.md$/.test(file)) server.ws.send({ type: 'full-reload' });
      });
    },
  };
}

/**
 * The 3D view's worker (src/runtime/worker.ts) built as one more entry of the site's own bundle,
 * not as a bundle apart: its chunks are the pages' chunks, so what both run (a lesson's maths,
 * its scene module, three.js for the main-thread fallback) is downloaded once, and a chunk the
 * page has loaded is in the browser's cache when the worker imports it.
 * The page gets the worker's address from `virtual:scene-worker` (src/env.d.ts).
 */
function sceneWorker(): Plugin {
  const id = 'virtual:scene-worker';
  const file = resolve(root, 'src/runtime/worker.ts');
  let ref = '';
  let build = false;
  return {
    name: 'scene-worker',
    configResolved(config) {
      build = config.command === 'build';
    },
    buildStart() {
      if (build) ref = this.emitFile({ type: 'chunk', id: file, name: WORKER_CHUNK });
    },
    resolveId: (source) => (source === id ? '\0' + id : null),
    load(loaded) {
      if (loaded !== '\0' + id) return null;
      // in dev the worker is served as a module like any other
      return build ? `export default import.meta.ROLLUP_FILE_URL_${ref};` : `export default new URL('/src/runtime/worker.ts?worker_file&type=module', import.meta.url).href;`;
    },
  };
}
/**
 * The two maths fonts every lesson's formulas use (KaTeX's main and math italic), preloaded from
 * the page's head: without, they are found only once the formulas are laid out, and each one that
 * arrives swaps in (font-display: swap) and lays out the whole page again, with its fitted formulas.
 */
function mathFontsPreload(): Plugin {
  const FONTS = /\/KaTeX_(Main-Regular|Math-Italic)-[\w-]+\.woff2$/;
  return {
    name: 'math-fonts-preload',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        if (!ctx.bundle || !ctx.path.startsWith('/lessons/')) return html;
        const up = '../'.repeat(ctx.path.split('/').length - 2);
        const fonts = Object.keys(ctx.bundle).filter((f) => FONTS.test(`/${f}`)).sort();
        if (fonts.length !== 2) throw new Error(`math-fonts-preload: expected KaTeX's two fonts in the bundle, found ${fonts.join(', ') || 'none'}`);
        return fonts.map((f) => ({ tag: 'link', attrs: { rel: 'preload', href: `${up}${f}`, as: 'font', type: 'font/woff2', crossorigin: '' }, injectTo: 'head' as const }));
      },
    },
  };
}

/** What always loads together with three.js: the view, its orbit control and the host. */
const SMALL_SHARED = /\/src\/(kit\/(html|i18n|format|exercises|seed-rule|code-targets|typography|plural|matrix-views|dom\/html)|math\/vec3)\.ts$/;
const VIEW_CHUNK = /\/node_modules\/three\/build\/|\/src\/three\/(viewport|orbit)\.ts$|\/src\/runtime\/host\.ts$/;
/** The worker's chunk name: its dynamic imports (the scene modules) must not preload with <link>, a worker has no document. */
const WORKER_CHUNK = 'scene-worker';

// The lessons' pages are generated from the catalogue (lesson-pages.ts): these inputs exist only there.
const input: Record<string, string> = { index: resolve(root, 'index.html'), course: resolve(root, 'course/index.html'), guide: resolve(root, 'guide/index.html'), ...lessonInputs(root, lessons) };

export default defineConfig({
  // Relative base: the built site works from any sub-folder (GitHub Pages, a course server, file shares).
  base: './',
  plugins: [
    lessonSlug(), lessonText(), lessonPages(root), lessonScenes(root), lessonTextCheck(root), homePage(), coursePage(), guidePage(), sceneWorker(), mathFontsPreload(), contentSecurityPolicy(),
    // offline after one visit: the manifest and icons (webApp), and a service worker precaching the
    // whole build (src/kit/build/offline.ts says what and why), registered by the pages themselves
    // (src/kit/offline.ts: no script injected, the registration is relative to the site's root)
    webApp(),
    VitePWA({ registerType: 'prompt', injectRegister: false, manifest: false, workbox: precache }),
    // SCORM 2004 packages for an LMS, written after the site: scorm/<slug>.zip and scorm/course.zip (src/kit/build/scorm.ts)
    scormPackages(root),
  ],
  build: {
    target: 'es2022',
    // fonts stay files, never data: addresses in the CSS (the pages' Content-Security-Policy allows
    // fonts from the site only: src/kit/build/csp.ts); other small assets inline as Vite does
    assetsInlineLimit: (file) => (/\.(woff2?|ttf|otf)$/i.test(file) ? false : undefined),
    // three.js and the view are one ~560 kB chunk (135 kB gzipped at level 9), loaded after the formulas are on screen
    chunkSizeWarningLimit: 800,
    rollupOptions: {
      input,
      // three.js, the view that runs it (src/three/viewport.ts, orbit.ts, the host) in
      // one chunk, for the worker and the main-thread fallback alike: split by what each scene
      // imports, they would gzip larger and cost more requests. Its addons a few scenes use (the
      // teapot) stay in their chunks.
      // The kit's small modules that lesson pages share with the home, course and guide pages (and
      // with their own lazy parts) in one chunk: left to the bundler, each is a chunk of its own
      // (by the set of pages that import it), six requests and their imports' overhead on every page.
      output: { manualChunks: (id) => (VIEW_CHUNK.test(id) ? 'three' : SMALL_SHARED.test(id) ? 'kit-base' : undefined) },
    },
    modulePreload: {
      // A page's HTML preloads every script its entry imports (no waterfall before the first draw);
      // a lazy import (a language's words, the exercises' code) lists only its stylesheets: each
      // list of scripts is JavaScript every page carries (0.6 KB gzipped on ffd), for a wait of one
      // round trip on first use. In the worker, and for a scene's target drawing (imported by the
      // scene, in the worker too), nothing: there is no document to add a link to.
      resolveDependencies: (url, deps, { hostId, hostType }) =>
        hostType === 'html' ? deps : hostId.includes(`/${WORKER_CHUNK}-`) || /(^|\/)target-scene-[^/]*\.js$/.test(url) ? [] : deps.filter((d) => d.endsWith('.css')),
    },
  },
  preview: { port: 4173, strictPort: false },
});
