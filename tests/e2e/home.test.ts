import { afterAll, describe, expect, it } from 'vitest';
import { catalogue, partHeading } from '../../src/kit/catalogue';
import { axeViolations, closeBrowser, open, reviewSizes, screenshot } from './support';

afterAll(closeBrowser);

describe('home page (built site in headless Chromium)', () => {
  it('lists every lesson of the catalogue (its lesson folders), part by part in the slides’ order, with no console error or warning', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    const slugs = await page.locator('[data-lang-block="fr"] .lesson-card').evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.slug));
    expect(slugs).toEqual(catalogue.map((e) => e.slug));
    const titles = await page.locator('[data-lang-block="fr"] .lesson-card__title').allTextContents();
    expect(titles.map((t) => t.replace(/^\d+\s*/, ''))).toEqual(catalogue.map((e) => e.title.fr));
    // one heading a part that has lessons, in the slides' order (the last, the synthesis)
    const headings = await page.locator('[data-lang-block="fr"] .lesson-part__title').allTextContents();
    expect(headings).toEqual([...new Set(catalogue.map((e) => e.part))].map((p) => partHeading(p, 'fr')));
    expect(await page.getAttribute('html', 'lang')).toBe('fr');
    expect(await page.locator('[data-lang-block="en"]').isVisible()).toBe(false);
    expect(problems).toEqual([]);
    await close();
  });

  it('switches language with its button, keeping the choice in the URL', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    await page.getByRole('button', { name: 'English' }).click();
    expect(await page.getAttribute('html', 'lang')).toBe('en');
    const titles = await page.locator('[data-lang-block="en"] .lesson-card__title').allTextContents();
    expect(titles.map((t) => t.replace(/^\d+\s*/, ''))).toEqual(catalogue.map((e) => e.title.en));
    expect(await page.locator('[data-lang-block="fr"]').isVisible()).toBe(false);
    expect(await page.locator('h1:visible').textContent()).toBe('3D Transformations');
    expect(new URL(page.url()).searchParams.get('lang')).toBe('en');
    await page.getByRole('button', { name: 'Français' }).click();
    expect(await page.getAttribute('html', 'lang')).toBe('fr');
    expect(problems).toEqual([]);
    await close();
  });

  it('opens in English from ?lang=en and links every built lesson with the language', async () => {
    const { page, close } = await open('/?lang=en');
    expect(await page.locator('h1:visible').textContent()).toBe('3D Transformations');
    const hrefs = await page.locator('[data-lang-block="en"] a.lesson-card__link').evaluateAll((els) => els.map((e) => e.getAttribute('href')));
    for (const href of hrefs) expect(href).toMatch(/^lessons\/[a-z-]+\/\?lang=en$/);
    await close();
  });

  it('shows the browser’s language before any script runs, and French without scripts', async () => {
    const { page, close } = await open('/');
    expect(await page.getAttribute('html', 'lang')).toBe('en'); // the test browser is en-US
    const shifts = await page.evaluate(
      () =>
        new Promise<number>((done) => {
          let total = 0;
          new PerformanceObserver((list) => {
            for (const e of list.getEntries()) total += (e as unknown as { value: number }).value;
          }).observe({ type: 'layout-shift', buffered: true });
          setTimeout(() => done(total), 500);
        }),
    );
    expect(shifts, 'cumulative layout shift').toBeLessThan(0.01);
    await close();
    const noScript = await (await import('./support')).getBrowser();
    const context = await noScript.newContext({ javaScriptEnabled: false });
    const bare = await context.newPage();
    await bare.goto(new URL('?lang=en', (await import('vitest')).inject('baseURL')).href);
    expect(await bare.locator('h1:visible').textContent()).toBe('Transformations 3D');
    expect(await bare.locator('[data-lang-block="fr"] .lesson-card').count()).toBe(catalogue.length);
    await context.close();
  });

  it('has no axe-core violation, in both languages', async () => {
    for (const lang of ['fr', 'en']) {
      const { page, close } = await open(`/?lang=${lang}`);
      expect(await axeViolations(page)).toEqual([]);
      await close();
    }
  });

  it('writes review screenshots at phone and projector sizes in both languages', async () => {
    for (const size of reviewSizes) {
      for (const lang of ['fr', 'en']) {
        const { page, close } = await open(`/?lang=${lang}`, size);
        await screenshot(page, `home-${lang}-${size.name}`);
        await close();
      }
    }
  });
});
