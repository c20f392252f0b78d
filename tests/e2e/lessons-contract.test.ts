// The browser contract of every lesson page (DESIGN.md "What every page exposes"), run on every
// lesson folder found (lessons/<slug>/lesson.ts; with LESSONS=a,b, the ones the site was built
// with), from the lesson's declaration alone: a new lesson is covered with no test file of its own.
// For each lesson, one page load per size, the language and presentation switched in the page by
// its own buttons (as a reader does), plus one load without WebGL:
// - it loads with no console error or warning and at most 200 KB of gzipped JavaScript (every
//   script of the page and its worker, each once, gzip level 9, read from the build), has every panel it declares (data-matrix) with no
//   NaN, axe-core finds nothing in English, presenting and French, at its last step its 3D view
//   is drawn, and its first slider moved changes the panels' data-values;
// - the URL the page then wrote, opened without WebGL, says so and restores every input and
//   panel, with the formulas typeset;
// - on a phone, axe-core finds nothing, and review screenshots are written at phone and projector
//   sizes, in both languages and presenting.
// It reuses the suite's browser and preview server (global-setup.ts).
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { axeViolations, closeBrowser, open, reviewSizes, screenshot, entryForm } from './support';
import { pixelStats } from './pixels';
import { drawn, fitted, mainCanvas, sceneReady, updated } from './lesson-contract';

afterAll(closeBrowser);

const lessonsDir = resolve(import.meta.dirname, '../../lessons');
/** The built site the preview serves (scripts/preview-server.mjs). */
const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(import.meta.dirname, '../../dist');
/** Text that no page writes: where it shows up, it came from the URL. */
const MARKER = 'zqxjv';
/** Gzipped JavaScript a lesson page may load, in KB (DESIGN.md's budget). */
const JS_BUDGET_KB = 200;
const only = process.env.LESSONS?.split(',').map((s) => s.trim()).filter(Boolean);
/** Every lesson folder (one with a lesson.ts), or those of LESSONS when the site was built with it. */
const slugs = readdirSync(lessonsDir, { withFileTypes: true })
  .filter((d) => d.isDirectory() && existsSync(resolve(lessonsDir, d.name, 'lesson.ts')))
  .map((d) => d.name)
  .filter((slug) => !only?.length || only.includes(slug))
  .sort();

/** What the contract reads of a lesson's declaration: the names of its panels, params and exercises. */
interface Declared {
  default: { slug: string; panels: readonly { name: string }[]; params: readonly { name: string }[]; exercises: readonly { id: string; kind: string }[] };
}
const declarations = import.meta.glob<Declared>('../../lessons/*/lesson.ts');
const declared = async (slug: string): Promise<Declared['default']> => {
  const load = declarations[`../../lessons/${slug}/lesson.ts`];
  if (!load) throw new Error(`lessons/${slug}/lesson.ts was not found by import.meta.glob`);
  return (await load()).default;
};

/** The page's state: every panel's data-values and every named input's value (a radio or a box: checked or not), a typed answer's boxes left out. */
async function pageState(page: Page): Promise<{ panels: Record<string, string>; inputs: Record<string, string> }> {
  await updated(page);
  return page.evaluate(() => {
    const panels: Record<string, string> = {};
    for (const t of document.querySelectorAll<HTMLElement>('[data-matrix]')) panels[t.dataset.matrix!] = t.dataset.values ?? '';
    const inputs: Record<string, string> = {};
    for (const e of document.querySelectorAll<HTMLInputElement | HTMLTextAreaElement | HTMLSelectElement>('input[name], textarea[name], select[name]')) {
      // a typed answer's boxes are no state of the URL's (and are built only once the exercises come near the screen)
      if (e.closest('form[data-exercise]')) continue;
      const checkable = e instanceof HTMLInputElement && (e.type === 'radio' || e.type === 'checkbox');
      inputs[checkable ? `${e.name}=${e.value}` : e.name] = checkable ? String(e.checked) : e.value;
    }
    return { panels, inputs };
  });
}

/**
 * A value of the slider other than its own, on its grid, halfway towards the middle of its range
 * (away from the ends, where a lesson often has a degenerate case, or bounds a value by another);
 * one step towards the middle when that is no move.
 */
function anotherValue(min: number, max: number, step: number, value: number): string {
  const decimals = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
  const snap = (x: number) => Math.min(max, Math.max(min, min + Math.round((x - min) / step) * step));
  const mid = (min + max) / 2;
  let next = snap(value + (mid === value ? (max - mid) / 2 : (mid - value) / 2));
  if (Math.abs(next - value) < step / 2) next = snap(value + (value > mid ? -step : step));
  return String(Number(next.toFixed(decimals)));
}

/** Switch the page's language with its own button (the other language's text loads on demand). */
async function switchLang(page: Page, lang: 'fr' | 'en'): Promise<void> {
  if ((await page.evaluate(() => document.documentElement.lang)) === lang) return;
  // a DOM click: on a phone the header's buttons may sit in a closed drawer
  await page.evaluate(() => document.getElementById('lang-switch')!.click());
  await page.waitForFunction((l) => document.documentElement.lang === l, lang);
  await updated(page);
  await fitted(page);
  await drawn(page);
}

/** Presenting on or off with the page's own button, once its layout has settled. */
async function setPresenting(page: Page, on: boolean): Promise<void> {
  if ((await page.getAttribute('#present-toggle', 'aria-pressed')) === String(on)) return;
  await page.evaluate(() => document.getElementById('present-toggle')!.click());
  await page.waitForFunction((o) => document.body.classList.contains('present') === o && !document.querySelector('main[data-present-fitting]'), on);
  await fitted(page);
  await drawn(page);
}

/** The three ways a reader sees a page, in the order the tests switch to them: English, presenting, French. */
const VIEWS = [
  { name: 'en', lang: 'en', present: false },
  { name: 'en-present', lang: 'en', present: true },
  { name: 'fr', lang: 'fr', present: false },
] as const;

async function showView(page: Page, view: (typeof VIEWS)[number]): Promise<void> {
  if (!view.present) await setPresenting(page, false);
  await switchLang(page, view.lang);
  if (view.present) await setPresenting(page, true);
}

for (const slug of slugs) {
  const path = `/lessons/${slug}/`;
  describe(`${slug}: the page contract`, () => {
    /** The URL the first test's page wrote after its slider moved, and the state it showed. */
    let moved: { search: string; state: Awaited<ReturnType<typeof pageState>>; slider: string } | null = null;

    it('loads with no console error or warning, at most 200 KB of gzipped JavaScript, shows its panels with no NaN, has no axe-core violation (English, presenting, French), draws its view, and a slider moves its panels', async () => {
      const { page, problems, scripts, close } = await open(`${path}?lang=en`);
      await sceneReady(page);
      // the JS budget (DESIGN.md): every script the page and its 3D view's worker loaded, each once, gzipped at level 9
      await page.waitForLoadState('networkidle');
      const js = [...scripts].map((s) => ({ s, gz: gzipSync(readFileSync(resolve(dist, s.slice(1))), { level: 9 }).length }));
      const total = js.reduce((sum, { gz }) => sum + gz, 0);
      expect(js.some(({ s }) => /scene-worker/.test(s)), 'the worker’s scripts are counted').toBe(true);
      expect(total / 1024, `gzipped JS (KB): ${js.map(({ s, gz }) => `${s} ${(gz / 1024).toFixed(1)}`).join(', ')}`).toBeLessThanOrEqual(JS_BUDGET_KB);
      const lesson = await declared(slug);
      expect(lesson.slug, 'the declared slug is the folder’s name').toBe(slug);
      // its Content-Security-Policy (src/kit/build/csp.ts); what it refuses is in `problems` (support.ts)
      expect(await page.locator('head > meta[http-equiv="Content-Security-Policy"]:first-child').count(), 'the policy first in the head').toBe(1);
      for (const { name } of lesson.panels) expect(await page.locator(`[data-matrix="${name}"]`).count(), `panel ${name}`).toBe(1);
      expect(await page.locator('.panels').textContent()).not.toMatch(/NaN|undefined|Infinity/);
      // each entry exercise as issue 21's contract says: its kind, quantity, givens and fields, once its module is here
      for (const { id } of lesson.exercises.filter((e) => e.kind === 'entry')) {
        const form = await entryForm(page, id);
        const [kind, quantity, given, names] = await form.evaluate((f: HTMLFormElement) => [
          f.dataset.answerKind, f.dataset.quantity, f.dataset.given, [...f.querySelectorAll('input')].map((i) => i.name),
        ] as const);
        expect(['number', 'vector', 'quaternion', 'matrix'], `${id}: data-answer-kind`).toContain(kind);
        expect(quantity, `${id}: data-quantity`).toMatch(/\S/);
        expect(Object.values(JSON.parse(given!) as Record<string, number>).every(Number.isFinite), `${id}: data-given`).toBe(true);
        const pattern = kind === 'matrix' ? /^e[1-4][1-4]$/ : /^e[1-4]$/;
        expect(names.length > 0 && names.every((n) => pattern.test(n)), `${id}: fields ${names.join(' ')}`).toBe(true);
      }
      for (const view of VIEWS) {
        await showView(page, view);
        expect(await axeViolations(page), view.name).toEqual([]);
      }
      await setPresenting(page, false);

      // at the last step (End), where a lesson's view draws all it has: the first may show only the frame it starts from
      await page.keyboard.press('End');
      await drawn(page);
      const stats = await pixelStats(page, await mainCanvas(page).screenshot());
      expect(stats.colours, 'distinct colours in the canvas').toBeGreaterThan(20);
      expect(stats.nonBackground, 'share of the canvas that is not background').toBeGreaterThan(0.05);

      const slider = page.locator('.controls input[type="range"]:visible').first();
      const [name, param, min, max, step, value] = await slider.evaluate((e: HTMLInputElement) => [
        e.name, e.closest('[data-param]')?.getAttribute('data-param') ?? e.name, e.min, e.max, e.step, e.value,
      ]);
      const before = await pageState(page);
      const urlBefore = await page.evaluate((p) => new URLSearchParams(location.search).get(p), param!);
      await slider.fill(anotherValue(Number(min), Number(max), Number(step), Number(value)));
      await drawn(page);
      const after = await pageState(page);
      expect(Object.keys(after.panels).filter((k) => after.panels[k] !== before.panels[k]), `panels changed by ${name}`).not.toEqual([]);
      // the URL is written once the page is quiet (src/kit/url-sync.ts)
      await page.waitForFunction(([p, b]) => new URLSearchParams(location.search).get(p!) !== b, [param, urlBefore] as const);
      moved = { search: await page.evaluate(() => location.search), state: await pageState(page), slider: name! };
      expect(problems).toEqual([]);
      await close();
    });

    it('the URL it writes restores every input and panel, and without WebGL it says so and still shows them', async () => {
      expect(moved, 'the first test wrote no URL').not.toBeNull();
      const { search, state, slider } = moved!;
      expect(search, `the URL after moving ${slider}`).toMatch(/lang=fr/);
      const { page, problems, close } = await open(`${path}${search}`, { noWebGL: true });
      await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL/);
      const restored = await pageState(page);
      expect(restored.inputs).toEqual(state.inputs);
      expect(restored.panels).toEqual(state.panels);
      expect(await page.locator('.katex').count(), 'formulas typeset').toBeGreaterThan(0);
      expect(problems).toEqual([]);
      await close();
    });

    it('a hostile URL never reaches the page as HTML: no value of its query is ever given to innerHTML or its kin', async () => {
      const lesson = await declared(slug);
      // every parameter (and the kit's keys) given markup around a marker; what the page shows of
      // them (its notices) must go in as text
      const hostile = (k: number) => `${MARKER}${k}<img src=x onerror="alert(1)">`;
      const query = [...lesson.params.map((p, k) => `${p.name}=${encodeURIComponent(hostile(k))}`), `step=${encodeURIComponent(hostile(90))}`, `present=${encodeURIComponent(hostile(91))}`, `embed=${encodeURIComponent(hostile(92))}`].join('&');
      const { page, problems, close } = await open(`${path}?lang=fr&${query}`, { noWebGL: true, watchHtml: MARKER });
      await expect.poll(() => page.locator('.viewport__message').textContent()).toMatch(/WebGL/);
      await updated(page);
      const reached = await page.evaluate(() => (window as unknown as { htmlWithMarker: string[] }).htmlWithMarker);
      expect(reached, 'HTML built from the URL').toEqual([]);
      expect(await page.locator('img[src="x"]').count(), 'an element made from the URL').toBe(0);
      // the page did read the query: it says what it refused, as text
      expect(await page.locator('body').textContent()).toContain(MARKER);
      expect(problems).toEqual([]);
      await close();
    });

    it('has no axe-core violation on a phone, and writes review screenshots at phone and projector sizes (English, presenting, French)', async () => {
      for (const size of reviewSizes) {
        const { page, problems, close } = await open(`${path}?lang=en`, size);
        await sceneReady(page);
        if (size.name === 'phone') {
          // a display formula wider than the column must be a focusable scroller, in the prose's
          // sections off screen too (scrollable-region-focusable)
          await fitted(page);
          expect(await axeViolations(page), `at ${size.width}×${size.height}`).toEqual([]);
        }
        for (const view of VIEWS) {
          await showView(page, view);
          await screenshot(page, `${slug}-${view.name}-${size.name}`);
        }
        expect(problems).toEqual([]);
        await close();
      }
    });
  });
}
