// A lesson's text is data (a JSON file per language, src/kit/build/vite-plugin.ts), not code: the
// page fetches the language it shows, and the other one only when the learner switches. Its
// formulas (formulas.ts?tex, KaTeX's HTML) are a JSON file too, none of it in the scripts.
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, getBrowser, url } from './support';

afterAll(closeBrowser);

describe('lesson text', () => {
  it('camera in French fetches only its French text, as JSON; the switch fetches the English', async () => {
    const context = await (await getBrowser()).newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const fetched: string[] = [];
    const formulas: string[] = [];
    const scripts: Promise<string>[] = [];
    page.on('response', (r) => {
      if (/\/camera-formulas-[\w-]+\.json$/.test(r.url())) formulas.push(r.headers()['content-type']?.split(';')[0] ?? '');
      if (r.request().resourceType() === 'script') scripts.push(r.text().catch(() => ''));
      if (/-text\.(fr|en)-[\w-]+\.json$/.test(r.url())) fetched.push(`${r.url().match(/([a-z-]+-text\.(fr|en))-/)![1]} ${r.headers()['content-type']?.split(';')[0]}`);
    });
    await page.goto(url('/lessons/camera/?lang=fr'));
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached' });
    expect(fetched).toEqual(['camera-text.fr application/json']);
    expect(await page.locator('[data-step-text]').textContent()).toMatch(/repère du monde/);
    // the panels' formulas came as JSON, and are on the page; no script carries KaTeX's markup
    expect(formulas).toEqual(['application/json']);
    await page.locator('.katex').first().waitFor({ state: 'attached' });
    for (const text of await Promise.all(scripts)) expect(/<span class=\\?"katex\\?">/.test(text)).toBe(false);
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    expect(fetched).toEqual(['camera-text.fr application/json', 'camera-text.en application/json']);
    expect(await page.locator('[data-step-text]').textContent()).toMatch(/world frame/);
    await context.close();
  });
});
