// The quaternion-rotation lesson in a real browser: what is its own (the page contract is lessons-contract.test.ts): its control and URL against src/math,
// sections and presentation steps move together and show only their part, the annex's animation
// plays and pauses through its parameters, a zero axis is announced with no NaN, the axis tip can
// be dragged (src/three/drag.ts), and the page works without WebGL.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { PerspectiveCamera, Vector3 } from 'three';
import { fromAxisAngle, fromPitchYawRoll, mul, rotatePoint } from '../../src/math/quaternion';
import type { Vec3 } from '../../src/math/types';
import { closeBrowser, open } from './support';
import { dataValues, lessonValues, mainCanvas as canvas, sceneReady, settled, drawn } from './lesson-contract';
import { pixelDifference } from './pixels';
import { HOMES } from '../../lessons/quaternion-rotation/views';

afterAll(closeBrowser);

const rad = Math.PI / 180;
const SLOW = 120_000;
const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[] | null;
const axisOf = async (page: Page) => Promise.all(['x', 'y', 'z'].map((c) => page.inputValue(`input[name="axis-${c}"]`)));

lessonValues({
  slug: 'quaternion-rotation',
  control: { name: 'angle', value: '150' },
  changes: { matrix: 'pPrime', expected: [...rotatePoint(fromAxisAngle([0, -1, 1], 150 * rad)!, [1, 1, 1])!] },
  restore: {
    query: 'section=euler&pitch=10&yaw=-90&roll=35&order=rpy&lang=fr',
    inputs: { pitch: '10', yaw: '-90', roll: '35' },
    matrix: { name: 'qPYR', expected: [...fromPitchYawRoll(10 * rad, -90 * rad, 35 * rad)] },
  },
});

/** Where a world point is drawn in the main view at a section's home pose (views.ts, the viewport's fov 40°). */
async function screenPoint(page: Page, p: Vec3, section: keyof typeof HOMES): Promise<{ x: number; y: number }> {
  const box = (await canvas(page).boundingBox())!;
  const camera = new PerspectiveCamera(40, box.width / box.height, 0.1, 500);
  camera.up.set(0, 0, 1);
  camera.position.set(...HOMES[section].position);
  camera.lookAt(...HOMES[section].target);
  camera.updateMatrixWorld();
  const v = new Vector3(...p).project(camera);
  return { x: box.x + ((v.x + 1) / 2) * box.width, y: box.y + ((1 - v.y) / 2) * box.height };
}

describe('quaternion-rotation: what is its own', () => {
  it('sections and steps move together, each showing its own controls and panels, with the slide’s values', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?lang=en');
    await sceneReady(page);
    expect(await page.locator('.steps__label').textContent()).toBe('Step 1 of 10');
    expect(await page.locator('[data-param="pitch"]').isVisible()).toBe(false);
    const rotatePicture = await canvas(page).screenshot();

    // choosing a section moves to its step; composition: one product, both orders
    await page.locator('label[for="param-section-compose"]').click();
    await expect.poll(() => page.locator('.steps__label').textContent()).toBe('Step 3 of 10');
    expect(await page.locator('[data-matrix="q2q1"]').isVisible()).toBe(true);
    expect(await page.locator('[data-matrix="pPrime"]').isVisible()).toBe(false);
    expect(await page.locator('[data-param="axis2"]').isVisible()).toBe(true);
    const q1 = fromAxisAngle([0, -1, 1], 90 * rad)!, q2 = fromAxisAngle([0, 0, 1], 90 * rad)!;
    expect(await values(page, 'q2q1')).toBeCloseToArray([...mul(q2, q1)], 1e-12);
    expect(await values(page, 'pProduct')).toBeCloseToArray([...rotatePoint(mul(q2, q1), [1, 1, 1])!], 1e-12);
    expect(await values(page, 'pSwapped')).toBeCloseToArray([...rotatePoint(mul(q1, q2), [1, 1, 1])!], 1e-12);
    expect((await values(page, 'assocGap'))![0]).toBeLessThan(1e-14);
    await drawn(page);
    expect(await pixelDifference(page, rotatePicture, await canvas(page).screenshot()), 'the view changed with the section').toBeGreaterThan(0.01);

    // the arrow key moves to the next step, which chooses the section (and the URL follows): associativity,
    // a section of the same part, whose controls and panels stay
    await page.locator('h1').click();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => page.locator('input[name="section"][value="assoc"]').isChecked()).toBe(true);
    await expect.poll(() => page.evaluate(() => location.search)).toContain('section=assoc');
    expect(await page.locator('[data-param="axis2"]').isVisible()).toBe(true);
    expect(await page.locator('#panel-assocGap').getAttribute('class')).toMatch(/is-current/);
    expect(await page.locator('#panel-q2q1').getAttribute('class')).not.toMatch(/is-current/);
    // a dot moves to pitch, yaw, roll: another part
    await page.locator('.steps__dot[data-step="5"]').click();
    await expect.poll(() => page.locator('input[name="section"][value="euler"]').isChecked()).toBe(true);
    expect(await page.locator('[data-param="axis"]').isVisible()).toBe(false);
    await page.locator('[data-param="yaw"] input.control__number').fill('90');
    await page.locator('[data-param="yaw"] input.control__number').press('Enter');
    await expect.poll(() => page.locator('[data-status="info"]').textContent()).toMatch(/Gimbal lock.*pitch \+ roll/);
    expect(Math.abs((await values(page, 'eulerDet'))![0]!)).toBeLessThan(1e-15);
    expect(await page.locator('[data-exercise="lock"]').getAttribute('class')).toMatch(/is-done/);

    // the annex plays by itself: θ and the sphere's position advance; Pause stops them, and the URL keeps θ
    await page.locator('.steps__dot[data-step="7"]').click();
    await expect.poll(() => page.locator('input[name="section"][value="annex"]').isChecked()).toBe(true);
    const first = await values(page, 'pAnnex');
    await expect.poll(async () => JSON.stringify(await values(page, 'pAnnex'))).not.toBe(JSON.stringify(first));
    await page.locator('label[for="param-play-pause"]').click();
    // the view may have sent a phase before it got the paused model: wait until it has drawn that
    await expect.poll(() => page.locator('input[name="play"][value="pause"]').isChecked()).toBe(true);
    await drawn(page);
    const phase = await page.inputValue('[data-param="phase"] input.control__number');
    const paused = await values(page, 'pAnnex');
    // paused means nothing moves over time: this one wait is for time itself
    await page.waitForTimeout(400);
    expect(await values(page, 'pAnnex')).toEqual(paused);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`phase=${phase}`);
    const gl = (await values(page, 'pGL'))!;
    expect(gl).toEqual([paused![1], paused![2], paused![0]]); // xyz_to_zxy: (y, z, x)
    const p = rotatePoint(fromAxisAngle([Math.SQRT1_2, -Math.SQRT1_2, 0], Number(phase) * rad)!, [0.5, 0.5, 0.5])!;
    expect(paused).toBeCloseToArray([...p], 1e-12);

    // slerp: the long way uses −q_b, cos Ω changes sign, the end orientation is the same rotation
    await page.locator('.steps__dot[data-step="9"]').click();
    await expect.poll(() => page.locator('input[name="section"][value="slerp"]').isChecked()).toBe(true);
    const shortB = (await values(page, 'qb'))!;
    const shortCos = (await values(page, 'cosOmega'))![0]!;
    expect(shortCos).toBeGreaterThanOrEqual(0);
    await page.locator('label[for="param-path-long"]').click();
    await expect.poll(async () => (await values(page, 'qb'))![0]).toBeCloseTo(-shortB[0]!, 14);
    expect((await values(page, 'cosOmega'))![0]).toBeCloseTo(-shortCos, 14);
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('a zero axis is announced with no NaN; once fixed, its tip can be dragged and the controls, q and the URL follow', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?axis=0,0,0&lang=en');
    await sceneReady(page);
    await expect.poll(() => page.locator('[data-status="degenerate"]').textContent()).toMatch(/zero vector/);
    for (const name of ['axisUnit', 'q', 'qp', 'pPrime']) expect(await values(page, name), name).toBeNull();
    expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
    for (const live of await page.locator('[data-live]').allTextContents()) expect(live).not.toMatch(/NaN|undefined|Infinity/);
    // a section that does not use the axis is fine
    await page.locator('label[for="param-section-euler"]').click();
    await expect.poll(() => page.locator('[data-status="degenerate"]').count()).toBe(0);
    await page.locator('label[for="param-section-rotate"]').click();
    await page.locator('input[name="axis-x"]').fill('1');
    await expect.poll(() => page.locator('[data-status="degenerate"]').count()).toBe(0);
    expect(await values(page, 'q')).toBeCloseToArray([Math.SQRT1_2, Math.SQRT1_2, 0, 0], 1e-12);
    await drawn(page);

    // drag the tip of the axis (now i; back at the section's home view)
    const before = await axisOf(page);
    const start = await screenPoint(page, [1, 0, 0], 'rotate');
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 30, start.y - 20, { steps: 4 });
    await page.mouse.move(start.x + 60, start.y - 40, { steps: 4 });
    await page.mouse.up();
    const after = await settled(page, () => axisOf(page), before);
    expect(after).not.toEqual(before);
    const axis = after.map(Number) as unknown as Vec3;
    expect(await values(page, 'q')).toBeCloseToArray([...fromAxisAngle(axis, 90 * rad)!], 1e-12);
    expect(await values(page, 'axisUnit')).toBeCloseToArray(axis.map((x) => x / Math.hypot(...axis)), 1e-12);
    await expect.poll(() => page.evaluate(() => location.search)).toContain(`axis=${after.join(',')}`);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the URLs of the five parts open on their first section; presenting shows only the section’s own panels', async () => {
    // a URL written when the lesson had five sections names one of them: each is still a section, the first of its part
    for (const [section, label] of [['compose', 'Step 3 of 10'], ['euler', 'Step 6 of 10'], ['annex', 'Step 8 of 10'], ['slerp', 'Step 10 of 10']] as const) {
      const { page, close } = await open(`/lessons/quaternion-rotation/?lang=en&section=${section}`);
      expect(await page.locator('.steps__label').textContent(), section).toBe(label);
      await close();
    }
    const { page, close } = await open('/lessons/quaternion-rotation/?lang=en&present=1&section=reverse');
    expect(await page.locator('.steps__label').textContent()).toBe('Step 5 of 10');
    const shown = () => page.locator('.panels .panel').evaluateAll((ps) => ps.filter((p) => getComputedStyle(p).display !== 'none').map((p) => (p as HTMLElement).dataset.panel));
    expect(await shown()).toEqual(['q1q2', 'pProduct', 'pSwapped']);
    // PageDown: pitch, yaw, roll, and its four quaternions
    await page.keyboard.press('PageDown');
    await expect.poll(() => page.locator('input[name="section"][value="euler"]').isChecked()).toBe(true);
    await expect.poll(shown).toEqual(['qPitch', 'qYaw', 'qRoll', 'qPYR']);
    await close();
  }, SLOW);

  it('without WebGL the sections, formulas and values still work, with a clear message', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?lang=fr&section=slerp', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL/);
    expect(await page.locator('.steps__label').textContent()).toBe('Étape 10 sur 10');
    await page.locator('input[name="t"]').fill('1');
    await expect.poll(async () => values(page, 'slerp')).toEqual(expect.arrayContaining([expect.any(Number)]));
    const end = (await values(page, 'slerp'))!;
    expect(Math.abs(end.reduce((s, x, k) => s + x * [...fromAxisAngle([0, 0, 1], 90 * rad)!][k]!, 0))).toBeCloseTo(1, 12);
    expect(await page.locator('.panel__formula .katex').count()).toBeGreaterThan(3);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);
});
