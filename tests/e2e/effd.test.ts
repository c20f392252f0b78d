// The EFFD lesson in a real browser: its own checks (the page contract is lessons-contract.test.ts): its control and URL against src/math, the twins
// panel, a drag of a merged point in the 3D view moving all its twins (one P entry, under the
// canonical node), the kit's lattice editor (keys on its key surface only, a merged twin moved and
// reset under its canonical node, ← → to the steps after a click on its buttons), the undeformed
// object drawn on request, a URL naming a twin restored canonically, the dense mesh's update
// time, presenting (each step’s own panels, the halves and their captions stacked on a 4:3 screen),
// and the page without WebGL.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { PerspectiveCamera, Vector3 } from 'three';
import { compute, DEFAULTS, type EffdParams } from '../../lessons/effd/model';
import lesson from '../../lessons/effd/lesson';
import { presetMoves } from '../../lessons/effd/lattice';
import type { Vec3 } from '../../src/math/types';
import { addTestStyle, closeBrowser, open, screenshot } from './support';
import { pixelDifference, pixelStats } from './pixels';
import { dataValues, drawn, lessonValues, mainCanvas as canvas, sceneReady, updated } from './lesson-contract';

afterAll(closeBrowser);

/** expect.poll with room for a loaded machine (its default waits 1 s). */
const until = <T>(read: () => T | Promise<T>) => expect.poll(read, { timeout: 20_000 });

const model = (p: Partial<EffdParams>) => compute({ ...DEFAULTS, ...p } as EffdParams);
const vector = async (page: Page, name: string) => (await dataValues(page, name)) as number[];

lessonValues({
  slug: 'effd',
  control: { name: 'amount', value: '0.6' },
  changes: { matrix: 'Xdef', expected: model({ amount: 0.6, P: presetMoves('bulge', 0.6) }).Xdef },
  restore: {
    query: 'preset=custom&P=0,2,1,0.3,0,0&select=8,2,1&probe=0.5,0.2,0.8&lang=fr',
    inputs: { 'select-x': '8', 'select-y': '2', 'select-z': '1', 'probe-x': '0.5', P: '0,2,1,0.3,0,0' },
    matrix: { name: 'Xdef', expected: model({ preset: 'custom', P: [{ i: 0, j: 2, k: 1, d: [0.3, 0, 0] }], select: [8, 2, 1], probe: [0.5, 0.2, 0.8] }).Xdef },
  },
});

/**
 * Where a world point is drawn on the canvas (CSS px from its top-left): the scene's camera at its
 * home pose (scene.ts: setHome, fov 40, z up) with its view offset of a quarter width.
 */
async function screenPoint(page: Page, p: Vec3): Promise<{ x: number; y: number }> {
  const box = (await canvas(page).boundingBox())!;
  const camera = new PerspectiveCamera(40, box.width / box.height, 0.1, 500);
  camera.up.set(0, 0, 1);
  camera.position.set(5.3, -6.2, 4.5);
  camera.lookAt(0, 0, 0.9);
  camera.setViewOffset(1, 1, 0.25, 0, 1, 1);
  camera.updateMatrixWorld();
  const v = new Vector3(...p).project(camera);
  return { x: box.x + ((v.x + 1) / 2) * box.width, y: box.y + ((1 - v.y) / 2) * box.height };
}

/** The share of a screenshot's pixels that are coloured (red and blue apart by more than 40: the vase, the lattices; the background and the ground grid are grey). */
async function colouredShare(page: Page, png: Buffer): Promise<number> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let k = 0; k < px.length; k += 4) if (Math.abs(px[k]! - px[k + 2]!) > 40) n++;
    return n / (px.length / 4);
  }, png.toString('base64'));
}

const twins = async (page: Page) => JSON.parse((await page.getAttribute('[data-matrix="twins"]', 'data-values'))!) as number[][];
const editor = (page: Page) => page.locator('[data-lattice-editor]');
const surface = (page: Page) => page.locator('[data-lattice-editor] [data-key-surface]');
const shownStep = (page: Page) => page.getAttribute('.steps__dot[aria-current="step"]', 'data-step');
const query = (page: Page, name: string) => page.evaluate((n) => new URLSearchParams(location.search).get(n), name);

describe('effd lesson: what is its own', () => {
  it('the twins panel lists the selected point’s merged nodes: the seam pair, the nine nodes of an axis level', async () => {
    const { page, problems, close } = await open('/lessons/effd/?lang=en');
    await updated(page);
    expect(await twins(page)).toEqual([[0, 2, 2], [8, 2, 2]]);
    await page.locator('input[name="select-y"]').fill('0');
    await page.locator('input[name="select-y"]').press('Enter');
    await until(() => twins(page)).toEqual(Array.from({ length: 9 }, (_, i) => [i, 0, 2]));
    expect(await page.locator('[data-matrix="twins"] li').count()).toBe(9);
    expect(problems).toEqual([]);
    await close();
  });

  it('dragging the merged top centre along z moves all its twins: one P entry under (0, 0, 3), only dz', async () => {
    const { page, problems, close } = await open('/lessons/effd/?preset=none&constraint=z&lang=en', { width: 1280, height: 900 });
    await sceneReady(page);
    const from = await screenPoint(page, [0, 0, 2]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let s = 1; s <= 8; s++) await page.mouse.move(from.x, from.y - 6 * s);
    await page.mouse.up();
    await drawn(page);
    // the grab selected one of the nine coincident nodes (i, 0, 3)
    const sel = await twins(page);
    expect(sel).toEqual(Array.from({ length: 9 }, (_, i) => [i, 0, 3]));
    await page.waitForFunction(() => /P=0,0,3,/.test(decodeURIComponent(location.search)));
    const P = decodeURIComponent(new URL(page.url()).searchParams.get('P')!);
    expect(P.split(';')).toHaveLength(1);
    const moved = (await vector(page, 'dPsel'));
    expect(moved[0]).toBe(0);
    expect(moved[1]).toBe(0);
    expect(moved[2]).toBeGreaterThan(0.05);
    // every twin is at the same place: select another twin, same P and same move
    await page.locator('input[name="select-x"]').fill('6');
    await page.locator('input[name="select-x"]').press('Enter');
    await until(async () => (await page.locator('input[name="select-x"]').inputValue())).toBe('6');
    await updated(page);
    expect(await vector(page, 'dPsel')).toEqual(moved);
    expect(await page.locator('.viewport__timing').getAttribute('data-update-ms')).toMatch(/^\d/);
    expect(problems).toEqual([]);
    await close();
  });

  it('the editor: keys on its key surface move a seam twin under its canonical node; Backspace resets it; [ ] walk the points', async () => {
    const { page, problems, close } = await open('/lessons/effd/?preset=none&select=8,2,1&lang=en');
    await updated(page);
    await page.locator('.steps__dot[data-step="1"]').click();
    await until(() => shownStep(page)).toBe('1');
    expect(await twins(page)).toEqual([[0, 2, 1], [8, 2, 1]]);
    await surface(page).focus();
    for (let n = 0; n < 3; n++) await page.keyboard.press('ArrowRight');
    await until(() => vector(page, 'dPsel')).toEqual([0.15, 0, 0]);
    await page.waitForFunction(() => decodeURIComponent(location.search).includes('P=0,2,1,0.15,0,0'));
    await page.keyboard.press('Shift+ArrowDown'); // z − 0.05
    await page.keyboard.press('ArrowUp'); // y + 0.05
    await until(() => vector(page, 'dPsel')).toEqual([0.15, 0.05, -0.05]);
    // the clicker's keys are not the editor's, and the editor's were not the step's
    for (const key of ['PageDown', 'PageUp', ' ']) await page.keyboard.press(key);
    await updated(page);
    expect(await vector(page, 'dPsel')).toEqual([0.15, 0.05, -0.05]);
    expect(await shownStep(page)).toBe('1');
    expect(await editor(page).locator('.lattice-editor__current').textContent()).toMatch(/P8,2,1, displacement d = \(0\.15, 0\.05, −0\.05\)/);
    await page.keyboard.press('Backspace');
    await until(() => vector(page, 'dPsel')).toEqual([0, 0, 0]);
    await page.waitForFunction(() => !new URLSearchParams(location.search).has('P') || new URLSearchParams(location.search).get('P') === '');
    // the next point after the seam twin P8,2,1 (the last nodes are twins): back to P0,0,0, an axis point of nine nodes
    await page.keyboard.press(']');
    await until(() => twins(page)).toEqual(Array.from({ length: 9 }, (_, i) => [i, 0, 0]));
    await page.keyboard.press('[');
    await until(() => page.inputValue('input[name="select-x"]')).toBe('7');
    expect(await page.inputValue('input[name="select-z"]')).toBe('3');
    expect(problems).toEqual([]);
    await close();
  });

  it('after a click on an editor button, ← → change the step and leave the point; the buttons move and reset it', async () => {
    const { page, problems, close } = await open('/lessons/effd/?preset=none&select=5,0,3&lang=fr');
    await updated(page);
    await page.locator('.steps__dot[data-step="2"]').click();
    await until(() => shownStep(page)).toBe('2');
    await editor(page).locator('[data-action="z+"]').click();
    await until(() => vector(page, 'dPsel')).toEqual([0, 0, 0.05]);
    await page.waitForFunction(() => decodeURIComponent(location.search).includes('P=0,0,3,0,0,0.05'));
    await page.keyboard.press('ArrowRight');
    await until(() => shownStep(page)).toBe('3');
    await page.keyboard.press('ArrowLeft');
    await until(() => shownStep(page)).toBe('2');
    expect(await vector(page, 'dPsel')).toEqual([0, 0, 0.05]);
    await editor(page).locator('[data-action="reset"]').click();
    await until(() => vector(page, 'dPsel')).toEqual([0, 0, 0]);
    expect(await editor(page).locator('[data-action="reset"]').textContent()).toBe('Remettre ce point au repos');
    expect(await editor(page).locator('.lattice-editor__current').textContent()).toBe('Point choisi\u202f: P5,0,3, déplacement d = (0\u202f; 0\u202f; 0)');
    expect(problems).toEqual([]);
    await close();
  });

  it('the undeformed object: a toggle, kept in the URL, drawn in both halves', async () => {
    const { page, problems, close } = await open('/lessons/effd/?lang=en');
    await sceneReady(page);
    await addTestStyle(page, '.viewport__timing { visibility: hidden; }');
    await page.locator('label[for="param-undeformed-show"]').scrollIntoViewIfNeeded();
    await drawn(page);
    const box = (await canvas(page).boundingBox())!;
    const half = (x: number) => ({ x, y: box.y + 2, width: Math.floor(box.width / 2) - 4, height: Math.floor(box.height) - 4 });
    const before = [await page.screenshot({ clip: half(box.x + 2) }), await page.screenshot({ clip: half(box.x + box.width / 2 + 2) })];
    await page.locator('label[for="param-undeformed-show"]').click();
    await until(() => query(page, 'undeformed')).toBe('show');
    await drawn(page);
    const after = [await page.screenshot({ clip: half(box.x + 2) }), await page.screenshot({ clip: half(box.x + box.width / 2 + 2) })];
    for (const k of [0, 1]) expect(await pixelDifference(page, before[k]!, after[k]!), `half ${k}`).toBeGreaterThan(0.01);
    await screenshot(page, 'effd-undeformed');
    expect(problems).toEqual([]);
    await close();
  });

  it('a URL naming a twin restores the state and is written back under the canonical node', async () => {
    const { page, close } = await open('/lessons/effd/?P=8,2,1,0.3,0,0;5,0,3,0,0,0.2&select=8,2,1&lang=en');
    await updated(page);
    expect(await vector(page, 'dPsel')).toEqual([0.3, 0, 0]);
    await page.waitForFunction(() => decodeURIComponent(location.search).includes('P=0,0,3,0,0,0.2;0,2,1,0.3,0,0'));
    expect(await page.isChecked('#param-preset-custom')).toBe(true);
    const expected = model({ preset: 'custom', P: [{ i: 0, j: 0, k: 3, d: [0, 0, 0.2] }, { i: 0, j: 2, k: 1, d: [0.3, 0, 0] }], select: [8, 2, 1] });
    expect(await vector(page, 'Xdef')).toBeCloseToArray(expected.Xdef, 1e-12);
    expect(await vector(page, 'Xbox')).toBeCloseToArray(expected.Xbox, 1e-12);
    await close();
  });

  it('the dense mesh (over 100,000 vertices) shows the time of its last update', async () => {
    const { page, problems, close } = await open('/lessons/effd/?mesh=dense&lang=en');
    await sceneReady(page);
    const timing = page.locator('.viewport__timing');
    await until(() => timing.getAttribute('data-update-ms')).toMatch(/^\d/);
    const first = Number(await timing.getAttribute('data-update-ms'));
    expect(first).toBeGreaterThan(0);
    await editor(page).locator('[data-action="x+"]').click();
    await drawn(page);
    await until(async () => Number(await timing.getAttribute('data-update-ms'))).not.toBe(first);
    console.log(`effd dense mesh: full update ${first.toFixed(1)} ms, after a move ${(await timing.getAttribute('data-update-ms'))} ms`);
    expect(await timing.textContent()).toMatch(/ms/);
    expect(problems).toEqual([]);
    await close();
  });

  it('draws both halves: the EFFD view and the box view, each with its object', async () => {
    const { page, close } = await open('/lessons/effd/?lang=en');
    await sceneReady(page);
    await addTestStyle(page, '.effd-caption, .viewport__timing { visibility: hidden; }');
    const box = (await canvas(page).boundingBox())!;
    const w = Math.floor(box.width / 2) - 4;
    for (const x of [box.x + 2, box.x + box.width - w - 2]) {
      const stats = await pixelStats(page, await page.screenshot({ clip: { x, y: box.y + 2, width: w, height: Math.floor(box.height) - 4 } }));
      expect(stats.colours).toBeGreaterThan(20);
      expect(stats.nonBackground).toBeGreaterThan(0.05);
    }
    expect(await page.locator('.effd-caption--effd').textContent()).toMatch(/EFFD/);
    expect(await page.locator('.effd-caption--box').textContent()).toMatch(/box/);
    await close();
  });

  it('presents at 1920×1080, 1280×720 and 1024×768: each step’s own panels in the window, X_def with X_box at the box step; the halves stacked on a 4:3 screen; review screenshots of the presets', async () => {
    // the panels each step explains (lesson.ts), stepped as a clicker does; the twins go with dPsel
    const stepPanels = [['rst'], ['Psel', 'dPsel'], ['Psel', 'dPsel'], ['Xdef'], ['Xdef', 'Xbox']];
    expect(stepPanels.length).toBe(lesson.steps.length);
    for (const size of [{ width: 1920, height: 1080 }, { width: 1280, height: 720 }, { width: 1024, height: 768 }]) {
      const { page, problems, close } = await open('/lessons/effd/?present=1&lang=fr&step=0', size);
      await sceneReady(page);
      expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
      for (const [k, names] of stepPanels.entries()) {
        if (k > 0) await page.keyboard.press('PageDown');
        await until(() => shownStep(page)).toBe(String(k));
        const shown = await page.locator('.panels .panel').evaluateAll((ps) => ps.filter((p) => getComputedStyle(p).display !== 'none').map((p) => (p as HTMLElement).dataset.panel));
        expect(shown, `step ${k + 1}'s panels`).toEqual(names);
        expect(await page.locator('.effd-twins').isVisible(), `the twins at step ${k + 1}`).toBe(names.includes('dPsel'));
        for (const name of names) {
          const b = (await page.locator(`[data-matrix="${name}"]`).boundingBox())!;
          expect(b.x + b.width, `${name} inside the window`).toBeLessThanOrEqual(size.width);
          expect(b.y + b.height, `${name} above the window's bottom`).toBeLessThanOrEqual(size.height);
        }
      }
      const view = (await canvas(page).boundingBox())!;
      const stacked = view.height > view.width;
      if (size.width === 1024) expect(stacked, 'on a 4:3 screen the view is taller than wide: the halves are stacked').toBe(true);
      const effdCaption = (await page.locator('[data-caption="effd"]').boundingBox())!;
      const boxCaption = (await page.locator('[data-caption="box"]').boundingBox())!;
      if (stacked) {
        expect(effdCaption.y + effdCaption.height, 'the EFFD caption on the upper half').toBeLessThanOrEqual(view.y + view.height / 2);
        expect(boxCaption.y, 'the box caption on the lower half').toBeGreaterThanOrEqual(view.y + view.height / 2);
        // the EFFD picture is centred in its half: its object and lattice (coloured pixels) stay clear of the halves' border
        await addTestStyle(page, '.effd-caption { visibility: hidden; }');
        await drawn(page);
        const strip = await page.screenshot({ clip: { x: view.x + 2, y: view.y + view.height / 2 - 14, width: view.width - 4, height: 10 } });
        expect(await colouredShare(page, strip), 'coloured pixels along the bottom of the upper half').toBeLessThan(0.01);
        for (const y of [view.y + 2, view.y + view.height / 2 + 2]) {
          const stats = await pixelStats(page, await page.screenshot({ clip: { x: view.x + 2, y, width: view.width - 4, height: Math.floor(view.height / 2) - 4 } }));
          expect(stats.nonBackground, 'each half draws its object').toBeGreaterThan(0.05);
        }
      } else {
        expect(effdCaption.x + effdCaption.width, 'the EFFD caption on the left half').toBeLessThanOrEqual(view.x + view.width / 2);
        expect(boxCaption.x, 'the box caption on the right half').toBeGreaterThanOrEqual(view.x + view.width / 2);
      }
      await screenshot(page, `effd-fr-present-${size.width}x${size.height}`);
      expect(problems).toEqual([]);
      await close();
    }
    for (const q of ['preset=pinch&amount=0.4', 'preset=twist&amount=0.8', 'preset=lean&amount=0.6&object=cylinder', 'preset=bulge&sum=slide', 'preset=bulge&amount=0.5&step=4']) {
      const { page, close } = await open(`/lessons/effd/?${q}&lang=en`, { width: 1920, height: 1080 });
      await sceneReady(page);
      await screenshot(page, `effd-${q.replace(/preset=|amount=|object=|sum=|step=/g, '').replace(/&/g, '-')}`);
      await close();
    }
  }, 300_000);

  it('without WebGL the formulas, the editor, the twins and a clear message still show', async () => {
    const { page, problems, close } = await open('/lessons/effd/?preset=none&lang=en', { noWebGL: true });
    await until(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    expect(await twins(page)).toEqual([[0, 2, 2], [8, 2, 2]]);
    await editor(page).locator('[data-action="y+"]').click();
    await until(() => vector(page, 'dPsel')).toEqual([0, 0.05, 0]);
    expect(problems).toEqual([]);
    await close();
  });
});
