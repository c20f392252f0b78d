// Typed answers (issue 21's contract): a form[data-exercise] with data-answer-kind, data-quantity and
// data-given, fields e11…e44 or e1…e4; after a check data-verdict and, for a recognised mistake,
// data-mistake. The expected answers are computed here from src/math for the page's own givens.
import { afterAll, describe, expect, it } from 'vitest';
import type { Locator } from 'playwright';
import { closeBrowser, open, entryForm, problemsBesidesLeaving } from './support';
import { cameraMatrix } from '../../src/math/camera';
import { fromAxisAngle } from '../../src/math/quaternion';
import { perspective } from '../../src/math/projection';
import { frameMatrix } from '../../src/math/frames';
import { transformPoint } from '../../src/math/mat4';

afterAll(closeBrowser);

const rad = (d: number) => (d * Math.PI) / 180;
/** Fill a matrix form from a column-major value, each entry written by `write`. */
async function fillMatrix(form: Locator, m: ArrayLike<number>, n: number, write: (x: number) => string) {
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) await form.locator(`input[name="e${r + 1}${c + 1}"]`).fill(write(m[c * n + r]!));
}
async function check(form: Locator) {
  const before = await form.locator('.exercise__feedback').innerHTML();
  await form.locator('button[type="submit"]').click();
  await form.page().waitForFunction(([el, b]) => (el as HTMLElement).querySelector('.exercise__feedback')!.innerHTML !== b, [await form.elementHandle(), before] as const);
}
const fr = (x: number) => x.toFixed(4).replace('.', ',');

describe('entry exercises', () => {
  it('camera, French, seed=td3: C typed with decimal commas and an expression is right; its transpose is named; an unreadable box gives no verdict; the words follow the language', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&seed=td3');
    const form = await entryForm(page, 'camera-by-hand');
    expect(await form.getAttribute('data-answer-kind')).toBe('matrix');
    expect(await form.getAttribute('data-quantity')).toBe('C');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { rho: number; theta: number; phi: number };
    expect(Object.keys(g).sort()).toEqual(['phi', 'rho', 'theta']);
    expect(await form.locator('input').count()).toBe(16);
    expect(await form.locator('.exercise__given').textContent()).toContain(`ρ = ${g.rho}`);
    const C = cameraMatrix(g.rho, rad(g.theta), rad(g.phi));
    // one entry as an expression: e44 = 1 as cos(0°)
    await fillMatrix(form, C, 4, fr);
    await form.locator('input[name="e44"]').fill('cos(0°)');
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    expect(await form.getAttribute('data-mistake')).toBeNull();
    // the transpose
    const T = Float64Array.from({ length: 16 }, (_, i) => C[(i % 4) * 4 + Math.floor(i / 4)]!);
    await fillMatrix(form, T, 4, fr);
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('wrong');
    expect(await form.getAttribute('data-mistake')).toBe('transposed');
    expect(await form.locator('.exercise__feedback').textContent()).toContain('transposée');
    expect(await form.locator('input[aria-invalid="true"]').count()).toBeGreaterThan(0);
    // an unreadable box: no verdict, the box marked, its text kept
    await form.locator('input[name="e23"]').fill('1,2,3');
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBeNull();
    expect(await form.locator('input[name="e23"]').getAttribute('aria-invalid')).toBe('true');
    expect(await form.locator('input[name="e23"]').inputValue()).toBe('1,2,3');
    expect(await form.locator('.exercise__feedback').textContent()).toMatch(/^Ligne 2, colonne 3\u202f: Illisible/);
    // English: the same feedback in English
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    await page.waitForFunction(() => /Row 2, column 3: Cannot read/.test(document.querySelector('form[data-exercise] .exercise__feedback')?.textContent ?? ''));
    // the URL the page rewrites keeps the class's seed
    await page.waitForFunction(() => new URLSearchParams(location.search).get('lang') === 'en');
    expect(new URL(page.url()).searchParams.get('seed')).toBe('td3');
    // the same seed gives the same givens on a reload; the learner’s own seed is kept without one
    const again = await open('/lessons/camera/?lang=fr&seed=td3');
    expect(JSON.parse((await (await entryForm(again.page, 'camera-by-hand')).getAttribute('data-given'))!)).toEqual(g);
    await again.close();
    // without seed=: the learner's own seed, drawn once and kept (the same givens after a reload)
    const own = async () => {
      const f = await entryForm(page, 'camera-by-hand');
      return f.getAttribute('data-given');
    };
    await page.goto(new URL('?lang=fr', page.url()).href);
    const first = await own();
    await page.reload();
    expect(await own()).toBe(first);
    expect(await page.evaluate(() => localStorage.getItem('transformations:seed'))).toMatch(/^[a-z2-9]{8}$/);
    expect(problemsBesidesLeaving(problems)).toEqual([]);
    await close();
  });

  it('camera: a typed answer is not lost on a reload — it comes back in its boxes for the same seed and givens, unjudged, and not for another seed', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&seed=keep1');
    let form = await entryForm(page, 'camera-by-hand');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { rho: number; theta: number; phi: number };
    const C = cameraMatrix(g.rho, rad(g.theta), rad(g.phi));
    await fillMatrix(form, C, 4, fr);
    await form.locator('input[name="e12"]').fill('-sqrt(3)/2 + 0'); // one box as an expression: kept as typed
    await check(form);
    // the progress recorder writes it (loaded at this first answer)
    await page.waitForFunction(() => (localStorage.getItem('transformations:progress') ?? '').includes('camera-by-hand'));
    await page.reload();
    form = await entryForm(page, 'camera-by-hand');
    await expect.poll(() => form.locator('input[name="e12"]').inputValue()).toBe('-sqrt(3)/2 + 0');
    expect(await form.locator('input[name="e11"]').inputValue()).toBe(fr(C[0]!));
    expect(await form.locator('input[name="e34"]').inputValue()).toBe(fr(C[14]!));
    expect(await form.getAttribute('data-verdict')).toBeNull();
    // another seed: other givens, empty boxes
    await page.goto(page.url().replace('seed=keep1', 'seed=keep2'));
    form = await entryForm(page, 'camera-by-hand');
    await page.waitForTimeout(300);
    expect(await form.locator('input[name="e11"]').inputValue()).toBe('');
    expect(problemsBesidesLeaving(problems)).toEqual([]);
    await close();
  });

  it('quaternion-rotation, English: −q is right too, θ for θ/2 is named half-angle', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-rotation/?lang=en&seed=class-b');
    const form = await entryForm(page, 'q-by-hand');
    await form.scrollIntoViewIfNeeded();
    expect(await form.getAttribute('data-answer-kind')).toBe('quaternion');
    expect(await form.getAttribute('data-quantity')).toBe('q');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { ax: number; ay: number; az: number; theta: number };
    const q = fromAxisAngle([g.ax, g.ay, g.az], rad(g.theta))!;
    for (let i = 0; i < 4; i++) await form.locator(`input[name="e${i + 1}"]`).fill((-q[i]!).toFixed(4));
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    const doubled = fromAxisAngle([g.ax, g.ay, g.az], rad(2 * g.theta))!;
    for (let i = 0; i < 4; i++) await form.locator(`input[name="e${i + 1}"]`).fill(doubled[i]!.toFixed(4));
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('wrong');
    expect(await form.getAttribute('data-mistake')).toBe('half-angle');
    expect(await form.locator('.exercise__feedback').textContent()).toContain('half angle');
    expect(problems).toEqual([]);
    await close();
  });

  it('projection on a phone: M_P up to a factor (d·M_P) is right, and the 4×4 boxes fit the screen', async () => {
    const { page, problems, close } = await open('/lessons/projection/?lang=fr&seed=td3', { width: 390, height: 844 });
    const form = await entryForm(page, 'mp-by-hand');
    await form.scrollIntoViewIfNeeded();
    expect(await form.getAttribute('data-quantity')).toBe('MP');
    const { d } = JSON.parse((await form.getAttribute('data-given'))!) as { d: number };
    const scaled = perspective(d)!.map((x) => x * d);
    await fillMatrix(form, scaled, 4, (x) => String(x).replace('.', ','));
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    expect(overflow).toBeLessThanOrEqual(0);
    const box = await form.locator('.entry').boundingBox();
    expect(box!.x + box!.width).toBeLessThanOrEqual(390);
    await form.screenshot({ path: 'test-output/screenshots/entry-projection-phone-fr.png' });
    expect(problems).toEqual([]);
    await close();
  });

  it('frames, French: P read in a turned frame, typed with decimal commas, is right', async () => {
    const { page, problems, close } = await open('/lessons/frames/?lang=fr&seed=td3');
    const form = await entryForm(page, 'frame-point-by-hand');
    await form.scrollIntoViewIfNeeded();
    expect(await form.getAttribute('data-answer-kind')).toBe('vector');
    expect(await form.getAttribute('data-quantity')).toBe('pObject');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as Record<'alpha' | 'a' | 'b' | 'c' | 'x' | 'y' | 'z', number>;
    const [c, s] = [Math.cos(rad(g.alpha)), Math.sin(rad(g.alpha))];
    const p = transformPoint(frameMatrix([c, s, 0], [-s, c, 0], [0, 0, 1], [g.a, g.b, g.c]), [g.x, g.y, g.z])!;
    for (let i = 0; i < 3; i++) await form.locator(`input[name="e${i + 1}"]`).fill(fr(p[i]!));
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    expect(await form.locator('.exercise__feedback').textContent()).toContain('Juste');
    expect(problems).toEqual([]);
    await close();
  });
});
