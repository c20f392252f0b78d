// French as printed, in what a page shows once it runs (issue 18): the build's typography pass
// (src/kit/typography.ts) fixes the lessons' Markdown, but the kit, the lessons and the 3D view's
// captions also write text at run time (live vectors, counters, labels). On every lesson page
// (found from the lessons folder, so new ones are covered), at every step, and on the home and
// course pages and the instructors' guide, in French: every text node a reader sees or hears (hidden words for screen readers
// included) and every aria-label must have a no-break space (U+202F or U+00A0) before ; : ! ? and
// inside « », and a decimal comma, never a point, between digits. What is code or data keeps its
// own marks: `code`, `pre`, input values, data-values, URLs and KaTeX's MathML are not checked.
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { closeBrowser, open } from './support';
import { updated } from './lesson-contract';

afterAll(closeBrowser);

const lessonsDir = resolve(process.cwd(), 'lessons');
const slugs = readdirSync(lessonsDir).filter((d) => existsSync(resolve(lessonsDir, d, 'lesson.ts'))).sort();

/**
 * What the page in French shows that breaks the rules above, one line a fault ("where: fault
 * «context»"), without repeats.
 */
async function frenchFaults(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out = new Set<string>();
    const NBSP = /[\u00A0\u202F]/;
    // a box a reader neither sees nor hears: display: none or visibility: hidden (the visually
    // hidden words for screen readers are clipped, not hidden, and are checked)
    const hidden = (e: Element) => {
      for (let a: Element | null = e; a; a = a.parentElement) {
        const st = getComputedStyle(a);
        if (st.display === 'none') return true;
      }
      return getComputedStyle(e).visibility === 'hidden';
    };
    // code or data, or another language's text inside the page
    const exempt = (e: Element) => !!e.closest('code, pre, script, style, textarea, .katex-mathml') || (e.closest('[lang]')?.getAttribute('lang') ?? 'fr') !== 'fr';
    const describe = (e: Element) => {
      const named = e.closest('[data-panel], [data-step-text], [data-matrix], [id], [class]');
      if (!named) return e.tagName.toLowerCase();
      const h = named as HTMLElement;
      if (h.dataset.panel) return `panel ${h.dataset.panel}`;
      if (h.dataset.matrix) return `matrix ${h.dataset.matrix}`;
      if (h.hasAttribute('data-step-text')) return 'step text';
      return h.id ? `#${h.id}` : `${h.tagName.toLowerCase()}.${[...h.classList].join('.')}`;
    };
    // a URL or a host name written as text (the course's addresses) is data
    const isAddress = (s: string) => /^(https?:\/\/|www\.)|^[a-z0-9.-]+\.[a-z]{2,}(\/\S*)?$/i.test(s.trim());

    /** The faults of one run of text; `before` is the character just before it on the line. */
    const check = (text: string, before: string, where: string) => {
      const s = before + text;
      const at = (i: number) => JSON.stringify(s.slice(Math.max(0, i - 14), i + 14));
      for (const m of s.matchAll(/[ \u2009]([;:!?»])/g)) out.add(`${where}: a plain space before ${m[1]} ${at(m.index)}`);
      // glued to a word: « mot; », « Pourquoi? », « valeur: » (not 12:30, http://, ?!, (;)
      for (const m of s.matchAll(/[^\s\u00A0\u202F\u2009([{«;:!?'"’]([;!?»])/g)) out.add(`${where}: no space before ${m[1]} ${at(m.index)}`);
      for (const m of s.matchAll(/[^\s\u00A0\u202F\u2009([{«;:!?'"’]:(?=\s|$)/g)) out.add(`${where}: no space before : ${at(m.index)}`);
      for (const m of s.matchAll(/«(.|$)/g)) if (!NBSP.test(m[1]!)) out.add(`${where}: no no-break space after « ${at(m.index)}`);
      for (const m of s.matchAll(/\d\.\d/g)) out.add(`${where}: a decimal point ${at(m.index)}`);
    };

    // text nodes in order, each with the last character of the text before it in the same block
    // (so « <b>Vrai</b> : » and « (6<span>;</span> » are read as one line); a KaTeX formula counts
    // as one word: its glyphs are spaced by the layout, not by characters, so only its numbers
    // are checked (a French formula writes 0{,}5)
    const blockOf = (e: Element): Element => {
      for (let a: Element | null = e; a; a = a.parentElement) {
        const d = getComputedStyle(a).display;
        if (!d.startsWith('inline') && d !== 'contents') return a;
      }
      return document.body;
    };
    let lastBlock: Element | null = null;
    let last = '';
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const e = n.parentElement!;
      const text = n.textContent ?? '';
      if (!text || hidden(e) || exempt(e)) continue;
      const block = blockOf(e);
      if (block !== lastBlock) last = '';
      lastBlock = block;
      const katex = e.closest('.katex');
      if (katex) {
        for (const m of text.matchAll(/\d\.\d/g)) out.add(`${describe(katex)}: a decimal point in a formula ${JSON.stringify(text.slice(Math.max(0, m.index - 8), m.index + 8))}`);
        last = 'x';
        continue;
      }
      if (e.closest('a') && isAddress(text)) {
        last = text.slice(-1);
        continue;
      }
      check(text, last, describe(e));
      last = text.slice(-1);
    }
    for (const e of document.querySelectorAll('[aria-label]')) {
      if (hidden(e) || exempt(e)) continue;
      check(e.getAttribute('aria-label')!, '', `aria-label of ${describe(e)}`);
    }
    return [...out];
  });
}

/**
 * Wait until the 3D view has drawn the revision the panels show (its captions come with it); not
 * until it stays there: an animated part (the annex's sphere) moves on by itself.
 */
const viewShows = (page: Page) =>
  page.waitForFunction(() => Number(document.getElementById('viewport')?.dataset.rev ?? -1) >= Number(document.body.dataset.rev), undefined, { timeout: 60_000, polling: 'raf' });

describe('French typography in what the pages write (built site in headless Chromium)', () => {
  it('the faults are found: a plain space, none, a decimal point (the checker on a page written for it)', async () => {
    const { page, close } = await open('/?lang=fr');
    await page.evaluate(() => {
      const main = document.querySelector('[data-lang-block="fr"] main')!;
      main.insertAdjacentHTML(
        'beforeend',
        '<p id="t1">Vrai : non</p><p id="t2">mot; suite</p><p id="t3">« citation\u202f»</p><p id="t4">vaut 0.5 ici</p>' +
          '<p id="t5"><b>Vrai</b>: oui</p><button id="t6" aria-label="Pourquoi ?">?</button>' +
          '<p id="ok">Bien\u202f: 0,5\u202f; «\u00A0x\u00A0» à 12:30 <code>0.5;</code> <span style="display:none">a : b</span></p>',
      );
    });
    const faults = await frenchFaults(page);
    await close();
    for (const id of ['t1', 't2', 't3', 't4', 't5', 't6']) expect(faults.some((f) => f.includes(`#${id}`)), id).toBe(true);
    expect(faults.filter((f) => f.includes('#ok'))).toEqual([]);
  });

  it('the home and course pages, and the instructors’ guide', async () => {
    const problems: string[] = [];
    for (const path of ['/?lang=fr', '/course/?lang=fr', '/guide/?lang=fr']) {
      const { page, close } = await open(path);
      problems.push(...(await frenchFaults(page)).map((f) => `${path}: ${f}`));
      await close();
    }
    expect(problems).toEqual([]);
  });

  for (const slug of slugs) {
    it(`${slug}, every step`, async () => {
      const { page, close } = await open(`/lessons/${slug}/?lang=fr`);
      // the captions over the 3D view come from its scene
      await page.locator('#viewport[data-scene="ready"]').waitFor({ timeout: 30_000 });
      await viewShows(page);
      const found = new Set<string>();
      const steps = await page.locator('.steps__dot').count();
      // every step, by its button (whatever step the page opens on)
      for (let k = 0; k < Math.max(steps, 1); k++) {
        if (steps) {
          await page.locator(`[data-step="${k}"]`).click();
          await page.waitForFunction((k) => document.querySelector(`[data-step="${k}"]`)?.getAttribute('aria-current') === 'step', k);
          await updated(page);
          await viewShows(page);
        }
        for (const f of await frenchFaults(page)) found.add(f);
      }
      await close();
      expect([...found]).toEqual([]);
    });
  }
});
