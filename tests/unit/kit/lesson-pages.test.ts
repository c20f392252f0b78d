// The lessons' pages generated from their entries (src/kit/build/lesson-pages.ts): every lesson
// folder is found and listed, and its page has the right <html lang>, <title> and description in
// each language once its inline boot script has run (run here against a minimal document).
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { runInNewContext } from 'node:vm';
import { afterAll, describe, expect, it } from 'vitest';
import { catalogue, catalogueEntry, type CatalogueEntry } from '../../../src/kit/catalogue';
import { discoverLessons, lessonHead, lessonInputs, lessonPageHtml, plainText } from '../../../src/kit/build/lesson-pages';
import { languages, type Lang } from '../../../src/kit/i18n';
import { ui } from '../../../src/kit/ui';
import { lessonTitle } from '../../../src/kit/dom/lesson-title';

const lessonsDir = resolve(import.meta.dirname, '../../../lessons');
const slugs = discoverLessons(lessonsDir, []);

/** The head as the browser has it once the page's inline scripts ran, for a visitor who chose `query`, `stored` or `browser`. */
function headAfterBoot(html: string, visitor: { query?: string; stored?: string | null; browser?: string[] }) {
  const head = {
    lang: /<html lang="([^"]*)"/.exec(html)![1]!,
    dataLang: null as string | null,
    scriptRemoved: false,
    title: decode(/<title>([^<]*)<\/title>/.exec(html)![1]!),
    description: decode(/<meta name="description" content="([^"]*)"/.exec(html)![1]!),
  };
  const meta = { setAttribute: (name: string, value: string) => { if (name === 'content') head.description = value; } };
  const document = {
    documentElement: {
      set lang(l: string) { head.lang = l; },
      setAttribute: (name: string, value: string) => { if (name === 'data-lang') head.dataLang = value; },
    },
    set title(t: string) { head.title = t; },
    querySelector: (selector: string) => (selector === 'meta[name="description"]' ? meta : null),
    currentScript: { remove: () => { head.scriptRemoved = true; } },
  };
  const scripts = [...html.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]!);
  expect(scripts).toHaveLength(1);
  runInNewContext(scripts[0]!, {
    document,
    location: { search: visitor.query ?? '' },
    localStorage: { getItem: () => visitor.stored ?? null },
    navigator: { languages: visitor.browser ?? [], language: '' },
    URLSearchParams,
  });
  return head;
}

function decode(s: string): string {
  return s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
}

describe('discoverLessons', () => {
  const dir = mkdtempSync(join(tmpdir(), 'lessons-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const folder = (name: string, files: string[]) => {
    mkdirSync(join(dir, name));
    for (const f of files) writeFileSync(join(dir, name, f), '');
  };
  folder('b-lesson', ['lesson.ts', 'main.ts']);
  folder('a-lesson', ['lesson.ts', 'main.ts', 'scene.ts']);
  folder('no-page', ['lesson.ts']);
  folder('no-lesson', ['main.ts']);
  writeFileSync(join(dir, 'lesson.ts'), '');

  it('finds the folders with a lesson.ts and a main.ts, sorted', () => {
    expect(discoverLessons(dir, [])).toEqual(['a-lesson', 'b-lesson']);
  });
  it('keeps only the slugs asked for (LESSONS=a,b)', () => {
    expect(discoverLessons(dir, ['b-lesson', 'no-page'])).toEqual(['b-lesson']);
    const saved = process.env.LESSONS;
    process.env.LESSONS = ' b-lesson ,';
    try {
      expect(discoverLessons(dir)).toEqual(['b-lesson']);
    } finally {
      if (saved === undefined) delete process.env.LESSONS;
      else process.env.LESSONS = saved;
    }
  });
  it('gives nothing for a missing folder', () => expect(discoverLessons(join(dir, 'none'), [])).toEqual([]));
  it('names each page as an input at lessons/<slug>/index.html', () => {
    expect(lessonInputs('/site', ['camera'])).toEqual({ 'lessons/camera': resolve('/site', 'lessons', 'camera', 'index.html') });
  });
});

describe('the catalogue is the one source of every lesson page', () => {
  it('finds the lessons, each listed in the catalogue once', () => {
    expect(slugs.length).toBeGreaterThan(0);
    const listed = catalogue.map((e) => e.slug);
    expect(new Set(listed).size).toBe(listed.length);
    for (const slug of slugs) expect(listed).toContain(slug);
    expect(() => catalogueEntry('no-such-lesson')).toThrow(/^lessons\/no-such-lesson\/entry\.ts: missing/);
  });

  for (const slug of slugs) {
    const entry = catalogueEntry(slug);
    const html = lessonPageHtml(entry);

    it(`${slug}: is served with the French head, the noscript sentence and its main.ts`, () => {
      expect(html).toMatch(/^<!doctype html>\n<html lang="fr">/);
      expect(html).toContain(`<title>${entry.title.fr} — ${ui.fr.siteTitle}</title>`);
      expect(html).toContain(`<meta name="description" content="${plainText(entry.summary.fr)}" />`);
      expect(html).not.toMatch(/content="[^"]*<sub>/);
      expect(html).toContain('<noscript>Cette leçon a besoin de JavaScript.');
      expect(html).toContain('<script type="module" src="./main.ts"></script>');
      // the boot script comes after the elements it changes
      expect(html.indexOf('<script>')).toBeGreaterThan(html.indexOf('<title>'));
      expect(html.indexOf('<script>')).toBeGreaterThan(html.indexOf('name="description"'));
    });

    for (const lang of languages) {
      it(`${slug}: in ${lang}, <html lang>, <title> and description are that language's`, () => {
        const expected = { lang, dataLang: lang, scriptRemoved: true, title: `${entry.title[lang]} — ${ui[lang].siteTitle}`, description: plainText(entry.summary[lang]) };
        expect(lessonHead(entry, lang)).toEqual({ title: expected.title, description: expected.description });
        expect(headAfterBoot(html, { query: `?lang=${lang}` })).toEqual(expected);
        expect(headAfterBoot(html, { stored: lang, browser: ['de-DE'] })).toEqual(expected);
        expect(headAfterBoot(html, { browser: [lang === 'fr' ? 'fr-CA' : 'en-GB'] })).toEqual(expected);
      });
    }

    it(`${slug}: states its title in each language for the page's script (dom/lesson-title.ts), as the catalogue writes it`, () => {
      // a document that answers the meta selectors from the generated HTML, decoded as a parser would
      const doc = {
        querySelector(selector: string) {
          const m = /^meta\[name="([^"]+)"\]\[lang="([^"]+)"\]$/.exec(selector);
          const found = m && new RegExp(`<meta name="${m[1]}" lang="${m[2]}" content="([^"]*)" />`).exec(html);
          return found ? { content: decode(found[1]!) } : null;
        },
      } as unknown as Document;
      for (const lang of languages) expect(lessonTitle(lang, doc)).toBe(entry.title[lang]);
      expect(() => lessonTitle('en', { querySelector: () => null } as unknown as Document)).toThrow(/lesson-title/);
    });

    it(`${slug}: shows French to a visitor with no known language, and ?lang= wins over the rest`, () => {
      expect(headAfterBoot(html, { browser: ['de-DE'] }).lang).toBe('fr');
      expect(headAfterBoot(html, { query: '?lang=en', stored: 'fr', browser: ['fr'] }).title).toBe(lessonHead(entry, 'en').title);
    });
  }
});

describe('lessonPageHtml escapes what the catalogue says', () => {
  const text = (fr: string, en: string): Record<Lang, string> => ({ fr, en });
  const entry: CatalogueEntry = {
    slug: 'odd',
    part: 'camera',
    slides: [],
    title: text('A & B <i>', '</script><script>alert(1)</script>'),
    summary: text('« "quoted" »', 'x < y'),
  };
  const html = lessonPageHtml(entry);
  it('in the HTML head and inside the boot script', () => {
    expect(html).toContain('<title>A &amp; B &lt;i&gt; — Transformations 3D</title>');
    expect(html).toContain('content="« &quot;quoted&quot; »"');
    expect(html.match(/<\/script>/g)).toHaveLength(2); // the boot script's own end and the module script's
    expect(headAfterBoot(html, { query: '?lang=en' })).toMatchObject({ title: '</script><script>alert(1)</script> — 3D Transformations', description: 'x < y' });
    expect(headAfterBoot(html, { query: '?lang=fr' })).toMatchObject({ title: 'A & B <i> — Transformations 3D', description: '« "quoted" »' });
  });
});
