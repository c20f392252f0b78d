/**
 * Vite plugin: build-time typesetting for lessons.
 * - `import fr from './text.fr.md'` → `{ slots: Record<id, html> }` (see markdown.ts);
 * - `import formulas from './formulas.ts?tex'` → the module's default export (plain data, no
 *   imports) with every `{ tex }` → `{ html }` and every `{ matrix: string[][] }` → `{ html, rows, cols }`.
 * Both ship KaTeX's HTML as `shippedKatex` trims it (the TeX annotation dropped, the MathML kept).
 */
import { readFileSync } from 'node:fs';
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
  return {
    name: 'lesson-text',
    enforce: 'pre',
    async load(id) {
      const [file, query] = id.split('?');
      if (!file) return null;
      if (file.endsWith('.md') && query === undefined) {
        this.addWatchFile(file);
        const slots = Object.fromEntries(Object.entries(parseLessonText(readFileSync(file, 'utf8'), file)).map(([id, html]) => [id, shippedKatex(html)]));
        return { code: `export default ${JSON.stringify({ slots })};`, map: null };
      }
      if (query === 'tex') {
        this.addWatchFile(file);
        const js = ts.transpileModule(readFileSync(file, 'utf8'), {
          compilerOptions: { module: ts.ModuleKind.ESNext, target: ts.ScriptTarget.ES2022 },
        }).outputText;
        const mod = (await import(`data:text/javascript;base64,${Buffer.from(js).toString('base64')}`)) as { default: unknown };
        return { code: `export default ${JSON.stringify(typeset(mod.default, file))};`, map: null };
      }
      return null;
    },
  };
}
