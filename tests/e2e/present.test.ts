// Presenting, as an instructor meets it (DESIGN.md, "The lecture hall"): a clicker's PageDown and
// PageUp change the step whatever has the focus (a slider, a field, a button just clicked), Space
// and the arrows too where they are not a widget's own; the controls wait in a drawer (its button,
// C, Escape); B blanks the screen; ? lists the keys; leaving presentation puts everything back.
// (The fit at every size and step is tests/e2e/fit.test.ts.)
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { updated } from './lesson-contract';

afterAll(closeBrowser);

const step = (page: Page) => page.evaluate(() => Number(document.querySelector('.steps__dot[aria-current="step"]')?.getAttribute('data-step')));
const press = async (page: Page, key: string) => {
  await page.keyboard.press(key);
  await updated(page);
};

describe('presenting a lesson (camera, 1280×720)', () => {
  it('steps with a clicker’s keys wherever the focus is, opens and closes the drawer, blanks the screen, lists the keys, and leaves as it came', async () => {
    const { page, close, problems } = await open('/lessons/camera/?lang=en&present=1', { width: 1280, height: 720 });
    expect(await step(page)).toBe(0);
    // the page itself has the focus
    await press(page, 'PageDown');
    expect(await step(page)).toBe(1);
    await press(page, ' ');
    expect(await step(page)).toBe(2);
    await press(page, 'Shift+Space');
    expect(await step(page)).toBe(1);
    await press(page, 'ArrowRight');
    expect(await step(page)).toBe(2);
    await press(page, 'PageUp');
    expect(await step(page)).toBe(1);

    // the controls are in the drawer, closed; the step and its panels are beside the view
    const drawer = page.locator('#lesson-drawer');
    expect(await drawer.isHidden()).toBe(true);
    expect(await page.locator('.lesson__side [data-step-text]').count()).toBe(1);
    expect(await page.locator('#lesson-drawer .controls').count()).toBe(1);
    await page.locator('#drawer-toggle').click();
    expect(await drawer.isVisible()).toBe(true);
    expect(await page.locator('#drawer-toggle').getAttribute('aria-expanded')).toBe('true');
    // a slider used, then the clicker: the step changes, the slider does not
    const theta = page.locator('#lesson-drawer input[name="theta"]');
    await theta.focus();
    await press(page, 'ArrowRight'); // the slider's own key
    expect(await theta.inputValue()).toBe('31');
    expect(await step(page)).toBe(1);
    await press(page, 'PageDown');
    expect(await step(page)).toBe(2);
    expect(await theta.inputValue()).toBe('31');
    // a field being typed in keeps ← → and Space, not PageDown
    const rho = page.locator('#lesson-drawer [data-param="rho"] input.control__number');
    await rho.focus();
    await press(page, 'ArrowLeft');
    await press(page, ' ');
    expect(await step(page)).toBe(2);
    await press(page, 'PageUp');
    expect(await step(page)).toBe(1);
    // a button clicked with the mouse keeps the focus; → and Space still step
    await page.locator('#lesson-drawer #reset').click();
    await press(page, 'ArrowRight');
    expect(await step(page)).toBe(2);
    await press(page, ' ');
    expect(await step(page)).toBe(3);
    // Escape closes the drawer and gives the focus back to its button; C opens it again
    await press(page, 'Escape');
    expect(await drawer.isHidden()).toBe(true);
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('drawer-toggle');
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await press(page, 'c');
    expect(await drawer.isVisible()).toBe(true);
    await page.locator('#drawer-close').click();
    expect(await drawer.isHidden()).toBe(true);

    // B blanks the screen; a step key brings the lesson back without moving; so do B and a click
    const blank = page.locator('#blank-screen');
    await press(page, 'b');
    expect(await blank.isVisible()).toBe(true);
    await press(page, 'PageDown');
    expect(await blank.isHidden()).toBe(true);
    expect(await step(page)).toBe(3);
    await press(page, 'B');
    await press(page, 'B');
    expect(await blank.isHidden()).toBe(true);
    await press(page, '.');
    await blank.click();
    expect(await blank.isHidden()).toBe(true);

    // ? lists the clicker's keys
    await press(page, '?');
    const help = page.locator('dialog.help');
    expect(await help.isVisible()).toBe(true);
    expect(await help.textContent()).toMatch(/Page Down, → or Space: next step/);
    expect(await help.textContent()).toMatch(/B or \.: blank screen/);
    await press(page, 'Escape');

    // P leaves: the controls come back beside the panels, the step box under the view
    await press(page, 'p');
    expect(await page.locator('body.present').count()).toBe(0);
    expect(await page.locator('.lesson__side > .controls').count()).toBe(1);
    expect(await page.locator('.lesson__stage-sticky > .steps').count()).toBe(1);
    expect(await page.locator('#drawer-toggle').isHidden()).toBe(true);
    await close();
    expect(problems).toEqual([]);
  });
});
