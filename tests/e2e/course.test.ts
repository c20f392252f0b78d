// The course page (course/index.html, rendered at build time by src/course/render.ts): the
// conclusion's three parts with their lessons taken from the catalogue, the bibliography and the
// slides' addresses, in French and English, linked from the home page; no console problem, no
// axe-core violation, no sideways scroll on a phone, readable on a projector.
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { catalogue } from '../../src/kit/catalogue';
import { addresses, articles, books, conclusion, courseHeads } from '../../src/course/content';
import { axeViolations, closeBrowser, open, reviewSizes, screenshot, screenshotDir } from './support';

afterAll(closeBrowser);

const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(process.cwd(), 'dist');
const built = readdirSync(resolve(dist, 'lessons')).filter((d) => existsSync(resolve(dist, 'lessons', d, 'index.html')));

/** The slugs a part lists, and for each whether it is a link, in the shown language's block. */
async function partLessons(page: Page, lang: string, part: string) {
  return page.locator(`[data-lang-block="${lang}"] [data-part="${part}"] .course-lessons .course-lesson`).evaluateAll((els) =>
    els.map((e) => ({ slug: (e as HTMLElement).dataset.slug, href: e.getAttribute('href') })),
  );
}

describe('course page (built site in headless Chromium)', () => {
  it('shows the conclusion’s three parts, each listing its catalogue lessons, linked when built', async () => {
    const { page, problems, close } = await open('/course/?lang=fr');
    expect(await page.getAttribute('html', 'lang')).toBe('fr');
    expect(await page.title()).toBe(courseHeads.fr.title);
    expect(await page.locator('h1:visible').textContent()).toBe('Le cours en entier');
    const parts = await page.locator('[data-lang-block="fr"] .course-part').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.part));
    expect(parts).toEqual(['matrices', 'quaternions', 'deformations']);
    // every catalogue lesson is in exactly one part, each part's in the catalogue's order (a part of
    // the conclusion may sum up catalogue parts that are not neighbours: 'matrices' ends with 'synthesis')
    const all: string[] = [];
    for (const p of conclusion) {
      const lessons = await partLessons(page, 'fr', p.id);
      expect(lessons.map((l) => l.slug)).toEqual(catalogue.filter((e) => p.parts.includes(e.part)).map((e) => e.slug));
      for (const l of lessons) expect(l.href).toBe(built.includes(l.slug!) ? `../lessons/${l.slug}/?lang=fr` : null);
      all.push(...lessons.map((l) => l.slug!));
    }
    expect([...all].sort()).toEqual(catalogue.map((e) => e.slug).sort());
    // the synthesis closes the first part, after the projection's lessons
    const synthesis = catalogue.filter((e) => e.part === 'synthesis').map((e) => e.slug);
    const matrices = await partLessons(page, 'fr', 'matrices');
    expect(synthesis.length, 'a lesson of the synthesis').toBeGreaterThan(0);
    expect(matrices.slice(-synthesis.length).map((l) => l.slug)).toEqual(synthesis);
    // the conclusion's points name their lessons: FFD and EFFD under the deformations
    const deformationPoints = await page.locator('[data-lang-block="fr"] [data-part="deformations"] .course-points [data-slug]').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.slug));
    expect(deformationPoints).toEqual(['barr', 'ffd', 'effd', 'barr'].filter((s) => catalogue.some((e) => e.slug === s)));
    expect(problems).toEqual([]);
    await close();
  });

  it('every lesson link opens its lesson', async () => {
    const { page, close } = await open('/course/?lang=en');
    const hrefs = await page.locator('[data-lang-block="en"] a.course-lesson').evaluateAll((els) => [...new Set(els.map((e) => (e as HTMLAnchorElement).href))]);
    expect(hrefs.length).toBe(new Set(built).size);
    for (const href of hrefs) expect((await page.request.get(href)).status(), href).toBe(200);
    await close();
  });

  it('has the bibliography and the slides’ addresses', async () => {
    const { page, close } = await open('/course/?lang=fr');
    const refs = await page.locator('[data-lang-block="fr"] .course-ref cite').allTextContents();
    for (const r of [...books, ...articles]) expect(refs).toContain(`«\u202f${r.title}\u202f»`);
    const links = await page.locator('[data-lang-block="fr"] .course-address a').evaluateAll((els) => els.map((e) => e.getAttribute('href')));
    expect(links).toEqual(addresses.map((a) => a.href));
    await close();
  });

  it('switches language with its button, and is linked from the home page in both languages', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    await page.locator('[data-lang-block="fr"] .home__course a').click();
    await page.waitForURL(/\/course\/\?lang=fr$/);
    expect(await page.locator('h1:visible').textContent()).toBe('Le cours en entier');
    await page.getByRole('button', { name: 'English' }).click();
    expect(await page.getAttribute('html', 'lang')).toBe('en');
    expect(await page.title()).toBe(courseHeads.en.title);
    expect(await page.locator('h1:visible').textContent()).toBe('The course as a whole');
    expect(new URL(page.url()).searchParams.get('lang')).toBe('en');
    expect(await page.locator('[data-lang-block="fr"]').isVisible()).toBe(false);
    await page.locator('[data-lang-block="en"] .course__back a').click();
    await page.waitForURL(/\/\?lang=en$/);
    await page.locator('[data-lang-block="en"] .home__course a').click();
    await page.waitForURL(/\/course\/\?lang=en$/);
    expect(problems).toEqual([]);
    await close();
  });

  it('has no axe-core violation, in both languages', async () => {
    for (const lang of ['fr', 'en']) {
      const { page, close } = await open(`/course/?lang=${lang}`);
      expect(await axeViolations(page), lang).toEqual([]);
      await close();
    }
  });

  it('does not scroll sideways on a phone, and keeps its text readable on a projector; writes review screenshots', async () => {
    for (const size of reviewSizes) {
      for (const lang of ['fr', 'en']) {
        const { page, problems, close } = await open(`/course/?lang=${lang}`, size);
        const fit = await page.evaluate(() => {
          const shown = [...document.querySelectorAll<HTMLElement>('main p, main li, main h2, main h3, main a')].filter((e) => e.offsetParent !== null);
          return {
            scrollWidth: document.documentElement.scrollWidth,
            smallest: Math.min(...shown.map((e) => parseFloat(getComputedStyle(e).fontSize))),
            // the shown language's main column (the other language's is display: none, width 0)
            mainWidth: Math.max(...[...document.querySelectorAll('main')].map((m) => m.getBoundingClientRect().width)),
          };
        });
        expect(fit.scrollWidth, `${lang} ${size.name}: page width`).toBeLessThanOrEqual(size.width);
        expect(fit.smallest, `${lang} ${size.name}: smallest text`).toBeGreaterThanOrEqual(16);
        expect(fit.mainWidth).toBeGreaterThan(0);
        if (size.name === 'projector') expect(fit.mainWidth, 'line length on a projector').toBeLessThanOrEqual(1500);
        await screenshot(page, `course-${lang}-${size.name}`);
        await page.screenshot({ path: resolve(screenshotDir, `course-${lang}-${size.name}-full.png`), fullPage: true });
        expect(problems).toEqual([]);
        await close();
      }
    }
  });
});
