// More typed answers (issue 21's content): barr's N = J̃ n in French and quaternion-algebra's pq in
// English, each answer computed here with src/math from the page's own data-given, typed with
// decimal commas (French) or points; a right one gets data-verdict="right", a likely wrong one is
// named (data-mistake).
import { afterAll, describe, expect, it } from 'vitest';
import type { Locator } from 'playwright';
import { closeBrowser, open, entryForm } from './support';
import { linearProfile, taperJacobian } from '../../src/math/barr';
import { cofactor3, transformVec3, transpose3 } from '../../src/math/mat3';
import { mul } from '../../src/math/quaternion';

afterAll(closeBrowser);

async function check(form: Locator) {
  const before = await form.locator('.exercise__feedback').innerHTML();
  await form.locator('button[type="submit"]').click();
  await form.page().waitForFunction(([el, b]) => (el as HTMLElement).querySelector('.exercise__feedback')!.innerHTML !== b, [await form.elementHandle(), before] as const);
}
async function fill(form: Locator, values: readonly number[], write: (x: number) => string) {
  for (let i = 0; i < values.length; i++) await form.locator(`input[name="e${i + 1}"]`).fill(write(values[i]!));
}
const fr = (x: number) => x.toFixed(4).replace('.', ',');

describe('more entry exercises', () => {
  it('barr, French: N = [J̃] n at the page’s point typed with decimal commas is right; det(J)·J⁻¹ n (the transpose) is named', async () => {
    const { page, problems, close } = await open('/lessons/barr/?lang=fr&seed=td3');
    const form = await entryForm(page, 'n-by-hand');
    await form.scrollIntoViewIfNeeded();
    expect(await form.getAttribute('data-answer-kind')).toBe('vector');
    expect(await form.getAttribute('data-quantity')).toBe('N');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as Record<'a' | 'x' | 'y' | 'z' | 'nx' | 'ny' | 'nz', number>;
    expect(await form.locator('input').count()).toBe(3);
    expect(await form.locator('.exercise__given').textContent()).toContain(`a = ${String(g.a).replace('.', ',').replace('-', '−')}`);
    const Jcof = cofactor3(taperJacobian([g.x, g.y, g.z], linearProfile(1, g.a)));
    await fill(form, transformVec3(Jcof, [g.nx, g.ny, g.nz]), fr);
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    await fill(form, transformVec3(transpose3(Jcof), [g.nx, g.ny, g.nz]), fr);
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('wrong');
    expect(await form.getAttribute('data-mistake')).toBe('transposed');
    expect(await form.locator('.exercise__feedback').textContent()).toContain('transposée');
    expect(problems).toEqual([]);
    await close();
  });

  it('quaternion-algebra, English: pq is right, qp is named the other order', async () => {
    const { page, problems, close } = await open('/lessons/quaternion-algebra/?lang=en&seed=class-b');
    const form = await entryForm(page, 'pq-by-hand');
    await form.scrollIntoViewIfNeeded();
    expect(await form.getAttribute('data-answer-kind')).toBe('quaternion');
    expect(await form.getAttribute('data-quantity')).toBe('pq');
    const g = JSON.parse((await form.getAttribute('data-given'))!) as Record<string, number>;
    const p = [g.p0!, g.p1!, g.p2!, g.p3!] as const;
    const q = [g.q0!, g.q1!, g.q2!, g.q3!] as const;
    await fill(form, mul(p, q), String);
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('right');
    await fill(form, mul(q, p), String);
    await check(form);
    expect(await form.getAttribute('data-verdict')).toBe('wrong');
    expect(await form.getAttribute('data-mistake')).toBe('order');
    expect(await form.locator('.exercise__feedback').textContent()).toContain('other order');
    expect(problems).toEqual([]);
    await close();
  });
});
