// A page opened on a degenerate state (a shared URL with a taper squeezed to a point) has no
// "last valid picture" to keep: the 3D view shows the lesson at its default values and the status
// says so, next to the lesson's own word on the degenerate case; the first valid state takes over.
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, open } from './support';
import { drawn, sceneReady, updated } from './lesson-contract';
import { pixelDifference } from './pixels';

afterAll(closeBrowser);

const canvas = '[data-viewport="main"]';

describe('opening a degenerate state from the URL', () => {
  it('barr, a taper squeezed to a point: the view shows the defaults and says so; a valid taper then draws, and the note goes', async () => {
    const defaults = await open('/lessons/barr/?lang=en', { width: 1280, height: 800 });
    await sceneReady(defaults.page);
    await drawn(defaults.page);
    const atDefaults = await defaults.page.locator(canvas).screenshot();
    await defaults.close();

    const { page, close, problems } = await open('/lessons/barr/?lang=en&deformation=taper&amount=-0.6', { width: 1280, height: 800 });
    await sceneReady(page);
    await drawn(page);
    const status = page.locator('[role="status"]');
    expect(await status.locator('[data-status="degenerate"]').count()).toBe(1);
    expect(await status.locator('[data-status-note]').textContent()).toBe('These values have no picture: the 3D view shows the lesson at its default values until the parameters give one.');
    const opened = await page.locator(canvas).screenshot();
    expect(await pixelDifference(page, atDefaults, opened), 'the view is not the defaults’ picture').toBeLessThan(0.002);

    // a valid taper: it is drawn, and the kit's note goes with the lesson's
    await page.locator('[data-param="amountTaper"] input.control__number').fill('-0.3');
    await page.locator('[data-param="amountTaper"] input.control__number').press('Enter');
    await updated(page);
    await drawn(page);
    expect(await status.locator('[data-status-note]').count()).toBe(0);
    expect(await status.locator('[data-status="degenerate"]').count()).toBe(0);
    const valid = await page.locator(canvas).screenshot();
    expect(await pixelDifference(page, atDefaults, valid), 'the valid taper was not drawn').toBeGreaterThan(0.005);
    await close();
    expect(problems).toEqual([]);
  });
});
