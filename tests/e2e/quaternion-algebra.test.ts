// The quaternion-algebra lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math,
// Hamilton's table driven from the keyboard, the example buttons writing p and q through the
// kit's fields, the annex's console printing the slide's digits, q = 0 announced with no NaN,
// presentation steps, and the page without WebGL.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { mul } from '../../src/math/quaternion';
import type { Quat } from '../../src/math/types';
import { closeBrowser, open } from './support';
import { dataValues, lessonValues, mainCanvas, sceneReady, settled, drawn, updated } from './lesson-contract';
import { densestColour, pixelDifference } from './pixels';

afterAll(closeBrowser);

/**
 * Centre of the p⃗ tip handle (colour #d35400) in page coordinates: the point of that colour with
 * the most hits around it, topmost first (the handle is the widest part of the arrow, at its tip).
 */
async function pTipCentre(page: Page): Promise<{ x: number; y: number }> {
  const found = await densestColour(page, mainCanvas(page), [211, 84, 0], { radius: 8 });
  expect(found.hits, 'the p⃗ tip is drawn').toBeGreaterThan(40);
  return found;
}

const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[] | null;
const P: Quat = [1, 0.5, 0.5, 1.5];
const Q: Quat = [0.5, -0.5, 1, 0.5];

lessonValues({
  slug: 'quaternion-algebra',
  control: { name: 'p-q1', value: '-1' },
  changes: { matrix: 'pq', expected: mul([1, -1, 0.5, 1.5], Q) },
  restore: {
    query: 'p=0,1,1,1&q=0,0,-0.71,0.71&lang=fr&step=4',
    inputs: { 'p-q0': '0', 'p-q1': '1', 'p-q3': '1', 'q-q2': '-0.71', 'q-q3': '0.71' },
    matrix: { name: 'qpqInv', expected: [0, -1, -1, -1] },
  },
});

describe('quaternion-algebra: what is its own', () => {
  it('Hamilton’s table from the keyboard, the examples, the annex’s console and q = 0', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-algebra/?lang=en');
    await sceneReady(page);
    const steps = page.locator('.steps__label');
    const stepBefore = await steps.textContent();

    // the table opens on i·j = k; the arrow keys move inside the grid, not through the steps
    const selected = page.locator('.qa-table td[aria-selected="true"]');
    expect(await selected.getAttribute('data-cell')).toBe('1-2');
    await selected.focus();
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowLeft');
    expect(await page.evaluate(() => (document.activeElement as HTMLElement).dataset.cell)).toBe('2-1');
    expect(await selected.locator('.qa-cell__unit').textContent()).toBe('−k');
    expect(await page.locator('.qa-detail__rule').textContent()).toMatch(/ji = −k, while ij = k/);
    expect(await steps.textContent()).toBe(stepBefore);
    // the four cells that land on k are lit, and j·i's mirror i·j is outlined
    expect(await page.locator('.qa-table td.is-same-unit').count()).toBe(4);
    expect(await page.locator('.qa-table td.is-mirror').getAttribute('data-cell')).toBe('1-2');
    // and the k component (entry 4) of the pq and qp panels is marked
    expect(await page.locator('.qa-from-table').evaluateAll((tds) => tds.map((td) => `${td.closest('[data-matrix]')!.getAttribute('data-matrix')}:${(td as HTMLElement).dataset.entry}`))).toEqual(['pq:4', 'qp:4']);
    // the sums the table writes for the k component are the panels' pq and qp
    const pq = (await values(page, 'pq'))!;
    const qp = (await values(page, 'qp'))!;
    expect(pq).toBeCloseToArray(mul(P, Q), 1e-15);
    const total = (sel: string) => page.locator(sel).textContent().then((t) => Number(t!.split('=').pop()!.trim().replace('−', '-')));
    expect(await total('.qa-detail__sum--pq')).toBeCloseTo(pq[3]!, 2);
    expect(await total('.qa-detail__sum--qp')).toBeCloseTo(qp[3]!, 2);
    await page.keyboard.press('Home');
    expect(await page.evaluate(() => (document.activeElement as HTMLElement).dataset.cell)).toBe('2-0');

    // the annex's p and q, through the kit's own fields: the URL follows, q p q⁻¹ = (−1, −1, −1)
    const canvasBefore = await mainCanvas(page).screenshot();
    await page.getByRole('button', { name: 'The annex’s p and q' }).click();
    expect(await values(page, 'p')).toEqual([0, 1, 1, 1]);
    expect(await values(page, 'q')).toEqual([0, 0, -0.71, 0.71]);
    expect(await values(page, 'qpqInv')).toBeCloseToArray([0, -1, -1, -1], 1e-15);
    await expect.poll(() => page.evaluate(() => location.search)).toMatch(/p=0%2C1%2C1%2C1|p=0,1,1,1/);
    await drawn(page);
    expect(await pixelDifference(page, canvasBefore, await mainCanvas(page).screenshot())).toBeGreaterThan(0.003);
    // the console prints the slide's lines, digit for digit, and the gap panel says 0
    const printed = (await page.locator('[data-console="printed"]').textContent())!.split('\n').slice(1);
    expect(await page.locator('[data-console="ours"]').textContent()).toBe(printed.join('\n'));
    expect(printed[0]).toBe('Q*P:(0.0)+(-1.4142135623730951)i+(0.7071067811865477)j+(0.7071067811865477)k');
    expect(await values(page, 'annexGap')).toEqual([0]);
    expect(await values(page, 'annexQP')).toEqual([0, -1.4142135623730951, 0.7071067811865477, 0.7071067811865477]);

    // q = 0: announced as degenerate, q⁻¹ has no value (—), nothing reads NaN
    await page.getByRole('button', { name: 'q = 0' }).click();
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/has no inverse/);
    expect(await values(page, 'qInv')).toBeNull();
    expect(await values(page, 'qqInv')).toBeNull();
    expect(await page.locator('[data-matrix="qInv"]').textContent()).toBe('—');
    expect(await page.locator('.lesson__side').textContent()).not.toMatch(/NaN|Infinity|undefined/);

    // parallel vector parts: they commute, the page says so and exercise 2 is met
    await page.getByRole('button', { name: 'Parallel vector parts' }).click();
    await expect.poll(() => page.locator('[data-status="info"]').textContent()).toMatch(/pq = qp/);
    expect(await values(page, 'pqMinusQp')).toBeCloseToArray([0, 0, 0, 0], 1e-15);
    // exercise 2 wants the default p kept: the button changed p, so it is not met; typing q⃗ ∥ p⃗ meets it
    expect(await page.locator('[data-exercise="commute"]').getAttribute('class')).not.toMatch(/is-done/);
    await page.locator('#reset').click();
    const qFields = page.locator('[data-param="q"] input.control__number');
    for (const [k, x] of ['0.3', '0.2', '0.2', '0.6'].entries()) {
      await qFields.nth(k).fill(x);
      await qFields.nth(k).press('Enter');
    }
    expect(await values(page, 'q')).toEqual([0.3, 0.2, 0.2, 0.6]);
    expect(await page.locator('[data-exercise="commute"]').getAttribute('class')).toMatch(/is-done/);
    // a wrong then the right answer to exercise 1
    await page.locator('label[for="exercise-ji-k"]').click();
    expect(await page.locator('[data-exercise="ji"]').getAttribute('class')).toMatch(/is-wrong/);
    await page.locator('label[for="exercise-ji-minus-k"]').click();
    expect(await page.locator('[data-exercise="ji"]').getAttribute('class')).toMatch(/is-done/);

    // dragging the tip of p⃗ changes p's vector part and keeps its scalar part; the URL follows
    await page.locator('#reset').click();
    await drawn(page);
    const at = await pTipCentre(page);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) await page.mouse.move(at.x + 7 * k, at.y + 4 * k);
    await page.mouse.up();
    const dragged = (await settled(page, () => values(page, 'p'), [1, 0.5, 0.5, 1.5]))!;
    expect(dragged[0]).toBe(1);
    expect(dragged.slice(1)).not.toEqual([0.5, 0.5, 1.5]);
    expect(await values(page, 'pq')).toBeCloseToArray(mul(dragged as unknown as Quat, Q), 1e-15);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`p=${dragged.join(',')}`);
    expect(problems).toEqual([]);
    await close();
  });

  it('presentation steps light the panels of each step; the French page names p’s components p₀…p₃', async () => {
    const { page, close } = await open('/lessons/quaternion-algebra/?lang=fr&present=1&step=9');
    expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
    expect(await page.locator('.steps__label').textContent()).toBe('Étape 10 sur 10');
    expect(await page.locator('#panel-pqMinusQp').getAttribute('class')).toMatch(/is-current/);
    await page.locator('h1').click();
    // back through the annex: the Python session, the page's console with the gap, the slide's console, the test's panels
    const back = async (label: string) => {
      await page.keyboard.press('PageUp');
      await updated(page);
      expect(await page.locator('.steps__label').textContent()).toBe(label);
    };
    const figures = ['#qa-class', '#qa-console-ours', '#qa-console'];
    const onlyFigure = async (shown: string | null) => {
      for (const f of figures) expect(await page.locator(f).isVisible(), f).toBe(f === shown);
      if (shown) expect(await page.locator(shown).evaluate((e) => e.closest('.lesson__side') !== null)).toBe(true);
    };
    await onlyFigure(null);
    await back('Étape 9 sur 10');
    await onlyFigure('#qa-class');
    await back('Étape 8 sur 10');
    await onlyFigure('#qa-console-ours');
    expect(await page.locator('#panel-annexGap').getAttribute('class')).toMatch(/is-current/);
    await back('Étape 7 sur 10');
    await onlyFigure('#qa-console');
    // the slide's long lines wrap between a quaternion's terms, at 18 px or more, instead of scrolling out of sight
    const printed = page.locator('[data-console="printed"]');
    expect(await printed.evaluate((e) => e.scrollWidth <= e.clientWidth + 1 && parseFloat(getComputedStyle(e).fontSize) >= 18)).toBe(true);
    expect(await printed.evaluate((e) => e.getBoundingClientRect().height > 5 * parseFloat(getComputedStyle(e).lineHeight))).toBe(true);
    await back('Étape 6 sur 10');
    await onlyFigure(null);
    expect(await page.locator('#panel-annexQP').getAttribute('class')).toMatch(/is-current/);
    expect(await page.locator('[data-param="p"] label.control__component').allTextContents()).toEqual(['p₀', 'p₁', 'p₂', 'p₃']);
    expect(await page.locator('[data-param="p"] input.control__number').first().getAttribute('aria-label')).toBe('p = [p₀, p⃗] p₀');
    await close();
  });

  it('without WebGL the table, the examples and the panels still work', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-algebra/?lang=en', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.getByRole('button', { name: 'p = i, q = j' }).click();
    expect(await values(page, 'pq')).toEqual([0, 0, 0, 1]);
    expect(await values(page, 'qp')).toEqual([0, 0, 0, -1]);
    await page.locator('.qa-table td[data-cell="3-1"]').click();
    expect(await page.locator('.qa-detail__rule').textContent()).toMatch(/ki = j/);
    expect(problems).toEqual([]);
    await close();
  });
});
