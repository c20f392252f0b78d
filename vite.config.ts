import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { lessonText } from './src/kit/build/vite-plugin';

const root = import.meta.dirname;

/** Every lesson folder that has a page: lessons/<slug>/index.html, found on disk, never listed by hand. */
export function discoverLessons(dir = resolve(root, 'lessons')): string[] {
  if (!existsSync(dir)) return [];
  return readdirSync(dir, { withFileTypes: true })
    .filter((d) => d.isDirectory() && existsSync(resolve(dir, d.name, 'index.html')))
    .map((d) => d.name)
    .sort();
}

/** `import built from 'virtual:built-lessons'`: the slugs that have a page in this build. */
function builtLessons(): Plugin {
  const id = 'virtual:built-lessons';
  return {
    name: 'built-lessons',
    resolveId: (source) => (source === id ? '\0' + id : null),
    load: (resolved) => (resolved === '\0' + id ? `export default ${JSON.stringify(discoverLessons())};` : null),
  };
}

const input: Record<string, string> = { index: resolve(root, 'index.html') };
for (const slug of discoverLessons()) input[`lessons/${slug}`] = resolve(root, 'lessons', slug, 'index.html');

export default defineConfig({
  // Relative base: the built site works from any sub-folder (GitHub Pages, a course server, file shares).
  base: './',
  plugins: [lessonText(), builtLessons()],
  build: {
    target: 'es2022',
    // three.js is one ~570 kB chunk (141 kB gzipped), loaded after the formulas are on screen
    chunkSizeWarningLimit: 800,
    rollupOptions: { input },
  },
  preview: { port: 4173, strictPort: false },
});
