// The FFD lesson in a real browser: its own checks (the page contract is lessons-contract.test.ts): its control and URL against src/math; without
// WebGL; a pointer drag of a control point along an axis (constraint=x) moves only its x, and
// the panels follow; a touch drag; the kit's lattice editor (its keys only on its key surface,
// never Page Up / Page Down, ← → to the steps after a click on its buttons, a point put back at
// rest); the selection bounded by the degrees; the undeformed object drawn on request; a P in
// the URL restores the state; the dense mesh (104k vertices) shows its update time; a degree
// change says what became of the moved points; presenting, the Bernstein bars at the weights’ step.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { PerspectiveCamera, Vector3 } from 'three';
import lesson, { BERNSTEIN_STEP, compute, type FfdParams } from '../../lessons/ffd/lesson';
import { DEFAULT_FRAME, presetMoves } from '../../lessons/ffd/lattice';
import { defaults } from '../../src/kit/params';
import type { Vec3 } from '../../src/math/types';
import { closeBrowser, open, screenshot } from './support';
import { dataValues, drawn, fitted, lessonValues, mainCanvas as canvas, sceneReady, settled, updated } from './lesson-contract';
import { pixelDifference } from './pixels';

afterAll(closeBrowser);

/** expect.poll with room for a loaded machine (its default waits 1 s). */
const until = <T>(read: () => T | Promise<T>) => expect.poll(read, { timeout: 20_000 });

const SLOW = 120_000;
const DEFAULTS = defaults(lesson.params) as unknown as FfdParams;
const model = (patch: Partial<FfdParams>) => compute({ ...DEFAULTS, ...patch });
/** The camera's home pose in scene.ts (the viewport's fov is 40°). */
const HOME = { position: [4.3, -5.4, 3.7] as Vec3, target: [0, 0, 0.75] as Vec3 };

lessonValues({
  slug: 'ffd',
  control: { name: 'l', value: '1' },
  // (a new degree recomputes the preset, bulge by default, for the new grid: the lesson's derive)
  changes: { matrix: 'Xdef', expected: [...model({ l: 1, P: presetMoves('bulge', { ...DEFAULT_FRAME, l: 1 }) }).Xdef!] },
  restore: {
    query: 'P=1,1,2,0,0,0.5&l=2&probe=0,0,0.8&lang=fr',
    inputs: { l: '2', P: '1,1,2,0,0,0.5', 'probe-x': '0', 'probe-z': '0.8' },
    matrix: { name: 'Xdef', expected: [...model({ l: 2, P: [{ i: 1, j: 1, k: 2, d: [0, 0, 0.5] }], probe: [0, 0, 0.8], preset: 'custom' }).Xdef!] },
  },
});

/** Where a world point is drawn in the main view at its home pose. */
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

const pText = (page: Page) => page.inputValue('[name="P"]');
const query = (page: Page, name: string) => page.evaluate((n) => new URLSearchParams(location.search).get(n), name);
const shownStep = (page: Page) => page.getAttribute('.steps__dot[aria-current="step"]', 'data-step');
const editor = (page: Page) => page.locator('[data-lattice-editor]');
const surface = (page: Page) => page.locator('[data-lattice-editor] [data-key-surface]');

describe('ffd lesson: what is its own', () => {
  it('without WebGL the formulas, the controls, the bars and a clear message still show', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?lang=en', { noWebGL: true });
    await until(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    const m = model({});
    expect(await dataValues(page, 'rst')).toBeCloseToArray([...m.rst!], 1e-12);
    expect(await dataValues(page, 'Br')).toBeCloseToArray([...m.weights!.r], 1e-12);
    // the keyboard editor works without the view
    await editor(page).locator('[data-action="z+"]').click();
    await until(() => pText(page)).toMatch(/(^|;)3,0,3,0,0,0\.05(;|$)/);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('a pointer drag along x moves the grabbed point along x only; P and the panels follow', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?preset=rest&constraint=x&select=0,0,0&lang=en');
    await sceneReady(page);
    const start: Vec3 = [1.8, 1.2, 1.7]; // P_333 at rest: X0 + R + S + T
    const p = await screenPoint(page, start);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x - 30, p.y - 20, { steps: 5 });
    await page.mouse.move(p.x - 60, p.y - 40, { steps: 5 });
    await page.mouse.up();
    const text = await settled(page, () => pText(page), '');
    const moves = text.split(';').map((e) => e.split(',').map(Number));
    expect(moves.length).toBe(1);
    const [i, j, k, dx, dy, dz] = moves[0]!;
    expect([i, j, k]).toEqual([3, 3, 3]);
    expect(Math.abs(dx!)).toBeGreaterThan(0.1);
    expect([dy, dz]).toEqual([0, 0]);
    expect(await page.inputValue('input[name="select-x"]')).toBe('3');
    // the selection's fields are named as the URL writes them, but read i, j, k beside them
    expect(await page.locator('[data-param="select"] .control__component').allTextContents()).toEqual(['i', 'j', 'k']);
    expect(await page.inputValue('input[name="preset"][value="custom"]').catch(() => 'custom')).toBeTruthy();
    const m = model({ preset: 'custom', P: [{ i: 3, j: 3, k: 3, d: [dx!, 0, 0] }], select: [3, 3, 3], constraint: 'x' });
    expect(await dataValues(page, 'Pijk')).toBeCloseToArray([...m.selectedPoint], 1e-12);
    expect(await dataValues(page, 'Xdef')).toBeCloseToArray([...m.Xdef!], 1e-12);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('a touch drag (a finger, a wider pick) moves a point too', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?preset=rest&constraint=z&lang=en');
    await sceneReady(page);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    const p = await screenPoint(page, [1.8, -1.2, -0.1]); // P_300 at rest, a corner alone on the screen
    const at = (x: number, y: number) => [{ x: Math.round(x), y: Math.round(y), id: 1, radiusX: 8, radiusY: 8, force: 1 }];
    // 17 px off the point's centre: beyond a mouse's pick radius (14 px), within a finger's (28 px)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(p.x + 12, p.y + 12) });
    for (let q = 1; q <= 8; q++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(p.x + 12, p.y + 12 - 8 * q) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    const text = await settled(page, () => pText(page), '');
    const [i, j, k, dx, dy, dz] = text.split(',').map(Number);
    expect([i, j, k, dx, dy]).toEqual([3, 0, 0, 0, 0]);
    expect(dz).toBeGreaterThan(0.1);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the editor’s keys act on its key surface only: ← → x, ↓ ↑ y, Shift+↑ z, [ ] the point; Page Up / Page Down never move it', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?preset=rest&select=1,1,1&lang=en');
    await sceneReady(page);
    await page.locator('.steps__dot[data-step="2"]').click();
    await until(() => shownStep(page)).toBe('2');
    await surface(page).focus();
    await page.keyboard.press(']'); // next point: (1,1,2)
    await until(() => page.inputValue('input[name="select-z"]')).toBe('2');
    await page.keyboard.press('ArrowRight'); // x + 0.05
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp'); // y + 0.05
    await page.keyboard.press('Shift+ArrowUp'); // z + 0.05
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('ArrowDown'); // y − 0.05
    await until(() => pText(page)).toBe('1,1,2,0.1,0,0.1');
    // the clicker's keys and the kit's are not the editor's: the point stays
    for (const key of ['PageUp', 'PageDown', ' ']) await page.keyboard.press(key);
    await updated(page);
    expect(await pText(page)).toBe('1,1,2,0.1,0,0.1');
    // the keys moved the point, not the step
    expect(await shownStep(page)).toBe('2');
    expect(await editor(page).locator('.lattice-editor__current').textContent()).toMatch(/P₁₁₂, displacement d = \(0\.10, 0, 0\.10\)/);
    const m = model({ preset: 'custom', P: [{ i: 1, j: 1, k: 2, d: [0.1, 0, 0.1] }], select: [1, 1, 2] });
    expect(await dataValues(page, 'Xdef')).toBeCloseToArray([...m.Xdef!], 1e-12);
    await drawn(page);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('after a click on an editor button, ← → change the step and leave the point; the buttons move, walk and reset it', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?P=3,0,3,0,0,0.4;1,1,1,0.2,0,0&select=1,1,1&lang=fr');
    await sceneReady(page);
    await page.locator('.steps__dot[data-step="1"]').click();
    await until(() => shownStep(page)).toBe('1');
    await editor(page).locator('[data-action="x+"]').click();
    await until(() => pText(page)).toBe('1,1,1,0.25,0,0;3,0,3,0,0,0.4');
    await page.keyboard.press('ArrowRight');
    await until(() => shownStep(page)).toBe('2');
    await page.keyboard.press('ArrowLeft');
    await until(() => shownStep(page)).toBe('1');
    expect(await pText(page)).toBe('1,1,1,0.25,0,0;3,0,3,0,0,0.4');
    // the point put back at rest, by the button, then by a key on the surface
    await editor(page).locator('[data-action="reset"]').click();
    await until(() => pText(page)).toBe('3,0,3,0,0,0.4');
    await editor(page).locator('[data-action="previous"]').click(); // (1,1,0)
    await editor(page).locator('[data-action="next"]').click();
    await editor(page).locator('[data-action="next"]').click(); // (1,1,2)
    await until(() => page.inputValue('input[name="select-z"]')).toBe('2');
    await page.locator('input[name="select-x"]').fill('3');
    await page.locator('input[name="select-y"]').fill('0');
    await page.locator('input[name="select-z"]').fill('3');
    await page.locator('input[name="select-z"]').press('Enter');
    await until(() => page.getAttribute('.lattice-editor__current', 'data-selected')).toBe('3,0,3');
    await surface(page).focus();
    await page.keyboard.press('Delete');
    await until(() => pText(page)).toBe('');
    expect(await page.isChecked('input[name="preset"][value="rest"]')).toBe(true);
    // French words in the editor, as printed
    expect(await editor(page).locator('.lattice-editor__current').textContent()).toMatch(/^Point choisi\u202f: P₃₀₃, déplacement d = \(0\u202f; 0\u202f; 0\)$/);
    expect(await editor(page).locator('[data-action="x+"]').textContent()).toBe('x +0,05');
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the selection is bounded by the degrees: select=5,5,5 on a 3 × 3 × 3 lattice shows and writes 3,3,3; a lower degree brings it in', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?select=5,5,5&lang=en');
    await updated(page);
    for (const c of ['x', 'y', 'z']) expect(await page.inputValue(`input[name="select-${c}"]`)).toBe('3');
    await until(() => query(page, 'select')).toBe('3,3,3');
    expect(await editor(page).locator('.lattice-editor__current').getAttribute('data-selected')).toBe('3,3,3');
    await page.locator('input[name="select-y"]').fill('5');
    await page.locator('input[name="select-y"]').press('Enter');
    await until(() => page.inputValue('input[name="select-y"]')).toBe('3');
    await page.locator('input[name="m"]').first().fill('2');
    await until(() => page.inputValue('input[name="select-y"]')).toBe('2');
    await until(() => query(page, 'select')).toBe('3,2,3');
    const m = model({ m: 2, select: [3, 2, 3], P: presetMoves('bulge', { ...DEFAULT_FRAME, m: 2 }) });
    expect(await dataValues(page, 'Pijk')).toBeCloseToArray([...m.selectedPoint], 1e-12);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('the undeformed object: a toggle, kept in the URL, drawn in the view as a wireframe', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?lang=en');
    await sceneReady(page);
    // the page scrolled to the toggle first, so that the three pictures are taken at one place
    await page.locator('label[for="param-undeformed-show"]').scrollIntoViewIfNeeded();
    await drawn(page);
    const before = await canvas(page).screenshot();
    await page.locator('label[for="param-undeformed-show"]').click();
    await until(() => query(page, 'undeformed')).toBe('show');
    await drawn(page);
    const after = await canvas(page).screenshot();
    expect(await pixelDifference(page, before, after), 'share of pixels the wireframe changed').toBeGreaterThan(0.01);
    await screenshot(page, 'ffd-undeformed');
    await page.locator('label[for="param-undeformed-hide"]').click();
    await drawn(page);
    expect(await pixelDifference(page, before, await canvas(page).screenshot())).toBeLessThan(0.002);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('P in the URL restores the lattice; a lower degree says which moved points are dropped', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?P=3,0,3,0,0,0.4;1,1,1,0.2,0,0&lang=en');
    await sceneReady(page);
    expect(await pText(page)).toBe('1,1,1,0.2,0,0;3,0,3,0,0,0.4');
    expect(await page.isChecked('input[name="preset"][value="custom"]')).toBe(true);
    const m = model({ preset: 'custom', P: [{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] }] });
    expect(await dataValues(page, 'Xdef')).toBeCloseToArray([...m.Xdef!], 1e-12);
    await page.locator('input[name="l"]').first().fill('2');
    await until(() => page.locator('.ffd-degree-note').textContent()).toMatch(/one moved point no longer exists \(P₃₀₃\)/);
    expect(await page.locator('.ffd-degree-note').textContent()).toMatch(/one moved point keeps its displacement/);
    await until(() => page.locator('[role="status"]').textContent()).toMatch(/One moved point of P \(P303\) does not exist/);
    expect(await pText(page)).toBe('1,1,1,0.2,0,0;3,0,3,0,0,0.4'); // kept in P
    await drawn(page);
    expect(problems).toEqual([]);
    await close();
  }, SLOW);

  it('presenting, the Bernstein bars are a figure of the weights’ step: beside the view at that step only, whole, in the window', async () => {
    for (const size of [{ width: 1280, height: 720 }, { width: 1024, height: 768 }]) {
      const { page, problems, close } = await open('/lessons/ffd/?present=1&lang=en&step=0', size);
      await sceneReady(page);
      const bars = page.locator('.ffd-bars');
      for (let k = 0; k < lesson.steps.length; k++) {
        if (k > 0) await page.keyboard.press('PageDown');
        await until(() => shownStep(page)).toBe(String(k));
        expect(await bars.isVisible(), `the bars at step ${k + 1}`).toBe(k === BERNSTEIN_STEP);
        if (k !== BERNSTEIN_STEP) continue;
        await fitted(page);
        // in the side column with the weight's panel, after it, all of them in the window
        expect(await bars.evaluate((e) => e.parentElement?.classList.contains('lesson__side'))).toBe(true);
        const [w, b] = [(await page.locator('#panel-w').boundingBox())!, (await bars.boundingBox())!];
        expect(b.y).toBeGreaterThanOrEqual(w.y + w.height);
        expect(b.y + b.height, 'the bars above the window’s bottom').toBeLessThanOrEqual(size.height);
        expect(b.x + b.width, 'the bars inside the window').toBeLessThanOrEqual(size.width);
        const m = model({});
        expect(await dataValues(page, 'Bt')).toBeCloseToArray([...m.weights!.t], 1e-12);
      }
      expect(problems).toEqual([]);
      await close();
    }
  }, SLOW);

  it('the dense mesh (over 100k vertices) deforms and shows its update time', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?mesh=dense&lang=fr');
    await sceneReady(page);
    const timing = page.locator('.viewport__timing');
    await until(() => timing.isVisible()).toBe(true);
    expect(await timing.textContent()).toMatch(/^mise à jour du maillage\u202f: \d+,\d\u00a0ms$/);
    expect(Number(await timing.getAttribute('data-update-ms'))).toBeGreaterThan(0);
    await page.locator('label[for="param-preset-twist"]').click();
    await drawn(page);
    await screenshot(page, 'ffd-dense-twist');
    expect(problems).toEqual([]);
    await close();
  }, SLOW);
});
