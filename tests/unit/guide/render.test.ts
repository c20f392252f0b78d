// The instructors' guide (src/guide/): its French and English texts kept in step (the same slots
// in the same order, the same lists, code and commands), French printed as French, the page's
// sections and embedding tool, and what the guide says held to the code it describes: the keys
// (src/kit/steps.ts), the buttons' words (src/kit/i18n.ts), the sizes the fit test presents at,
// the relative base, a policy that leaves framing open.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { catalogue } from '../../../src/kit/catalogue';
import { splitLessonText } from '../../../src/kit/build/markdown';
import { pagePolicy } from '../../../src/kit/build/csp';
import { plainText } from '../../../src/kit/build/lesson-pages';
import { keyAction, type KeyPress } from '../../../src/kit/steps';
import { type Lang } from '../../../src/kit/i18n';
import { ui } from '../../../src/kit/ui';
import { frenchTypographyFaults } from '../../../src/kit/typography';
import { guideText, renderGuide } from '../../../src/guide/render';
import { SECTIONS, guideHeads, words } from '../../../src/guide/content';
import { embedPath, embedSnippet } from '../../../src/guide/snippet';
import { renderHome } from '../../../src/home/render';

const root = resolve(import.meta.dirname, '../../..');
const LANGS: readonly Lang[] = ['fr', 'en'];
const text = { fr: guideText('fr'), en: guideText('en') };
const all = catalogue.map((e) => e.slug);

/** What must be the same in both languages of a slot: its list items, code blocks, and every code span's text (the language's own `lang=` aside). */
function shape(html: string) {
  return {
    items: (html.match(/<li>/g) ?? []).length,
    blocks: (html.match(/<pre>/g) ?? []).length,
    code: [...html.matchAll(/<code[^>]*>(.*?)<\/code>/gs)].map((m) => m[1]!.replace(/lang=(fr|en)/g, 'lang=…')),
  };
}

/** The page's text as a reader meets it: no markup, and code (which keeps its own marks) read as one word. */
const proseOf = (html: string) =>
  /<main[^>]*>(.*)<\/main>/s.exec(html)![1]!.replace(/<(code|pre|textarea|select)[^>]*>.*?<\/\1>/gs, 'x').replace(/<[^>]*>/g, '');

describe('the guide’s text', () => {
  it('text.fr.md and text.en.md have the same slots in the same order: the introduction, then each section', () => {
    const slots = (lang: Lang) => splitLessonText(readFileSync(resolve(root, `src/guide/text.${lang}.md`), 'utf8')).map(([id]) => id);
    expect(slots('fr')).toEqual(['intro', ...SECTIONS]);
    expect(slots('en')).toEqual(slots('fr'));
  });

  for (const slot of ['intro', ...SECTIONS]) {
    it(`${slot}: the same lists, code blocks and code in both languages`, () => {
      expect(text.fr[slot]!.trim()).not.toBe('');
      expect(shape(text.en[slot]!)).toEqual(shape(text.fr[slot]!));
    });
  }

  it('French is printed as French: a narrow no-break space before : ; ! ? and inside « », the apostrophe ’', () => {
    const html = renderGuide('fr', all);
    expect(frenchTypographyFaults(proseOf(html))).toEqual([]);
    expect(frenchTypographyFaults(guideHeads.fr.title + guideHeads.fr.description)).toEqual([]);
    expect(frenchTypographyFaults(Object.values(words.fr).join(' '))).toEqual([]);
  });

  it('English has no space before its colons and semicolons, and curly apostrophes', () => {
    const prose = proseOf(renderGuide('en', all));
    expect(prose).not.toMatch(/ [:;]/);
    expect(prose).not.toMatch(/[A-Za-z]'[A-Za-z]/);
  });
});

describe('what the guide says is what the code does', () => {
  const press = (key: string, o: Partial<KeyPress> = {}): KeyPress => ({
    key, modified: false, shift: false, handled: false, focus: 'none', focusVisible: false, dialogOpen: false, blanked: false, presenting: false, drawerOpen: false, ...o,
  });
  // each key the guide's "projecting" section names (its words in each language), and what it does
  const KEYS: { fr: string; en: string; press: KeyPress; does: string }[] = [
    { fr: 'P', en: 'P', press: press('p'), does: 'present' },
    { fr: 'C', en: 'C', press: press('c', { presenting: true }), does: 'drawer' },
    { fr: 'Échap', en: 'Esc', press: press('Escape', { presenting: true, drawerOpen: true }), does: 'drawer' },
    // "wherever the focus is, even on a slider or in a field"
    { fr: 'Page suivante', en: 'Page Down', press: press('PageDown', { focus: 'text' }), does: 'next' },
    { fr: 'Page précédente', en: 'Page Up', press: press('PageUp', { focus: 'widget' }), does: 'previous' },
    { fr: 'Espace', en: 'Space', press: press(' '), does: 'next' },
    { fr: '→', en: '→', press: press('ArrowRight'), does: 'next' },
    { fr: 'Maj + Espace', en: 'Shift + Space', press: press(' ', { shift: true }), does: 'previous' },
    { fr: '←', en: '←', press: press('ArrowLeft'), does: 'previous' },
    { fr: 'Début', en: 'Home', press: press('Home'), does: 'first' },
    { fr: 'Fin', en: 'End', press: press('End'), does: 'last' },
    { fr: 'F', en: 'F', press: press('f'), does: 'fullscreen' },
    { fr: 'B', en: 'B', press: press('b'), does: 'blank' },
    { fr: '.', en: '.', press: press('.'), does: 'blank' },
    { fr: '?', en: '?', press: press('?'), does: 'help' },
  ];

  it('each key of the projecting section does what the section says (src/kit/steps.ts)', () => {
    for (const k of KEYS) {
      expect(keyAction(k.press, 6), k.en).toBe(k.does);
      for (const lang of LANGS) expect(text[lang].project, `${lang}: ${k[lang]}`).toContain(`<strong>${k[lang]}</strong>`);
    }
    // "B again, a step key or a click brings the lesson back"
    for (const key of ['b', 'PageDown', 'ArrowRight']) expect(keyAction(press(key, { blanked: true }), 6), key).toBe('blank');
    // the slider's own arrows stay its own, the clicker's do not
    expect(keyAction(press('ArrowRight', { focus: 'widget' }), 6)).toBeNull();
  });

  it('the buttons it names are the lesson page’s words, in each language (src/kit/i18n.ts)', () => {
    for (const lang of LANGS) {
      expect(text[lang].project).toContain(`<strong>${ui[lang].presentOn}</strong>`);
      expect(text[lang].project).toContain(`<strong>${ui[lang].drawerButton}</strong>`);
      expect(text[lang].share).toContain(`<strong>${ui[lang].copyLink}</strong>`);
      expect(text[lang].print).toContain(`<strong>${ui[lang].saveImage}</strong>`);
    }
  });

  it('the presenting and phone sizes it gives are the ones tests/e2e/fit.test.ts checks', () => {
    const fit = readFileSync(resolve(root, 'tests/e2e/fit.test.ts'), 'utf8');
    const sizes = [...fit.matchAll(/width: (\d+), height: (\d+), present: (true|false)/g)].map((m) => `${m[1]}×${m[2]}`);
    expect(sizes).toEqual(['1920×1080', '1280×720', '1024×768', '390×844']);
    for (const lang of LANGS) for (const size of sizes) expect(text[lang].project, `${lang} ${size}`).toContain(size);
  });

  it('deploying: the build’s base is relative, and the pages’ policy does not forbid framing', () => {
    expect(readFileSync(resolve(root, 'vite.config.ts'), 'utf8')).toMatch(/^\s*base: '\.\/',$/m);
    for (const lang of LANGS) expect(text[lang].deploy).toContain("<code>base: './'</code>");
    const policy = pagePolicy('<html><head><script>x</script></head></html>');
    expect(policy).not.toMatch(/frame-ancestors/);
    for (const lang of LANGS) expect(text[lang].deploy).toContain('<code>frame-ancestors</code>');
  });

  it('embedding: the text names embed=1, as the code it gives', () => {
    for (const lang of LANGS) expect(text[lang].embed).toContain('<code>embed=1</code>');
    expect(embedPath('camera', 'en')).toBe('../lessons/camera/?embed=1&lang=en');
  });
});

describe('renderGuide', () => {
  it('a heading, the introduction, a table of contents of its sections, each section with an id its heading names', () => {
    for (const lang of LANGS) {
      const html = renderGuide(lang, all);
      expect(html).toContain(`<h1 class="guide__heading">${words[lang].heading}</h1>`);
      const sections = [...html.matchAll(/<section class="guide-section" id="([^"]+)" data-section="([a-z]+)" aria-labelledby="([^"]+)">(<h2 id="([^"]+)">)?/g)];
      expect(sections.map((m) => m[2])).toEqual([...SECTIONS]);
      for (const m of sections) {
        expect(m[1]).toBe(`guide-${m[2]}-${lang}`);
        expect(m[5], `${m[2]}'s heading`).toBe(m[3]);
      }
      const contents = [...html.matchAll(/<li><a href="#([^"]+)">/g)].map((m) => m[1]);
      expect(contents).toEqual(SECTIONS.map((s) => `guide-${s}-${lang}`));
    }
  });

  it('the two languages’ ids do not collide (both are in one page)', () => {
    const ids = (lang: Lang) => [...renderGuide(lang, all).matchAll(/\bid="([^"]+)"/g)].map((m) => m[1]);
    const fr = ids('fr'), en = ids('en');
    expect(new Set([...fr, ...en]).size).toBe(fr.length + en.length);
  });

  it('the embedding tool lists the lessons the build has, in the slides’ order, and shows the first one’s code', () => {
    const built = ['effd', 'camera'];
    const html = renderGuide('fr', built);
    const options = [...html.matchAll(/<option value="([a-z-]+)" data-title-fr="([^"]*)" data-title-en="([^"]*)"/g)];
    expect(options.map((m) => m[1])).toEqual(catalogue.filter((e) => built.includes(e.slug)).map((e) => e.slug));
    const camera = catalogue.find((e) => e.slug === 'camera')!;
    expect(options[0]![2]).toBe(plainText(camera.title.fr));
    expect(options[0]![3]).toBe(plainText(camera.title.en));
    const code = /<textarea[^>]*data-embed-code[^>]*>(.*?)<\/textarea>/s.exec(html)![1]!;
    expect(code.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&')).toBe(embedSnippet('../lessons/camera/?embed=1&lang=fr', plainText(camera.title.fr)));
    expect(renderGuide('fr', [])).not.toContain('data-embed-tool');
  });

  it('a section without its slot, or without its heading, stops the build with the file named', () => {
    const rest = Object.fromEntries(Object.entries(text.en).filter(([slot]) => slot !== 'embed'));
    expect(() => renderGuide('en', all, rest)).toThrow(/text\.en\.md: no slot "embed"/);
    expect(() => renderGuide('en', all, { ...text.en, print: '<p>no heading</p>' })).toThrow(/text\.en\.md#print: .*## heading/);
  });

  it('the home page links to it, in each language', () => {
    for (const lang of LANGS) expect(renderHome(lang, all)).toContain(`<p class="home__guide"><a href="guide/?lang=${lang}">${words[lang].homeLink}</a></p>`);
  });
});

describe('embedSnippet', () => {
  it('an iframe of the address, named by its title, full width, full screen allowed; quotes and ampersands escaped', () => {
    const code = embedSnippet('https://example.edu/t/lessons/camera/?embed=1&lang=en', 'A "quoted" <title>');
    expect(code).toBe(
      '<iframe src="https://example.edu/t/lessons/camera/?embed=1&amp;lang=en" title="A &quot;quoted&quot; &lt;title>" width="100%" height="720" style="border: 0;" allow="fullscreen" loading="lazy"></iframe>',
    );
  });
});
