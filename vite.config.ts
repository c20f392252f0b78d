import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { lessonText } from './src/kit/build/vite-plugin.ts';
import { discoverLessons, lessonInputs, lessonPages } from './src/kit/build/lesson-pages.ts';
import { renderHome } from './src/home/render.ts';
import { renderCourse } from './src/course/render.ts';
import { courseHeads } from './src/course/content.ts';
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

// The lessons' pages are generated from the catalogue (lesson-pages.ts): these inputs exist only there.
const input: Record<string, string> = { index: resolve(root, 'index.html'), course: resolve(root, 'course/index.html'), ...lessonInputs(root, lessons) };

export default defineConfig({
  // Relative base: the built site works from any sub-folder (GitHub Pages, a course server, file shares).
  base: './',
  plugins: [lessonText(), lessonPages(root), homePage(), coursePage()],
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
