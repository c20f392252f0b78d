// Predict, then reveal (issue 21; src/kit/dom/entry-predict.ts): "Predict" sets the lesson's
// controls to the exercise's givens and hides the panels that would answer (a cover says so; their
// values are out of the accessibility tree); two wrong tries offer "Reveal", which shows them; a
// right answer shows them too; "Leave" puts the controls back. One page load per case.
import { afterAll, describe, expect, it } from 'vitest';
import type { Locator, Page } from 'playwright';
import { axeViolations, closeBrowser, open, entryForm } from './support';
import { cameraMatrix } from '../../src/math/camera';

afterAll(closeBrowser);

const rad = (d: number) => (d * Math.PI) / 180;

async function check(form: Locator) {
  const before = await form.locator('.exercise__feedback').innerHTML();
  await form.locator('button[type="submit"]').click();
  await form.page().waitForFunction(([el, b]) => (el as HTMLElement).querySelector('.exercise__feedback')!.innerHTML !== b, [await form.elementHandle(), before] as const);
}
/** The panel's live table as assistive technology finds it (role-based: hidden elements are left out). */
const liveTable = (page: Page, name: string) => page.getByRole('table', { name, exact: true });
async function predictOn(page: Page, exercise: string) {
  const form = await entryForm(page, exercise);
  const start = form.locator('.entry__predict-start');
  await start.waitFor();
  await start.scrollIntoViewIfNeeded();
  await start.click();
  await page.waitForFunction((id) => document.querySelector(`form[data-exercise="${id}"]`)?.getAttribute('data-predict') === 'on', exercise);
  return form;
}

describe('predict, then reveal', () => {
  it('camera, English, 1280×720: predict sets ρ θ φ to the givens and hides C and MuRuRzT; two wrong tries offer the reveal, which shows them', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en&seed=predict1', { width: 1280, height: 720 });
    expect(await liveTable(page, 'C').count()).toBe(1);
    const form = await predictOn(page, 'camera-by-hand');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { rho: number; theta: number; phi: number };
    await page.waitForFunction((g) => (document.querySelector<HTMLInputElement>('input[name="rho"]')!.value === String(g.rho)), g);
    expect(await page.inputValue('input[name="theta"]')).toBe(String(g.theta));
    expect(await page.inputValue('input[name="phi"]')).toBe(String(g.phi));
    // the URL follows the controls (the state can be shared)
    await page.waitForFunction((g) => new URLSearchParams(location.search).get('rho') === String(g.rho), g);
    // hidden: not on screen, not in the accessibility tree; a cover says why; the factors stay
    for (const name of ['C', 'MuRuRzT']) {
      expect(await liveTable(page, name).count(), name).toBe(0);
      expect(await page.locator(`[data-panel="${name}"] .panel__cover`).textContent()).toContain('Hidden until you answer');
    }
    expect(await liveTable(page, 'T').count()).toBe(1);
    expect(await form.locator('.entry__predict-note').textContent()).toContain('C and MuRuRzT stay hidden until you answer.');
    expect(await form.locator('.entry__predict-reveal').isVisible()).toBe(false);
    // the boxes have the focus, ready for the answer
    expect(await page.evaluate(() => document.activeElement?.getAttribute('name'))).toBe('e11');
    expect(await axeViolations(page)).toEqual([]);
    // two wrong tries (zeros, then nines: two different feedbacks): the reveal is offered after the second only
    for (const n of [1, 2]) {
      for (const input of await form.locator('input.entry__field').all()) await input.fill(n === 1 ? '0' : '9');
      await check(form);
      expect(await form.getAttribute('data-verdict')).toBe('wrong');
      expect(await form.locator('.entry__predict-reveal').isVisible(), `after ${n}`).toBe(n === 2);
      expect(await liveTable(page, 'C').count()).toBe(0);
    }
    await form.locator('.entry__predict-reveal').click();
    await page.waitForFunction(() => document.querySelector('form[data-exercise]')?.getAttribute('data-predict') === 'revealed');
    expect(await liveTable(page, 'C').count()).toBe(1);
    expect(await page.locator('[data-panel="C"] .panel__cover').isVisible()).toBe(false);
    // the revealed C is the givens' camera matrix, and the focus is on it
    const shown = JSON.parse((await page.getAttribute('[data-matrix="C"]', 'data-values'))!) as number[][];
    const C = cameraMatrix(g.rho, rad(g.theta), rad(g.phi));
    shown.forEach((row, i) => row.forEach((x, j) => expect(x).toBeCloseTo(C[j * 4 + i]!, 9)));
    expect(await page.evaluate(() => document.activeElement?.closest('[data-panel]')?.getAttribute('data-panel'))).toBe('C');
    await page.screenshot({ path: 'test-output/screenshots/predict-camera-en-revealed.png' });
    expect(problems).toEqual([]);
    await close();
  });

  it('camera, French: a right answer (decimal commas) shows the hidden panels; the cover’s words are French, the notes follow a switch to English', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&seed=predict2', { width: 1280, height: 720 });
    const form = await predictOn(page, 'camera-by-hand');
    expect(await page.locator('[data-panel="C"] .panel__cover').textContent()).toBe('Masqué jusqu’à votre réponse (mode prédiction).');
    expect(await form.locator('.entry__predict-leave').textContent()).toBe('Quitter la prédiction');
    await page.screenshot({ path: 'test-output/screenshots/predict-camera-fr-on.png' });
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { rho: number; theta: number; phi: number };
    const C = cameraMatrix(g.rho, rad(g.theta), rad(g.phi));
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) await form.locator(`input[name="e${r + 1}${c + 1}"]`).fill(C[c * 4 + r]!.toFixed(4).replace('.', ','));
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    await page.waitForFunction(() => document.querySelector('form[data-exercise]')?.getAttribute('data-predict') === 'right');
    expect(await liveTable(page, 'C').count()).toBe(1);
    expect(await liveTable(page, 'MuRuRzT').count()).toBe(1);
    expect(await form.locator('.entry__predict-note').textContent()).toBe('Juste\u202f! C et MuRuRzT sont de nouveau affichés\u202f: comparez.');
    expect(await form.locator('.entry__predict-reveal').isVisible()).toBe(false);
    // the words follow a language switch
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    await page.waitForFunction(() => document.querySelector('form[data-exercise] .entry__predict-note')?.textContent === 'Right! C and MuRuRzT are shown again: compare.');
    expect(await form.locator('.entry__predict-start').textContent()).toBe('Predict again');
    expect(problems).toEqual([]);
    await close();
  });

  it('quaternion-rotation, phone 390×844, English: predict sets the axis and the angle and hides q; leaving puts the controls back and shows q', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?lang=en&seed=predict3', { width: 390, height: 844 });
    const axis = () => Promise.all(['x', 'y', 'z'].map((c) => page.inputValue(`input[name="axis-${c}"]`)));
    const before = { axis: await axis(), angle: await page.inputValue('input[name="angle"]') };
    const form = await predictOn(page, 'q-by-hand');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { ax: number; ay: number; az: number; theta: number };
    await page.waitForFunction((t) => document.querySelector<HTMLInputElement>('input[name="angle"]')!.value === String(t), g.theta);
    expect((await axis()).map(Number)).toEqual([g.ax, g.ay, g.az]);
    expect(await liveTable(page, 'q').count()).toBe(0);
    const cover = page.locator('[data-panel="q"] .panel__cover');
    await cover.scrollIntoViewIfNeeded();
    expect(await cover.isVisible()).toBe(true);
    // on the phone, the cover fits its panel
    const [coverBox, panelBox] = await Promise.all([cover.boundingBox(), page.locator('[data-panel="q"]').boundingBox()]);
    expect(coverBox!.x + coverBox!.width).toBeLessThanOrEqual(panelBox!.x + panelBox!.width + 0.5);
    expect(coverBox!.x + coverBox!.width).toBeLessThanOrEqual(390);
    await page.screenshot({ path: 'test-output/screenshots/predict-qrot-phone-en-on.png' });
    expect(await axeViolations(page)).toEqual([]);
    await form.locator('.entry__predict-leave').scrollIntoViewIfNeeded();
    await form.locator('.entry__predict-leave').click();
    await page.waitForFunction(() => document.querySelector('form[data-exercise="q-by-hand"]')?.getAttribute('data-predict') === 'off');
    await page.waitForFunction((a) => document.querySelector<HTMLInputElement>('input[name="angle"]')!.value === a, before.angle);
    expect(await axis()).toEqual(before.axis);
    expect(await liveTable(page, 'q').count()).toBe(1);
    expect(await form.locator('.entry__predict-start').textContent()).toBe('Predict');
    expect(problems).toEqual([]);
    await close();
  });
});
