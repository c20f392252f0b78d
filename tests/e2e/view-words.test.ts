// The 3D view in words (src/kit/view-words.ts, DESIGN.md "What every page exposes") on the built
// site: the canvas's accessible description, as Chromium's accessibility tree computes it, is the
// text of the element its aria-describedby names, and that text is what the lesson's describeView
// says of the model (computed here from the lesson's own model.ts); nothing is said at load or on a
// language switch; a slider moved ten times within a second writes the polite live region at most
// twice, the last time with the final state. (axe-core on every lesson: lessons-contract.test.ts.)
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { mainCanvas, sceneReady, updated } from './lesson-contract';
import { viewText } from '../../src/kit/view-words';
import { compute as cameraModel } from '../../lessons/camera/model';
import { describeView as cameraWords } from '../../lessons/camera/view-words';
import { compute as effdModel, DEFAULTS as effdDefaults } from '../../lessons/effd/model';
import { describeView as effdWords } from '../../lessons/effd/view-words';

afterAll(closeBrowser);

/** The canvas's accessible description, as the browser's accessibility tree has it. */
async function accessibleDescription(page: Page): Promise<string | undefined> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Accessibility.enable');
  const { root } = await cdp.send('DOM.getDocument', { depth: 0 });
  const { nodeId } = await cdp.send('DOM.querySelector', { nodeId: root.nodeId, selector: 'canvas[data-viewport="main"]' });
  const { nodes } = await cdp.send('Accessibility.getPartialAXTree', { nodeId, fetchRelatives: false });
  await cdp.detach();
  return nodes[0]?.description?.value as string | undefined;
}

/** The text of the element the canvas's aria-describedby names. */
const describedText = (page: Page) =>
  mainCanvas(page).evaluate((c) => document.getElementById(c.getAttribute('aria-describedby') ?? '')?.textContent ?? null);
const liveText = (page: Page) => page.locator('#view-announcer').textContent();

describe('the 3D view in words (built site in headless Chromium)', () => {
  it('camera: the canvas is described by the hidden element, whose text is the lesson’s words for its model; nothing is said at load or on a language switch', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en&theta=50');
    await sceneReady(page);
    const expected = viewText(cameraWords, cameraModel({ rho: 8, theta: 50, phi: 60 }), 'en', 0);
    expect(await describedText(page)).toBe(expected);
    expect(await accessibleDescription(page)).toBe(expected);
    expect(await page.locator('#view-announcer').getAttribute('aria-live')).toBe('polite');
    expect(await liveText(page)).toBe('');

    // another language: the description follows, the live region says nothing
    await page.evaluate(() => document.getElementById('lang-switch')!.click());
    await page.waitForFunction(() => document.documentElement.lang === 'fr');
    await updated(page);
    const french = viewText(cameraWords, cameraModel({ rho: 8, theta: 50, phi: 60 }), 'fr', 0);
    expect(await describedText(page)).toBe(french);
    expect(await accessibleDescription(page)).toBe(french);
    expect(await liveText(page)).toBe('');
    // another step: the frame drawn is said in the description, not announced
    await page.keyboard.press('End');
    await updated(page);
    expect(await describedText(page)).toBe(viewText(cameraWords, cameraModel({ rho: 8, theta: 50, phi: 60 }), 'fr', 5));
    expect(await liveText(page)).toBe('');
    expect(problems).toEqual([]);
    await close();
  });

  it('camera: θ moved ten times within a second writes the live region at most twice, and it ends on the final state', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en');
    await sceneReady(page);
    // count every write of the live region from now on
    await page.evaluate(() => {
      const w = window as unknown as { liveWrites: string[] };
      w.liveWrites = [];
      new MutationObserver(() => w.liveWrites.push(document.getElementById('view-announcer')!.textContent ?? '')).observe(document.getElementById('view-announcer')!, {
        childList: true, characterData: true, subtree: true,
      });
    });
    // ten moves of the slider, 80 ms apart (720 ms in all), as a dragged thumb sends them
    const took = await page.evaluate(async () => {
      const slider = document.querySelector<HTMLInputElement>('input[type="range"][name="theta"]')!;
      const t0 = performance.now();
      for (let k = 1; k <= 10; k++) {
        slider.value = String(30 + 7 * k);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((r) => setTimeout(r, 80));
      }
      return performance.now() - t0;
    });
    expect(took).toBeLessThan(1000);
    await updated(page);
    // the last write comes a second after the first; then nothing more
    await page.waitForTimeout(1500);
    const writes = await page.evaluate(() => (window as unknown as { liveWrites: string[] }).liveWrites);
    expect(writes.length, writes.join('\n')).toBeGreaterThanOrEqual(1);
    expect(writes.length, writes.join('\n')).toBeLessThanOrEqual(2);
    const final = viewText(cameraWords, cameraModel({ rho: 8, theta: 100, phi: 60 }), 'en', 0);
    expect(final).toContain('The camera at (−1.20, 6.82, 4.00)'); // 8 sin 60° (cos 100°, sin 100°), 8 cos 60°
    expect(await liveText(page)).toBe(final);
    expect(await describedText(page)).toBe(final);
    expect(await accessibleDescription(page)).toBe(final);
    expect(problems).toEqual([]);
    await close();
  });

  it('effd: the description is the lesson’s words for its model, in French', async () => {
    const { page, problems, close } = await open('/lessons/effd/?lang=fr');
    await sceneReady(page);
    const expected = viewText(effdWords, effdModel(effdDefaults), 'fr', 0);
    expect(expected).toContain('le point choisi P0,2,2, déplacé de (0,30\u202f; 0\u202f; 0), est l’un des 2 nœuds fondus en un seul point\u202f: P0,2,2, P8,2,2.');
    expect(await describedText(page)).toBe(expected);
    expect(await accessibleDescription(page)).toBe(expected);
    expect(await liveText(page)).toBe('');
    expect(problems).toEqual([]);
    await close();
  });
});
