// The instructors' guide (guide/index.html, rendered at build time by src/guide/render.ts): its
// sections in French and English, linked from the home page, its language switch, the embedding
// tool (the iframe code of a built lesson with this site's real address, copied to the clipboard,
// or selected by hand where the browser refuses); no console problem, no axe-core violation, no
// sideways scroll on a phone, readable on a projector.
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { catalogue } from '../../src/kit/catalogue';
import { plainText } from '../../src/kit/build/lesson-pages';
import { SECTIONS, guideHeads, words } from '../../src/guide/content';
import { embedSnippet } from '../../src/guide/snippet';
import { axeViolations, closeBrowser, open, reviewSizes, screenshot, screenshotDir, url } from './support';

afterAll(closeBrowser);

const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(process.cwd(), 'dist');
const built = readdirSync(resolve(dist, 'lessons')).filter((d) => existsSync(resolve(dist, 'lessons', d, 'index.html')));
const lessons = catalogue.filter((e) => built.includes(e.slug));

describe('instructors’ guide (built site in headless Chromium)', () => {
  it('shows its sections in French, each reachable from its table of contents', async () => {
    const { page, problems, close } = await open('/guide/?lang=fr');
    expect(await page.getAttribute('html', 'lang')).toBe('fr');
    expect(await page.title()).toBe(guideHeads.fr.title);
    expect(await page.locator('h1:visible').textContent()).toBe(words.fr.heading);
    const sections = await page.locator('[data-lang-block="fr"] .guide-section').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.section));
    expect(sections).toEqual([...SECTIONS]);
    // each entry of the contents leads to its section, whose heading names it
    const entries = page.locator('[data-lang-block="fr"] .guide__contents a');
    expect(await entries.count()).toBe(SECTIONS.length);
    for (let k = 0; k < SECTIONS.length; k++) {
      const entry = entries.nth(k);
      const name = await entry.textContent();
      await entry.click();
      await page.waitForURL(new RegExp(`#guide-${SECTIONS[k]}-fr$`));
      const heading = page.locator(`#guide-${SECTIONS[k]}-fr h2`);
      expect(await heading.textContent()).toBe(name);
      expect(await heading.isVisible()).toBe(true);
    }
    expect(problems).toEqual([]);
    await close();
  });

  it('is linked from the home page in both languages, and switches language with its button', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    await page.locator('[data-lang-block="fr"] .home__guide a').click();
    await page.waitForURL(/\/guide\/\?lang=fr$/);
    expect(await page.locator('h1:visible').textContent()).toBe(words.fr.heading);
    await page.getByRole('button', { name: 'English' }).click();
    expect(await page.getAttribute('html', 'lang')).toBe('en');
    expect(await page.title()).toBe(guideHeads.en.title);
    expect(await page.locator('h1:visible').textContent()).toBe(words.en.heading);
    expect(new URL(page.url()).searchParams.get('lang')).toBe('en');
    expect(await page.locator('[data-lang-block="fr"]').isVisible()).toBe(false);
    await page.locator('[data-lang-block="en"] .guide__back a').click();
    await page.waitForURL(/\/\?lang=en$/);
    await page.locator('[data-lang-block="en"] .home__guide a').click();
    await page.waitForURL(/\/guide\/\?lang=en$/);
    expect(problems).toEqual([]);
    await close();
  });

  it('its embedding tool gives the iframe of the chosen lesson and language at this site’s address, and copies it', async () => {
    expect(lessons.length, 'a built lesson').toBeGreaterThan(0);
    const { page, context, problems, close } = await open('/guide/?lang=en');
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url('/')).origin });
    const tool = page.locator('[data-lang-block="en"] [data-embed-tool]');
    const code = tool.locator('[data-embed-code]');
    const first = lessons[0]!;
    expect(await code.inputValue()).toBe(embedSnippet(url(`/lessons/${first.slug}/?embed=1&lang=en`), plainText(first.title.en)));
    const last = lessons[lessons.length - 1]!;
    await tool.locator('[data-embed-lesson]').selectOption(last.slug);
    await tool.locator('[data-embed-lang]').selectOption('fr');
    const expected = embedSnippet(url(`/lessons/${last.slug}/?embed=1&lang=fr`), plainText(last.title.fr));
    expect(await code.inputValue()).toBe(expected);
    // the tool's link opens the lesson as the frame will show it
    expect(await tool.locator('[data-embed-open]').getAttribute('href')).toBe(`../lessons/${last.slug}/?embed=1&lang=fr`);
    expect((await page.request.get(url(`/lessons/${last.slug}/?embed=1&lang=fr`))).status()).toBe(200);
    await tool.locator('[data-embed-copy]').click();
    await expect.poll(() => tool.locator('[data-embed-status]').textContent()).toBe(words.en.copied);
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(expected);
    expect(problems).toEqual([]);
    await close();
  });

  it('where the clipboard is refused, the code is selected to copy by hand', async () => {
    const { page, problems, close } = await open('/guide/?lang=fr');
    await page.evaluate(() => Object.defineProperty(navigator.clipboard, 'writeText', { value: () => Promise.reject(new DOMException('refused', 'NotAllowedError')) }));
    const tool = page.locator('[data-lang-block="fr"] [data-embed-tool]');
    await tool.locator('[data-embed-copy]').click();
    await expect.poll(() => tool.locator('[data-embed-status]').textContent()).toBe(words.fr.copyFailed);
    const selection = await tool.locator('[data-embed-code]').evaluate((e: HTMLTextAreaElement) => ({
      focused: document.activeElement === e, start: e.selectionStart, end: e.selectionEnd, length: e.value.length,
    }));
    expect(selection).toEqual({ focused: true, start: 0, end: selection.length, length: selection.length });
    expect(selection.length).toBeGreaterThan(0);
    expect(problems).toEqual([]);
    await close();
  });

  it('has no axe-core violation, in both languages', async () => {
    for (const lang of ['fr', 'en']) {
      const { page, close } = await open(`/guide/?lang=${lang}`);
      expect(await axeViolations(page), lang).toEqual([]);
      await close();
    }
  });

  it('does not scroll sideways on a phone, and keeps its text readable; writes review screenshots', async () => {
    for (const size of [...reviewSizes, { name: 'laptop', width: 1280, height: 720 }]) {
      for (const lang of ['fr', 'en']) {
        const { page, problems, close } = await open(`/guide/?lang=${lang}`, size);
        const fit = await page.evaluate(() => {
          const shown = [...document.querySelectorAll<HTMLElement>('main p, main li, main h2, main h3, main a, main label')].filter((e) => e.offsetParent !== null);
          const wide = [...document.querySelectorAll<HTMLElement>('main *')].filter((e) => e.offsetParent !== null && e.getBoundingClientRect().right > document.documentElement.clientWidth + 0.5);
          return {
            scrollWidth: document.documentElement.scrollWidth,
            smallest: Math.min(...shown.map((e) => parseFloat(getComputedStyle(e).fontSize))),
            wide: wide.map((e) => `${e.tagName.toLowerCase()}.${e.className}`),
          };
        });
        expect(fit.scrollWidth, `${lang} ${size.name}: page width`).toBeLessThanOrEqual(size.width);
        expect(fit.wide, `${lang} ${size.name}: boxes past the right edge`).toEqual([]);
        expect(fit.smallest, `${lang} ${size.name}: smallest text`).toBeGreaterThanOrEqual(16);
        await screenshot(page, `guide-${lang}-${size.name}`);
        await page.screenshot({ path: resolve(screenshotDir, `guide-${lang}-${size.name}-full.png`), fullPage: true });
        expect(problems).toEqual([]);
        await close();
      }
    }
  });
});
