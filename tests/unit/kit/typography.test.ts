// French as it is printed: the rules of typography.ts on their own, then over what pages show —
// every lesson's French text as the build renders it (build/markdown.ts), the interface strings
// (i18n.ts) and the catalogue's French titles, summaries and slide titles.
import { readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseLessonText, renderMarkdown } from '../../../src/kit/build/markdown';
import { catalogue, partHeading, parts } from '../../../src/kit/catalogue';
import { ui } from '../../../src/kit/ui';
import { frenchTypography, frenchTypographyFaults, NNBSP } from '../../../src/kit/typography';
import type { LessonSpec } from '../../../src/kit/lesson';
import type { ParamSpec } from '../../../src/kit/params';

const lessonModules = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });

const lessonsDir = resolve(__dirname, '../../../lessons');
const N = NNBSP;

/** An element with its whole content removed: from `<tag` at `at` to its matching close. */
function skipElement(html: string, at: number, tag: string): number {
  const open = new RegExp(`<${tag}\\b|</${tag}>`, 'g');
  open.lastIndex = at;
  let depth = 0;
  for (let m = open.exec(html); m; m = open.exec(html)) {
    depth += m[0].startsWith('</') ? -1 : 1;
    if (depth === 0) return m.index + m[0].length;
  }
  return html.length;
}

/** The prose of rendered HTML, as a reader sees it: no formulas (KaTeX), no code, no tags, entities decoded. */
function proseOf(html: string): string {
  let out = '';
  let k = 0;
  const marker = /<span class="katex|<code>/g;
  for (let m = marker.exec(html); m; m = marker.exec(html)) {
    out += html.slice(k, m.index) + ' ';
    k = skipElement(html, m.index, m[0] === '<code>' ? 'code' : 'span');
    marker.lastIndex = k;
  }
  out += html.slice(k);
  return out
    .replace(/<[^>]+>/g, ' ')
    .replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, '&');
}

describe('frenchTypography', () => {
  it('puts a narrow no-break space before ; : ! ? whatever space was typed, or none', () => {
    expect(frenchTypography('Ici : trois ; là ! Pourquoi ?')).toBe(`Ici${N}: trois${N}; là${N}! Pourquoi${N}?`);
    expect(frenchTypography('Pourquoi? Voici: ceci; cela!')).toBe(`Pourquoi${N}? Voici${N}: ceci${N}; cela${N}!`);
    expect(frenchTypography('a\u00A0: b')).toBe(`a${N}: b`);
    expect(frenchTypography(`déjà${N}: bon`)).toBe(`déjà${N}: bon`);
  });

  it('leaves times, addresses and a colon inside a word alone', () => {
    expect(frenchTypography('à 12:30, voir https://example.org/a?b=1 et a:b')).toBe('à 12:30, voir https://example.org/a?b=1 et a:b');
  });

  it('puts the narrow space inside « », and the curly apostrophe for the ASCII one', () => {
    expect(frenchTypography('« Comme écrite »')).toBe(`«${N}Comme écrite${N}»`);
    expect(frenchTypography('«collé»')).toBe(`«${N}collé${N}»`);
    expect(frenchTypography("l'axe d'un quaternion")).toBe('l’axe d’un quaternion');
  });

  it('after a formula or a value, a mark at the start of a run gets its space too', () => {
    expect(frenchTypography(': la suite', true)).toBe(`${N}: la suite`);
    expect(frenchTypography(': la suite', false)).toBe(': la suite');
    expect(frenchTypography('» fin', true)).toBe(`${N}» fin`);
  });

  it('the fault finder sees each fault, and none in printed text', () => {
    expect(frenchTypographyFaults('Ici : là')).toHaveLength(1);
    expect(frenchTypographyFaults('Ici: là')).toHaveLength(1);
    expect(frenchTypographyFaults('« là »')).toHaveLength(2);
    expect(frenchTypographyFaults("l'axe")).toHaveLength(1);
    expect(frenchTypographyFaults(frenchTypography("Ici : « l'axe » ; quoi ? à 12:30"))).toEqual([]);
  });
});

describe('the Markdown pipeline prints French prose, and only prose', () => {
  it('French slots get the typography; formulas, code and link addresses keep theirs', () => {
    const html = renderMarkdown("Soit $f(x; y)$ : c'est `a:b ? 'c'` et [l'aide](../x/?a=1) !", 'x.fr.md', 'fr');
    // The formula and its colon share one unbreakable span; the colon keeps its narrow space.
    expect(html).toContain(`</span>${N}:</span> c’est`);
    expect(html).toMatch(/<span class="nobr"><span class="katex">/);
    expect(html).toContain("<code>a:b ? 'c'</code>");
    expect(html).toContain('href="../x/?a=1"');
    expect(html).toContain(`l’aide</a>${N}!`);
    expect(html).toContain('<mi>f</mi><mo stretchy="false">(</mo><mi>x</mi><mo separator="true">;</mo>');
  });

  it('English slots are left as typed', () => {
    expect(renderMarkdown("Here: it's «fine»", 'x.en.md', 'en')).toBe("<p>Here: it's «fine»</p>");
  });

  it('the language comes from the file name', () => {
    expect(parseLessonText('<!-- slot: a -->\nIci : là', 'lessons/x/text.fr.md').a).toBe(`<p>Ici${N}: là</p>`);
    expect(parseLessonText('<!-- slot: a -->\nHere : there', 'lessons/x/text.en.md').a).toBe('<p>Here : there</p>');
  });

  it('the prose extractor drops formulas and code, and keeps the text between them', () => {
    expect(proseOf(renderMarkdown('Un $x ; y$ et `a : b` puis « c »', 'x.fr.md', 'fr'))).toBe(`<p>Un   et   puis «${N}c${N}»</p>`.replace(/<\/?p>/g, ' '));
  });
});

describe('French as printed, over everything French a page shows', () => {
  const slugs = readdirSync(lessonsDir, { withFileTypes: true }).filter((d) => d.isDirectory()).map((d) => d.name);
  it('finds the lessons', () => expect(slugs.length).toBeGreaterThanOrEqual(9));

  for (const slug of slugs) {
    it(`${slug}: text.fr.md as built has no fault`, () => {
      const slots = parseLessonText(readFileSync(resolve(lessonsDir, slug, 'text.fr.md'), 'utf8'), `${slug}/text.fr.md`);
      const faults = Object.entries(slots).flatMap(([id, html]) => frenchTypographyFaults(proseOf(html)).map((f) => `#${id} ${f}`));
      expect(faults).toEqual([]);
    });
  }

  it('i18n.ts: every French interface string', () => {
    const faults = Object.entries(ui.fr).flatMap(([key, s]) => frenchTypographyFaults(s).map((f) => `${key}: ${f}`));
    expect(faults).toEqual([]);
  });

  it('every lesson’s controls: each French label of its parameters, options, chain operations and fields', () => {
    const faults: string[] = [];
    for (const { default: spec } of Object.values(lessonModules)) {
      for (const p of spec.params) {
        const labels = [p.label.fr];
        if ('options' in p) labels.push(...p.options.map((o) => o.label.fr));
        if ('ops' in p) for (const op of p.ops) labels.push(op.label.fr, ...op.fields.map((f) => f.label.fr));
        for (const l of labels) faults.push(...frenchTypographyFaults(l).map((f) => `${spec.slug} ${p.name}: ${f}`));
      }
    }
    expect(faults).toEqual([]);
  });

  it('every lesson’s 3D view description (viewLabel), as defineLesson prints it', () => {
    const faults = Object.values(lessonModules).flatMap(({ default: spec }) => frenchTypographyFaults(spec.viewLabel.fr).map((f) => `${spec.slug}: ${f}`));
    expect(faults).toEqual([]);
  });

  it('the lessons’ entry.ts: every French title, summary and slide title, and the parts’ headings', () => {
    const faults = catalogue.flatMap((e) =>
      [e.title.fr, proseOf(e.summary.fr), ...e.slides].flatMap((s) => frenchTypographyFaults(s).map((f) => `${e.slug}: ${f}`)));
    faults.push(...parts.flatMap((p) => frenchTypographyFaults(partHeading(p.id, 'fr')).map((f) => `part ${p.id}: ${f}`)));
    expect(faults).toEqual([]);
  });
});
