// The Barr lesson in a real browser: the shared page contract, then its own checks: the
// deformation choice changes J, a URL restores the state, a taper with r(z) = 0 is announced and
// the picture stays, both halves of the view are drawn (and differ: J n against N), presenting.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { deformer } from '../../lessons/barr/deformation';
import { toRows3 } from '../../src/math/mat3';
import type { Vec3 } from '../../src/math/types';
import { closeBrowser, open, screenshot } from './support';
import { pixelDifference, pixelStats } from './pixels';
import { dataValues, drawn, lessonContract, mainCanvas as canvas, sceneReady, settled } from './lesson-contract';

afterAll(closeBrowser);

const values = async (page: Page, name: string) => (await dataValues(page, name)) as number[][];
/** A scalar panel's one number (its data-values is a one-element array). */
const scalar = async (page: Page, name: string) => ((await dataValues(page, name)) as number[])[0]!;
const J = (kind: 'scale' | 'taper' | 'twist' | 'bend', profile: 'linear' | 'quadratic' | 'sine', amount: number, P: Vec3) =>
  toRows3(deformer({ kind, profile, amount }).jacobian(P));
const PROBE: Vec3 = [0.15, -0.5, 1];

lessonContract({
  slug: 'barr',
  panels: ['Pdef', 'J', 'n', 'Jn', 'Jcof', 'N', 'detJ'],
  control: { name: 'amount', value: '120' },
  changes: { matrix: 'J', expected: J('twist', 'linear', 120, PROBE) },
  restore: {
    query: 'deformation=bend&profile=sine&amount=30&probe=0,0.5,1&lang=fr&step=4',
    inputs: { amount: '30', 'probe-x': '0', 'probe-y': '0.5', 'probe-z': '1' },
    matrix: { name: 'J', expected: J('bend', 'sine', 30, [0, 0.5, 1]) },
  },
});

/** The two halves of the canvas as screenshots (a margin keeps the split line out). */
async function halves(page: Page): Promise<[Buffer, Buffer]> {
  const box = (await canvas(page).boundingBox())!;
  const w = Math.floor(box.width / 2) - 4;
  const shot = (x: number) => page.screenshot({ clip: { x, y: box.y + 2, width: w, height: Math.floor(box.height) - 4 } });
  return [await shot(box.x + 2), await shot(box.x + box.width - w - 2)];
}

describe('barr lesson: what is its own', () => {
  it('changing the deformation changes J’s data-values to that deformation’s Jacobian', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en');
    expect(await values(page, 'J')).toBeCloseToArray(J('twist', 'linear', 90, PROBE), 1e-12);
    expect(await scalar(page, 'detJ')).toBeCloseTo(1, 12);
    await page.locator('label[for="param-deformation-taper"]').click();
    await expect.poll(async () => (await values(page, 'J'))[0]![2]).not.toBe(J('twist', 'linear', 90, PROBE)[0]![2]);
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'linear', 90, PROBE), 1e-12);
    await page.locator('label[for="param-deformation-scale"]').click();
    await expect.poll(async () => (await values(page, 'J'))[0]![0]).toBe(91);
    expect(await values(page, 'Jcof')).toBeCloseToArray([[1, 0, 0], [0, 91, 0], [0, 0, 91]], 1e-12);
    await page.waitForFunction(() => location.search.includes('deformation=scale'));
    expect(problems).toEqual([]);
    await close();
  });

  it('a URL restores the deformation, the profile and the probe', async () => {
    const { page, close } = await open('/lessons/barr/?deformation=taper&profile=quadratic&amount=-0.25&probe=0.5,0,2&lang=en');
    expect(await page.isChecked('#param-deformation-taper')).toBe(true);
    expect(await page.isChecked('#param-profile-quadratic')).toBe(true);
    expect(await values(page, 'J')).toBeCloseToArray(J('taper', 'quadratic', -0.25, [0.5, 0, 2]), 1e-12);
    // r(2) = 1 − 0.25·2 = 0.5: det J = r² on the top
    expect(await scalar(page, 'detJ')).toBeCloseTo(0.25, 12);
    // and exercise 1 is met by this state: its feedback says why
    await expect.poll(() => page.locator('[data-exercise="half-top"] .exercise__feedback').textContent()).toMatch(/^Yes/);
    expect(await page.locator('[data-exercise="naive-right"] .exercise__feedback').textContent()).not.toMatch(/^Right/);
    await close();
  });

  it('a taper with r(z) = 0 on the bar is announced in role="status" and the picture keeps its last valid state', async () => {
    const { page, problems, close } = await open('/lessons/barr/?deformation=taper&amount=0.3&lang=en');
    await sceneReady(page);
    const before = await canvas(page).screenshot();
    await page.locator('[data-param="amount"] input.control__number').fill('-0.6');
    await page.locator('[data-param="amount"] input.control__number').press('Enter');
    const status = page.locator('[role="status"] [data-status="degenerate"]');
    await expect.poll(() => status.textContent()).toMatch(/zero at z = 1\.67/);
    expect(await status.textContent()).toMatch(/squeezed to a point/);
    // the panels follow the current state (det J = r² at the probe's height, r(1) = 0.4)
    expect(await scalar(page, 'detJ')).toBeCloseTo((1 - 0.6 * 1) ** 2, 12);
    await drawn(page);
    const during = await canvas(page).screenshot();
    expect(await pixelDifference(page, before, during), 'the picture did not move').toBeLessThan(0.002);
    // back to a valid taper: the picture follows again and the message goes
    await page.locator('[data-param="amount"] input.control__number').fill('-0.3');
    await page.locator('[data-param="amount"] input.control__number').press('Enter');
    await expect.poll(() => status.count()).toBe(0);
    const after = await settled(page, () => canvas(page).screenshot().then((b) => b.toString('base64')));
    expect(await pixelDifference(page, before, Buffer.from(after, 'base64'))).toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
    await close();
  });

  it('draws both halves of the view, the wrong shading (J n) and the right one (N), and they differ', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en');
    await sceneReady(page);
    expect(await page.locator('.barr-caption--naive').textContent()).toMatch(/Wrong: J n/);
    expect(await page.locator('.barr-caption--right').textContent()).toMatch(/Right: N = J̃ n/);
    // the captions (HTML over the canvas) would differ anyway: out of the comparison
    await page.addStyleTag({ content: '.barr-caption { visibility: hidden; }' });
    const [left, right] = await halves(page);
    for (const [name, png] of [['left', left], ['right', right]] as const) {
      const stats = await pixelStats(page, png);
      expect(stats.colours, `${name}: distinct colours`).toBeGreaterThan(20);
      expect(stats.nonBackground, `${name}: share that is not background`).toBeGreaterThan(0.05);
    }
    expect(await pixelDifference(page, left, right), 'left (J n) against right (N)').toBeGreaterThan(0.005);
    expect(problems).toEqual([]);
    await close();
  });

  it('with no deformation the two halves are the same picture but for their arrows’ colours', async () => {
    const { page, close } = await open('/lessons/barr/?amount=0&step=1&lang=en');
    await sceneReady(page);
    // the captions (HTML over the canvas) say which is which: out of the comparison
    await page.addStyleTag({ content: '.barr-caption { visibility: hidden; }' });
    const [left, right] = await halves(page);
    expect(await pixelDifference(page, left, right)).toBeLessThan(0.01);
    await close();
  });

  it('presents at 1920×1080 and 1280×720 with the panels and both views on screen', async () => {
    for (const size of [{ width: 1920, height: 1080 }, { width: 1280, height: 720 }]) {
      const { page, close } = await open('/lessons/barr/?present=1&lang=fr', size);
      await sceneReady(page);
      expect(await page.locator('.lesson__prose').isVisible()).toBe(false);
      for (const name of ['J', 'Jcof', 'N']) {
        const box = (await page.locator(`[data-matrix="${name}"]`).boundingBox())!;
        expect(box.x + box.width, `${name} inside the window`).toBeLessThanOrEqual(size.width);
        const scroll = await page.locator(`#panel-${name}`).evaluate((el) => el.scrollWidth - el.clientWidth);
        expect(scroll, `${name} does not scroll sideways`).toBeLessThanOrEqual(0);
      }
      await screenshot(page, `barr-fr-present-${size.width}x${size.height}`);
      await close();
    }
  });

  it('writes review screenshots of each deformation and profile', async () => {
    for (const q of ['deformation=scale&amount=1', 'deformation=taper&amount=0.4', 'deformation=taper&profile=sine&amount=-1.2', 'deformation=bend&amount=45', 'deformation=twist&profile=sine&amount=150']) {
      const { page, close } = await open(`/lessons/barr/?${q}&lang=en`, { width: 1920, height: 1080 });
      await sceneReady(page);
      await screenshot(page, `barr-${q.replace(/deformation=|profile=|amount=/g, '').replace(/&/g, '-')}`);
      await close();
    }
  }, 300_000); // five pages, each with its 3D view: longer than one page's test

  it('without WebGL the formulas, the controls and a clear message still show', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=en', { noWebGL: true });
    await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL is not available/);
    await page.locator('label[for="param-deformation-bend"]').click();
    // det J = 1 − kx at the probe (x = 0.15), k = 90° per unit
    await expect.poll(() => scalar(page, 'detJ')).toBeCloseTo(1 - ((90 * Math.PI) / 180) * 0.15, 12);
    expect(problems).toEqual([]);
    await close();
  });
});
