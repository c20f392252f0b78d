// The frames lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math, the presets
// and the vector controls kept in step, what the page says when the frame is not orthonormal,
// the flat (degenerate) triad, the camera frame as one more frame, dragging P in the 3D view.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { PerspectiveCamera, Vector3 } from 'three';
import { frameMatrix } from '../../src/math/frames';
import { toRows } from '../../src/math/mat4';
import type { Vec3 } from '../../src/math/types';
import { PRESETS } from '../../lessons/frames/presets';
import { HOME_FOV, homePose } from '../../lessons/frames/view';
import { closeBrowser, open, url } from './support';
import { dataValues, lessonValues, settled, mainCanvas, sceneReady } from './lesson-contract';
import { pixelStats } from './pixels';

afterAll(closeBrowser);

// Several people share this machine and one `vite preview` lock: make sure the server answering
// is serving THIS build, or every check below would be about someone else's files.
beforeAll(async () => {
  const dist = resolve(process.env.DIST_DIR ?? 'dist');
  const served = await (await fetch(url('/lessons/frames/'))).text();
  expect(served, `the preview server is not serving ${dist}`).toBe(readFileSync(resolve(dist, 'lessons/frames/index.html'), 'utf8'));
});

const rowsC = (f: { U: Vec3; V: Vec3; N: Vec3; origin: Vec3 }) => toRows(frameMatrix(f.U, f.V, f.N, f.origin));
const vector = async (page: Page, name: string) => (await dataValues(page, name)) as number[];
const checkedPreset = (page: Page) => page.locator('input[name="preset"]:checked').getAttribute('value');
const statusText = (page: Page) => page.locator('[role="status"]').first().textContent();

lessonValues({
  slug: 'frames',
  control: { name: 'U-x', value: '1.5' },
  changes: { matrix: 'C', expected: rowsC({ ...PRESETS.object, U: [1.5, 0.6, 0] }) },
  restore: {
    query: 'preset=custom&U=1,0,0&V=0,1,0&N=0,0,-1&origin=1,2,0.5&p=0.5,-1,1.5&lang=fr&step=3',
    inputs: { 'U-x': '1', 'N-z': '-1', 'origin-y': '2', 'p-x': '0.5' },
    matrix: { name: 'C', expected: rowsC({ U: [1, 0, 0], V: [0, 1, 0], N: [0, 0, -1], origin: [1, 2, 0.5] }) },
  },
  // the first step draws the world frame alone: the object's frame, which U-x moves, comes at the second
  step: 1,
});

describe('frames lesson: what is its own', () => {
  it('a preset fills U, V, N and O; editing a vector makes the choice “your own”; the camera preset gives P_OCS = P_CCS', async () => {
    const { page, problems, close } = await open('/lessons/frames/?lang=en');
    expect(await checkedPreset(page)).toBe('object');
    expect(await statusText(page)).toMatch(/Orthonormal, direct/);
    await page.locator('label[for="param-preset-skewed"]').click();
    await expect.poll(() => vector(page, 'V')).toEqual([...PRESETS.skewed.V]);
    expect(await dataValues(page, 'C')).toBeCloseToArray(rowsC(PRESETS.skewed), 1e-15);
    expect(await page.inputValue('input[name="V-x"]')).toBe('0');
    // what breaks, said in role=status: not a rotation, inverse ≠ transpose, lengths and angles
    const skewed = await statusText(page);
    expect(skewed).toMatch(/not orthogonal/);
    expect(skewed).toMatch(/inverse is not its transpose/);
    expect(skewed).toMatch(/neither lengths nor angles/);
    const back = await vector(page, 'pBack');
    expect(back).not.toBeCloseToArray(await vector(page, 'pWorld'), 1e-3);
    // one component changed by hand: no longer a preset
    await page.locator('input[name="U-z"]').fill('0.5');
    await expect.poll(() => checkedPreset(page)).toBe('custom');
    await expect.poll(() => page.evaluate(() => location.search)).toMatch(/preset=custom/);
    // the camera's own frame: the object frame on the CCS
    await page.locator('label[for="param-preset-camera"]').click();
    await expect.poll(() => vector(page, 'origin')).toEqual([...PRESETS.camera.origin]);
    expect(await vector(page, 'pObject')).toBeCloseToArray(await vector(page, 'pCamera'), 1e-12);
    expect(await statusText(page)).toMatch(/indirect/);
    expect(await dataValues(page, 'det')).toBeCloseToArray([-1], 1e-12);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|Infinity|undefined/);
    expect(problems).toEqual([]);
    await close();
  });

  it('a URL naming only a preset opens on it; typing a preset’s values selects it again', async () => {
    const { page, close } = await open('/lessons/frames/?preset=scaled&lang=fr');
    await expect.poll(() => vector(page, 'N')).toEqual([...PRESETS.scaled.N]);
    expect(await statusText(page)).toMatch(/pas tous de longueur 1/);
    // R·Rᵀ is diagonal with the squared lengths
    const g = (await dataValues(page, 'RRt')) as number[][];
    expect([g[0]![0], g[1]![1], g[2]![2]]).toBeCloseToArray([1.5625, 0.64, 1.44], 1e-12);
    expect([g[0]![1], g[0]![2], g[1]![2]]).toBeCloseToArray([0, 0, 0], 1e-15);
    await expect.poll(() => page.evaluate(() => location.search)).toMatch(/U=1,0.75,0/);
    // back to N = (0, 0, 1) and V, U of the object frame: the choice follows
    for (const [name, value] of Object.entries({ 'N-z': '1', 'U-x': '0.8', 'U-y': '0.6', 'V-x': '-0.48', 'V-y': '0.64', 'V-z': '0.6' })) {
      await page.locator(`[data-param="${name.split('-')[0]}"] input.control__number`).nth('xyz'.indexOf(name.slice(-1))).fill(value);
    }
    await page.locator('[data-param="N"] input.control__number').nth(0).fill('0.36');
    await page.locator('[data-param="N"] input.control__number').nth(1).fill('-0.48');
    await page.locator('[data-param="N"] input.control__number').nth(2).fill('0.8');
    await expect.poll(() => checkedPreset(page)).toBe('object');
    expect(await statusText(page)).toMatch(/orthonormé direct/);
    await close();
  });

  it('a flat triad is announced as degenerate, C⁻¹ shows — and nothing reads NaN; the picture stays', async () => {
    const { page, problems, close } = await open('/lessons/frames/?preset=custom&U=1,0,0&V=0,1,0&N=1,1,0&lang=en');
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/coplanar/);
    expect(await page.getAttribute('[data-matrix="Cinv"]', 'data-values')).toBe('null');
    expect(await dataValues(page, 'det')).toEqual([0]);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|Infinity|undefined/);
    expect(await page.locator('[data-matrix="Cinv"]').textContent()).toMatch(/—/);
    // leave the flat triad: the status says what holds again
    await page.locator('input[name="N-z"]').fill('1');
    await expect.poll(() => page.locator('[data-status="degenerate"]').count()).toBe(0);
    expect(await statusText(page)).toMatch(/not orthogonal/);
    await sceneReady(page);
    const stats = await pixelStats(page, await mainCanvas(page).screenshot());
    expect(stats.colours).toBeGreaterThan(20);
    expect(problems).toEqual([]);
    await close();
  });

  it('P can be dragged in the 3D view: the p controls and P_WCS follow', async () => {
    const { page, problems, close } = await open('/lessons/frames/?lang=en');
    await sceneReady(page);
    const box = (await mainCanvas(page).boundingBox())!;
    // where P (1, 1, 2) is on screen, from the view's home pose
    const camera = new PerspectiveCamera(HOME_FOV, box.width / box.height, 0.1, 500);
    const home = homePose(box.width / box.height);
    camera.up.set(0, 0, 1);
    camera.position.set(...home.position);
    camera.lookAt(...home.target);
    camera.updateMatrixWorld();
    const ndc = new Vector3(1, 1, 2).project(camera);
    const x = box.x + ((ndc.x + 1) / 2) * box.width;
    const y = box.y + ((1 - ndc.y) / 2) * box.height;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 30, y - 20, { steps: 4 });
    await page.mouse.move(x + 60, y - 40, { steps: 4 });
    await page.mouse.up();
    const p = await settled(page, () => vector(page, 'pWorld'), [1, 1, 2]);
    expect(p).not.toEqual([1, 1, 2]);
    expect(await page.inputValue('input[name="p-x"]')).toBe(String(p[0]));
    // dragged on the step grid of the control, and P_OCS follows from C
    for (const c of p) expect(Math.abs(c * 10 - Math.round(c * 10))).toBeLessThan(1e-9);
    expect(problems).toEqual([]);
    await close();
  });
});
