// A lesson on paper and its view as a PNG (src/kit/page/print.ts, view-image.ts, src/styles/print.css;
// the stills come from the scene's host, src/runtime/host.ts). Printed (Playwright's page.pdf, after
// the print media's emulation): the still of the 3D view stands in the canvas's place, decoded, at
// the canvas's backing size; the step's text, the parameters' values as text and every panel with
// its values are there, nothing clipped, the screen's tools gone; the PDF holds the picture (an
// image object), and goes to test-output/print/ to be looked at. The image button saves
// `<slug>-<step>.png` at the canvas's size in device pixels, a picture and not a blank. Without
// WebGL the button is disabled with its reason, and the print still has the text and the matrices.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { drawn, sceneReady } from './lesson-contract';
import { pixelStats } from './pixels';

afterAll(closeBrowser);

const outDir = resolve(process.cwd(), 'test-output/print');
mkdirSync(outDir, { recursive: true });

const imageButton = (page: Page) => page.locator('#viewport [data-viewport-action="image"]');

/** The canvas's backing size: its box in CSS pixels times the pixel ratio the view uses (at most 2). */
const backingSize = (page: Page) =>
  page.evaluate(() => {
    const box = document.getElementById('viewport')!;
    const ratio = Math.min(devicePixelRatio || 1, 2);
    return { width: Math.floor(box.clientWidth * ratio), height: Math.floor(box.clientHeight * ratio) };
  });

/** Wait until the view keeps a still of the revision it shows (a worker sends one once the view has settled). */
async function stillKept(page: Page): Promise<void> {
  await drawn(page);
  await page.waitForFunction(() => {
    const d = document.getElementById('viewport')!.dataset;
    return d.stillRev !== undefined && d.stillRev === d.rev;
  }, undefined, { timeout: 30_000 });
}

/** What the page shows on paper, read under the print media: the still, the texts, what is hidden, what overflows. */
const onPaper = (page: Page) =>
  page.evaluate(() => {
    const shown = (el: Element | null) => !!el && (el as HTMLElement).offsetParent !== null && getComputedStyle(el).visibility !== 'hidden';
    const still = document.querySelector<HTMLImageElement | HTMLCanvasElement>('#viewport .viewport__still');
    const size = still instanceof HTMLImageElement ? { width: still.naturalWidth, height: still.naturalHeight, complete: still.complete } : still ? { width: still.width, height: still.height, complete: true } : null;
    const pageWidth = document.documentElement.clientWidth;
    const clipped = [...document.querySelectorAll('.panel, .panel__formula, .panel__live, .controls, .steps__text')]
      .filter((el) => shown(el) && (el.scrollWidth > el.clientWidth + 1 || el.getBoundingClientRect().right > pageWidth + 1))
      .map((el) => `${el.className} ${el.closest('[data-panel]')?.getAttribute('data-panel') ?? ''}`);
    return {
      still: size && shown(still) ? size : null,
      alt: still instanceof HTMLImageElement ? still.alt : still?.getAttribute('aria-label') ?? null,
      canvasShown: shown(document.querySelector('canvas[data-viewport="main"]')),
      stepText: shown(document.querySelector('[data-step-text]')) ? document.querySelector('[data-step-text]')!.textContent!.trim() : '',
      stepLabel: shown(document.querySelector('.steps__label')),
      matrices: [...document.querySelectorAll('[data-matrix]')].filter(shown).length,
      // every matrix of this state: a panel another value of the lesson's groups shows (camera's conv=opengl panels) is not one
      allMatrices: [...document.querySelectorAll('[data-matrix]')].filter((m) => !m.closest('.is-other-group')).length,
      values: [...document.querySelectorAll('.print-value')].filter(shown).map((v) => v.textContent),
      fieldsShown: [...document.querySelectorAll('.control__number, .control__text, .control__range')].filter(shown).length,
      hiddenShown: [...document.querySelectorAll('.lesson-header__tools, .steps__bar, .viewport__image, .viewport__recentre, .lesson__prose, .panel__code, .controls__tools')].filter(shown).map((e) => e.className),
      clipped,
    };
  });

/** The PDF of the page as printed, written for a person to look at; its bytes. */
async function pdf(page: Page, name: string): Promise<Buffer> {
  const bytes = await page.pdf({ format: 'A4' });
  writeFileSync(resolve(outDir, `${name}.pdf`), bytes);
  expect(bytes.subarray(0, 5).toString()).toBe('%PDF-');
  return bytes;
}
/** Whether a PDF holds a picture (an image XObject: Chromium writes its dictionaries uncompressed). */
const hasImage = (bytes: Buffer) => /\/Subtype\s*\/Image/.test(bytes.toString('latin1'));

/** A PNG's width and height, from its IHDR chunk. */
function pngSize(bytes: Buffer): { width: number; height: number } {
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(bytes.subarray(12, 16).toString()).toBe('IHDR');
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

describe('printing a lesson (built site in headless Chromium, page.pdf)', () => {
  const cases = [
    { slug: 'camera', lang: 'fr', query: '', value: '8' },
    { slug: 'camera', lang: 'en', query: '&step=2', value: '8' },
    { slug: 'effd', lang: 'fr', query: '', value: '0,3' },
    { slug: 'effd', lang: 'en', query: '&step=1', value: '0.3' },
  ] as const;
  for (const c of cases) {
    it(`${c.slug} (${c.lang}${c.query}): the view's still in the canvas's place, the step, the parameters as text, every matrix, nothing clipped`, async () => {
      const { page, problems, close } = await open(`/lessons/${c.slug}/?lang=${c.lang}${c.query}`, { width: 1280, height: 800 });
      await sceneReady(page);
      await stillKept(page);
      const size = await backingSize(page);
      await page.emulateMedia({ media: 'print' });
      await page.locator('#viewport .viewport__still').waitFor({ state: 'attached' });
      const paper = await onPaper(page);
      // the still, decoded before the print needs it, at the canvas's size in device pixels, named as the view is
      expect(paper.still).toEqual({ ...size, complete: true });
      expect(paper.alt).toBe(await page.getAttribute('canvas[data-viewport="main"]', 'aria-label'));
      expect(paper.canvasShown).toBe(false);
      expect(paper.stepLabel).toBe(true);
      expect(paper.stepText.length).toBeGreaterThan(20);
      expect(paper.matrices).toBe(paper.allMatrices);
      expect(paper.matrices).toBeGreaterThan(3);
      // the parameters' values as text (French decimal commas on a French page), no field boxes
      expect(paper.values).toContain(c.value);
      expect(paper.fieldsShown).toBe(0);
      expect(paper.hiddenShown).toEqual([]);
      expect(paper.clipped).toEqual([]);
      const bytes = await pdf(page, `${c.slug}-${c.lang}`);
      expect(hasImage(bytes)).toBe(true);
      // back on screen: the canvas again, the still and the printed values gone
      await page.emulateMedia({ media: 'screen' });
      await expect.poll(() => page.locator('#viewport .viewport__still, .print-value').count()).toBe(0);
      expect(await page.locator('canvas[data-viewport="main"]').isVisible()).toBe(true);
      expect(problems).toEqual([]);
      await close();
    });
  }

  it('presenting (camera, fr): the still, and the parameters from the drawer, every panel (not only the step’s)', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr&present=1&step=3', { width: 1280, height: 720 });
    await sceneReady(page);
    await stillKept(page);
    await page.emulateMedia({ media: 'print' });
    await page.locator('#viewport .viewport__still').waitFor({ state: 'attached' });
    const paper = await onPaper(page);
    expect(paper.still?.width).toBeGreaterThan(0);
    expect(paper.matrices).toBe(paper.allMatrices);
    expect(paper.values).toEqual(['8', '30', '60']);
    expect(paper.hiddenShown).toEqual([]);
    expect(paper.clipped).toEqual([]);
    expect(hasImage(await pdf(page, 'camera-fr-present'))).toBe(true);
    expect(problems).toEqual([]);
    await close();
  });

  it('drawn on the page’s thread (no OffscreenCanvas): a frame drawn as the print starts, copied in the canvas’s place', async () => {
    const { page, problems, close } = await open('/lessons/effd/?lang=en', { width: 1280, height: 800, pageThread: true });
    await sceneReady(page);
    expect(await page.getAttribute('#viewport', 'data-scene-thread')).toBe('page');
    const size = await backingSize(page);
    await page.emulateMedia({ media: 'print' });
    await page.locator('#viewport .viewport__still').waitFor({ state: 'attached' });
    const paper = await onPaper(page);
    expect(paper.still).toEqual({ ...size, complete: true });
    // the copy is the picture, not a blank: its pixels vary
    const varied = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('#viewport canvas.viewport__still')!;
      const px = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set<number>();
      for (let k = 0; k < px.length; k += 4 * 97) seen.add((px[k]! << 16) | (px[k + 1]! << 8) | px[k + 2]!);
      return seen.size;
    });
    expect(varied).toBeGreaterThan(20);
    expect(hasImage(await pdf(page, 'effd-en-page-thread'))).toBe(true);
    expect(problems).toEqual([]);
    await close();
  });

  it('without WebGL: the image button is disabled with its reason, and the print has the step, the parameters and the matrices, and no picture', async () => {
    const { page, problems, close } = await open('/lessons/camera/?lang=fr', { width: 1280, height: 800, noWebGL: true });
    await page.locator('#viewport.viewport--problem').waitFor();
    const button = imageButton(page);
    expect(await button.isDisabled()).toBe(true);
    expect(await button.getAttribute('aria-label')).toBe('Pas d’image à enregistrer\u202F: la vue 3D n’est pas affichée');
    const reason = await button.getAttribute('aria-describedby');
    expect(await page.locator(`#${reason!}`).textContent()).toMatch(/WebGL n’est pas disponible/);
    await page.emulateMedia({ media: 'print' });
    // the fields' values are written out for paper when the print media applies (a media query's change event)
    await expect.poll(async () => (await onPaper(page)).values).toEqual(['8', '30', '60']);
    const paper = await onPaper(page);
    expect(paper.still).toBeNull();
    expect(await page.locator('#viewport').isVisible()).toBe(false);
    expect(paper.stepText.length).toBeGreaterThan(20);
    expect(paper.matrices).toBe(paper.allMatrices);
    expect(paper.values).toEqual(['8', '30', '60']);
    expect(paper.clipped).toEqual([]);
    expect(hasImage(await pdf(page, 'camera-fr-no-webgl'))).toBe(false);
    expect(problems).toEqual([]);
    await close();
  });
});

describe('saving the view as a PNG (built site in headless Chromium)', () => {
  for (const o of [{ slug: 'camera', pageThread: false }, { slug: 'effd', pageThread: true }]) {
    it(`${o.slug}${o.pageThread ? ', on the page’s thread' : ''}: <slug>-<step>.png at the canvas’s size in device pixels (×2), a picture, not a blank`, async () => {
      const { page, problems, close } = await open(`/lessons/${o.slug}/?lang=en&step=2`, { width: 1100, height: 800, deviceScaleFactor: 2, pageThread: o.pageThread });
      await sceneReady(page);
      const button = imageButton(page);
      await expect.poll(() => button.isEnabled()).toBe(true);
      expect(await button.getAttribute('aria-label')).toBe('Save the view as an image (PNG)');
      const size = await backingSize(page);
      expect(size.width).toBe(2 * (await page.evaluate(() => document.getElementById('viewport')!.clientWidth)));
      const download = page.waitForEvent('download');
      await button.click();
      const file = await download;
      expect(file.suggestedFilename()).toBe(`${o.slug}-3.png`);
      const saved = resolve(outDir, file.suggestedFilename());
      await file.saveAs(saved);
      const bytes = readFileSync(saved);
      expect(pngSize(bytes)).toEqual(size);
      const stats = await pixelStats(page, bytes);
      expect(stats.colours).toBeGreaterThan(50);
      expect(stats.nonBackground).toBeGreaterThan(0.03);
      // the other language names it in its words
      await page.locator('#lang-switch').click();
      await page.waitForFunction(() => document.documentElement.lang === 'fr');
      expect(await button.getAttribute('aria-label')).toBe('Enregistrer la vue en image (PNG)');
      expect(problems).toEqual([]);
      await close();
    });
  }
});
