// Numbers typed as written (issue 18): on a French page a student types 0,5 and gets 0.5 (a
// browser number field read it as 5, silently). Every kind of number field — an angle, a length, a
// vector's component, a quaternion's, a chain's field, a lesson's own editor — reads either
// decimal mark, shows the page's, refuses what it cannot read with a message (the last valid
// value kept) and says when a value was brought into range. Nothing changes silently.
import { afterAll, describe, expect, it } from 'vitest';
import type { Locator, Page } from 'playwright';
import { closeBrowser, open } from './support';
import { updated } from './lesson-contract';

afterAll(closeBrowser);

/** The page's query once the URL writer has written it (debounced). */
const query = async (page: Page, name: string) => {
  await updated(page);
  await page.waitForFunction(() => !('pending' in document.body.dataset));
  await page.waitForTimeout(200);
  return new URL(page.url()).searchParams.get(name);
};

async function type(field: Locator, text: string): Promise<void> {
  await field.fill(text);
  await field.press('Enter');
}

describe('number fields read the page’s decimal mark and the other', () => {
  it('camera, French: a length takes 6,5 and shows it; an angle off its 1° steps is rounded, and said; 1,2,3 is refused with a message; −0.3 is brought into range, and said', async () => {
    const { page, close, problems } = await open('/lessons/camera/?lang=fr');
    const theta = page.locator('[data-param="theta"] input.control__number');
    const rho = page.locator('[data-param="rho"] input.control__number');
    await type(theta, '12,5');
    // θ moves by whole degrees (its slider's step): 12,5 is rounded, and the field says so
    expect(await query(page, 'theta')).toBe('13');
    expect(await theta.inputValue()).toBe('13');
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toMatch(/^12,5° n’est pas une valeur permise ici \(pas de 1°\)\u202f: 13° est utilisé\.$/);
    await type(rho, '6,5');
    expect(await query(page, 'rho')).toBe('6.5');
    await type(rho, '-0.3 ');
    // the point is read too; below ρ's minimum it is brought to 1, and the field says so
    expect(await query(page, 'rho')).toBe('1');
    const rhoMessage = page.locator('[data-param="rho"] .control__error');
    expect(await rhoMessage.textContent()).toMatch(/−0,3 est hors de l’intervalle permis, de 1 à 20\u202f: 1 est utilisé\./);
    await type(theta, '1,2,3');
    expect(await theta.getAttribute('aria-invalid')).toBe('true');
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toContain('«\u202f1,2,3\u202f» n’est pas un nombre');
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toContain('13°');
    expect(await query(page, 'theta')).toBe('13');
    // the learner fixes it: the message goes
    await type(theta, '−20');
    expect(await query(page, 'theta')).toBe('-20');
    expect(await theta.getAttribute('aria-invalid')).toBeNull();
    expect(await page.locator('[data-param="theta"] .control__error').textContent()).toBe('');
    // ↑ steps the field as a number field would
    await theta.press('ArrowUp');
    expect(await query(page, 'theta')).toBe('-19');
    // English: the same values with a point, and a comma still read
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    expect(await theta.inputValue()).toBe('-19');
    await type(rho, '2,5');
    expect(await query(page, 'rho')).toBe('2.5');
    expect(await rho.inputValue()).toBe('2.5');
    await close();
    expect(problems).toEqual([]);
  });

  it('a vector’s component (frames), a quaternion’s (quaternion-algebra) and a chain’s field (homogeneous), in French', async () => {
    {
      const { page, close, problems } = await open('/lessons/frames/?lang=fr');
      const nz = page.locator('[data-param="origin"] input.control__number').nth(2);
      await type(nz, '0,5');
      expect((await query(page, 'origin'))?.split(',')[2]).toBe('0.5');
      expect(await nz.inputValue()).toBe('0,5');
      await close();
      expect(problems).toEqual([]);
    }
    {
      const { page, close, problems } = await open('/lessons/quaternion-algebra/?lang=fr');
      const q1 = page.locator('[data-param="q"] input.control__number').nth(1);
      await type(q1, '-0,25');
      expect((await query(page, 'q'))?.split(',')[1]).toBe('-0.25');
      await close();
      expect(problems).toEqual([]);
    }
    {
      const { page, close, problems } = await open('/lessons/homogeneous/?lang=fr');
      const x = page.locator('input[name="chain-1-x"]');
      await type(x, '1,5');
      expect(await query(page, 'chain')).toMatch(/^S\(1\.5,/);
      expect(await x.inputValue()).toBe('1,5');
      await type(x, 'deux');
      expect(await x.getAttribute('aria-invalid')).toBe('true');
      expect(await query(page, 'chain')).toMatch(/^S\(1\.5,/);
      await close();
      expect(problems).toEqual([]);
    }
  });

  it('a lesson’s own editor (coordinates’ spherical ρ) reads 2,5', async () => {
    const { page, close, problems } = await open('/lessons/coordinates/?lang=fr');
    const rho = page.locator('[data-edit-number="sph-rho"]');
    await type(rho, '2,5');
    await updated(page);
    const p = (await query(page, 'p'))!.split(',').map(Number);
    expect(Math.hypot(...p)).toBeCloseTo(2.5, 2);
    await close();
    expect(problems).toEqual([]);
  });
});
