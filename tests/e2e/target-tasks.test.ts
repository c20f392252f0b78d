// Target tasks (issue 21): reach a target with the lesson's own controls. One page load per lesson:
// the task's button shows the target (aria-pressed, data-target="shown", data-given) and the 3D view
// changes; the controls set to the target (computed here from data-given) meet it (data-met="true")
// and one 'lesson-outcome' event says so (kind 'target', the parameters as the response, the seed
// and the target); hiding it takes the target out of the view.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { pixelDifference } from './pixels';
import { drawn, mainCanvas, sceneReady } from './lesson-contract';
import type { OutcomeDetail } from '../../src/kit/exercises';

afterAll(closeBrowser);

/** Set a number control by its field, as a reader types a value. */
async function setNumber(page: Page, name: string, value: number | string) {
  const field = page.locator(`[data-param="${name}"] input.control__number, input.control__number[name="${name}"]`).first();
  await field.fill(String(value));
  await field.press('Enter');
}

/** The view's picture once it has drawn the latest update; with `differsFrom`, the first one that differs from it by more than `min` of its pixels. */
async function picture(page: Page, differsFrom?: Buffer, min = 0.0005): Promise<Buffer> {
  for (let k = 0; ; k++) {
    await drawn(page);
    const shot = await mainCanvas(page).screenshot();
    if (!differsFrom || (await pixelDifference(page, differsFrom, shot)) > min) return shot;
    if (k > 60) throw new Error('the view did not change');
    await page.waitForTimeout(250);
  }
}

async function begin(page: Page, id: string) {
  await page.evaluate(() => {
    const w = window as unknown as { outcomes: OutcomeDetail[] };
    w.outcomes = [];
    addEventListener('lesson-outcome', (e) => w.outcomes.push((e as CustomEvent<OutcomeDetail>).detail));
  });
  const task = page.locator(`section[data-exercise="${id}"]`);
  await task.scrollIntoViewIfNeeded();
  const button = task.locator('button.exercise__target');
  expect(await button.getAttribute('aria-pressed')).toBe('false');
  expect(await task.getAttribute('data-target')).toBe('hidden');
  await mainCanvas(page).scrollIntoViewIfNeeded();
  const before = await picture(page);
  await button.click();
  await expect.poll(() => task.getAttribute('data-target')).toBe('shown');
  expect(await button.getAttribute('aria-pressed')).toBe('true');
  expect(await task.getAttribute('data-met')).toBe('false');
  await mainCanvas(page).scrollIntoViewIfNeeded();
  await picture(page, before); // the target is drawn
  return { task, button, before, given: JSON.parse((await task.getAttribute('data-given'))!) as Record<string, number> };
}

async function metOnce(page: Page, task: ReturnType<Page['locator']>, id: string) {
  await expect.poll(() => task.getAttribute('data-met'), { timeout: 10_000 }).toBe('true');
  expect(await task.locator('.exercise__feedback').textContent()).not.toBe('');
  const outcomes = await page.evaluate(() => (window as unknown as { outcomes: OutcomeDetail[] }).outcomes);
  expect(outcomes.filter((o) => o.kind === 'target')).toHaveLength(1);
  const o = outcomes.find((x) => x.kind === 'target')!;
  expect(o).toMatchObject({ exercise: id, kind: 'target', right: true, seed: 'e2e' });
  return o;
}

async function hide(page: Page, task: ReturnType<Page['locator']>, button: ReturnType<Page['locator']>) {
  const shown = await picture(page);
  await button.click();
  await expect.poll(() => task.getAttribute('data-target')).toBe('hidden');
  expect(await button.getAttribute('aria-pressed')).toBe('false');
  expect(await task.getAttribute('data-met')).toBe('false');
  await mainCanvas(page).scrollIntoViewIfNeeded();
  await picture(page, shown); // the target is no longer drawn
}

describe('target tasks', () => {
  it('camera, English, seed=e2e: the ghost camera and its view are drawn, ρ θ φ set to the target meet it once, hiding it takes it away, showing it again where it is met tells it again', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=en&seed=e2e');
    await sceneReady(page);
    const { task, button, given } = await begin(page, 'match-view');
    expect(Object.keys(given).sort()).toEqual(['phi', 'rho', 'theta']);
    expect(await page.locator('.viewport__caption--target').textContent()).toBe('Target view');
    // near, not yet: θ 4° off
    await setNumber(page, 'rho', given.rho!);
    await setNumber(page, 'phi', given.phi!);
    await setNumber(page, 'theta', given.theta! === 180 ? 176 : given.theta! + 4);
    await drawn(page);
    expect(await task.getAttribute('data-met')).toBe('false');
    await setNumber(page, 'theta', given.theta! === 180 ? 178 : given.theta! + 2);
    const o = await metOnce(page, task, 'match-view');
    expect(o.response).toBe(`rho=${given.rho}&theta=${given.theta! === 180 ? 178 : given.theta! + 2}&phi=${given.phi}`);
    expect(o.given).toEqual(given);
    await hide(page, task, button);
    expect(await page.locator('.viewport__caption--target').count()).toBe(0);
    // shown again where it is met: met at once, told a second time, its live value written
    await button.click();
    await expect.poll(() => task.getAttribute('data-met')).toBe('true');
    expect(await page.evaluate(() => (window as unknown as { outcomes: OutcomeDetail[] }).outcomes.filter((x) => x.kind === 'target').length)).toBe(2);
    await expect.poll(() => task.locator('.exercise__feedback').textContent()).toMatch(/^Met: your camera, at \(\S/);
    expect(problems).toEqual([]);
    await close();
  });

  it('quaternion-rotation, French, seed=e2e: A and B are drawn, the axis and angle of B’s rotation meet it once, hiding it takes it away', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?lang=fr&seed=e2e');
    await sceneReady(page);
    const { task, button, given } = await begin(page, 'turn-onto');
    expect(Object.keys(given).sort()).toEqual(['angle', 'ax', 'ay', 'az']);
    for (const [c, v] of [['x', given.ax], ['y', given.ay], ['z', given.az]] as const) await page.locator(`input[name="axis-${c}"]`).fill(String(v));
    await drawn(page);
    await setNumber(page, 'angle', given.angle! + 8); // 8° off
    await drawn(page);
    expect(await task.getAttribute('data-met')).toBe('false');
    await setNumber(page, 'angle', given.angle! + 4);
    const o = await metOnce(page, task, 'turn-onto');
    expect(o.response).toBe(`axis=${given.ax},${given.ay},${given.az}&angle=${given.angle! + 4}`);
    expect(await task.locator('.exercise__feedback').textContent()).toContain('Réussi');
    await hide(page, task, button);
    expect(problems).toEqual([]);
    await close();
  });

  it('ffd, English, seed=e2e: the target marker is drawn at X + d and d is stated; moving P000 by what is missing over its weight meets it once; hiding it takes it away', async () => {
    const { page, problems, close } = await open('/lessons/ffd/?lang=en&seed=e2e');
    await sceneReady(page);
    const { task, button, given } = await begin(page, 'land-on');
    expect(Object.keys(given).sort()).toEqual(['dx', 'dy', 'dz']);
    const stated = /^Given: d₁ = (\S+), d₂ = (\S+), d₃ = (\S+)\.$/.exec((await task.locator('.exercise__given').textContent())!);
    expect(stated?.slice(1).map((x) => Number(x.replace('−', '-')))).toEqual([given.dx, given.dy, given.dz]);
    // what X_def still lacks, over P000's weight at the probe, added to P000's displacement
    await page.locator('input[name="select-x"]').fill('0');
    await page.locator('input[name="select-y"]').fill('0');
    await page.locator('input[name="select-z"]').fill('0');
    await page.locator('input[name="select-z"]').press('Enter');
    await drawn(page);
    const read = async (name: string) => JSON.parse((await page.locator(`[data-matrix="${name}"]`).getAttribute('data-values'))!) as number[];
    const [Xdef, w, probe] = [await read('Xdef'), (await read('w'))[0]!, (await page.inputValue('input[name="probe-x"]').then(Number))];
    const X = [probe, Number(await page.inputValue('input[name="probe-y"]')), Number(await page.inputValue('input[name="probe-z"]'))];
    const P = await page.inputValue('[name="P"]');
    const d = [given.dx!, given.dy!, given.dz!];
    const own = /(^|;)0,0,0,([^;]*)/.exec(P)?.[2]?.split(',').map(Number) ?? [0, 0, 0];
    const moved = own.map((x, c) => (x + (X[c]! + d[c]! - Xdef[c]!) / w).toFixed(3));
    const rest = P.split(';').filter((m) => m && !m.startsWith('0,0,0,'));
    await page.locator('[name="P"]').fill([...rest, `0,0,0,${moved.join(',')}`].join(';'));
    await page.locator('[name="P"]').press('Tab');
    const o = await metOnce(page, task, 'land-on');
    expect(o.response).toMatch(/^P=/);
    await hide(page, task, button);
    expect(problems).toEqual([]);
    await close();
  });
});
