// The projection lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math, M_P, w and the
// divide for the probe, ∞ in the URL (dx=inf), one to three vanishing points on the cube grid,
// the parallel mode, the w = 0 and all-infinite degenerate cases, the exercises.
import { afterAll, describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright';
import { perspective, perspective3 } from '../../src/math/projection';
import { toRows } from '../../src/math/mat4';
import { mat4 as glMat4 } from 'gl-matrix';
import { closeBrowser, open } from './support';
import { pixelDifference } from './pixels';
import { dataValues, lessonValues, mainCanvas, sceneReady, drawn, updated } from './lesson-contract';

afterAll(closeBrowser);
// The contract opens three pages in one test (axe, screenshots); on the shared 2-core machine with
// SwiftShader that can pass 60 s under load, so this file allows each test two minutes.
vi.setConfig({ testTimeout: 120_000 });

const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[] | number[][] | null;
const status = (page: Page) => page.locator('[role="status"]').first();

lessonValues({
  slug: 'projection',
  control: { name: 'd', value: '4.5' },
  changes: { matrix: 'MP', expected: toRows(perspective(4.5)!) },
  restore: {
    query: 'mode=perspective&d=2.5&p=1,-2,4&dx=2&dy=inf&dz=1&lang=fr&step=3',
    inputs: { d: '2.5', 'p-x': '1', 'p-y': '-2', 'p-z': '4' },
    matrix: { name: 'MP3', expected: toRows(perspective3(2, Infinity, 1)!) },
  },
});

describe('projection lesson: what is its own', () => {
  it('the probe goes through M_P step by step: P_h = (x, y, z, z/d), then P_d = (d·x/z, d·y/z, d); conv=opengl puts gl-matrix’s perspective beside it and the NDC beside P_d', async () => {
    const { page, close } = await open('/lessons/projection/?d=2&p=3,-1,4&lang=en&conv=opengl');
    expect(await values(page, 'Po')).toEqual([3, -1, 4, 1]);
    expect(await values(page, 'Ph')).toBeCloseToArray([3, -1, 4, 2], 1e-15);
    expect(await values(page, 'w')).toBeCloseToArray([2], 1e-15);
    expect(await values(page, 'Pd')).toBeCloseToArray([1.5, -0.5, 2], 1e-15);
    // the intro's live x_d follows
    expect(await page.locator('[data-live="xd"]').first().textContent()).toBe('1.50');
    // the frustum through the square of half-side 3 on z = d = 2: near 2, far 10; the probe in OpenGL's eye frame (3, −1, −4)
    const gl = glMat4.perspective(new Float64Array(16), 2 * Math.atan(3 / 2), 1, 2, 10);
    expect(await values(page, 'MPgl')).toBeCloseToArray(toRows(Float64Array.from(gl)), 1e-12);
    const clip = [0, 1, 2, 3].map((i) => gl[i]! * 3 + gl[4 + i]! * -1 + gl[8 + i]! * -4 + gl[12 + i]!);
    expect(await values(page, 'Pndc')).toBeCloseToArray([clip[0]! / clip[3]!, clip[1]! / clip[3]!, clip[2]! / clip[3]!], 1e-12);
    // x, y are P_d's over 3; WebGPU's matrix is not shown under opengl
    expect(await values(page, 'Pndc')).toBeCloseToArray([0.5, -1 / 6, 0.25], 1e-12);
    expect(await page.locator('[data-matrix="Pndc"]').isVisible()).toBe(true);
    expect(await page.locator('[data-matrix="MPzo"]').isVisible()).toBe(false);
    await close();
  });

  it('∞ is written inf in the URL; choosing d_x and d_y gives two vanishing points and changes the picture', async () => {
    const { page, problems, close } = await open('/lessons/projection/?lang=en', { width: 640, height: 700 });
    await sceneReady(page);
    expect(await values(page, 'Fx')).toBeNull();
    expect(await values(page, 'Fz')).toBeCloseToArray([0, 0, 2], 0);
    const before = await mainCanvas(page).screenshot();
    await page.check('#param-dx-2');
    await page.check('#param-dy-4');
    await page.check('#param-dz-inf');
    await drawn(page);
    expect(await values(page, 'Fx')).toBeCloseToArray([2, 0, 0], 0);
    expect(await values(page, 'Fy')).toBeCloseToArray([0, 4, 0], 0);
    expect(await values(page, 'Fz')).toBeNull();
    expect(await values(page, 'MP3')).toBeCloseToArray(toRows(perspective3(2, 4, Infinity)!), 0);
    expect(await page.locator('[data-exercise="two-points"]').getAttribute('class')).toMatch(/is-done/);
    await page.waitForFunction(() => location.search.includes('dx=2&dy=4&dz=inf'));
    const after = await mainCanvas(page).screenshot();
    expect(await pixelDifference(page, before, after), 'share of pixels changed').toBeGreaterThan(0.005);
    // three finite distances: three vanishing points
    await page.check('#param-dz-1');
    await expect.poll(() => values(page, 'Fz')).toEqual([0, 0, 1]);
    expect(await page.locator('article.prose [data-live="count"]').first().textContent()).toBe('3');
    expect(problems).toEqual([]);
    await close();
  });

  it('parallel: w = 1, the probe drops straight onto z = 0 and no line vanishes', async () => {
    const { page, close } = await open('/lessons/projection/?p=3,-1,4&dx=1&lang=en');
    await page.check('#param-mode-parallel');
    await expect.poll(() => values(page, 'w')).toEqual([1]);
    expect(await values(page, 'Pd')).toEqual([3, -1, 0]);
    for (const f of ['Fx', 'Fy', 'Fz']) expect(await values(page, f), f).toBeNull();
    expect(await values(page, 'Mpar')).toEqual([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]]);
    await close();
  });

  it('a point at z = 0 (w = 0) is announced as degenerate and no panel reads NaN', async () => {
    const { page, problems, close } = await open('/lessons/projection/?p=1,2,0&lang=en');
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/w = 0/);
    expect(await values(page, 'w')).toEqual([0]);
    expect(await values(page, 'Pd')).toBeNull();
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|Infinity|undefined/);
    expect(await page.locator('article.prose').textContent()).not.toMatch(/NaN|undefined/);
    // x_d, y_d, w; the conventions' section (hidden under the course's): fovy, near, far, P_d, P_ndc; vanishing points
    expect(await page.locator('[data-live]').allTextContents()).toEqual(['—', '—', '0', '90°', '3', '10', '—', '—', '1']);
    // moving the point off the plane of the centre clears the announcement
    await page.locator('input[name="p-z"]').fill('2');
    await expect.poll(() => page.locator('[data-status="degenerate"]').count()).toBe(0);
    expect(problems).toEqual([]);
    await close();
  });

  it('d_x = d_y = d_z = ∞ is announced: the last row of the three-axis M_P is zero', async () => {
    const { page, close } = await open('/lessons/projection/?dx=inf&dy=inf&dz=inf&lang=fr');
    await expect.poll(() => status(page).textContent()).toMatch(/dernière ligne/);
    expect(((await values(page, 'MP3')) as number[][])[3]).toEqual([0, 0, 0, 0]);
    await close();
  });

  it('the exercises give instant feedback', async () => {
    const { page, close } = await open('/lessons/projection/?lang=en');
    await page.check('#exercise-w-d-over-z');
    expect(await page.locator('[data-exercise="w"]').getAttribute('class')).toMatch(/is-wrong/);
    await page.check('#exercise-w-z-over-d');
    expect(await page.locator('[data-exercise="w"]').getAttribute('class')).toMatch(/is-done/);
    const image = page.locator('[data-exercise="image"]');
    expect(await image.getAttribute('class')).not.toMatch(/is-done/);
    await page.locator('[data-param="d"] input.control__number').fill('2');
    await page.locator('[data-param="d"] input.control__number').press('Enter');
    for (const [c, v] of [['x', '2'], ['y', '-1'], ['z', '4']] as const) {
      await page.locator(`input[name="p-${c}"]`).fill(v);
    }
    await expect.poll(() => image.getAttribute('class')).toMatch(/is-done/);
    await close();
  });

  it('presentation mode shows M_P and P_h at the matrix step, then w and P_d at the divide; the Thalès figure at its two steps only', async () => {
    const { page, close } = await open('/lessons/projection/?present=1&lang=en&step=3');
    expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
    const current = async (names: string[]) => {
      for (const name of names) expect(await page.locator(`#panel-${name}`).getAttribute('class'), name).toMatch(/is-current/);
      for (const name of ['MP', 'Ph', 'w', 'Pd', 'Po', 'MP3'].filter((n) => !names.includes(n))) {
        expect(await page.locator(`#panel-${name}`).isVisible(), `${name} hidden`).toBe(false);
      }
    };
    await current(['MP', 'Ph']);
    const figure = page.locator('.projection-diagram');
    expect(await figure.isVisible()).toBe(false);
    await page.locator('h1').click();
    await page.keyboard.press('ArrowRight');
    await updated(page);
    expect(await page.locator('.steps__label').textContent()).toBe('Step 5 of 7');
    await current(['w', 'Pd']);
    // back to the one-axis step, then Thalès: the figure is beside the view, in the side column, not in the drawer
    for (const label of ['Step 4 of 7', 'Step 3 of 7', 'Step 2 of 7']) {
      await page.keyboard.press('PageUp');
      await updated(page);
      expect(await page.locator('.steps__label').textContent()).toBe(label);
    }
    await expect.poll(() => figure.isVisible()).toBe(true);
    expect(await figure.evaluate((f) => f.closest('.lesson__side') !== null)).toBe(true);
    await current(['Po']);
    await page.keyboard.press('End');
    await updated(page);
    expect(await page.locator('.steps__label').textContent()).toBe('Step 7 of 7');
    await current(['Fx', 'Fy', 'Fz']);
    expect(await figure.isVisible()).toBe(false);
    await close();
  });
});
