// The lesson store in a real browser: however many inputs arrive in one task, the page runs one
// update (one 'lesson-update' measure, one revision), and the scene draws that revision.
import { afterAll, describe, expect, it } from 'vitest';
import { cameraMatrix } from '../../src/math/camera';
import { toRows } from '../../src/math/mat4';
import { closeBrowser, open } from './support';
import { dataValues, drawn, sceneReady, shownRev } from './lesson-contract';

afterAll(closeBrowser);

describe('the lesson store', () => {
  it('fifty input events fired in one task lead to exactly one update', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en');
    await sceneReady(page);
    const rev = await shownRev(page);
    const counted = await page.evaluate(() => {
      performance.clearMeasures('lesson-update');
      const range = document.querySelector<HTMLInputElement>('input[type="range"][name="theta"]')!;
      for (let k = 1; k <= 50; k++) {
        range.value = String(k);
        range.dispatchEvent(new Event('input', { bubbles: true }));
      }
      // nothing has run yet: the update waits for the next animation frame
      return performance.getEntriesByName('lesson-update').length;
    });
    expect(counted, 'updates run inside the task').toBe(0);
    await drawn(page);
    expect(await page.evaluate(() => performance.getEntriesByName('lesson-update').length), 'updates').toBe(1);
    expect(await shownRev(page), 'revision').toBe(rev + 1);
    expect(await page.getAttribute('#viewport', 'data-rev'), 'the scene drew it').toBe(String(rev + 1));
    // the one update shows the last value
    expect(await dataValues(page, 'C')).toBeCloseToArray(toRows(cameraMatrix(8, (50 * Math.PI) / 180, Math.PI / 3)), 1e-12);
    expect(problems).toEqual([]);
    await close();
  });

  it('an update does not rewrite a live region whose words stay the same (a screen reader would say them again)', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?lang=en');
    await sceneReady(page);
    await page.evaluate(() => {
      const regions = [...document.querySelectorAll<HTMLElement>('[aria-live], [role="status"]')];
      const w = window as unknown as { liveBefore: string[]; liveWritten: Set<number> };
      w.liveBefore = regions.map((r) => r.textContent ?? '');
      w.liveWritten = new Set();
      new MutationObserver((records) => {
        for (const r of records) {
          const node = r.target instanceof Element ? r.target : r.target.parentElement;
          const region = node?.closest<HTMLElement>('[aria-live], [role="status"]');
          if (region) w.liveWritten.add(regions.indexOf(region));
        }
      }).observe(document.body, { subtree: true, childList: true, characterData: true });
    });
    const range = page.locator('input[type="range"]').first();
    const [min, max] = [Number(await range.getAttribute('min')), Number(await range.getAttribute('max'))];
    for (let k = 1; k <= 8; k++) {
      await range.evaluate((el: HTMLInputElement, v) => {
        el.value = String(v);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, min + ((max - min) * k) / 17);
      await drawn(page);
    }
    const rewritten = await page.evaluate(() => {
      const w = window as unknown as { liveBefore: string[]; liveWritten: Set<number> };
      const regions = [...document.querySelectorAll<HTMLElement>('[aria-live], [role="status"]')];
      return [...w.liveWritten].filter((i) => i >= 0 && regions[i]!.textContent === w.liveBefore[i]).map((i) => regions[i]!.outerHTML.slice(0, 120));
    });
    expect(rewritten, 'live regions written with the same words').toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });
});
