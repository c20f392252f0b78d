// A lesson's text is data (a JSON file per language, src/kit/build/vite-plugin.ts), not code: the
// page fetches the language it shows, and the other one only when the learner switches.
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, getBrowser, url } from './support';

afterAll(closeBrowser);

describe('lesson text', () => {
  it('camera in French fetches only its French text, as JSON; the switch fetches the English', async () => {
    const context = await (await getBrowser()).newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const fetched: string[] = [];
    page.on('response', (r) => {
      if (/-text\.(fr|en)-[\w-]+\.json$/.test(r.url())) fetched.push(`${r.url().match(/([a-z-]+-text\.(fr|en))-/)![1]} ${r.headers()['content-type']?.split(';')[0]}`);
    });
    await page.goto(url('/lessons/camera/?lang=fr'));
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached' });
    expect(fetched).toEqual(['camera-text.fr application/json']);
    expect(await page.locator('[data-step-text]').textContent()).toMatch(/repère du monde/);
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    expect(fetched).toEqual(['camera-text.fr application/json', 'camera-text.en application/json']);
    expect(await page.locator('[data-step-text]').textContent()).toMatch(/world frame/);
    await context.close();
  });
});
