// Every lesson's French and English text files have the same slots (Mathigon's drift, caught),
// and the build-time Markdown/KaTeX renderer does what lesson text relies on.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { parseLessonText, renderMarkdown, shippedKatex, texMatrix, tex } from '../../../src/kit/build/markdown';
import { discoverLessons } from '../../../src/kit/build/lesson-pages';
import { lessonTextProblems } from '../../../src/kit/build/text-check';
import { missingSlotMessage, requiredSlots, slotDifferences, textProblems, type LessonSpec } from '../../../src/kit/lesson';
import type { ParamSpec } from '../../../src/kit/params';

const lessonsDir = resolve(import.meta.dirname, '../../../lessons');
const slugs = discoverLessons(lessonsDir, []);

describe('lesson text files', () => {
  it('there is at least one lesson to check', () => expect(slugs.length).toBeGreaterThan(0));
  for (const slug of slugs) {
    it(`${slug}: text.fr.md and text.en.md have the same slots, each non-empty`, () => {
      const fr = parseLessonText(readFileSync(resolve(lessonsDir, slug, 'text.fr.md'), 'utf8'), `${slug}/text.fr.md`);
      const en = parseLessonText(readFileSync(resolve(lessonsDir, slug, 'text.en.md'), 'utf8'), `${slug}/text.en.md`);
      expect(slotDifferences({ slots: fr }, { slots: en })).toEqual({ onlyInFirst: [], onlyInSecond: [] });
      expect(Object.keys(fr)).toEqual(Object.keys(en)); // same order too, so translators read side by side
      for (const [id, html] of [...Object.entries(fr), ...Object.entries(en)]) expect(html.trim(), id).not.toBe('');
    });
  }
});

describe('renderMarkdown', () => {
  it('keeps a formula and the punctuation right after it on one line, French no-break space included', () => {
    const en = renderMarkdown('The map $(f, g, h)$. Then $x$, $y$ and $z$ alone.');
    expect(en).toMatch(/<span class="nobr"><span class="katex">.*?<\/span>\.<\/span> Then/);
    expect(en.match(/class="nobr"/g)).toHaveLength(2); // (f, g, h). and x, — not y nor z
    const fr = renderMarkdown('On a $x$ : donc $y$ ; voilà $z$.', '', 'fr');
    expect(fr).toMatch(/\u202f:<\/span> donc/);
    expect(fr).toMatch(/\u202f;<\/span> voilà/);
    expect(fr).toMatch(/\.<\/span>(<\/p>)?\s*$/);
  });

  it('French: a mark that opens its line, inside emphasis too, gets no space; after a formula or a word it does', () => {
    expect(renderMarkdown('- **?** : l’aide\n- *!* vu', '', 'fr').replace(/>\s+</g, '><')).toBe('<ul><li><strong>?</strong>\u202f: l’aide</li><li><em>!</em> vu</li></ul>');
    expect(renderMarkdown('Vrai $x$**?**', '', 'fr')).toContain('<strong>\u202f?</strong>');
  });

  it('renders paragraphs, lists, headings, emphasis, code and links', () => {
    const html = renderMarkdown('### Title\n\nSome **bold** and *em* and `code` and [a link](../x/).\n\n- one\n- two');
    expect(html).toContain('<h3>Title</h3>');
    expect(html).toContain('<strong>bold</strong>');
    expect(html).toContain('<em>em</em>');
    expect(html).toContain('<code>code</code>');
    expect(html).toContain('<a href="../x/">a link</a>');
    expect(html.replace(/>\s+</g, '><')).toContain('<ul><li>one</li><li>two</li></ul>');
  });
  it('typesets inline and display formulas with KaTeX and leaves live slots for the page', () => {
    const html = renderMarkdown('Here $x^2$ and {{C}}.\n\n$$\na = b\n$$');
    expect(html).toContain('class="katex"');
    expect(html).toContain('katex-display');
    expect(html).toContain('<span class="live" data-live="C"></span>');
  });
  it('escapes HTML in the text', () => {
    expect(renderMarkdown('a <b> & c')).toBe('<p>a &lt;b&gt; &amp; c</p>');
  });
  it('fails the build on a formula error, naming where', () => {
    expect(() => renderMarkdown('bad $\\frac{1$', 'x.md#intro')).toThrow(/KaTeX error in x\.md#intro/);
  });
  it('cuts a file into slots and refuses duplicates or text before the first slot', () => {
    expect(Object.keys(parseLessonText('<!-- slot: a -->\nA\n<!-- slot: b-C -->\nB'))).toEqual(['a', 'b-C']);
    expect(() => parseLessonText('<!-- slot: a -->\nA\n<!-- slot: a -->\nB')).toThrow(/twice/);
    expect(() => parseLessonText('hello\n<!-- slot: a -->\nA')).toThrow(/before the first slot/);
  });
  it('texMatrix tags every entry with its 1-based row and column', () => {
    const html = tex(texMatrix([['a', 'b'], ['c', 'd']]), true);
    for (const e of ['1-1', '1-2', '2-1', '2-2']) expect(html).toContain(`data-entry="${e}"`);
  });
});

describe('renderMarkdown: markdown-it with the math and live rules', () => {
  const flat = (html: string) => html.replace(/>\s+</g, '><');
  const katexCount = (html: string) => (html.match(/class="katex"/g) ?? []).length;

  it('typesets $…$ inline, leaving Markdown characters inside the formula alone', () => {
    const html = renderMarkdown('Let $a*b*c_1 + [x](y)$ be *it*.');
    expect(katexCount(html)).toBe(1);
    expect(html).toContain('<annotation encoding="application/x-tex">a*b*c_1 + [x](y)</annotation>');
    expect(html).toContain('<em>it</em>');
    expect(html).not.toContain('<a ');
    expect(html.startsWith('<p>')).toBe(true);
  });

  it('makes a $$…$$ that stands alone a div.formula, on one line or several', () => {
    for (const md of ['$$x = 1$$', '$$\nx = 1\n$$', '$$ x\n= 1 $$']) {
      const html = renderMarkdown(`Before.\n\n${md}\n\nAfter.`);
      expect(flat(html)).toMatch(/^<p>Before\.<\/p><div class="formula"><span class="katex-display">.*<\/span><\/div><p>After\.<\/p>$/s);
      expect(html).toContain('<annotation encoding="application/x-tex">x');
    }
  });

  it('a display formula right after a line of text, or inside a line or a list item, is a span.formula', () => {
    const after = renderMarkdown('The squares:\n$$a = b$$');
    expect(flat(after)).toMatch(/^<p>The squares:\s*<span class="formula"><span class="katex-display">.*<\/span><\/span><\/p>$/s);
    const inside = renderMarkdown('So $$a = b$$ holds.');
    expect(inside).toMatch(/^<p>So <span class="formula"><span class="katex-display">.*<\/span><\/span> holds\.<\/p>$/s);
    const item = renderMarkdown('- one $$a$$\n- two $b$');
    expect(flat(item)).toMatch(/^<ul><li>one <span class="formula">.*<\/li><li>two <span class="katex">/s);
    expect(renderMarkdown('$$a$$ and more')).toMatch(/^<p><span class="formula">/);
  });

  it('leaves a lone or escaped dollar, and dollars in code, as text', () => {
    expect(renderMarkdown('It costs $5.')).toBe('<p>It costs $5.</p>');
    expect(renderMarkdown('From \\$1 to \\$2')).toBe('<p>From $1 to $2</p>');
    expect(renderMarkdown('Write `$x$` or `{{C}}`.')).toBe('<p>Write <code>$x$</code> or <code>{{C}}</code>.</p>');
    expect(renderMarkdown('$$')).toBe('<p>$$</p>');
  });

  it('keeps {{name}} as an empty live span wherever text goes, and other braces as text', () => {
    expect(renderMarkdown('Here {{C}}.')).toBe('<p>Here <span class="live" data-live="C"></span>.</p>');
    expect(flat(renderMarkdown('### Title {{t-1}}\n\n- **{{a_b}}**'))).toBe(
      '<h3>Title <span class="live" data-live="t-1"></span></h3><ul><li><strong><span class="live" data-live="a_b"></span></strong></li></ul>',
    );
    expect(renderMarkdown('{{not a name}} and {x} and {{}}')).toBe('<p>{{not a name}} and {x} and {{}}</p>');
    expect(renderMarkdown('$x$={{x}}')).toMatch(/<\/span>=<span class="live" data-live="x"><\/span><\/p>$/);
  });

  it('escapes raw HTML, in text and around formulas, and keeps links and code as written', () => {
    expect(renderMarkdown('<script>alert(1)</script> $x$ <b onclick="y">')).toMatch(/^<p>&lt;script&gt;alert\(1\)&lt;\/script&gt; <span class="katex">.*<\/span> &lt;b onclick=&quot;y&quot;&gt;<\/p>$/s);
    expect(renderMarkdown('<!-- a comment -->')).toBe('<p>&lt;!-- a comment --&gt;</p>');
    expect(renderMarkdown('[the camera](../camera/?rho=6&theta=30 "go")')).toBe('<p><a href="../camera/?rho=6&amp;theta=30" title="go">the camera</a></p>');
    expect(renderMarkdown('[bad](javascript:alert(1))')).not.toContain('href="javascript');
    expect(renderMarkdown('`(q1*p)*q1.inverse()`')).toBe('<p><code>(q1*p)*q1.inverse()</code></p>');
  });

  it('renders what lesson text may use beyond the old subset: ordered lists and tables', () => {
    expect(flat(renderMarkdown('1. one\n2. two $x$'))).toMatch(/^<ol><li>one<\/li><li>two <span class="katex">/s);
    const table = flat(renderMarkdown('| a | b |\n| --- | --- |\n| $x$ | {{v}} |'));
    expect(table).toMatch(/^<table><thead><tr><th>a<\/th><th>b<\/th><\/tr><\/thead><tbody><tr><td><span class="katex">.*<\/td><td><span class="live" data-live="v"><\/span><\/td><\/tr><\/tbody><\/table>$/s);
  });

  it('fails on a formula error, inline or display, naming the slot', () => {
    expect(() => renderMarkdown('ok\n\n$$\\frac{1$$', 'y.md#s')).toThrow(/KaTeX error in y\.md#s/);
    expect(() => parseLessonText('<!-- slot: a -->\nfine\n<!-- slot: b -->\nbad $\\sqrt{$', 'z.md')).toThrow(/KaTeX error in z\.md#b/);
  });

  it('renders each slot on its own: a formula cannot run from one slot into the next', () => {
    const slots = parseLessonText('<!-- slot: a -->\nopen $x\n<!-- slot: b -->\nclose $y$', 'f.md');
    expect(slots.a).toBe('<p>open $x</p>');
    expect(katexCount(slots.b!)).toBe(1);
  });
});

describe('shippedKatex: the KaTeX HTML the page receives', () => {
  it('drops the TeX annotation, the semantics wrapper and the namespace, and keeps the MathML and the HTML', () => {
    const full = tex('\\frac{a}{b} < c_1', true);
    const shipped = shippedKatex(full);
    expect(shipped).not.toMatch(/annotation|semantics|xmlns/);
    // the same MathML elements, in the same order, and the same visual HTML
    const mathml = (html: string) => /<math[^>]*>([\s\S]*)<\/math>/.exec(html)![1]!.replace(/<\/?semantics>|<annotation[\s\S]*<\/annotation>/g, '');
    expect(mathml(shipped)).toBe(mathml(full));
    expect(shipped).toContain('<mfrac><mi>a</mi><mi>b</mi></mfrac><mo>&lt;</mo>');
    expect(shipped.slice(shipped.indexOf('<span class="katex-html"'))).toBe(full.slice(full.indexOf('<span class="katex-html"')));
    expect(shipped.length).toBeLessThan(full.length);
  });
  it('parsed as HTML, the <math> element is MathML', () => {
    expect(shippedKatex(tex('x'))).toMatch(/^<span class="katex"><span class="katex-mathml"><math><mrow>/);
  });
});

describe('every lesson declares the slots its page reads, in both languages', () => {
  const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBe(slugs.length));
  for (const mod of Object.values(lessons)) {
    const spec = mod.default;
    it(`${spec.slug}: no required slot is missing and FR/EN are in step`, async () => {
      const [fr, en] = [(await spec.text.fr()).default, (await spec.text.en()).default];
      expect(textProblems(spec, fr, en)).toEqual([]);
    });
  }

  it('the check names the file, the slot and the marker to add', () => {
    const spec = Object.values(lessons)[0]!.default;
    const problems = textProblems(spec, { slots: { intro: 'x' } }, { slots: { intro: 'x', extra: 'y' } });
    const slot = requiredSlots(spec).find((s) => s !== 'intro')!;
    expect(problems).toContain(`lessons/${spec.slug}/text.fr.md: missing slot "${slot}" (add "<!-- slot: ${slot} -->")`);
    expect(problems).toContain(`lessons/${spec.slug}/text.en.md: missing slot "${slot}" (add "<!-- slot: ${slot} -->")`);
    expect(problems).toContain(`lessons/${spec.slug}/text.fr.md: missing slot "extra" (add "<!-- slot: extra -->"; text.en.md has it)`);
    // a required slot one language lacks is said once, as missing there
    expect(problems.filter((p) => p.includes(`"${slot}"`))).toHaveLength(2);
    expect(missingSlotMessage('camera', 'fr', 'intro')).toBe('lessons/camera/text.fr.md: missing slot "intro" (add "<!-- slot: intro -->")');
  });
});

describe('the build stops on a missing slot, or a lesson that does not say its view in words (src/kit/build/text-check.ts)', () => {
  const dir = mkdtempSync(join(tmpdir(), 'text-check-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const lesson = (slug: string, declared: string, fr: string, en: string, words = `describeView: () => 'The view.',`) => {
    mkdirSync(join(dir, slug));
    // what textProblems reads of a declaration (requiredSlots), its view in words, and its two texts
    writeFileSync(join(dir, slug, 'lesson.ts'), `export default { slug: '${declared}', prose: ['why'], steps: [{ id: 'one' }], panels: [], exercises: [], ${words}
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') } };\n`);
    writeFileSync(join(dir, slug, 'text.fr.md'), fr);
    writeFileSync(join(dir, slug, 'text.en.md'), en);
  };
  const all = '<!-- slot: intro -->\nA\n<!-- slot: why -->\nB\n<!-- slot: step-one -->\nC\n';
  lesson('whole', 'whole', all, all);
  lesson('short', 'short', '<!-- slot: intro -->\nA\n<!-- slot: step-one -->\nC\n', all);
  lesson('moved', 'other', all, all);
  lesson('mute', 'mute', all, all, '');

  it('loads each lesson’s declaration and texts as the build does, and names the file and the slot', async () => {
    expect(await lessonTextProblems(dir, ['whole'])).toEqual([]);
    expect(await lessonTextProblems(dir, ['whole', 'short', 'moved', 'mute'])).toEqual([
      'lessons/short/text.fr.md: missing slot "why" (add "<!-- slot: why -->")',
      'lessons/moved/lesson.ts: its slug is "other", not its folder\'s name "moved"',
      'lessons/mute/lesson.ts: no describeView, its 3D view in words (lessons/README.md)',
    ]);
  });
  it('the site’s lesson camera passes', async () => {
    expect(await lessonTextProblems(resolve(import.meta.dirname, '../../../lessons'), ['camera'])).toEqual([]);
  });
});
