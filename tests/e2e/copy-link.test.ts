// The lesson header's "copy link" (src/kit/dom/copy-link.ts): it puts the address of the state
// shown on the clipboard, at once (not the address bar's, which the URL writer updates a moment
// later), says so in a polite status, and that address reopens the same state: parameters, step,
// language, panels. Where the clipboard is refused, the link is shown selected in a field to copy
// by hand, Escape closes it, and the page stays axe-clean. (camera; the clipboard granted to the
// test's context, as a browser grants it after a click.)
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { ui } from '../../src/kit/ui';
import { axeViolations, closeBrowser, open, url } from './support';
import { drawn, updated } from './lesson-contract';

afterAll(closeBrowser);

/** The page's state: the step shown, every panel's data-values and every named input's value. */
async function stateOf(page: Page) {
  await updated(page);
  return page.evaluate(() => {
    const panels: Record<string, string> = {};
    for (const t of document.querySelectorAll<HTMLElement>('[data-matrix]')) panels[t.dataset.matrix!] = t.dataset.values ?? '';
    const inputs: Record<string, string> = {};
    for (const e of document.querySelectorAll<HTMLInputElement | HTMLSelectElement>('.controls input[name], .controls select[name]')) {
      const checkable = e instanceof HTMLInputElement && (e.type === 'radio' || e.type === 'checkbox');
      inputs[checkable ? `${e.name}=${e.value}` : e.name] = checkable ? String((e as HTMLInputElement).checked) : e.value;
    }
    return { lang: document.documentElement.lang, step: document.querySelector('[aria-current="step"]')?.getAttribute('data-step'), panels, inputs };
  });
}

describe('copy link (camera)', () => {
  it('copies the address of the state shown, says so, and the address reopens that state', async () => {
    const { page, context, problems, close } = await open('/lessons/camera/?lang=en&rho=8');
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url('/')).origin });
    await page.locator('[data-step="2"]').click();
    await page.locator('.controls input[name="theta"]').fill('75');
    await drawn(page);
    const shown = await stateOf(page);
    expect(shown.step).toBe('2');
    await page.locator('#copy-link').click();
    const status = page.locator('.copy-link__status');
    await expect.poll(() => status.textContent()).toBe(ui.en.linkCopied);
    // a polite live region (not role="status", which is the lesson's own status line)
    expect(await status.getAttribute('aria-live')).toBe('polite');
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    const link = new URL(copied);
    expect(link.origin + link.pathname).toBe(url('/lessons/camera/'));
    expect(Object.fromEntries(link.searchParams)).toMatchObject({ rho: '8', theta: '75', lang: 'en', step: '2' });
    // the address bar comes to the same address once the page is quiet
    await page.waitForFunction((c) => location.href === c, copied);
    expect(await page.locator('.copy-link__manual').isHidden()).toBe(true);
    expect(problems).toEqual([]);
    await close();

    const again = await open(`${link.pathname}${link.search}`);
    await drawn(again.page);
    expect(await stateOf(again.page)).toEqual(shown);
    expect(again.problems).toEqual([]);
    await again.close();
  });

  it('where the clipboard is refused, shows the link selected in a field; Escape closes it and gives the focus back', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&phi=40');
    await page.evaluate(() => Object.defineProperty(navigator.clipboard, 'writeText', { value: () => Promise.reject(new DOMException('refused', 'NotAllowedError')) }));
    await page.locator('#copy-link').click();
    const field = page.locator('#copy-link-field');
    await field.waitFor({ state: 'visible' });
    expect(await page.locator('.copy-link__status').textContent()).toBe(ui.fr.linkCopyFailed);
    const selection = await field.evaluate((e: HTMLInputElement) => ({ focused: document.activeElement === e, start: e.selectionStart, end: e.selectionEnd, value: e.value }));
    expect(selection).toMatchObject({ focused: true, start: 0, end: selection.value.length });
    expect(new URL(selection.value).searchParams.get('phi')).toBe('40');
    expect(new URL(selection.value).searchParams.get('lang')).toBe('fr');
    // the field is labelled, and the page stays clean with it open
    expect(await page.getByLabel(ui.fr.linkField).count()).toBe(1);
    expect(await axeViolations(page)).toEqual([]);
    // keys typed there are the field's, not the lesson's: P does not present
    await page.keyboard.press('p');
    expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
    await page.keyboard.press('Escape');
    expect(await field.isHidden()).toBe(true);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('copy-link');
    expect(await page.locator('.copy-link__status').textContent()).toBe('');
    expect(problems).toEqual([]);
    await close();
  });
});
