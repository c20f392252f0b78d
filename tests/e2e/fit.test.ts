// Every lesson fits its screen (issue 10, DESIGN.md "Budgets"): on a projector (1920×1080 and
// 1280×720, presentation mode) no matrix, formula or panel scrolls sideways or is cut, at every
// step the current step's panels come first and are all in sight, and no visible text is under
// 18 CSS px; on a phone (390×844) no live matrix is cut. In both languages, over every lesson in the lessons folder, so new ones are covered.
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open, screenshot } from './support';
import { sceneReady, updated } from './lesson-contract';

afterAll(closeBrowser);

const lessonsDir = resolve(process.cwd(), 'lessons');
const slugs = readdirSync(lessonsDir).filter((d) => existsSync(resolve(lessonsDir, d, 'lesson.ts'))).sort();

const sizes = [
  { name: '1920', width: 1920, height: 1080, present: true },
  { name: '1280', width: 1280, height: 720, present: true },
  { name: 'phone', width: 390, height: 844, present: false },
] as const;

/** What breaks the fit rules on the page, one line each (empty when it fits). */
async function fitProblems(page: Page, present: boolean): Promise<string[]> {
  return page.evaluate((present) => {
    const out: string[] = [];
    const shown = (e: Element) => {
      const st = getComputedStyle(e);
      if (st.display === 'none' || st.visibility === 'hidden') return false;
      const b = e.getBoundingClientRect();
      return b.width > 0 && b.height > 0;
    };
    const name = (e: Element) => `${e.tagName.toLowerCase()}.${[...e.classList].join('.')}${e.closest('[data-panel]') ? ` in ${(e.closest('[data-panel]') as HTMLElement).dataset.panel}` : ''}`;
    // a live matrix scrolls in its .panel__live box: the box is what must not overflow
    const boxes = present ? '[data-matrix], .panel__live, .panel__formula, .formula, .katex-display, .panel, .panels, .controls' : '[data-matrix], .panel__live';
    for (const e of document.querySelectorAll(boxes)) {
      if (shown(e) && e.scrollWidth > e.clientWidth + 1) out.push(`overflows: ${name(e)} ${e.scrollWidth} > ${e.clientWidth}`);
    }
    if (document.documentElement.scrollWidth > innerWidth) out.push(`page scrolls sideways: ${document.documentElement.scrollWidth} > ${innerWidth}`);
    if (present) {
      const small = new Map<string, number>();
      const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const e = n.parentElement;
        if (!n.textContent?.trim() || !e || !shown(e) || e.closest('[aria-hidden="true"], .visually-hidden, .katex-mathml')) continue;
        // an SVG's text is drawn at its font size times the SVG's scale
        const svgScale = e instanceof SVGGraphicsElement ? Math.abs(e.getScreenCTM()?.a ?? 1) : 1;
        const size = parseFloat(getComputedStyle(e).fontSize) * svgScale;
        if (size < 17.9) {
          const key = `${name(e)} ${size.toFixed(1)}px`;
          small.set(key, (small.get(key) ?? 0) + 1);
        }
      }
      for (const [k, c] of small) out.push(`text under 18 px: ${k} ×${c}`);
      // the current step's panels come first, all of them in sight without scrolling
      const panels = [...document.querySelectorAll<HTMLElement>('.panels .panel')].filter(shown).sort((a, b) => a.getBoundingClientRect().top - b.getBoundingClientRect().top || a.getBoundingClientRect().left - b.getBoundingClientRect().left);
      const current = panels.filter((p) => p.classList.contains('is-current'));
      if (current.length && !panels[0]!.classList.contains('is-current')) out.push(`the first panel is not the current step's: ${panels[0]!.dataset.panel}`);
      for (const p of current) {
        const b = p.getBoundingClientRect();
        if (b.bottom > innerHeight + 1 || b.right > innerWidth + 1) out.push(`current panel below the fold: ${p.dataset.panel} bottom ${Math.round(b.bottom)} > ${innerHeight}`);
      }
    }
    return out;
  }, present);
}

// the page's web fonts have loaded (a late KaTeX font widens formulas, and the kit fits them again), then two frames
const settled = (page: Page) =>
  page.evaluate(async () => {
    await document.fonts.ready;
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  });

describe('every lesson fits its screen (built site in headless Chromium)', () => {
  for (const slug of slugs) {
    for (const size of sizes) {
      // one page load per lesson and size: French, then English through the page's own button;
      // presenting, every step in both languages (French walks back from the last step, English forward)
      it(`${slug} ${size.name}, French and English${size.present ? ', every step' : ''}`, async () => {
        const { page, close } = await open(`/lessons/${slug}/?lang=fr${size.present ? '&present=1' : ''}`, { width: size.width, height: size.height });
        const problems: string[] = [];
        const steps = size.present ? await page.locator('.steps__dot').count() : 1;
        const check = async (where: string) => {
          // fonts and the fitted boxes settle in the frames after the layout
          await settled(page);
          problems.push(...(await fitProblems(page, size.present)).map((p) => `${where}: ${p}`));
        };
        // the screenshot shows the 3D view drawn (its scene is a lazily loaded chunk)
        const shoot = async (lang: string) => {
          await sceneReady(page);
          // on a phone the matrices are below the view: show the first one in the screenshot
          if (!size.present) await page.evaluate(() => document.querySelector('.panel--matrix')?.scrollIntoView({ block: 'center' }));
          await screenshot(page, `fit-${slug}-${lang}-${size.name}`);
          if (!size.present) await page.evaluate(() => window.scrollTo(0, 0));
        };
        const moveStep = async (key: 'ArrowLeft' | 'ArrowRight') => {
          await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
          await page.keyboard.press(key);
          await updated(page);
        };
        // French: the last step (the default) first, then each one before it
        await check(`fr step ${steps}`);
        await shoot('fr');
        for (let k = steps - 1; k >= 1; k--) {
          await moveStep('ArrowLeft');
          await check(`fr step ${k}`);
        }
        await page.locator('#lang-switch').click();
        await page.waitForFunction(() => document.documentElement.lang === 'en');
        // English: from the first step forward, back to the default
        for (let k = 1; k <= steps; k++) {
          if (k > 1) await moveStep('ArrowRight');
          await check(`en step ${k}`);
        }
        await shoot('en');
        await close();
        expect(problems).toEqual([]);
      });
    }
  }
});
