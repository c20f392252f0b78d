// Undo and the browser's history on a lesson page (src/kit/dom/history.ts, wired in
// src/kit/page/page-store.ts): Ctrl+Z and Ctrl+Shift+Z / Ctrl+Y undo and redo parameter changes — a slider
// moved several times in a row is one change —, the browser's Back and Forward walk through the
// same settled states, Ctrl+Z in a number field is the field's own, and undo never leaves the page.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { updated } from './lesson-contract';

afterAll(closeBrowser);

/** theta and phi as the page's URL holds them (the URL writer is debounced: wait for it). */
const inUrl = (page: Page) => {
  const q = new URL(page.url()).searchParams;
  return { theta: q.get('theta'), phi: q.get('phi') };
};
const fields = async (page: Page) => ({ theta: await page.inputValue('input[type="range"][name="theta"]'), phi: await page.inputValue('input[type="range"][name="phi"]') });

/** Both the sliders and, once written, the URL show this state. */
async function shows(page: Page, theta: string, phi: string) {
  await updated(page);
  await expect.poll(() => fields(page)).toEqual({ theta, phi });
  await expect.poll(() => inUrl(page)).toEqual({ theta, phi });
}

/** Press a key with nothing focused (Ctrl+Z in a field is the field's own). */
async function pageKey(page: Page, key: string) {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press(key);
}

/** Move a slider by `n` key presses in a row (one change), then let the change settle. */
async function slide(page: Page, name: string, key: 'ArrowRight' | 'ArrowLeft', n: number) {
  const range = page.locator(`input[type="range"][name="${name}"]`);
  await range.focus();
  for (let k = 0; k < n; k++) await range.press(key);
  await updated(page);
  // a pause longer than the history's coalescing window (500 ms): the next change is a new entry
  await page.waitForTimeout(700);
}

describe('undo, redo and the browser’s history (built site in headless Chromium)', () => {
  it('Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y undo and redo settled changes, a slider’s run of key presses as one', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&rho=8&theta=30&phi=60');
    await shows(page, '30', '60');
    await slide(page, 'theta', 'ArrowRight', 5);
    await shows(page, '35', '60');
    await slide(page, 'phi', 'ArrowLeft', 3);
    await shows(page, '35', '57');
    await pageKey(page, 'Control+z');
    await shows(page, '35', '60');
    await pageKey(page, 'Control+z');
    await shows(page, '30', '60');
    // nothing left to undo: the page stays
    await pageKey(page, 'Control+z');
    await pageKey(page, 'Control+z');
    await shows(page, '30', '60');
    expect(new URL(page.url()).pathname).toBe('/lessons/camera/');
    await pageKey(page, 'Control+Shift+z');
    await shows(page, '35', '60');
    await pageKey(page, 'Control+y');
    await shows(page, '35', '57');
    // a new change after an undo: redo has nothing left
    await pageKey(page, 'Control+z');
    await shows(page, '35', '60');
    await slide(page, 'theta', 'ArrowLeft', 2);
    await shows(page, '33', '60');
    await pageKey(page, 'Control+y');
    await shows(page, '33', '60');
    expect(problems).toEqual([]);
    await close();
  });

  it('the browser’s Back and Forward walk through the same states', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en&rho=8&theta=30&phi=60');
    await slide(page, 'theta', 'ArrowRight', 4);
    await slide(page, 'phi', 'ArrowRight', 2);
    await shows(page, '34', '62');
    await page.goBack();
    await shows(page, '34', '60');
    await page.goBack();
    await shows(page, '30', '60');
    await page.goForward();
    await shows(page, '34', '60');
    // Ctrl+Y is Forward
    await pageKey(page, 'Control+y');
    await shows(page, '34', '62');
    expect(problems).toEqual([]);
    await close();
  });

  it('in a number field Ctrl+Z is the field’s own: the page’s history does not move', async () => {
    const { page, close } = await open('/lessons/camera/?lang=fr&rho=8&theta=30&phi=60');
    await slide(page, 'phi', 'ArrowRight', 2);
    await shows(page, '30', '62');
    const field = page.locator('input[data-param-number="theta"]');
    await field.fill('45');
    await field.press('Enter');
    await updated(page);
    // the page's entry (its number in history.state): Ctrl+Z on the page would go back one
    const entry = () => page.evaluate(() => (history.state as { lessonHistory?: { index: number } } | null)?.lessonHistory?.index ?? null);
    await expect.poll(entry).toBe(2);
    await field.focus();
    await page.keyboard.press('Control+z');
    await updated(page);
    await page.waitForTimeout(300);
    expect(await entry()).toBeGreaterThanOrEqual(2);
    expect((await fields(page)).phi).toBe('62');
    await close();
  });
});
