import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { lessonText } from './src/kit/build/vite-plugin.ts';
import { renderHome } from './src/home/render.ts';
import { langBootScript } from './src/kit/i18n.ts';

const root = import.meta.dirname;

/** Every lesson folder that has a page: lessons/<slug>/index.html, found on disk, never listed by hand. */
export function discoverLessons(dir = resolve(root, 'lessons')): string[] {
  if (!existsSync(dir)) return [];
  // LESSONS=camera,look-at builds only those (quicker while working on one lesson)
  const only = process.env.LESSONS?.split(',').map((s) => s.trim()).filter(Boolean);
  return readdirSync(dir, { withFileTypes: true })
    .filter((d) => d.isDirectory() && existsSync(resolve(dir, d.name, 'index.html')))
    .map((d) => d.name)
    .filter((slug) => !only || only.includes(slug))
    .sort();
}

/** The home page is rendered here, in both languages, so it shows at once and nothing moves. */
function homePage(): Plugin {
  return {
    name: 'home-page',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('<!--home:content-->')) return html;
        const built = discoverLessons();
        return html
          .replace('<!--home:lang-boot-->', `<script>${langBootScript()}</script>`)
          .replace('<!--home:content-->', renderHome('fr', built) + renderHome('en', built));
      },
    },
  };
}

const input: Record<string, string> = { index: resolve(root, 'index.html') };
for (const slug of discoverLessons()) input[`lessons/${slug}`] = resolve(root, 'lessons', slug, 'index.html');

export default defineConfig({
  // Relative base: the built site works from any sub-folder (GitHub Pages, a course server, file shares).
  base: './',
  plugins: [lessonText(), homePage()],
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
