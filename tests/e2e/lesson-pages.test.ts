// Every generated lesson page (src/kit/build/lesson-pages.ts) has the right <html lang>, <title>
// and description in each language before its scripts run (the inline boot script alone, the
// module scripts blocked), and the page the kit then builds keeps them.
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { plainText } from '../../src/kit/build/lesson-pages';
import { catalogueEntry } from '../../src/kit/catalogue';
import { type Lang } from '../../src/kit/i18n';
import { ui } from '../../src/kit/ui';
import { closeBrowser, getBrowser, open, url } from './support';

const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(process.cwd(), 'dist');
const built = readdirSync(resolve(dist, 'lessons')).filter((d) => existsSync(resolve(dist, 'lessons', d, 'index.html'))).sort();

const expected = (slug: string, lang: Lang) => {
  const entry = catalogueEntry(slug);
  return { lang, title: `${entry.title[lang]} — ${ui[lang].siteTitle}`, description: plainText(entry.summary[lang]) };
};

/** Pages whose module scripts and stylesheets are blocked, one per browser language: only a page's inline script runs. */
const blocked = new Map<string, Page>();
afterAll(async () => {
  for (const page of blocked.values()) await page.context().close();
  await closeBrowser();
});

/** The page's head with only its inline script run, for a browser in `locale`. */
async function headBeforeScripts(path: string, locale: string) {
  let page = blocked.get(locale);
  if (!page) {
    const context = await (await getBrowser()).newContext({ locale });
    await context.route('**/assets/**', (route) => route.abort());
    page = await context.newPage();
    blocked.set(locale, page);
  }
  await page.goto(url(path), { waitUntil: 'domcontentloaded' });
  const head = await page.evaluate(() => ({
    lang: document.documentElement.lang,
    title: document.title,
    description: document.querySelector('meta[name="description"]')?.getAttribute('content') ?? null,
  }));
  expect(await page.locator('[data-matrix]').count(), 'the kit did not run').toBe(0);
  return head;
}

describe('generated lesson pages, in each language', () => {
  it('the build has every lesson of the catalogue that has a folder', () => {
    expect(built.length).toBeGreaterThan(0);
    for (const slug of built) expect(() => catalogueEntry(slug)).not.toThrow();
  });

  for (const slug of built) {
    it(`${slug}: the head is French or English before any module script, by ?lang= and by the browser's language`, async () => {
      expect(await headBeforeScripts(`/lessons/${slug}/?lang=fr`, 'en-US')).toEqual(expected(slug, 'fr'));
      expect(await headBeforeScripts(`/lessons/${slug}/?lang=en`, 'fr-FR')).toEqual(expected(slug, 'en'));
      expect(await headBeforeScripts(`/lessons/${slug}/`, 'en-GB')).toEqual(expected(slug, 'en'));
      expect(await headBeforeScripts(`/lessons/${slug}/`, 'fr-FR')).toEqual(expected(slug, 'fr'));
    });
  }

  it('the kit keeps the same head once the lesson is built, and switches it with the language', async () => {
    const slug = built.includes('camera') ? 'camera' : built[0]!;
    const { page, problems, close } = await open(`/lessons/${slug}/?lang=en`);
    const head = () => page.evaluate(() => ({ lang: document.documentElement.lang, title: document.title }));
    expect(await head()).toEqual({ lang: 'en', title: expected(slug, 'en').title });
    expect(await page.locator('h1').first().textContent()).toBe(catalogueEntry(slug).title.en);
    await page.getByRole('button', { name: 'Français' }).click();
    await expect.poll(head).toEqual({ lang: 'fr', title: expected(slug, 'fr').title });
    expect(problems).toEqual([]);
    await close();
  });
});
