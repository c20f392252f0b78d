// Every lesson fits its screen (DESIGN.md "The lecture hall" and "Budgets"): presenting at
// 1920×1080, 1280×720 and 1024×768, at every step, stepped with PageDown and PageUp as a clicker
// does: the 3D view is at least 40 % of the screen, the step's text and its panels are all in
// sight without scrolling, no matrix, formula, panel, input, console or table scrolls sideways or
// is cut, no visible text is under 18 CSS px and no timing badge shows; the drawer's controls and
// editors fit it too. On a phone (390×844) no live matrix is cut. In both languages, over every
// lesson in the lessons folder, so new ones are covered.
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
  { name: '1024', width: 1024, height: 768, present: true },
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
    // a live matrix scrolls in its .panel__live box: the box is what must not overflow; presenting,
    // neither may a field (its text cut), a table, a console or any box of the side column or the drawer
    const boxes = present
      ? '[data-matrix], .panel__live, .panel__formula, .formula, .katex-display, .panel, .panels, .controls, .steps, .lesson__side > *, .drawer__body > *, input[type="text"], textarea, table, pre'
      : '[data-matrix], .panel__live';
    for (const e of document.querySelectorAll(boxes)) {
      if (shown(e) && e.scrollWidth > e.clientWidth + 1) out.push(`overflows: ${name(e)} ${e.scrollWidth} > ${e.clientWidth}`);
    }
    if (document.documentElement.scrollWidth > innerWidth) out.push(`page scrolls sideways: ${document.documentElement.scrollWidth} > ${innerWidth}`);
    if (present) {
      const small = new Map<string, number>();
      const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const e = n.parentElement;
        if (!n.textContent?.trim() || !e || !shown(e) || e.closest('.visually-hidden, .katex-mathml')) continue;
        // KaTeX's drawn formula is hidden from screen readers (its MathML speaks), not from the eye: its scripts count
        const unspoken = e.closest('[aria-hidden="true"]');
        if (unspoken && !unspoken.classList.contains('katex-html')) continue;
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
      // the step's text, whole, on the screen; the side column needs no scrolling
      const stepText = document.querySelector('[data-step-text]');
      const t = stepText?.getBoundingClientRect();
      if (!t || !shown(stepText!)) out.push('no step text shown');
      else if (t.top < -1 || t.bottom > innerHeight + 1) out.push(`step text off screen: ${Math.round(t.top)}–${Math.round(t.bottom)} of ${innerHeight}`);
      const side = document.querySelector('.lesson__side');
      if (side && side.scrollHeight > side.clientHeight + 1) out.push(`side column scrolls: ${side.scrollHeight} > ${side.clientHeight}`);
      // the view is the largest thing on the screen: at least 40 % of it
      const v = document.querySelector('[data-viewport="main"]')?.getBoundingClientRect() ?? document.getElementById('viewport')?.getBoundingClientRect();
      const share = v ? (Math.max(0, Math.min(v.right, innerWidth) - Math.max(v.left, 0)) * Math.max(0, Math.min(v.bottom, innerHeight) - Math.max(v.top, 0))) / (innerWidth * innerHeight) : 0;
      if (share < 0.4) out.push(`3D view is ${(share * 100).toFixed(1)} % of the screen`);
      const timing = document.querySelector('.viewport__timing');
      if (timing && shown(timing)) out.push('a timing badge shows');
      // a box squeezed under its smallest font, or scrolling sideways, beside the view or in the open drawer
      for (const e of document.querySelectorAll('.lesson__side [data-squeezed], .lesson__side .is-overflowing, .drawer:not([hidden]) .is-overflowing')) {
        if (shown(e)) out.push(`${'squeezed' in (e as HTMLElement).dataset ? 'squeezed' : 'scrolls sideways'}: ${name(e)}`);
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
    // presenting, the side column's width is searched one level a frame (src/kit/dom/present-fit.ts)
    for (let k = 0; k < 60 && document.querySelector('main[data-present-fitting]'); k++) await new Promise((done) => requestAnimationFrame(done));
  });

describe('every lesson fits its screen (built site in headless Chromium)', () => {
  for (const slug of slugs) {
    for (const size of sizes) {
      // one page load per lesson and size: French, then English through the page's own button;
      // presenting, every step in both languages (French forward with PageDown, English back with PageUp)
      it(`${slug} ${size.name}, French and English${size.present ? ', every step, and the drawer' : ''}`, async () => {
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
        // a clicker's keys, wherever the focus is (the last control used keeps it)
        const moveStep = async (key: 'PageDown' | 'PageUp') => {
          await page.keyboard.press(key);
          await updated(page);
        };
        const shownStep = () => page.evaluate(() => Number(document.querySelector('.steps__dot[aria-current="step"]')?.getAttribute('data-step')));
        // French: from the first step (the default) forward
        await check('fr step 1');
        await shoot('fr');
        if (size.present) {
          // the drawer: its controls and editors fit it, at 18 px or more
          await page.locator('#drawer-toggle').click();
          await check('fr drawer');
          await screenshot(page, `fit-${slug}-fr-${size.name}-drawer`);
          await page.locator('#drawer-close').click();
          // a control keeps the focus: the clicker's PageDown must still change the step
          await page.locator('#lesson-drawer').evaluate((d) => d.querySelector<HTMLElement>('input, select, button')?.focus());
        }
        for (let k = 2; k <= steps; k++) {
          await moveStep('PageDown');
          if ((await shownStep()) !== k - 1) problems.push(`fr PageDown did not reach step ${k}`);
          await check(`fr step ${k}`);
        }
        await page.locator('#lang-switch').click();
        await page.waitForFunction(() => document.documentElement.lang === 'en');
        // English: from the last step back
        for (let k = steps; k >= 1; k--) {
          if (k < steps) {
            await moveStep('PageUp');
            if ((await shownStep()) !== k - 1) problems.push(`en PageUp did not reach step ${k}`);
          }
          await check(`en step ${k}`);
        }
        await shoot('en');
        await close();
        expect(problems).toEqual([]);
      });
    }
  }
});
