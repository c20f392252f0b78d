// KaTeX's faces and the rules that set them (src/kit/dom/math-fonts.ts), read from the style sheet
// the site ships (katex-swap.css), parsed here on its own: its @font-face blocks and its rules.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { faceKey, faceSelector, KATEX_FACE_SELECTORS, mathFaceSelectors, type FontRule } from '../../../src/kit/dom/math-fonts';

const css = readFileSync(createRequire(import.meta.url).resolve('katex/dist/katex-swap.css'), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '');

/** The top-level blocks of the sheet, `@media` ones left out: [prelude, declarations]. */
function blocks(text: string): [string, Record<string, string>][] {
  const out: [string, Record<string, string>][] = [];
  let depth = 0, start = 0, prelude = '';
  for (let i = 0; i < text.length; i++) {
    if (text[i] === '{') {
      if (depth === 0) {
        prelude = text.slice(start, i).trim();
        start = i + 1;
      }
      depth++;
    } else if (text[i] === '}') {
      depth--;
      if (depth === 0) {
        if (!prelude.startsWith('@media')) {
          const decls: Record<string, string> = {};
          for (const d of text.slice(start, i).split(';')) {
            const colon = d.indexOf(':');
            if (colon > 0) decls[d.slice(0, colon).trim()] = d.slice(colon + 1).trim();
          }
          out.push([prelude, decls]);
        }
        start = i + 1;
      }
    }
  }
  return out;
}

const all = blocks(css);
const fontFaces = all.filter(([p]) => p === '@font-face').map(([, d]) => d);
/** The family list of a `font` shorthand (`normal 1.21em KaTeX_Main, serif`): what follows the size. */
const familyOf = (font: string | undefined) => font?.replace(/^.*?[\d.]+(em|rem|px|%)(\/\S+)?\s+/, '') ?? '';
const rules: FontRule[] = all
  .filter(([p]) => !p.startsWith('@'))
  .map(([prelude, d]) => ({ selectorText: prelude.replace(/\s+/g, ' '), style: { fontFamily: d['font-family'] ?? familyOf(d['font']), fontWeight: d['font-weight'] ?? '', fontStyle: d['font-style'] ?? '' } }));

describe('faceKey', () => {
  it('names a face by its first family, unquoted, its weight as 400 or 700 and its style as normal or italic', () => {
    expect(faceKey('"KaTeX_Main", serif', 'bold', 'normal')).toBe('KaTeX_Main 700 normal');
    expect(faceKey("'KaTeX_Math'", 'normal', 'italic')).toBe('KaTeX_Math 400 italic');
    expect(faceKey('KaTeX_Size3', '', '')).toBe('KaTeX_Size3 400 normal');
    expect(faceKey('KaTeX_Main', '700', 'oblique 10deg')).toBe('KaTeX_Main 700 italic');
    expect(faceKey('KaTeX_Main', '500', 'normal')).toBe('KaTeX_Main 400 normal');
  });

  it('any numeric weight: 600 and over is bold, under it regular (property)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 1000 }), fc.constantFrom('normal', 'italic', ''), (w, s) => {
        const [, weight, style] = faceKey('KaTeX_Main', String(w), s).split(' ');
        expect(weight).toBe(w >= 600 ? '700' : '400');
        expect(style).toBe(s === 'italic' ? 'italic' : 'normal');
      }),
    );
  });
});

describe("mathFaceSelectors on KaTeX's sheet", () => {
  const selectors = mathFaceSelectors(rules);
  const declared = new Set(fontFaces.map((d) => faceKey(d['font-family']!, d['font-weight'] ?? '', d['font-style'] ?? '')));

  it('the sheet was read: its 20 faces and rules that set them', () => {
    expect(fontFaces).toHaveLength(20);
    expect(selectors.size).toBeGreaterThan(10);
  });

  it('KATEX_FACE_SELECTORS is the sheet’s, written out (when KaTeX changes, copy the expected table)', () => {
    expect(KATEX_FACE_SELECTORS).toEqual(selectors); // in the order of katex-swap.css
  });

  it('every face a rule sets is a face the sheet declares (the keys of rules and of @font-face agree)', () => {
    for (const key of selectors.keys()) expect(declared, key).toContain(key);
  });

  it('gives the rules behind the faces the lessons use late: big delimiters, sans serif, bold symbols', () => {
    expect(selectors.get('KaTeX_Size3 400 normal')).toBe('.katex .delimsizing.size3');
    expect(selectors.get('KaTeX_Size1 400 normal')!.split(', ')).toContain('.katex .delimsizing.size1');
    expect(selectors.get('KaTeX_SansSerif 400 normal')).toBe('.katex .textsf, .katex .mathsf'); // two rules name .textsf: once here
    expect(selectors.get('KaTeX_Math 700 italic')!.split(', ')).toContain('.katex .boldsymbol');
    expect(selectors.get('KaTeX_Main 400 normal')!.split(', ')).toContain('.katex');
  });

  it('leaves out rules whose font is not KaTeX’s', () => {
    const extra = mathFaceSelectors([...rules, { selectorText: '.prose', style: { fontFamily: 'system-ui, serif', fontWeight: 'bold', fontStyle: '' } }]);
    expect([...extra.values()].join(', ')).not.toContain('.prose');
    expect(mathFaceSelectors([{ selectorText: 'p', style: { fontFamily: '', fontWeight: '', fontStyle: '' } }]).size).toBe(0);
  });

  it('puts KaTeX_Main faces, and KaTeX faces no rule names, in any formula; the others where their rules say; a face not KaTeX’s anywhere', () => {
    expect(faceSelector('KaTeX_Main 700 normal', selectors)).toBe('.katex'); // .textbf sets only a weight
    expect(faceSelector('KaTeX_Main 400 italic', selectors)).toBe('.katex');
    expect(faceSelector('KaTeX_Unknown 400 normal', selectors)).toBe('.katex');
    expect(faceSelector('KaTeX_Size3 400 normal', selectors)).toBe('.katex .delimsizing.size3');
    expect(faceSelector('KaTeX_SansSerif 400 normal', selectors)).toBe(selectors.get('KaTeX_SansSerif 400 normal'));
    expect(faceSelector('Inter 400 normal', selectors)).toBeNull();
  });
});
