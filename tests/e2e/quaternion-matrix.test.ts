// The quaternion ⇄ matrix lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math,
// the input modes, the pivot marked and its case spelled out with numbers, −q from the round trip,
// a typed non-rotation refused with the last rotation kept, the half-turn study, presentation,
// keyboard, and no WebGL. Few pages, each doing several checks (the machine has 2 cores).
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { fromAxisAngle, toMatrix } from '../../src/math/quaternion';
import { toRows } from '../../src/math/mat4';
import { closeBrowser, open } from './support';
import { pixelDifference } from './pixels';
import { dataValues, lessonValues, mainCanvas, sceneReady, drawn, updated } from './lesson-contract';

afterAll(closeBrowser);

const path = '/lessons/quaternion-matrix/';
const rad = Math.PI / 180;

lessonValues({
  slug: 'quaternion-matrix',
  control: { name: 'q-q0', value: '0.2' },
  // q = [0.2, −0.3, 0.1, 0.3]: the general form as src/math computes it (M44 = ‖q‖² = 0.23)
  changes: { matrix: 'M', expected: toRows(toMatrix([0.2, -0.3, 0.1, 0.3])) },
  restore: {
    query: 'mode=axis&axis=0,0,1&theta=90&lang=fr&step=1',
    inputs: { theta: '90', 'axis-z': '1' },
    matrix: { name: 'M', expected: toRows(toMatrix(fromAxisAngle([0, 0, 1], 90 * rad)!)) },
  },
  // the first step draws the axis alone: the teapot turns by M from the second on
  step: 1,
});

const cellClasses = (page: Page, name: string) =>
  page.locator(`[data-matrix="${name}"] td`).evaluateAll((tds) => tds.map((td) => td.classList.contains('qm-is-pivot')));

describe('quaternion-matrix lesson: what is its own', () => {
  it('the annex’s half-turn: M22 is marked, its case is spelled out, the Trace case fails, modes show their own controls', async () => {
    const { page, problems, close } = await open(`${path}?mode=axis&axis=0,-1,1&theta=180&lang=en`);
    await sceneReady(page);
    // only the axis-angle controls are shown
    expect(await page.locator('[data-param="axis"]').isVisible()).toBe(true);
    expect(await page.locator('[data-param="q"]').isVisible()).toBe(false);
    expect(await page.locator('[data-param="c1"]').isVisible()).toBe(false);
    // Trace = M11 = −1, M22 = M33 = 0: the slide's order breaks the tie for M22
    expect(await dataValues(page, 'pivot')).toBeCloseToArray([-1, -1, 0, 0], 1e-15);
    expect(await cellClasses(page, 'pivot')).toEqual([false, false, true, false]);
    expect(await page.locator('.qm-card__line').first().textContent()).toMatch(/q₂ = ½√\(2M₂₂ − Trace \+ 1\)/);
    expect(await page.locator('.qm-card__max').textContent()).toMatch(/M₂₂$/);
    expect(await dataValues(page, 'qBack')).toBeCloseToArray([0, 0, Math.SQRT1_2, -Math.SQRT1_2], 1e-15);
    await expect.poll(() => page.locator('[data-status="info"]').textContent()).toMatch(/half-turn/);
    // the study: ten rows, the pivot at rounding level in every one
    expect(await page.locator('.qm-study tbody tr').count()).toBe(10);
    expect(await page.locator('.qm-study tbody tr').last().locator('th').textContent()).toBe('0');
    expect(await page.locator('.qm-study tbody tr').nth(4).locator('th').textContent()).toBe('10⁻³°');
    // switch to Euler angles: its three controls appear, M follows
    await page.locator('label[for="param-mode-euler"]').click();
    expect(await page.locator('[data-param="pitch"]').isVisible()).toBe(true);
    expect(await page.locator('[data-param="axis"]').isVisible()).toBe(false);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    expect(problems).toEqual([]);
    await close();
  });

  it('q with a negative pivot component comes back as −q; a typed non-rotation is refused and the picture stays', async () => {
    const { page, problems, close } = await open(`${path}?q=-0.8,0.2,-0.4,-0.4&lang=en&step=3`);
    await sceneReady(page);
    expect(await dataValues(page, 'qBack')).toBeCloseToArray([0.8, -0.2, 0.4, 0.4], 1e-15);
    expect(await page.locator('.qm-card__round-trip').textContent()).toMatch(/−q, its opposite/);
    expect(await page.locator('[data-exercise="minus-q"]').getAttribute('class')).toMatch(/is-done/);

    // the typed matrix: the default columns are 120° about (1, 1, 1), q = ½(1, 1, 1, 1)
    await page.locator('label[for="param-mode-matrix"]').click();
    await expect.poll(() => dataValues(page, 'q')).toEqual([0.5, 0.5, 0.5, 0.5]);
    await drawn(page);
    const before = await mainCanvas(page).screenshot();
    // stretch column 1: not a rotation any more
    const field = page.locator('[data-param="c1"] input.control__number').nth(1);
    await field.fill('1.2');
    await field.press('Enter');
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/not a rotation/);
    expect(await dataValues(page, 'qBack')).toBeNull();
    expect(await dataValues(page, 'orthoError')).toBeCloseToArray([0.44], 1e-12);
    expect(await page.locator('.qm-card__note').isVisible()).toBe(true);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    await drawn(page);
    expect(await pixelDifference(page, before, await mainCanvas(page).screenshot()), 'the last rotation stays drawn').toBeLessThan(0.002);
    // the URL holds the typed matrix
    await page.waitForFunction(() => location.search.includes('c1=0,1.2,0'));
    // a mirror is told apart
    await field.fill('-1');
    await field.press('Enter');
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/mirror/);
    expect(problems).toEqual([]);
    await close();
  });

  it('presentation mode steps through the lesson, each box of the case card at its step; the keyboard alone changes the input mode', async () => {
    const { page, close } = await open(`${path}?present=1&lang=fr&step=3`);
    expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
    const boxes = ['#qm-card', '#qm-cases', '#qm-trip', '#qm-study'];
    const onlyBox = async (shown: string | null) => {
      for (const b of boxes) expect(await page.locator(b).isVisible(), b).toBe(b === shown);
    };
    // the four candidates and the largest of them, with its numbers
    expect(await page.locator('.steps__label').textContent()).toBe('Étape 4 sur 8');
    expect(await page.locator('#panel-pivot').getAttribute('class')).toMatch(/is-current/);
    await onlyBox('#qm-card');
    await page.locator('h1').click();
    const next = async (label: string) => {
      await page.keyboard.press('PageDown');
      await updated(page);
      expect(await page.locator('.steps__label').textContent()).toBe(label);
    };
    // the chosen case's formulas with the numbers, then q back and the round trip
    await next('Étape 5 sur 8');
    await onlyBox('#qm-cases');
    await next('Étape 6 sur 8');
    await onlyBox('#qm-trip');
    expect(await page.locator('#panel-qBack').getAttribute('class')).toMatch(/is-current/);
    await next('Étape 7 sur 8');
    await onlyBox(null);
    // the study at its own step, beside the view, not cut
    await next('Étape 8 sur 8');
    await onlyBox('#qm-study');
    expect(await page.locator('#qm-study').evaluate((e) => e.closest('.lesson__side') !== null)).toBe(true);
    expect(await page.locator('.qm-study__scroll').evaluate((e) => e.scrollWidth <= e.clientWidth + 1)).toBe(true);
    // the controls are in the drawer while presenting: open it, Tab to the mode radios, an arrow key picks the next mode
    await page.locator('#drawer-toggle').click();
    let guard = 0;
    while (guard++ < 40) {
      await page.keyboard.press('Tab');
      if (await page.evaluate(() => (document.activeElement as HTMLInputElement | null)?.name === 'mode')) break;
    }
    await page.keyboard.press('ArrowRight');
    await updated(page);
    expect(await page.locator('input[name="mode"]:checked').getAttribute('value')).toBe('axis');
    expect(await page.locator('[data-param="theta"]').isVisible()).toBe(true);
    await close();
  });

  it('without WebGL the panels, the case box and a clear message still work', async () => {
    const { page, problems, close } = await open(`${path}?lang=en`, { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.locator('input[name="q-q0"]').fill('0');
    await expect.poll(async () => ((await dataValues(page, 'M')) as number[][])[3]![3]).toBeCloseTo(0.19, 12);
    expect(await page.locator('.qm-card__max').textContent()).toMatch(/M₁₁|M₃₃/);
    expect(problems).toEqual([]);
    await close();
  });
});
