import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { lessonText } from './src/kit/build/vite-plugin.ts';
import { discoverLessons, lessonInputs, lessonPages } from './src/kit/build/lesson-pages.ts';
import { renderHome } from './src/home/render.ts';
import { langBootScript } from './src/kit/i18n.ts';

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

// The lessons' pages are generated from the catalogue (lesson-pages.ts): these inputs exist only there.
const input: Record<string, string> = { index: resolve(root, 'index.html'), ...lessonInputs(root, lessons) };

export default defineConfig({
  // Relative base: the built site works from any sub-folder (GitHub Pages, a course server, file shares).
  base: './',
  plugins: [lessonText(), lessonPages(root), homePage()],
  // The 3D view renders in a module worker (src/three/worker.ts) that loads one scene chunk of
  // many: ES output is what allows code splitting in a worker.
  worker: { format: 'es', plugins: () => [lessonText()] },
  build: {
    target: 'es2022',
    // three.js is one ~570 kB chunk (141 kB gzipped), loaded after the formulas are on screen
    chunkSizeWarningLimit: 800,
    rollupOptions: { input },
  },
  preview: { port: 4173, strictPort: false },
});
