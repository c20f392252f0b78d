// The homogeneous lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math, the chain
// edited from the keyboard (add, move, remove, with focus following), the order of two factors
// and its ghost, the row-vector form, the tinted blocks of [M], the projective part, w′ = 0.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { product, rotationX, rotationZ, scaling, toRows, translation } from '../../src/math/mat4';
import { radians } from '../../src/kit/params';
import type { Mat4 } from '../../src/math/types';
import { closeBrowser, open } from './support';
import { pixelDifference } from './pixels';
import { dataValues, lessonValues, mainCanvas, sceneReady, drawn } from './lesson-contract';

afterAll(closeBrowser);

// SwiftShader on a shared 2-core machine: a page with its 3D view can take a while to load.
const SLOW = 120_000;

const S = scaling(1.5, 1, 1.5);
const Rz90 = rotationZ(radians(90));
const rows = (m: Mat4) => toRows(m);
/** M with its last row replaced, as the page builds [R T; P E]. */
const withLastRow = (m: Mat4, p: readonly number[], e: number) => {
  const r = toRows(m);
  r[3] = [...p, e];
  return r;
};
const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[];

lessonValues({
  slug: 'homogeneous',
  control: { name: 'chain-3-x', value: '3' },
  changes: { matrix: 'M', expected: rows(product(translation(3, 0, 0), Rz90, S)) },
  restore: {
    query: 'chain=T(1,2,0);Rx(45)&swap=1&P=1,0,0&proj=0,0,0.2&E=1.5&lang=fr',
    inputs: { 'chain-1-x': '1', 'chain-1-y': '2', 'chain-2-a': '45', 'P-x': '1', E: '1.5' },
    matrix: { name: 'M', expected: withLastRow(product(rotationX(radians(45)), translation(1, 2, 0)), [0, 0, 0.2], 1.5) },
  },
});

describe('homogeneous lesson: what is its own', () => {
  it('the chain is edited from the keyboard: add a step, move it up, remove it; focus follows; M and the URL follow', async () => {
    const { page, problems, close } = await open('/lessons/homogeneous/?lang=en');
    expect(await page.locator('#panel-M4').isVisible()).toBe(false);
    await page.selectOption('select[name="chain-new"]', 'Rx');
    await page.locator('[data-chain-action="add"]').focus();
    await page.keyboard.press('Enter');
    // the new step M4 = Rx(90°) exists, has its panel, and the focus is on its kind
    await expect.poll(() => page.locator('#panel-M4').isVisible()).toBe(true);
    expect(await page.evaluate(() => (document.activeElement as HTMLSelectElement).name)).toBe('chain-4-op');
    expect(await page.locator('#panel-M4 .panel__caption').textContent()).toMatch(/Rx\(90°\)/);
    const Rx90 = rotationX(radians(90));
    expect(await values(page, 'M')).toBeCloseToArray(rows(product(Rx90, translation(2, 0, 0), Rz90, S)), 1e-12);
    // move it up with the keyboard: Tab to its "up" button, Enter; the focus stays on the moved step
    await page.locator('[aria-label="Move M4 up"]').focus();
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe('Move M3 up');
    expect(await page.inputValue('input[name="chain-3-a"]')).toBe('90');
    expect(await values(page, 'M')).toBeCloseToArray(rows(product(translation(2, 0, 0), Rx90, Rz90, S)), 1e-12);
    await expect.poll(() => page.evaluate(() => decodeURIComponent(location.search))).toContain('chain=S(1.5,1,1.5);Rz(90);Rx(90);T(2,0,0)');
    // type a new angle
    await page.locator('input[name="chain-3-a"]').fill('-45');
    expect(await values(page, 'M')).toBeCloseToArray(rows(product(translation(2, 0, 0), rotationX(radians(-45)), Rz90, S)), 1e-12);
    // remove it: the panel M4 goes away, the focus stays in the list
    await page.locator('[aria-label="Remove M3"]').click();
    await expect.poll(() => page.locator('#panel-M4').isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement?.getAttribute('aria-label'))).toBe('Remove M3');
    expect(await values(page, 'M')).toBeCloseToArray(rows(product(translation(2, 0, 0), Rz90, S)), 1e-12);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('swapping two factors gives what the ghost showed, and the ghost changes the picture', async () => {
    const { page, problems, close } = await open('/lessons/homogeneous/?lang=en');
    await sceneReady(page);
    const ghostText = page.locator('.prose [data-live="ghost"]');
    // the ghost of M2 ↔ M3: S, then T, then Rz: P = (0.5, 0, 1.5) → (0.75, 0, 2.25) → (2.75, 0, 2.25) → (0, 2.75, 2.25)
    expect(await ghostText.textContent()).toBe('with M₂ and M₃ swapped, P′ would be at (0, 2.75, 2.25)');
    expect(await values(page, 'Pprime')).toBeCloseToArray([2, 0.75, 2.25, 1], 1e-12);
    await page.locator('[aria-label="Move M3 up"]').click();
    // now the chain is S, T, Rz: P′ is where the ghost was, and the ghost shows the old order
    expect(await values(page, 'Pprime')).toBeCloseToArray([0, 2.75, 2.25, 1], 1e-12);
    expect(await ghostText.textContent()).toBe('with M₂ and M₃ swapped, P′ would be at (2, 0.75, 2.25)');
    await drawn(page);
    const withGhost = await mainCanvas(page).screenshot();
    await page.locator('label[for="param-swap-none"]').click();
    await drawn(page);
    const without = await mainCanvas(page).screenshot();
    expect(await pixelDifference(page, withGhost, without), 'share of pixels the ghost covers').toBeGreaterThan(0.005);
    // two translations commute: the page says so
    await page.locator('select[name="chain-2-op"]').selectOption('T');
    await page.locator('select[name="chain-3-op"]').selectOption('T');
    await page.locator('label[for="param-swap-2"]').click();
    await expect.poll(() => ghostText.textContent()).toMatch(/commute/);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the row-vector form is a row holding the same numbers as M P; the blocks of M are tinted', async () => {
    const { page, close } = await open('/lessons/homogeneous/?P=1,-0.5,0.3&lang=en');
    const column = await values(page, 'Pprime');
    expect(await values(page, 'PprimeT')).toBeCloseToArray(column, 1e-12);
    expect(column).toBeCloseToArray([2.5, 1.5, 0.45, 1], 1e-12);
    const boxes = await page.locator('[data-matrix="PprimeT"] td').evaluateAll((tds) => tds.map((td) => td.getBoundingClientRect().top));
    expect(new Set(boxes.map(Math.round)).size, 'one row').toBe(1);
    const bg = (entry: string) => page.locator(`[data-matrix="M"] td[data-entry="${entry}"]`).evaluate((td) => getComputedStyle(td).backgroundColor);
    const [r, t, p, e] = await Promise.all(['1-1', '2-4', '4-2', '4-4'].map(bg));
    expect(new Set([r, t, p, e]).size, 'four block colours').toBe(4);
    await close();
  }, SLOW);

  it('the projective part changes w′ and the picture; w′ = 0 is announced, never NaN', async () => {
    const { page, problems, close } = await open('/lessons/homogeneous/?lang=en');
    await sceneReady(page);
    const before = await mainCanvas(page).screenshot();
    await page.locator('[data-param="proj"] input.control__number').nth(2).fill('0.3');
    await page.locator('[data-param="proj"] input.control__number').nth(2).press('Enter');
    // w′ = 0.3·z + 1 with z = 1.5
    await expect.poll(async () => (await values(page, 'Pprime'))[3]).toBeCloseTo(1.45, 12);
    expect(await dataValues(page, 'M')).toBeCloseToArray(withLastRow(product(translation(2, 0, 0), Rz90, S), [0, 0, 0.3], 1), 1e-12);
    await drawn(page);
    expect(await pixelDifference(page, before, await mainCanvas(page).screenshot())).toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
    await close();

    const zero = await open('/lessons/homogeneous/?E=0&lang=en');
    await expect.poll(() => zero.page.locator('[data-status="degenerate"]').textContent()).toMatch(/sent to infinity/);
    expect((await values(zero.page, 'Pprime'))[3]).toBe(0);
    expect(await zero.page.locator('.prose [data-live="point"]').textContent()).toBe('at infinity');
    expect(await zero.page.locator('main').textContent()).not.toMatch(/NaN|Infinity/);
    await zero.close();
  }, SLOW);

  it('a hostile chain in the URL keeps what it can read and says so', async () => {
    const { page, problems, close } = await open(`/lessons/homogeneous/?chain=${encodeURIComponent('T(1,0,0);Q(9);<script>alert(1)</script>;Rz(1e999)')}&lang=en`);
    await expect.poll(() => page.locator('[role="status"]').first().textContent()).toMatch(/is not valid: T\(1,0,0\) is used instead/);
    expect(await page.locator('script:not([src])').count()).toBe(0);
    expect(await page.inputValue('input[name="chain-1-x"]')).toBe('1');
    expect(await page.locator('[data-chain-index]').count()).toBe(1);
    expect(await page.locator('#panel-M2').isVisible()).toBe(false);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);
});
