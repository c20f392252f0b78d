// KaTeX's faces on a lesson page (src/kit/dom/math-fonts.ts): the faces its formulas use are asked
// for as soon as the formulas are on the page, before the browser lays them out (the prose, off
// screen, is laid out only when scrolled to); and the keys the kit gives the browser's FontFaces
// are those it gives KaTeX's rules (its table of them is the page's), so a face that arrives late is
// matched to the boxes using it.
import { afterAll, describe, expect, it } from 'vitest';
import { faceKey, KATEX_FACE_SELECTORS, mathFaceSelectors } from '../../src/kit/dom/math-fonts';
import { closeBrowser, getBrowser, url } from './support';

afterAll(closeBrowser);

describe('maths fonts on a lesson page', () => {
  it('quaternion-matrix on a phone: the prose’s big delimiters (KaTeX_Size3) are asked for when the prose is written, before it is laid out', async () => {
    const context = await (await getBrowser()).newContext({ viewport: { width: 390, height: 844 } });
    await context.addInitScript(() => {
      // the faces' states in the very task that writes the prose and marks the page laid out
      new MutationObserver((records, observer) => {
        if (!records.some((r) => (r.target as HTMLElement).dataset.laidOut === 'true')) return;
        observer.disconnect();
        const faces = [...document.fonts].map((f) => `${f.family.replace(/"/g, '')} ${f.status}`);
        const proseTop = document.querySelector('.prose')?.getBoundingClientRect().top ?? 0;
        (window as unknown as { atLaidOut: unknown }).atLaidOut = { faces, proseBelow: proseTop > innerHeight };
      }).observe(document, { attributes: true, attributeFilter: ['data-laid-out'], subtree: true });
    });
    const page = await context.newPage();
    await page.goto(url('/lessons/quaternion-matrix/?lang=en'), { waitUntil: 'load' });
    await page.waitForFunction(() => 'atLaidOut' in window, null, { timeout: 30_000 });
    const { faces, proseBelow } = await page.evaluate(() => (window as unknown as { atLaidOut: { faces: string[]; proseBelow: boolean } }).atLaidOut);
    expect(proseBelow).toBe(true); // off screen: no layout would have fetched its faces yet
    expect(await page.locator('.prose .delimsizing.size3').count()).toBeGreaterThan(0);
    expect(faces).toContainEqual(expect.stringMatching(/^KaTeX_Size3 (loading|loaded)$/));
    expect(faces).toContainEqual('KaTeX_Fraktur unloaded'); // a face no formula uses is not fetched
    await context.close();
  });

  it('the keys of the page’s FontFaces and of its KaTeX rules agree', async () => {
    const context = await (await getBrowser()).newContext();
    const page = await context.newPage();
    await page.goto(url('/lessons/homogeneous/?lang=en'), { waitUntil: 'load' });
    const seen = await page.evaluate(() => {
      const rules: { selectorText: string; style: { fontFamily: string; fontWeight: string; fontStyle: string } }[] = [];
      for (const sheet of Array.from(document.styleSheets))
        for (const r of Array.from(sheet.cssRules))
          if (r instanceof CSSStyleRule) rules.push({ selectorText: r.selectorText, style: { fontFamily: r.style.fontFamily, fontWeight: r.style.fontWeight, fontStyle: r.style.fontStyle } });
      return { rules, faces: [...document.fonts].map((f) => ({ family: f.family, weight: f.weight, style: f.style })) };
    });
    const faces = new Set(seen.faces.filter((f) => f.family.includes('KaTeX_')).map((f) => faceKey(f.family, f.weight, f.style)));
    expect(faces.size).toBe(20);
    const selectors = mathFaceSelectors(seen.rules);
    expect(selectors.get('KaTeX_Size3 400 normal')).toBe('.katex .delimsizing.size3');
    expect(selectors.get('KaTeX_Main 400 normal')!.split(', ')).toContain('.katex'); // from the `font` shorthand
    for (const key of selectors.keys()) expect(faces, key).toContain(key);
    // the table the kit uses, as the browser reads the sheet (the minified one: its rules in another order)
    const sorted = (m: ReadonlyMap<string, string>) => new Map([...m].map(([k, v]) => [k, v.split(', ').sort().join(', ')]));
    expect(sorted(selectors)).toEqual(sorted(KATEX_FACE_SELECTORS));
    await context.close();
  });
});
