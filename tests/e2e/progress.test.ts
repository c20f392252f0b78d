// Progress, kept and never lost (issue 21; src/kit/progress/, src/home/progress.ts): an answer on a
// lesson page shows on the home page's card after a reload, in French and English; broken data is
// set aside with a notice; export, import (a good file, a bad one), forget; storage refused.
import { afterAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright';
import { axeViolations, closeBrowser, open, problemsBesidesLeaving, screenshot, url } from './support';

afterAll(closeBrowser);

const real = problemsBesidesLeaving;

const KEY = 'transformations:progress';
const card = (page: Page, lang: 'fr' | 'en', slug: string) => page.locator(`[data-lang-block="${lang}"] .lesson-card[data-slug="${slug}"] [data-progress-count]`);
/** The camera lesson's exercises, as its card says (its total is read from lesson.ts at build time). */
const cameraTotal = async (page: Page) => (await card(page, 'fr', 'camera').getAttribute('data-exercises'))!.split(' ').length;

/** On the camera lesson, picks the right option of the 'flip' choice exercise and waits for it to be kept. */
async function answerFlip(page: Page, lang: 'fr' | 'en' = 'fr') {
  await page.goto(url(`/lessons/camera/?lang=${lang}`), { waitUntil: 'load' });
  await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
  const label = page.locator('label[for="exercise-flip-Mu"]');
  await label.scrollIntoViewIfNeeded();
  await label.click();
  await page.waitForFunction((key) => (localStorage.getItem(key) ?? '').includes('"flip"'), KEY);
  // the 3D view started before the test leaves (else its scene's request is cut short, a "problem")
  await page.locator('[data-scene="ready"]').waitFor({ state: 'attached', timeout: 30_000 });
}

describe('progress', () => {
  it('an exercise answered on a lesson page shows as 1 of N on the home page after a reload, in French and English; the lesson page marks it done', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    const total = await cameraTotal(page);
    expect(total).toBeGreaterThanOrEqual(3);
    expect(await card(page, 'fr', 'camera').textContent()).toBe(`Exercices réussis\u202f: 0 sur ${total}`);
    await answerFlip(page);
    await page.goto(url('/?lang=fr'), { waitUntil: 'load' });
    await expect.poll(() => card(page, 'fr', 'camera').textContent()).toBe(`Exercices réussis\u202f: 1 sur ${total}`);
    expect(await card(page, 'fr', 'camera').getAttribute('data-done')).toBe('1');
    expect(await card(page, 'fr', 'ffd').getAttribute('data-done')).toBe('0');
    // the count is text inside the card's link: its accessible name says it
    expect(await page.locator('[data-lang-block="fr"] .lesson-card[data-slug="camera"] a').textContent()).toContain(`1 sur ${total}`);
    await page.getByRole('button', { name: 'English' }).click();
    expect(await card(page, 'en', 'camera').textContent()).toBe(`Exercises done: 1 of ${total}`);
    await page.goto(url('/?lang=en'), { waitUntil: 'load' });
    await expect.poll(() => card(page, 'en', 'camera').textContent()).toBe(`Exercises done: 1 of ${total}`);
    expect(await axeViolations(page)).toEqual([]);
    await screenshot(page, 'progress-home-en-1280');
    // back on the lesson page: the exercise done before is marked, in words
    await page.goto(url('/lessons/camera/?lang=en'), { waitUntil: 'load' });
    const box = page.locator('[data-exercise="flip"]');
    await box.scrollIntoViewIfNeeded();
    await expect.poll(() => box.locator('[data-done-before]').textContent()).toBe('✓ Done before (kept in this browser)');
    expect(await page.locator('[data-exercise="look-minus-x"] [data-done-before]').count()).toBe(0);
    await page.locator('#lang-switch').click();
    await expect.poll(() => box.locator('[data-done-before]').textContent()).toBe('✓ Déjà réussi (gardé dans ce navigateur)');
    expect(real(problems)).toEqual([]);
    await close();
  });

  it('broken data kept in the browser: a notice, the page works, the data kept aside untouched', async () => {
    const { page, problems, close } = await open('/?lang=fr');
    const total = await cameraTotal(page);
    await page.evaluate((key) => localStorage.setItem(key, '{"schema":"transformations-progress","version":1,"lessons":{"camera":'), KEY);
    await page.reload({ waitUntil: 'load' });
    const notice = page.locator('[data-lang-block="fr"] [data-progress-notice]');
    await expect.poll(() => notice.isVisible()).toBe(true);
    expect(await notice.textContent()).toMatch(/^La progression gardée dans ce navigateur était illisible \(abîmée\)\u202f; elle est mise de côté, intacte, sous la clé «\u202ftransformations:progress:aside:/);
    const aside = await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('transformations:progress:aside:')));
    expect(aside).toHaveLength(1);
    expect(await page.evaluate((k) => localStorage.getItem(k), aside[0]!)).toBe('{"schema":"transformations-progress","version":1,"lessons":{"camera":');
    expect(await card(page, 'fr', 'camera').textContent()).toBe(`Exercices réussis\u202f: 0 sur ${total}`);
    // a record of another version, met on a lesson page: set aside too, said above the exercises, and the answer kept anew
    await page.evaluate((key) => localStorage.setItem(key, JSON.stringify({ schema: 'transformations-progress', version: 7, lessons: {} })), KEY);
    await answerFlip(page, 'en');
    const pageNotice = page.locator('[data-progress-notice="aside"]');
    expect(await pageNotice.textContent()).toMatch(/^The progress kept in this browser could not be read .* set aside, untouched, under the key “transformations:progress:aside:/);
    expect(await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('transformations:progress:aside:')).length)).toBe(2);
    expect(await page.locator('[data-progress-notice]').count()).toBe(1);
    await page.goto(url('/?lang=fr'), { waitUntil: 'load' });
    await expect.poll(() => card(page, 'fr', 'camera').getAttribute('data-done')).toBe('1');
    expect(await notice.isVisible()).toBe(false); // read fine now: no notice
    expect(real(problems)).toEqual([]);
    await close();
  });

  it('export gives a JSON file; imported in a fresh browser it gives the same counts; a bad file changes nothing; forget gives 0', async () => {
    const first = await open('/?lang=en');
    const total = await cameraTotal(first.page);
    await answerFlip(first.page);
    await first.page.goto(url('/?lang=en'), { waitUntil: 'load' });
    const [download] = await Promise.all([first.page.waitForEvent('download'), first.page.locator('[data-lang-block="en"] [data-progress-export]').click()]);
    expect(download.suggestedFilename()).toMatch(/^transformations-progress-\d{4}-\d\d-\d\d\.json$/);
    const saved = join(mkdtempSync(join(tmpdir(), 'progress-')), download.suggestedFilename());
    await download.saveAs(saved); // (the browser is a server's: its path is not ours)
    const file = readFileSync(saved, 'utf8');
    const exported = JSON.parse(file) as { schema: string; version: number; lessons: Record<string, { exercises: Record<string, { done: boolean; last: { response: string } }> }> };
    expect(exported.schema).toBe('transformations-progress');
    expect(exported.version).toBe(1);
    expect(exported.lessons.camera!.exercises.flip).toMatchObject({ done: true, last: { response: 'Mu' } });
    expect(real(first.problems)).toEqual([]);
    await first.close();

    const { page, problems, close } = await open('/?lang=en'); // a fresh context: nothing kept
    const tools = page.locator('[data-lang-block="en"] [data-progress-tools]');
    const message = tools.locator('[data-progress-message]');
    expect(await card(page, 'en', 'camera').getAttribute('data-done')).toBe('0');
    // a bad file: a message, nothing changed
    await tools.locator('[data-progress-import]').setInputFiles({ name: 'notes.json', mimeType: 'application/json', buffer: Buffer.from('{"hello": "world"}') });
    await expect.poll(() => message.textContent()).toBe('This file is not a progress file exported by this site. Nothing was changed.');
    expect(await page.evaluate((key) => localStorage.getItem(key), KEY)).toBeNull();
    const damaged = file.replace('"attempts": 1', '"attempts": -1');
    await tools.locator('[data-progress-import]').setInputFiles({ name: 'damaged.json', mimeType: 'application/json', buffer: Buffer.from(damaged) });
    await expect.poll(() => message.textContent()).toMatch(/^This file looks like a progress file of this site but is damaged/);
    expect(await card(page, 'en', 'camera').getAttribute('data-done')).toBe('0');
    // the exported file: the same counts
    await tools.locator('[data-progress-import]').setInputFiles({ name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(file) });
    await expect.poll(() => message.textContent()).toBe('File imported: 1 exercises done in 1 lessons, added to what this browser kept.');
    expect(await card(page, 'en', 'camera').textContent()).toBe(`Exercises done: 1 of ${total}`);
    await page.reload({ waitUntil: 'load' });
    await expect.poll(() => card(page, 'en', 'camera').getAttribute('data-done')).toBe('1');
    // a bad file now: what is kept stays as it was
    const before = await page.evaluate((key) => localStorage.getItem(key), KEY);
    await tools.locator('[data-progress-import]').setInputFiles({ name: 'x.json', mimeType: 'application/json', buffer: Buffer.from('not json') });
    await expect.poll(() => message.textContent()).toBe('This file is not JSON: it is not a progress file exported by this site. Nothing was changed.');
    expect(await page.evaluate((key) => localStorage.getItem(key), KEY)).toBe(before);
    expect(await card(page, 'en', 'camera').getAttribute('data-done')).toBe('1');
    // forget: asked first; cancel keeps it, yes forgets
    const forget = tools.locator('[data-progress-forget]');
    await forget.click();
    expect(await forget.getAttribute('aria-expanded')).toBe('true');
    await tools.getByRole('button', { name: 'Cancel' }).click();
    expect(await card(page, 'en', 'camera').getAttribute('data-done')).toBe('1');
    await forget.click();
    expect(await axeViolations(page)).toEqual([]);
    await tools.getByRole('button', { name: 'Yes, forget it all' }).click();
    expect(await card(page, 'en', 'camera').textContent()).toBe(`Exercises done: 0 of ${total}`);
    expect(await message.textContent()).toBe('Progress forgotten.');
    await page.reload({ waitUntil: 'load' });
    expect(await card(page, 'en', 'camera').getAttribute('data-done')).toBe('0');
    expect(await page.evaluate((key) => localStorage.getItem(key), KEY)).toBeNull();
    expect(real(problems)).toEqual([]);
    await close();
  });

  it('storage refused: the lesson page works and says once that progress is not kept; the home page says it too', async () => {
    const { page, context, problems, close } = await open('/?lang=fr');
    await context.addInitScript(() => {
      Object.defineProperty(window, 'localStorage', { get: () => { throw new DOMException('refused', 'SecurityError'); } });
    });
    await page.goto(url('/lessons/camera/?lang=fr'), { waitUntil: 'load' });
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    await page.locator('label[for="exercise-flip-T"]').scrollIntoViewIfNeeded();
    await page.locator('label[for="exercise-flip-T"]').click();
    const notice = page.locator('[data-progress-notice="not-kept"]');
    await expect.poll(() => notice.count()).toBe(1);
    expect(await notice.textContent()).toBe('Ce navigateur refuse de garder des données (navigation privée, ou stockage plein)\u202f: la page marche, mais votre progression ne sera pas gardée.');
    await page.locator('label[for="exercise-flip-Mu"]').click();
    expect(await page.locator('[data-exercise="flip"]').getAttribute('class')).toContain('is-done');
    expect(await page.locator('[data-progress-notice]').count()).toBe(1);
    await page.goto(url('/?lang=fr'), { waitUntil: 'load' });
    const homeNotice = page.locator('[data-lang-block="fr"] [data-progress-notice]');
    await expect.poll(() => homeNotice.isVisible()).toBe(true);
    expect(await homeNotice.textContent()).toContain('votre progression ne sera pas gardée');
    expect(real(problems)).toEqual([]);
    await close();
  });
});
