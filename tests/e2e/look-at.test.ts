// The look-at lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts): its control and URL against src/math, the slide's
// picture is the fixed picture upside down, N ∥ k is announced and drawn without U, C and O′ can
// be dragged (src/three/drag.ts), and the link opens the camera lesson at the same position.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { PerspectiveCamera, Vector3 } from 'three';
import { cameraMatrix, lookAtMatrix } from '../../src/math/camera';
import { toRows } from '../../src/math/mat4';
import type { Vec3 } from '../../src/math/types';
import { mat4 as glMat4 } from 'gl-matrix';
import { closeBrowser, open } from './support';
import { dataValues, lessonValues, settled, mainCanvas as canvas, sceneReady, drawn } from './lesson-contract';
import { HOME } from '../../lessons/look-at/scene';

afterAll(closeBrowser);

const rad = Math.PI / 180;
/** Timeout of this file's own tests that draw and compare pictures (SwiftShader is slow on a busy machine). */
const SLOW = 120_000;
const C = (eye: Vec3, target: Vec3 = [0, 0, 0]) => toRows(lookAtMatrix(eye, target)!);
const eyeOf = async (page: Page) => Promise.all(['x', 'y', 'z'].map((c) => page.inputValue(`input[name="eye-${c}"]`)));

lessonValues({
  slug: 'look-at',
  control: { name: 'eye-x', value: '-4' },
  changes: { matrix: 'C', expected: C([-4, 3.5, 4]) },
  restore: {
    query: 'eye=2,-5,3&target=1,0.5,-1&lang=fr&step=2',
    inputs: { 'eye-x': '2', 'eye-y': '-5', 'eye-z': '3', 'target-x': '1', 'target-y': '0.5', 'target-z': '-1' },
    matrix: { name: 'C', expected: C([2, -5, 3], [1, 0.5, -1]) },
  },
});

/** The rectangle of an inset in canvas CSS px from the BOTTOM-left, as the scene writes it on the inset's caption. */
async function insetRect(page: Page, k: number): Promise<{ x: number; y: number; w: number; h: number }> {
  const rect = await page.locator('#viewport .viewport__caption').nth(k).getAttribute('data-rect');
  const [x, y, w, h] = rect!.split(',').map(Number) as [number, number, number, number];
  return { x, y, w, h };
}

/**
 * Share of pixels of the left inset that differ from the right inset flipped top to bottom
 * (flip = true) or as it is (flip = false), over the insets' inner part (a margin keeps the
 * borders out).
 */
async function insetDifference(page: Page, flip: boolean): Promise<number> {
  const [ra, rb] = [await insetRect(page, 0), await insetRect(page, 1)];
  const png = (await canvas(page).screenshot()).toString('base64');
  return page.evaluate(async ({ png, ra, rb, flip }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${png}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d', { willReadFrequently: true })!;
    ctx.drawImage(img, 0, 0);
    const m = 6;
    const w = Math.min(ra.w, rb.w) - 2 * m, h = Math.min(ra.h, rb.h) - 2 * m;
    // rectangles are measured from the bottom of the canvas: the top row is height − y − h
    const A = ctx.getImageData(ra.x + m, img.height - ra.y - ra.h + m, w, h).data;
    const B = ctx.getImageData(rb.x + m, img.height - rb.y - rb.h + m, w, h).data;
    let diff = 0;
    for (let y = 0; y < h; y++) {
      const yb = flip ? h - 1 - y : y;
      for (let x = 0; x < w; x++) {
        const i = (y * w + x) * 4, j = (yb * w + x) * 4;
        if (Math.abs(A[i]! - B[j]!) + Math.abs(A[i + 1]! - B[j + 1]!) + Math.abs(A[i + 2]! - B[j + 2]!) > 60) diff++;
      }
    }
    return diff / (w * h);
  }, { png, ra, rb, flip });
}

/** Where a world point is drawn in the main view at its home pose (HOME in scene.ts, the viewport's fov 40°). */
async function screenPoint(page: Page, p: Vec3): Promise<{ x: number; y: number }> {
  const box = (await canvas(page).boundingBox())!;
  const camera = new PerspectiveCamera(40, box.width / box.height, 0.1, 500);
  camera.up.set(0, 0, 1);
  camera.position.set(...HOME.position);
  camera.lookAt(...HOME.target);
  camera.updateMatrixWorld();
  const v = new Vector3(...p).project(camera);
  return { x: box.x + ((v.x + 1) / 2) * box.width, y: box.y + ((1 - v.y) / 2) * box.height };
}

describe('look-at lesson: what is its own', () => {
  // the insets show from the slide's V (step 3) and the fixed V′ (step 5) on: these open on the last step, C
  it('the slide’s frame gives the fixed picture flipped top to bottom (left inset vs right inset)', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?lang=en&step=5');
    await sceneReady(page);
    expect(await dataValues(page, 'UVN')).toEqual([expect.closeTo(1, 12)]);
    expect(await dataValues(page, 'UVNfix')).toEqual([expect.closeTo(-1, 12)]);
    const V = (await dataValues(page, 'V')) as number[];
    expect(await dataValues(page, 'Vfix')).toBeCloseToArray(V.map((x) => -x), 1e-15);
    const flipped = await insetDifference(page, true);
    const straight = await insetDifference(page, false);
    // the letters i, j, k stay readable and the lighting is mirrored too: not pixel-exact, but close
    expect(flipped, 'left inset vs the right one flipped').toBeLessThan(0.04);
    expect(straight, 'left inset vs the right one as it is').toBeGreaterThan(3 * flipped + 0.02);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('N ∥ k is announced as degenerate, drawn without U or pictures, and never reads NaN', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?eye=0,0,5&target=0,0,0&lang=en&step=5');
    await sceneReady(page);
    const status = page.locator('[data-status="degenerate"]');
    await expect.poll(() => status.textContent()).toMatch(/straight above O′.*N ∧ k = 0/);
    expect(await dataValues(page, 'N')).toEqual([0, 0, -1]);
    for (const name of ['U', 'V', 'Vfix', 'C', 'Cslide']) expect(await dataValues(page, name), name).toBeNull();
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    // (the prose itself says "undefined" in words: only the live values are checked there)
    for (const live of await page.locator('[data-live]').allTextContents()) expect(live).not.toMatch(/NaN|undefined|Infinity/);
    // no inset: their captions are hidden; the view still shows the scene (N, the ring, the teapot)
    expect(await page.locator('#viewport .viewport__caption:visible').count()).toBe(0);
    const picture = await canvas(page).screenshot();
    // one step off the vertical: the frame, the matrix and both pictures come back
    await page.locator('input[name="eye-x"]').fill('0.1');
    await expect.poll(() => page.locator('[data-status="degenerate"]').count()).toBe(0);
    expect(await dataValues(page, 'C')).toBeCloseToArray(C([0.1, 0, 5]), 1e-12);
    // the captions come back with the scene's answer (its worker may be busy with a still for print)
    await expect.poll(() => page.locator('#viewport .viewport__caption:visible').count()).toBe(2);
    await drawn(page);
    const { pixelDifference } = await import('./pixels');
    expect(await pixelDifference(page, picture, await canvas(page).screenshot())).toBeGreaterThan(0.02);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('C = O′ is degenerate too: no N', async () => {
    const { page, close } = await open('/lessons/look-at/?eye=1,1,1&target=1,1,1&lang=fr');
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/confondus/);
    expect(await dataValues(page, 'N')).toBeNull();
    await close();
  }, SLOW);

  it('the eye C can be dragged in the 3D view; the controls, the URL and C follow', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?lang=en');
    await sceneReady(page);
    const before = await eyeOf(page);
    const start = await screenPoint(page, [6, 3.5, 4]);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x - 40, start.y + 30, { steps: 4 });
    await page.mouse.move(start.x - 80, start.y + 60, { steps: 4 });
    await page.mouse.up();
    const after = await settled(page, () => eyeOf(page), before);
    expect(after).not.toEqual(before);
    const eye = after.map(Number) as unknown as Vec3;
    expect(await dataValues(page, 'C')).toBeCloseToArray(C(eye), 1e-12);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`eye=${after.join(',')}`);
    // a press on empty ground orbits the view and moves no point
    const box = (await canvas(page).boundingBox())!;
    await page.mouse.move(box.x + 40, box.y + 40);
    await page.mouse.down();
    await page.mouse.move(box.x + 90, box.y + 60, { steps: 4 });
    await page.mouse.up();
    expect(await settled(page, () => eyeOf(page))).toEqual(after);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('a point hidden behind an inset cannot be grabbed through it', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?lang=en&step=5');
    await sceneReady(page);
    const box = (await canvas(page).boundingBox())!;
    const inset = await insetRect(page, 0);
    // an eye position of the grid (step 2) that the main view draws well inside the left inset
    const inside = async (q: Vec3) => {
      const s = await screenPoint(page, q);
      const x = s.x - box.x, fromBottom = box.y + box.height - s.y;
      return x > inset.x + 15 && x < inset.x + inset.w - 15 && fromBottom > inset.y + 15 && fromBottom < inset.y + inset.h - 15;
    };
    let hidden: Vec3 | null = null;
    for (let x = -8; x <= 8 && !hidden; x += 2) for (let y = -8; y <= 8 && !hidden; y += 2) for (let z = -8; z <= 8 && !hidden; z += 2) if (await inside([x, y, z])) hidden = [x, y, z];
    expect(hidden, 'an eye position behind the left inset').not.toBeNull();
    for (const [k, c] of ['x', 'y', 'z'].entries()) await page.locator(`input[name="eye-${c}"]`).fill(String(hidden![k]));
    await drawn(page);
    const p = await screenPoint(page, hidden!);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 60, p.y - 40, { steps: 4 });
    await page.mouse.up();
    expect(await settled(page, () => eyeOf(page))).toEqual(hidden!.map(String));
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the link opens the camera lesson at the same position, with the same C', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?eye=0,6,0&target=0,0,0&lang=en');
    // (leaving while the 3D view still loads would abort its requests: that is not what is tested here)
    await sceneReady(page);
    const link = page.locator('a[href^="../camera/"]');
    await expect.poll(() => link.getAttribute('href')).toBe('../camera/?rho=6&theta=90&phi=90&lang=en');
    const here = await dataValues(page, 'C');
    expect(here).toBeCloseToArray(toRows(cameraMatrix(6, 90 * rad, 90 * rad)), 1e-12);
    // the aimed point moved off O: the note says the camera lesson aims at O, the eye is taken relative to O′
    await page.locator('input[name="target-z"]').fill('1');
    await expect.poll(() => link.getAttribute('href')).toBe('../camera/?rho=6.1&theta=90&phi=99&lang=en');
    expect(await page.locator('[data-live="cameraNote"]').textContent()).toMatch(/always aims at O/);
    await page.locator('input[name="target-z"]').fill('0');
    await expect.poll(() => link.getAttribute('href')).toBe('../camera/?rho=6&theta=90&phi=90&lang=en');
    await link.click();
    await page.waitForURL(/\/lessons\/camera\//);
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached' }); // its text loads first
    expect(await page.inputValue('input[name="rho"]')).toBe('6');
    expect(await dataValues(page, 'C')).toBeCloseToArray(here as number[][], 1e-12);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the language switch changes the text, the captions and the link’s language; conv=webgpu shows gl-matrix’s lookAt and goes along the link', async () => {
    const { page, close } = await open('/lessons/look-at/?lang=fr&step=5&conv=webgpu');
    await sceneReady(page);
    expect(await page.locator('h1').textContent()).toBe('Choisir la direction de visée');
    expect(await page.locator('#viewport .viewport__caption').first().textContent()).toMatch(/diapositive/);
    await page.getByRole('button', { name: 'English' }).click();
    await expect.poll(() => page.locator('h1').textContent()).toBe('Choosing where to look');
    // the captions come from the scene (in its worker): they follow a message later
    await expect.poll(() => page.locator('#viewport .viewport__caption').first().textContent()).toMatch(/slide/);
    await expect.poll(() => page.locator('a[href^="../camera/"]').getAttribute('href')).toMatch(/lang=en&conv=webgpu$/);
    // the default eye (6, 3.5, 4) and aimed point O, in the y-up world (x, y, z) → (y, z, x)
    expect(await page.locator('[data-matrix="View"]').isVisible()).toBe(true);
    expect(await dataValues(page, 'View')).toBeCloseToArray(toRows(Float64Array.from(glMat4.lookAt(new Float64Array(16), [3.5, 4, 6], [0, 0, 0], [0, 1, 0]))), 1e-12);
    expect(await dataValues(page, 'eyeGL')).toEqual([3.5, 4, 6]);
    await close();
  });
});
