// The camera lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts): its control and
// URL against src/math, the step in the URL, languages, presentation, keyboard, no WebGL, a lost context.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { cameraMatrix } from '../../src/math/camera';
import { toRows } from '../../src/math/mat4';
import { mat4 as glMat4 } from 'gl-matrix';
import { closeBrowser, open } from './support';
import { pixelStats } from './pixels';
import { dataValues, lessonValues, mainCanvas as canvas, sceneReady, updated } from './lesson-contract';

afterAll(closeBrowser);

const rad = Math.PI / 180;
const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[][];

lessonValues({
  slug: 'camera',
  control: { name: 'theta', value: '120' },
  changes: { matrix: 'C', expected: toRows(cameraMatrix(8, 120 * rad, 60 * rad)) },
  restore: {
    query: 'rho=4.5&theta=-75&phi=110&lang=fr&step=2',
    inputs: { rho: '4.5', theta: '-75', phi: '110' },
    matrix: { name: 'C', expected: toRows(cameraMatrix(4.5, -75 * rad, 110 * rad)) },
  },
});

describe('camera lesson: what is its own', () => {
  it('a URL restores the step and the convention too: conv=opengl shows S and the view matrix, gl-matrix’s lookAt in a y-up world', async () => {
    const { page, close } = await open('/lessons/camera/?lang=fr&step=2&conv=opengl');
    expect(await page.locator('.steps__label').textContent()).toBe('Étape 3 sur 6');
    expect(await page.locator('#panel-Rz').getAttribute('class')).toMatch(/is-current/);
    expect(await page.locator('input[name="conv"][value="opengl"]').isChecked()).toBe(true);
    for (const name of ['S', 'Y', 'View']) expect(await page.locator(`[data-matrix="${name}"]`).isVisible(), name).toBe(true);
    expect(await page.locator('[data-slot="conventions"]').isVisible()).toBe(true);
    // the default camera (ρ = 8, θ = 30°, φ = 60°), its eye in the y-up world (x, y, z) → (y, z, x)
    const [x, y, z] = [8 * Math.sin(60 * rad) * Math.cos(30 * rad), 8 * Math.sin(60 * rad) * Math.sin(30 * rad), 8 * Math.cos(60 * rad)];
    const gl = glMat4.lookAt(new Float64Array(16), [y, z, x], [0, 0, 0], [0, 1, 0]);
    expect(await values(page, 'View')).toBeCloseToArray(toRows(Float64Array.from(gl)), 1e-12);
    await close();
  });

  it('hostile URL values give the defaults and a visible notice, never NaN', async () => {
    const { page, problems, close } = await open(`/lessons/camera/?rho=NaN&theta=%3Cscript%3Ealert(1)%3C%2Fscript%3E&phi=1e308&lang=en`);
    const status = page.locator('[role="status"]').first();
    await expect.poll(() => status.textContent()).toMatch(/ρ \(distance\)/);
    expect(await status.textContent()).toMatch(/θ \(azimuth\)/);
    expect(await status.textContent()).toMatch(/outside the allowed range/);
    expect(await page.locator('script:not([src])').count()).toBe(0);
    expect(await page.inputValue('input[name="rho"]')).toBe('8');
    expect(await page.inputValue('input[name="phi"]')).toBe('180');
    // the notice quotes the bad input as given; the controls and panels never read NaN
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|Infinity/);
    expect(await page.locator('.steps').textContent()).not.toMatch(/NaN|Infinity/);
    expect(problems).toEqual([]);
    await close();
  });

  it('at φ = 0 the page says what happens and C stays defined from θ', async () => {
    const { page, close } = await open('/lessons/camera/?phi=0&theta=25&lang=en');
    await expect.poll(() => page.locator('[data-status="info"]').textContent()).toMatch(/N is parallel to k/);
    const C = await values(page, 'C');
    expect(C[0]).toBeCloseToArray([-Math.sin(25 * rad), Math.cos(25 * rad), 0, 0], 1e-12);
    await close();
  });

  it('the language switch changes the text', async () => {
    const { page, close } = await open('/lessons/camera/?lang=fr');
    expect(await page.locator('h1').textContent()).toBe('Matrice de caméra');
    await page.getByRole('button', { name: 'English' }).click();
    // the English text is loaded on demand: it arrives a moment later
    await expect.poll(() => page.locator('h1').textContent()).toBe('The camera matrix');
    expect(await page.getAttribute('html', 'lang')).toBe('en');
    expect(await page.locator('.prose').first().textContent()).toMatch(/viewing direction/);
    await close();
  });

  it('presentation mode hides the prose and steps with the arrow keys; P toggles it', async () => {
    // the last step, the closed form: presenting shows only that step's panels
    const { page, close } = await open('/lessons/camera/?present=1&lang=en&step=5');
    expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
    expect(await page.locator('[data-matrix="C"]').isVisible()).toBe(true);
    expect(await page.locator('[data-matrix="MuRuRzT"]').isVisible()).toBe(false);
    await page.locator('h1').click();
    await page.keyboard.press('ArrowLeft');
    await updated(page);
    expect(await page.locator('.steps__label').textContent()).toBe('Step 5 of 6');
    expect(await page.locator('#panel-Mu').getAttribute('class')).toMatch(/is-current/);
    expect(await page.locator('[data-matrix="MuRuRzT"]').isVisible()).toBe(true);
    expect(await page.locator('[data-matrix="C"]').isVisible()).toBe(false);
    await page.keyboard.press('p');
    expect(await page.locator('.lesson__prose').isVisible()).toBe(true);
    await page.keyboard.press('?');
    expect(await page.locator('dialog.help').isVisible()).toBe(true);
    await page.keyboard.press('Escape');
    expect(await page.locator('dialog.help').isVisible()).toBe(false);
    await close();
  });

  it('works from the keyboard alone: Tab to θ, arrow keys move it and C follows', async () => {
    const { page, close } = await open('/lessons/camera/?lang=en');
    let guard = 0;
    while (guard++ < 40) {
      await page.keyboard.press('Tab');
      if (await page.evaluate(() => (document.activeElement as HTMLInputElement | null)?.name === 'theta')) break;
    }
    expect(await page.evaluate(() => (document.activeElement as HTMLInputElement).name)).toBe('theta');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    expect(await page.inputValue('input[name="theta"]')).toBe('32');
    expect(await values(page, 'C')).toBeCloseToArray(toRows(cameraMatrix(8, 32 * rad, 60 * rad)), 1e-12);
    // focusing a live entry lights up its symbolic entry in the slide's formula
    await page.locator('[data-matrix="C"] td[data-entry="2-3"]').focus();
    expect(await page.locator('#panel-C .panel__formula .is-linked').count()).toBeGreaterThan(0);
    await close();
  });

  it('shows the transposed and memory readings of the same matrix', async () => {
    const { page, close } = await open('/lessons/camera/?lang=en');
    // each cell's text and exactness mark, row by row
    const grid = () => page.locator('[data-matrix="C"] tr').evaluateAll((trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => `${td.textContent}${td.classList.contains('is-exact') ? ' exact' : ''}`)));
    const written = await grid();
    await page.locator('label[for="view-transposed"]').click();
    await expect.poll(grid).toEqual(written[0]!.map((_, c) => written.map((row) => row[c]!)));
    await page.locator('label[for="view-memory"]').click();
    const cells = await page.locator('[data-matrix="C"] td').evaluateAll((tds) => tds.map((td) => (td as HTMLElement).dataset.label));
    expect(cells.slice(0, 5)).toEqual(['m[0]', 'm[1]', 'm[2]', 'm[3]', 'm[4]']);
    // memory m[1] is M21 (column-major)
    expect(await page.locator('[data-matrix="C"] td').nth(1).getAttribute('data-entry')).toBe('2-1');
    await page.locator('label[for="view-transposed"]').click();
    expect(await page.locator('[data-matrix="C"] tr').nth(0).locator('td').nth(1).getAttribute('data-entry')).toBe('2-1');
    await close();
  });

  it('without WebGL the formulas, controls and a clear message still show', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.locator('input[name="theta"]').fill('90');
    await expect.poll(async () => (await values(page, 'C'))[0]![0]).toBeCloseTo(-1, 12);
    expect(await page.locator('.panel__formula .katex').count()).toBeGreaterThan(5);
    expect(problems).toEqual([]);
    await close();
  });

  it('says when the WebGL context is lost and comes back when it is restored', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en');
    await sceneReady(page);
    // the canvas belongs to the rendering worker: the kit asks it to lose its context (WEBGL_lose_context)
    await page.evaluate(() => document.getElementById('viewport')!.dispatchEvent(new CustomEvent('simulate-context', { detail: 'lose' })));
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL context was lost/);
    // the formulas keep working meanwhile
    await page.locator('input[name="theta"]').fill('0');
    await expect.poll(async () => (await values(page, 'C'))[0]![1]).toBeCloseTo(1, 12);
    await page.evaluate(() => document.getElementById('viewport')!.dispatchEvent(new CustomEvent('simulate-context', { detail: 'restore' })));
    await expect.poll(() => page.locator('.viewport__message').isVisible()).toBe(false);
    // the restored context draws again (no new revision: the same update, redrawn)
    await expect.poll(async () => (await pixelStats(page, await canvas(page).screenshot())).colours).toBeGreaterThan(20);
    const stats = await pixelStats(page, await canvas(page).screenshot());
    expect(stats.colours).toBeGreaterThan(20);
    // WebGL's own "context lost" notice is expected here; nothing else may be logged
    expect(problems.filter((p) => !/CONTEXT_LOST_WEBGL|context lost/i.test(p))).toEqual([]);
    await close();
  });

  it('the number field rejects text that is not a number, keeps the last valid value and says why', async () => {
    const { page, close } = await open('/lessons/camera/?lang=en');
    const field = page.locator('[data-param="theta"] input.control__number');
    const before = await values(page, 'C');
    await field.fill('');
    await field.press('Enter');
    await field.blur();
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toBe('The field is empty: the last valid value, 30°, is kept.');
    expect(await values(page, 'C')).toEqual(before);
    await field.fill('400');
    await field.press('Enter');
    // θ wraps (400° is the same direction as 40°); φ would be clamped
    expect(await page.inputValue('input[name="theta"]')).toBe('40');
    // and the field says so: nothing changes silently
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toBe('400° is outside the allowed range, −180° to 180°: 40° is used.');
    await close();
  });
});
