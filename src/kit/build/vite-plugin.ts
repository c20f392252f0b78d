/**
 * Vite plugin: build-time typesetting for lessons.
 * - `import fr from './text.fr.md'` → `{ slots: Record<id, html> }` (see markdown.ts). In a build the
 *   slots are a JSON file of their own, fetched by a two-line module: a lesson's text is data, not
 *   code, and the page's JavaScript (its budget, DESIGN.md "Budgets") is what the browser parses
 *   and compiles; JSON is parsed far faster. In the dev server and the tests, the module holds them;
 * - `import formulas from './formulas.ts?tex'` → the module's default export (plain data, no
 *   imports) with every `{ tex }` → `{ html }` and every `{ matrix: string[][] }` → `{ html, rows, cols }`.
 *   In a build it is a JSON file too, for the same reason (KaTeX's HTML is most of a lesson's own
 *   JavaScript otherwise): the module awaits it at the top level, so the lesson's module, which
 *   imports it, runs with its formulas there, as in the dev server and the tests.
 * Both ship KaTeX's HTML as `shippedKatex` trims it (the TeX annotation dropped, the MathML kept).
 */
import { readFileSync } from 'node:fs';
import { basename, dirname } from 'node:path';
import ts from 'typescript';
import type { Plugin } from 'vite';
import { parseLessonText, shippedKatex, tex, texMatrix } from './markdown.ts';

export interface TexFormula {
  tex: string;
  display?: boolean;
}
export interface TexMatrix {
  matrix: string[][];
  /** LaTeX before the matrix, e.g. "[C] = ". */
  prefix?: string;
}

function typeset(value: unknown, where: string): unknown {
  if (Array.isArray(value)) return value.map((v, k) => typeset(v, `${where}[${k}]`));
  if (value && typeof value === 'object') {
    const o = value as Record<string, unknown>;
    if (Array.isArray(o.matrix)) {
      const rows = o.matrix as string[][];
      return { html: shippedKatex(tex(texMatrix(rows, (o.prefix as string) ?? ''), true, where)), rows: rows.length, cols: rows[0]?.length ?? 0 };
    }
    if (typeof o.tex === 'string') return { html: shippedKatex(tex(o.tex, o.display !== false, where)) };
    return Object.fromEntries(Object.entries(o).map(([k, v]) => [k, typeset(v, `${where}.${k}`)]));
  }
  return value;
}

export function lessonText(): Plugin {
  let build = false;
  return {
    name: 'lesson-text',
    enforce: 'pre',
    configResolved(config) {
      build = config.command === 'build' && !config.build.ssr;
    },
    async load(id) {
      const [file, query] = id.split('?');
      if (!file) return null;
      if (file.endsWith('.md') && query === undefined) {
        this.addWatchFile(file);
        const slots = Object.fromEntries(Object.entries(parseLessonText(readFileSync(file, 'utf8'), file)).map(([id, html]) => [id, shippedKatex(html)]));
        if (!build) return { code: `export default ${JSON.stringify({ slots })};`, map: null };
        // lessons/<slug>/text.<lang>.md → assets/<slug>-text.<lang>-<hash>.json
        const name = `${basename(dirname(file))}-${basename(file).replace(/\.md$/, '.json')}`;
        const ref = this.emitFile({ type: 'asset', name, source: JSON.stringify({ slots }) });
        const url = `import.meta.ROLLUP_FILE_URL_${ref}`;
        return {
          code: `const r = await fetch(${url});\nif (!r.ok) throw new Error(\`\${${url}}: HTTP \${r.status}\`);\nexport default await r.json();`,
          map: null,
        };
      }
      if (query === 'tex') {
        this.addWatchFile(file);
        const js = ts.transpileModule(readFileSync(file, 'utf8'), {
          compilerOptions: { module: ts.ModuleKind.ESNext, target: ts.ScriptTarget.ES2022 },
        }).outputText;
        const mod = (await import(`data:text/javascript;base64,${Buffer.from(js).toString('base64')}`)) as { default: unknown };
        const data = JSON.stringify(typeset(mod.default, file));
        if (!build) return { code: `export default ${data};`, map: null };
        // lessons/<slug>/formulas.ts → assets/<slug>-formulas-<hash>.json
        const ref = this.emitFile({ type: 'asset', name: `${basename(dirname(file))}-${basename(file).replace(/\.ts$/, '.json')}`, source: data });
        const url = `import.meta.ROLLUP_FILE_URL_${ref}`;
        return {
          code: `const r = await fetch(${url});\nif (!r.ok) throw new Error(\`\${${url}}: HTTP \${r.status}\`);\nexport default await r.json();`,
          map: null,
        };
      }
      return null;
    },
  };
}
