// Every lesson's French and English text files have the same slots (Mathigon's drift, caught),
// and the build-time Markdown/KaTeX renderer does what lesson text relies on.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseLessonText, renderMarkdown, texMatrix, tex } from '../../../src/kit/build/markdown';
import { discoverLessons } from '../../../src/kit/build/lesson-pages';
import { slotDifferences, textProblems, type LessonSpec } from '../../../src/kit/lesson';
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
  it('renders paragraphs, lists, headings, emphasis, code and links', () => {
    const html = renderMarkdown('### Title\n\nSome **bold** and *em* and `code` and [a link](../x/).\n\n- one\n- two');
    expect(html).toContain('<h3>Title</h3>');
    expect(html).toContain('<strong>bold</strong>');
    expect(html).toContain('<em>em</em>');
    expect(html).toContain('<code>code</code>');
    expect(html).toContain('<a href="../x/">a link</a>');
    expect(html).toContain('<ul><li>one</li><li>two</li></ul>');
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

  it('the check names what is missing', () => {
    const spec = Object.values(lessons)[0]!.default;
    const problems = textProblems(spec, { slots: { intro: 'x' } }, { slots: { intro: 'x', extra: 'y' } });
    expect(problems).toContain('text.fr.md lacks slot "prose"'.replace('prose', spec.prose[0] ?? 'prose'));
    expect(problems).toContain('slot "extra" is in English only');
  });
});
