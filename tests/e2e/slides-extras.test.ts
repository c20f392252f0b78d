// What the slides have that the lessons first lacked, on the built pages: the camera plane's two
// cases (camera: panels N, U, V; look-at: its N against the default one) and the rest of the
// annex's class (quaternion-algebra: p / q and q⁻¹p panels, the console's Python session).
// Review screenshots of the new sections at phone and projector sizes, in both languages.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { classLines } from '../../lessons/quaternion-algebra/annex';
import { cameraPlane, cameraPosition } from '../../src/math/camera';
import { divide, inverse, mul } from '../../src/math/quaternion';
import type { Quat } from '../../src/math/types';
import { dataValues, drawn, fitted, updated } from './lesson-contract';
import { axeViolations, closeBrowser, open, reviewSizes, screenshotDir } from './support';
import { resolve } from 'node:path';

afterAll(closeBrowser);

/** A screenshot of one element (scrolled into view), for review. */
async function shoot(page: Page, selector: string, name: string): Promise<void> {
  const el = page.locator(selector).first();
  await el.scrollIntoViewIfNeeded();
  await el.screenshot({ path: resolve(screenshotDir, `${name}.png`) });
}

describe('camera: case 1 of « Calcul du plan de caméra »', () => {
  it('the panels N, U, V are cameraPlane’s for the URL’s ρ, θ, φ, and show nothing at a pole', async () => {
    const { page, problems, close } = await open('/lessons/camera/?rho=6&theta=40&phi=70&lang=fr');
    const plane = cameraPlane(cameraPosition(6, (40 * Math.PI) / 180, (70 * Math.PI) / 180))!;
    for (const axis of ['N', 'U', 'V'] as const) expect(await dataValues(page, axis)).toBeCloseToArray(plane[axis], 1e-12);
    expect(await page.locator('[data-live="planeGap"]').first().textContent()).toMatch(/^(0|\d,\de−\d+)$/);
    // let the 3D view finish loading first: leaving mid-load aborts its chunks (a 'requestfailed')
    await drawn(page);
    await page.goto(page.url().replace('phi=70', 'phi=0'));
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached' });
    await updated(page);
    expect(await page.getAttribute('[data-matrix="N"]', 'data-values')).toBe('null');
    expect(problems).toEqual([]);
    await close();
  });

  it('look-at names itself case 2 and measures its N against the default one', async () => {
    const { page, problems, close } = await open('/lessons/look-at/?eye=4,0,0&target=0,3,0&lang=en');
    await updated(page);
    // N = (−4, 3, 0)/5, default N = (−1, 0, 0): the angle is acos(4/5) = 36.87°
    expect(await page.locator('[data-live="angleToDefault"]').first().textContent()).toBe('36.87°');
    expect(problems).toEqual([]);
    await close();
  });

  it('review screenshots of the two sections', async () => {
    for (const size of reviewSizes) {
      for (const lang of ['fr', 'en']) {
        const camera = await open(`/lessons/camera/?lang=${lang}`, size);
        await shoot(camera.page, '.prose [data-slot="plane"]', `camera-plane-${lang}-${size.name}`);
        await camera.close();
        const lookAt = await open(`/lessons/look-at/?lang=${lang}`, size);
        await shoot(lookAt.page, '.prose [data-slot="plane-cases"]', `look-at-plane-cases-${lang}-${size.name}`);
        await lookAt.close();
      }
    }
  });
});

describe('quaternion-algebra: the rest of the annex’s class', () => {
  const p: Quat = [1, 0.5, 0.5, 1.5];
  const q: Quat = [0.5, -0.5, 1, 0.5];

  it('p / q = p q⁻¹ and q⁻¹ p as panels, the console’s session for the controls, ZeroDivisionError for q = 0', async () => {
    const { page, problems, close } = await open(`/lessons/quaternion-algebra/?p=${p.join(',')}&q=${q.join(',')}&lang=fr`);
    expect(await dataValues(page, 'pOverQ')).toBeCloseToArray(divide(p, q)!, 1e-15);
    expect(await dataValues(page, 'qInvP')).toBeCloseToArray(mul(inverse(q)!, p), 1e-15);
    expect(await page.locator('[data-console="class"]').textContent()).toBe(classLines(p, q).join('\n'));
    // let the 3D view finish loading first: leaving mid-load aborts its chunks (a 'requestfailed')
    await drawn(page);
    await page.goto(page.url().replace(`q=${q.join(',')}`, 'q=0,0,0,0'));
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached' });
    await updated(page);
    expect(await page.getAttribute('[data-matrix="pOverQ"]', 'data-values')).toBe('null');
    expect(await page.locator('[data-console="class"]').textContent()).toContain('ZeroDivisionError: float division by zero');
    expect(problems).toEqual([]);
    await close();
  });

  it('no axe-core violation with the new parts; review screenshots of the console and the section', async () => {
    for (const size of reviewSizes) {
      for (const lang of ['fr', 'en']) {
        const { page, close } = await open(`/lessons/quaternion-algebra/?lang=${lang}`, size);
        if (size.name === 'phone') {
          // the kit makes a wide formula a focusable scroller once the fonts are in, off screen
          // too (the "rules" and "pairs" sections' formulas): the whole page, loaded at 390 px
          await page.evaluate(() => document.fonts.ready);
          await fitted(page);
          expect(await axeViolations(page)).toEqual([]);
        }
        await shoot(page, '#qa-console', `quaternion-algebra-console-${lang}-${size.name}`);
        await shoot(page, '.prose [data-slot="class"]', `quaternion-algebra-class-${lang}-${size.name}`);
        await close();
      }
    }
  });
});
