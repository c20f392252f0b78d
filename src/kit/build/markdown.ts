/**
 * Lesson text at build time: one Markdown file per language, cut into named slots by
 * `<!-- slot: id -->` lines, turned into HTML by markdown-it (CommonMark with tables; raw HTML
 * is escaped, no typographic replacements) with two rules of ours:
 * - formulas typeset by KaTeX (no KaTeX JavaScript reaches the page): `$inline$`, and
 *   `$$display$$`, which is a `<div class="formula">` when it stands alone as a block (the
 *   page makes a wide one a focusable scroller) and a `<span class="formula">` inside a line;
 * - `{{name}}`, a live value the page fills in: `<span class="live" data-live="name"></span>`;
 * - in French text, the printed typography (typography.ts: a narrow no-break space before ; : ! ?
 *   and inside « », the curly ’), on prose only: never in formulas, code or links' addresses.
 * Runs in Node (Vite plugin and unit tests); the input is the project's own text.
 */
import katex from 'katex';
import markdownIt, { type MarkdownIt, type StateBlock, type StateCore, type StateInline } from 'markdown-it';
import { frenchTypography } from '../typography.ts';

export type Slots = Record<string, string>;

const katexOptions = { throwOnError: true, strict: false, trust: true, output: 'htmlAndMathml' } as const;

/** LaTeX → HTML; a formula error fails the build with the slot and the formula named. */
export function tex(source: string, displayMode = false, where = ''): string {
  try {
    return katex.renderToString(source, { ...katexOptions, displayMode });
  } catch (e) {
    throw new Error(`KaTeX error${where ? ` in ${where}` : ''}: ${(e as Error).message}\n  in: ${source}`);
  }
}

/**
 * KaTeX's HTML as the page ships it: the MathML that screen readers read is kept, without what
 * only a TeX copy tool would use (no KaTeX JavaScript reaches the page): the TeX source repeated
 * in an `<annotation>`, the `<semantics>` wrapper left with one child, and the MathML namespace,
 * which the HTML parser gives `<math>` anyway. Over a tenth of a lesson text's gzipped size.
 */
export function shippedKatex(html: string): string {
  return html
    .replace(/<annotation encoding="application\/x-tex">[^<]*<\/annotation>/g, '')
    .replace(/<\/?semantics>/g, '')
    .replace(/<math xmlns="http:\/\/www\.w3\.org\/1998\/Math\/MathML"/g, '<math');
}

/** What the rules know of where they are: the file and slot, for error messages. */
interface RenderEnv {
  where: string;
  /** The text's language: French prose gets its typography. */
  lang?: 'fr' | 'en';
}

/** French prose: each text token of the inline content, whatever follows math, code or a live value. */
function frenchProse(state: StateCore): void {
  if ((state.env as unknown as RenderEnv | undefined)?.lang !== 'fr') return;
  for (const block of state.tokens) {
    if (block.type !== 'inline' || !block.children) continue;
    block.children.forEach((t, k) => {
      if (t.type !== 'text') return;
      // after a word, formula or value on its line; not at the line's start, even inside an opening
      // mark (and the empty text an emphasis's delimiters leave): a list item that begins with
      // **?** is the key ?, with no space before it
      let j = k - 1;
      const skipped = (u: (typeof block.children)[number]) => u.type.endsWith('_open') || (u.type === 'text' && u.content === '');
      while (j >= 0 && skipped(block.children![j]!)) j--;
      const before = block.children![j];
      const afterWord = before !== undefined && before.type !== 'softbreak' && before.type !== 'hardbreak';
      t.content = frenchTypography(t.content, afterWord);
    });
  }
}

// punctuation that must not start a line after the formula it follows (with French's no-break space before it)
const TRAILING = /^[\u00a0\u202f]?[.,;:!?)\]»…]+/;

/**
 * A formula and the punctuation right after it stay on one line: a browser may break after
 * KaTeX's inline boxes, and « (f, g, h) » then ended a line with its « . » alone on the next.
 * The punctuation moves into the formula's token (`meta.trail`), drawn with it in one span.
 */
function mathKeepsPunctuation(state: StateCore): void {
  for (const block of state.tokens) {
    if (block.type !== 'inline' || !block.children) continue;
    block.children.forEach((t, k) => {
      const next = block.children![k + 1];
      if (t.type !== 'math_inline' || next?.type !== 'text') return;
      const trail = TRAILING.exec(next.content)?.[0];
      if (!trail) return;
      t.meta = { ...(t.meta as object | null), trail };
      next.content = next.content.slice(trail.length);
    });
  }
}

const DOLLAR = 0x24;
const LIVE = /^\{\{([A-Za-z0-9_-]+)\}\}/;

/** Inline: `$…$` (inline formula), `$$…$$` inside a line (a display formula in a span), `{{name}}` (a live value). */
function mathAndLive(state: StateInline, silent: boolean): boolean {
  const src = state.src;
  const at = state.pos;
  if (src.charCodeAt(at) === 0x7b) {
    const live = LIVE.exec(src.slice(at));
    if (!live) return false;
    if (!silent) state.push('live', 'span', 0).meta = { name: live[1] };
    state.pos += live[0].length;
    return true;
  }
  if (src.charCodeAt(at) !== DOLLAR) return false;
  const display = src.charCodeAt(at + 1) === DOLLAR;
  const open = display ? 2 : 1;
  const close = src.indexOf(display ? '$$' : '$', at + open);
  if (close < 0 || close === at + open) return false;
  if (!silent) {
    const token = state.push(display ? 'math_display_inline' : 'math_inline', 'math', 0);
    token.content = display ? src.slice(at + open, close).trim() : src.slice(at + open, close);
  }
  state.pos = close + open;
  return true;
}

/** Block: a `$$` … `$$` that stands alone (one line or several, nothing after the closing `$$`). */
function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const lineText = (line: number) => state.src.slice(state.bMarks[line]! + state.tShift[line]!, state.eMarks[line]);
  if (state.sCount[startLine]! - state.blkIndent >= 4) return false; // an indented code block
  const first = lineText(startLine);
  if (!first.startsWith('$$')) return false;
  let body = first.slice(2);
  let line = startLine;
  let end = body.indexOf('$$');
  while (end < 0) {
    line++;
    if (line >= endLine || state.isEmpty(line)) return false; // no closing $$ in this block: not ours
    body += '\n' + lineText(line);
    end = body.indexOf('$$');
  }
  if (body.slice(end + 2).trim() !== '') return false; // text follows on the closing line: an inline display
  if (silent) return true;
  const token = state.push('math_block', 'math', 0);
  token.block = true;
  token.content = body.slice(0, end).trim();
  token.map = [startLine, line + 1];
  state.line = line + 1;
  return true;
}

/** The lesson text renderer: markdown-it with the math and live rules, raw HTML escaped. */
function lessonMarkdown(): MarkdownIt {
  const md = markdownIt({ html: false, linkify: false, typographer: false });
  md.inline.ruler.after('escape', 'math_and_live', mathAndLive);
  // not in 'paragraph''s alt: a $$ right under a line of text stays in that paragraph, as a span.formula
  md.block.ruler.before('paragraph', 'math_block', mathBlock, { alt: ['reference', 'blockquote', 'list'] });
  const where = (env: unknown) => (env as RenderEnv | undefined)?.where ?? '';
  md.core.ruler.push('french_prose', frenchProse);
  md.core.ruler.push('math_keeps_punctuation', mathKeepsPunctuation);
  md.renderer.rules.math_inline = (tokens, i, _o, env) => {
    const formula = tex(tokens[i]!.content, false, where(env));
    const trail = (tokens[i]!.meta as { trail?: string } | null)?.trail;
    return trail ? `<span class="nobr">${formula}${md.utils.escapeHtml(trail)}</span>` : formula;
  };
  md.renderer.rules.math_display_inline = (tokens, i, _o, env) =>
    `<span class="formula">${tex(tokens[i]!.content, true, where(env))}</span>`;
  md.renderer.rules.math_block = (tokens, i, _o, env) => `<div class="formula">${tex(tokens[i]!.content, true, where(env))}</div>\n`;
  md.renderer.rules.live = (tokens, i) => `<span class="live" data-live="${md.utils.escapeHtml(String((tokens[i]!.meta as { name: string }).name))}"></span>`;
  return md;
}

const markdown = lessonMarkdown();

/**
 * One slot's Markdown → HTML.
 * @param md the slot's Markdown
 * @param where the file and slot, named in a formula error
 * @param lang the text's language ('fr': French typography on its prose)
 */
export function renderMarkdown(md: string, where = '', lang: 'fr' | 'en' = 'en'): string {
  return markdown.render(md, { where, lang } satisfies RenderEnv).trim();
}

/** The language of a lesson text file by its name: `text.fr.md` is French. */
export function textLang(file: string): 'fr' | 'en' {
  return /\.fr\.md$/.test(file) ? 'fr' : 'en';
}

/**
 * A whole text file cut at its slot markers: each slot's id and Markdown, in file order. No
 * marker, text before the first one or a slot written twice is an error naming the file.
 */
export function splitLessonText(md: string, file = ''): [id: string, markdown: string][] {
  const re = /^<!--\s*slot:\s*([A-Za-z0-9_-]+)\s*-->\s*$/gm;
  const marks = [...md.matchAll(re)];
  if (marks.length === 0) throw new Error(`${file}: no <!-- slot: id --> marker`);
  const before = md.slice(0, marks[0]!.index).trim();
  if (before) throw new Error(`${file}: text before the first slot marker`);
  const seen = new Set<string>();
  return marks.map((m, k) => {
    const id = m[1]!;
    if (seen.has(id)) throw new Error(`${file}: slot "${id}" appears twice`);
    seen.add(id);
    const end = k + 1 < marks.length ? marks[k + 1]!.index : md.length;
    return [id, md.slice(m.index! + m[0].length, end)];
  });
}

/**
 * A whole text file → its slots as HTML, in file order (`splitLessonText`).
 * @param lang the file's language; by default read from its name (`text.fr.md`)
 */
export function parseLessonText(md: string, file = '', lang: 'fr' | 'en' = textLang(file)): Slots {
  return Object.fromEntries(splitLessonText(md, file).map(([id, body]) => [id, renderMarkdown(body, `${file}#${id}`, lang)]));
}

/**
 * A matrix of LaTeX entries → a KaTeX bmatrix whose entry (i, j) carries `data-entry="i-j"`
 * (1-based), so the page can highlight the symbolic entry a live number comes from.
 */
export function texMatrix(rows: readonly (readonly string[])[], prefix = ''): string {
  const body = rows
    .map((row, i) => row.map((e, j) => `\\htmlData{entry=${i + 1}-${j + 1}}{${e}}`).join(' & '))
    .join(' \\\\ ');
  return `${prefix}\\begin{bmatrix} ${body} \\end{bmatrix}`;
}
