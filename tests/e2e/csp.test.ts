// The home, course and guide pages carry the Content-Security-Policy too (every lesson page is checked
// by the shared contract), and nothing on them trips it: support.ts turns every
// securitypolicyviolation into a problem of the page.
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, open } from './support';

afterAll(closeBrowser);

describe('the Content-Security-Policy of the site’s own pages', () => {
  for (const path of ['/', '/course/', '/guide/']) {
    it(`${path}: the policy first in the head, and nothing refused in either language`, async () => {
      const { page, problems, close } = await open(`${path}?lang=fr`);
      const policy = await page.locator('head > meta[http-equiv="Content-Security-Policy"]:first-child').getAttribute('content');
      expect(policy).toMatch(/^default-src 'self'; script-src 'self' 'sha256-[A-Za-z0-9+/=]+'; worker-src 'self'; .*object-src 'none'; base-uri 'none'/);
      await page.evaluate(() => (document.querySelector('.lang-switch') as HTMLElement | null)?.click());
      await page.waitForFunction(() => document.documentElement.lang === 'en');
      expect(problems).toEqual([]);
      await close();
    });
  }
});
