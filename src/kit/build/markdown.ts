/**
 * Lesson text at build time: one Markdown file per language, cut into named slots by
 * `<!-- slot: id -->` lines, turned into HTML with the formulas typeset by KaTeX (no KaTeX
 * JavaScript reaches the page). The Markdown is the small subset lesson text needs:
 * paragraphs, `### headings`, `- lists`, **bold**, *emphasis*, `code`, [links](url),
 * $inline$ and $$display$$ formulas, and `{{name}}` for a live value the page fills in.
 * Runs in Node (Vite plugin and unit tests); the input is the project's own text.
 */
import katex from 'katex';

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

function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** Inline Markdown of one block: formulas and live slots are set aside, the rest is marked up, then they go back. */
function inline(text: string, where: string): string {
  const held: string[] = [];
  const hold = (html: string) => `\u0001${held.push(html) - 1}\u0001`;
  const marked = markup(
    text.replace(/\$([^$]+)\$|\{\{([A-Za-z0-9_-]+)\}\}/g, (_, formula: string | undefined, live: string | undefined) =>
      hold(formula !== undefined ? tex(formula, false, where) : `<span class="live" data-live="${live}"></span>`),
    ),
  );
  return marked.replace(/\u0001(\d+)\u0001/g, (_, k: string) => held[Number(k)]!);
}

function markup(s: string): string {
  return escapeHtml(s)
    .replace(/`([^`]+)`/g, '<code>$1</code>')
    .replace(/\*\*([^*]+)\*\*/g, '<strong>$1</strong>')
    .replace(/\*([^*]+)\*/g, '<em>$1</em>')
    .replace(/\[([^\]]+)\]\(([^)\s]+)\)/g, '<a href="$2">$1</a>');
}

/** One slot's Markdown → HTML. */
export function renderMarkdown(md: string, where = ''): string {
  const out: string[] = [];
  // Display formulas may span lines: replace them by placeholders first.
  const displays: string[] = [];
  const body = md.replace(/\$\$([\s\S]+?)\$\$/g, (_, f: string) => {
    displays.push(tex(f.trim(), true, where));
    return `\u0000${displays.length - 1}\u0000`;
  });
  for (const block of body.split(/\n\s*\n/)) {
    const b = block.trim();
    if (!b) continue;
    const only = /^\u0000(\d+)\u0000$/.exec(b);
    if (only) {
      out.push(`<div class="formula">${displays[Number(only[1])]}</div>`);
      continue;
    }
    const lines = b.split('\n');
    const restore = (s: string) => s.replace(/\u0000(\d+)\u0000/g, (_, k) => `<span class="formula">${displays[Number(k)]}</span>`);
    if (/^###\s/.test(b)) {
      out.push(`<h3>${restore(inline(b.replace(/^###\s+/, ''), where))}</h3>`);
    } else if (lines.every((l) => /^\s*- /.test(l) || /^\s{2,}\S/.test(l))) {
      const items: string[] = [];
      for (const l of lines) {
        if (/^\s*- /.test(l)) items.push(l.replace(/^\s*- /, ''));
        else items[items.length - 1] += ' ' + l.trim();
      }
      out.push(`<ul>${items.map((i) => `<li>${restore(inline(i, where))}</li>`).join('')}</ul>`);
    } else {
      out.push(`<p>${restore(inline(lines.join(' '), where))}</p>`);
    }
  }
  return out.join('\n');
}

/** A whole text file → its slots, in file order. Text before the first slot marker is an error. */
export function parseLessonText(md: string, file = ''): Slots {
  const slots: Slots = {};
  const re = /^<!--\s*slot:\s*([A-Za-z0-9-]+)\s*-->\s*$/gm;
  const marks = [...md.matchAll(re)];
  if (marks.length === 0) throw new Error(`${file}: no <!-- slot: id --> marker`);
  const before = md.slice(0, marks[0]!.index).trim();
  if (before) throw new Error(`${file}: text before the first slot marker`);
  marks.forEach((m, k) => {
    const id = m[1]!;
    if (id in slots) throw new Error(`${file}: slot "${id}" appears twice`);
    const end = k + 1 < marks.length ? marks[k + 1]!.index : md.length;
    slots[id] = renderMarkdown(md.slice(m.index! + m[0].length, end), `${file}#${id}`);
  });
  return slots;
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
