// The coordinates lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts) — its control and URL against src/math, the
// spherical and cylindrical editors writing p back, dragging P in the 3D view, flipping an axis
// of the triad, and the origin and z axis announced in role=status, never NaN.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { cartesianToCylindrical, cartesianToSpherical } from '../../src/math/coordinates';
import type { Vec3 } from '../../src/math/types';
import { closeBrowser, open } from './support';
import { dataValues, settled, lessonValues, mainCanvas, sceneReady, drawn } from './lesson-contract';
import { densestColour, pixelDifference } from './pixels';

afterAll(closeBrowser);

const deg = (rad: number) => (rad / Math.PI) * 180;
const spherical = (p: Vec3) => {
  const s = cartesianToSpherical(p);
  return [s.rho, deg(s.theta), deg(s.phi)];
};
const cylindrical = (p: Vec3) => {
  const c = cartesianToCylindrical(p);
  return [c.r, deg(c.theta), c.z];
};
const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[];

lessonValues({
  slug: 'coordinates',
  control: { name: 'p-x', value: '-3' },
  changes: { matrix: 'spherical', expected: spherical([-3, 1.5, 2]) },
  restore: {
    query: 'p=-1.5,2,0.5&flip=y&lang=fr',
    inputs: { 'p-x': '-1.5', 'p-y': '2', 'p-z': '0.5' },
    matrix: { name: 'cylindrical', expected: cylindrical([-1.5, 2, 0.5]) },
  },
});

/** Centre of the point marker P (colour #b8323f) in page coordinates, from a screenshot of the canvas. */
async function markerCentre(page: Page): Promise<{ x: number; y: number }> {
  // the disk, not the thin strokes of the label "P": the densest spot of its colour
  const found = await densestColour(page, mainCanvas(page), [184, 50, 63]);
  expect(found.hits, 'the marker of P is drawn').toBeGreaterThan(30);
  return found;
}

describe('coordinates lesson: what is its own', () => {
  it('the spherical and cylindrical editors rewrite p; the three forms stay in sync', async () => {
    const { page, problems, close } = await open('/lessons/coordinates/?lang=en');
    await sceneReady(page);
    // ρ = 1 in the direction of (2, 1.5, 2): p/‖p‖, snapped by the kit to p's 0.01 grid
    const rho = page.locator('input[data-edit-number="sph-rho"]');
    await rho.fill('1');
    await rho.press('Enter');
    await expect.poll(() => values(page, 'p')).toEqual([0.62, 0.47, 0.62]);
    expect(await page.inputValue('input[name="p-x"]')).toBe('0.62');
    expect(await values(page, 'spherical')).toBeCloseToArray(spherical([0.62, 0.47, 0.62]), 1e-12);
    expect(await values(page, 'cylindrical')).toBeCloseToArray(cylindrical([0.62, 0.47, 0.62]), 1e-12);
    // θ = 90° in cylindrical form keeps r and z: P goes onto the plane Oyz
    const theta = page.locator('input[data-edit-number="cyl-theta"]');
    await theta.fill('90');
    await theta.press('Enter');
    await expect.poll(async () => (await values(page, 'p'))[0]).toBe(0);
    const p = await values(page, 'p');
    expect(p[1]).toBeCloseTo(Math.hypot(0.62, 0.47), 2);
    expect(p[2]).toBe(0.62);
    // the other editor follows, and the URL holds p alone
    expect(Number(await page.inputValue('input[data-edit-number="sph-theta"]'))).toBe(90);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`p=0,${p[1]},0.62`);
    expect(problems).toEqual([]);
    await close();
  });

  it('P can be dragged in the 3D view: p, its other forms and the URL follow', async () => {
    const { page, problems, close } = await open('/lessons/coordinates/?lang=en');
    await sceneReady(page);
    const before = await values(page, 'p');
    const { x, y } = await markerCentre(page);
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 30, y + 20, { steps: 4 });
    await page.mouse.move(x - 60, y + 40, { steps: 4 });
    await page.mouse.up();
    const after = await settled(page, () => values(page, 'p'), before);
    expect(after).not.toEqual(before);
    expect(await values(page, 'spherical')).toBeCloseToArray(spherical(after as unknown as Vec3), 1e-12);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`p=${after.join(',')}`);
    expect(problems).toEqual([]);
    await close();
  });

  it('flipping one axis makes the triad indirect: the triple product and the picture change', async () => {
    const { page, problems, close } = await open('/lessons/coordinates/?lang=en');
    await sceneReady(page);
    expect(await values(page, 'triple')).toEqual([1]);
    const before = await mainCanvas(page).screenshot();
    await page.locator('label[for="param-flip-z"]').click();
    await expect.poll(() => values(page, 'triple')).toEqual([-1]);
    expect(await dataValues(page, 'triad')).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, -1]]);
    expect(await page.locator('.prose').first().textContent()).toMatch(/\(i, j, −k\), which is indirect/);
    await drawn(page);
    expect(await pixelDifference(page, before, await mainCanvas(page).screenshot()), 'share of pixels changed').toBeGreaterThan(0.002);
    await page.locator('label[for="param-flip-x"]').click();
    await expect.poll(() => dataValues(page, 'triad')).toEqual([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]);
    expect(await values(page, 'triple')).toEqual([-1]);
    expect(problems).toEqual([]);
    await close();
  });

  it('the origin and the z axis are announced in role=status (θ undefined), never NaN', async () => {
    const { page, problems, close } = await open('/lessons/coordinates/?p=0,0,0&lang=en');
    const status = page.locator('[role="status"] [data-status="info"]');
    await expect.poll(() => status.textContent()).toMatch(/origin O: ρ = 0, and neither θ nor φ is defined/);
    expect(await values(page, 'spherical')).toEqual([0, 0, 0]);
    await sceneReady(page);
    await page.locator('input[name="p-z"]').fill('-2');
    await expect.poll(() => status.textContent()).toMatch(/on the z axis: r = 0, so the azimuth θ is undefined/);
    expect(await values(page, 'spherical')).toEqual([2, 0, 180]);
    expect(await values(page, 'cylindrical')).toEqual([0, 0, -2]);
    for (const sel of ['.panels', '.lesson__prose']) expect(await page.locator(sel).textContent(), sel).not.toMatch(/NaN|Infinity/);
    const editorValues = await page.locator('.coord-editors input.control__number').evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value));
    expect(editorValues).toEqual(['2', '0', '180', '0', '0', '-2']);
    await page.locator('input[name="p-x"]').fill('1');
    await expect.poll(() => page.locator('[role="status"] [data-status]').count()).toBe(0);
    expect(problems).toEqual([]);
    await close();
  });

  it('an exercise answers at once: P on the negative y axis at distance 3', async () => {
    const { page, close } = await open('/lessons/coordinates/?p=0,-3,0&lang=en');
    await expect.poll(() => page.locator('[data-exercise="minus-y"]').getAttribute('class')).toMatch(/is-done/);
    expect(await page.locator('[data-exercise="minus-y"] .exercise__feedback').textContent()).toMatch(/θ\s*=\s*−90°/);
    await page.locator('label[for="exercise-cyclic-jik"]').click();
    expect(await page.locator('[data-exercise="cyclic"]').getAttribute('class')).toMatch(/is-wrong/);
    await page.locator('label[for="exercise-cyclic-jki"]').click();
    expect(await page.locator('[data-exercise="cyclic"]').getAttribute('class')).toMatch(/is-done/);
    await close();
  });

  it('without WebGL the panels, x, y, z and the spherical editors still work', async () => {
    const { page, problems, close } = await open('/lessons/coordinates/?lang=en', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.locator('input[name="p-y"]').fill('-1.5');
    await expect.poll(() => values(page, 'cylindrical')).toEqual(cylindrical([2, -1.5, 2]));
    // the editors are page DOM: they write p without the 3D view
    await page.locator('input[data-edit-number="cyl-z"]').fill('1');
    await page.locator('input[data-edit-number="cyl-z"]').press('Enter');
    await expect.poll(async () => (await values(page, 'p'))[2]).toBe(1);
    expect(problems).toEqual([]);
    await close();
  });
});
