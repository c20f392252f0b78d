// The answer key of a seed in the instructors' guide (src/guide/answer-key.ts): a seed that breaks
// the rule of seed= is refused; a right one lists every lesson's typed-answer exercises with the
// givens a lesson page opened with that seed shows (data-given and its givens' line) and the right
// answer written as the page writes numbers; the lessons' entries modules are loaded only then.
import { afterAll, describe, expect, it } from 'vitest';
import { axeViolations, closeBrowser, open, entryForm } from './support';

afterAll(closeBrowser);

describe('the answer key of a seed', () => {
  it('French, 1280×720: a bad seed is refused; seed td3 gives, for camera, the givens its page shows with ?seed=td3, and a link carrying the seed', async () => {
    const { page, problems, scripts, close } = await open('/guide/?lang=fr', { width: 1280, height: 720 });
    const tool = page.locator('[data-lang-block="fr"] [data-key-tool]');
    await tool.scrollIntoViewIfNeeded();
    const entriesLoaded = () => [...scripts].filter((s) => /entries/.test(s));
    expect(entriesLoaded()).toEqual([]);
    await tool.locator('input[name="seed"]').fill('td 3');
    await tool.locator('button[type="submit"]').click();
    await page.waitForFunction(() => document.querySelector('[data-lang-block="fr"] [data-key-status]')?.textContent !== '');
    expect(await tool.locator('input[name="seed"]').getAttribute('aria-invalid')).toBe('true');
    expect(await tool.locator('[data-key-status]').textContent()).toContain('32 au plus');
    expect(await tool.locator('[data-key-lesson]').count()).toBe(0);
    await tool.locator('input[name="seed"]').fill('td3');
    await tool.locator('button[type="submit"]').click();
    await page.waitForFunction(() => document.querySelector('[data-lang-block="fr"] [data-key-tool]')?.getAttribute('data-seed') === 'td3');
    expect(await tool.locator('input[name="seed"]').getAttribute('aria-invalid')).toBeNull();
    expect(entriesLoaded().length).toBeGreaterThanOrEqual(4);
    expect(await tool.locator('[data-key-status]').textContent()).toMatch(/^Corrigé de la graine td3\u202f: \d+ exercices/);
    const item = tool.locator('[data-key-lesson="camera"] [data-key-exercise="camera-by-hand"]');
    const keyGiven = JSON.parse((await item.getAttribute('data-given'))!) as Record<string, number>;
    const keyLine = await item.locator('.key-exercise__given').textContent();
    // a matrix row by row: 4 rows of 4, decimal commas
    expect(await item.locator('table.key-matrix tr').count()).toBe(4);
    expect(await item.locator('table.key-matrix tr').first().locator('td').count()).toBe(4);
    expect((await item.locator('td').allTextContents()).join(' ')).not.toContain('.');
    const href = await tool.locator('[data-key-lesson="camera"] h4 a').getAttribute('href');
    expect(href).toBe('../lessons/camera/?lang=fr&seed=td3');
    expect(await axeViolations(page)).toEqual([]);
    await item.scrollIntoViewIfNeeded();
    await page.screenshot({ path: 'test-output/screenshots/answer-key-fr-1280.png' });
    // the lesson the link opens: the same givens
    await tool.locator('[data-key-lesson="camera"] h4 a').click();
    const form = await entryForm(page, 'camera-by-hand');
    expect(JSON.parse((await form.getAttribute('data-given'))!)).toEqual(keyGiven);
    await page.waitForFunction(() => (document.querySelector('form[data-exercise="camera-by-hand"] .exercise__given')?.textContent ?? '') !== '');
    expect(await form.locator('.exercise__given').textContent()).toBe(keyLine);
    expect(problems).toEqual([]);
    await close();
  });

  it('English, phone 390×844: the key with decimal points, nothing cut sideways', async () => {
    const { page, problems, close } = await open('/guide/?lang=en', { width: 390, height: 844 });
    const tool = page.locator('[data-lang-block="en"] [data-key-tool]');
    await tool.scrollIntoViewIfNeeded();
    await tool.locator('input[name="seed"]').fill('class_B-2027');
    await tool.locator('input[name="seed"]').press('Enter');
    await page.waitForFunction(() => document.querySelector('[data-lang-block="en"] [data-key-tool]')?.getAttribute('data-seed') === 'class_B-2027');
    expect(await tool.locator('[data-key-status]').textContent()).toMatch(/^Answer key of the seed class_B-2027: \d+ exercises/);
    const texts = await tool.locator('.key-matrix td, .key-value').allTextContents();
    expect(texts.join(' ')).toMatch(/\d\.\d/);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    await tool.locator('[data-key-lesson]').first().scrollIntoViewIfNeeded();
    await page.screenshot({ path: 'test-output/screenshots/answer-key-en-phone.png' });
    await tool.locator('[data-key-lesson="quaternion-rotation"]').scrollIntoViewIfNeeded();
    await page.screenshot({ path: 'test-output/screenshots/answer-key-en-phone-2.png' });
    expect(await axeViolations(page)).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });
});
