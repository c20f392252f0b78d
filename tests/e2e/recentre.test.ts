// The view's "recentre" button (src/runtime/viewport-client.ts, issue 18): after the reader has
// turned the view with the mouse, it puts the camera back where the scene placed it, pixel for
// pixel, and changes no parameter; it is named in the page's language, sits inside the view, and
// is not offered where the view cannot draw.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { mainCanvas, sceneReady } from './lesson-contract';
import { pixelDifference } from './pixels';

afterAll(closeBrowser);

const button = (page: Page) => page.locator('#viewport [data-viewport-action="recentre"]');

/** The canvas once it stops changing: two screenshots, two frames apart, alike (an orbit redraws on its own, with no revision to wait for). */
async function still(page: Page): Promise<Buffer> {
  let last = await mainCanvas(page).screenshot();
  for (let k = 0; k < 40; k++) {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const now = await mainCanvas(page).screenshot();
    if ((await pixelDifference(page, last, now)) === 0) return now;
    last = now;
  }
  throw new Error('the view never settled');
}

describe('the view’s recentre button (built site in headless Chromium)', () => {
  for (const slug of ['camera', 'barr']) {
    it(`${slug}: an orbit turns the view, the button brings the starting view back and no parameter moves`, async () => {
      const { page, problems, close } = await open(`/lessons/${slug}/?lang=fr`, { width: 1280, height: 800 });
      await sceneReady(page);
      await expect.poll(() => button(page).isVisible()).toBe(true);
      expect(await button(page).getAttribute('aria-label')).toBe('Recentrer la vue');
      // over the view, inside its box
      const box = (await page.locator('#viewport').boundingBox())!;
      const b = (await button(page).boundingBox())!;
      expect(b.x >= box.x && b.y >= box.y && b.x + b.width <= box.x + box.width && b.y + b.height <= box.y + box.height).toBe(true);
      expect(b.width).toBeGreaterThanOrEqual(44);
      const start = await still(page);
      const query = new URL(page.url()).search;
      const rev = await page.getAttribute('body', 'data-rev');
      // orbit: a drag from an empty corner of the view (no handle there)
      const c = (await mainCanvas(page).boundingBox())!;
      await page.mouse.move(c.x + c.width * 0.15, c.y + c.height * 0.8);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) await page.mouse.move(c.x + c.width * (0.15 + 0.03 * k), c.y + c.height * (0.8 - 0.01 * k));
      await page.mouse.up();
      const turned = await still(page);
      expect(await pixelDifference(page, start, turned)).toBeGreaterThan(0.02);
      await button(page).click();
      const back = await still(page);
      expect(await pixelDifference(page, start, back)).toBeLessThan(0.001);
      expect(new URL(page.url()).search).toBe(query);
      expect(await page.getAttribute('body', 'data-rev')).toBe(rev);
      // named in the page's language
      await page.locator('#lang-switch').click();
      await page.waitForFunction(() => document.documentElement.lang === 'en');
      expect(await button(page).getAttribute('aria-label')).toBe('Recentre the view');
      expect(problems).toEqual([]);
      await close();
    });
  }

  it('is not offered without WebGL', async () => {
    const { page, close } = await open('/lessons/camera/?lang=en', { noWebGL: true });
    await page.locator('.viewport__message').first().waitFor();
    await page.waitForFunction(() => !document.querySelector('#viewport canvas'));
    expect(await button(page).count()).toBe(1);
    expect(await button(page).isVisible()).toBe(false);
    await close();
  });
});
