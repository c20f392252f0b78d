// embed=1 (DESIGN.md, "What every page exposes"): a lesson framed by a page of another origin, as
// an LMS frames it with the code the instructors' guide gives (src/guide/snippet.ts). A second
// small static server (scripts/static-server.mjs, another port: another origin) serves a course
// page holding that iframe, pointed at the preview server's lesson. Inside the frame the lesson
// loads, its 3D view draws, no site header shows, a step button and the keys work, embed=1 stays in
// the URLs the page writes, and nothing is logged as an error or warning, in the frame or around it.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Frame } from 'playwright';
import { startStaticServer } from '../../scripts/static-server.mjs';
import { embedSnippet } from '../../src/guide/snippet';
import { closeBrowser, getBrowser, url } from './support';
import { pixelStats } from './pixels';

let lms: { url: string; stop: () => void } | null = null;
let dir = '';

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'embed-lms-'));
  const lesson = url('/lessons/camera/?embed=1&lang=en');
  writeFileSync(
    join(dir, 'index.html'),
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>A course page</title></head>
<body><h1>Week 3: the camera</h1><p>Before the lecture, go through this lesson.</p>${embedSnippet(lesson, 'The camera matrix')}</body></html>`,
  );
  lms = await startStaticServer(dir);
});

afterAll(async () => {
  lms?.stop();
  rmSync(dir, { recursive: true, force: true });
  await closeBrowser();
});

/** Wait in the frame until no update is queued and the 3D view has drawn the revision the panels show. */
async function drawnIn(frame: Frame): Promise<void> {
  await frame.waitForFunction(() => {
    const b = document.body.dataset;
    return b.rev !== undefined && !('pending' in b) && document.getElementById('viewport')?.dataset.rev === b.rev;
  }, undefined, { timeout: 60_000, polling: 'raf' });
}

describe('a lesson with embed=1 in an iframe of another origin', () => {
  it('loads inside, draws its 3D view, shows no site header, steps with its buttons and takes its keys, keeps embed=1, logs nothing', async () => {
    expect(new URL(lms!.url).origin, 'the course page is on another origin').not.toBe(new URL(url('/')).origin);
    const browser = await getBrowser();
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, locale: 'en-US' });
    // in every frame: what the lesson's Content-Security-Policy refuses is a problem (as support.ts's open() does)
    await context.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => console.error(`securitypolicyviolation: ${e.violatedDirective} refused ${e.blockedURI || 'inline'}`));
    });
    const page = await context.newPage();
    const problems: string[] = [];
    page.on('console', (m) => {
      if (/GL Driver Message .*ReadPixels/.test(m.text())) return; // the screenshot's read-back, not the page
      if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()}`));
    page.on('response', (r) => {
      if (r.status() >= 400) problems.push(`http ${r.status()}: ${r.url()}`);
    });
    await page.goto(lms!.url, { waitUntil: 'load' });

    // the code's frame loads lazily, as it comes near the screen (it is on screen here)
    const lessonFrame = () => page.frames().find((f) => f.url().includes('/lessons/camera/'));
    await expect.poll(() => lessonFrame() !== undefined, { timeout: 30_000 }).toBe(true);
    const f = lessonFrame()!;
    await f.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    await f.locator('#viewport[data-scene="ready"]').waitFor({ timeout: 30_000 });
    await drawnIn(f);
    // the lesson alone: no site header (home link, buttons), its title kept for screen readers
    expect(await f.evaluate(() => document.body.classList.contains('embed'))).toBe(true);
    expect(await f.locator('header.site-header').isHidden()).toBe(true);
    expect(await f.locator('a.lesson-header__home').isHidden()).toBe(true);
    expect(await f.locator('#present-toggle').isHidden()).toBe(true);
    expect(await f.locator('main h1').count()).toBe(1);
    expect((await f.locator('main h1').textContent())?.trim()).not.toBe('');
    // its 3D view draws
    const canvas = f.locator('canvas[data-viewport="main"]');
    const stats = await pixelStats(page, await canvas.screenshot());
    expect(stats.colours, 'distinct colours in the canvas').toBeGreaterThan(20);
    expect(stats.nonBackground, 'share of the canvas that is not background').toBeGreaterThan(0.05);
    // a step button works, and the page's own URL keeps embed=1 when it writes the new state
    const before = await f.locator('[data-matrix]').first().getAttribute('data-values');
    await f.locator('[data-step="1"]').click();
    await f.waitForFunction(() => document.querySelector('[data-step="1"]')?.getAttribute('aria-current') === 'step');
    await f.locator('.controls input[name="theta"]').fill('60');
    await drawnIn(f);
    expect(await f.locator('[data-matrix]').first().getAttribute('data-values')).not.toBe(before);
    await f.waitForFunction(() => new URLSearchParams(location.search).get('theta') === '60');
    const search = new URLSearchParams(await f.evaluate(() => location.search));
    expect(Object.fromEntries(search)).toMatchObject({ embed: '1', lang: 'en', step: '1', theta: '60' });
    // its keys work once the frame has the focus (a click in it, as above): ? lists them, P presents
    await f.locator('.steps').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('?');
    expect(await f.locator('dialog.help').evaluate((d: HTMLDialogElement) => d.open)).toBe(true);
    await page.keyboard.press('Escape');
    expect(await f.locator('dialog.help').evaluate((d: HTMLDialogElement) => d.open)).toBe(false);
    await page.keyboard.press('p');
    await f.waitForFunction(() => document.body.classList.contains('present') && new URLSearchParams(location.search).get('present') === '1');
    expect(new URLSearchParams(await f.evaluate(() => location.search)).get('embed')).toBe('1');
    // the course page around it is untouched
    expect(page.url()).toBe(lms!.url);
    expect(await page.locator('h1').textContent()).toBe('Week 3: the camera');
    expect(problems).toEqual([]);
    await context.close();
  });
});
