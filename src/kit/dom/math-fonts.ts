/**
 * KaTeX's fonts, face by face: which CSS rules set each face (KATEX_FACE_SELECTORS), so that a
 * page can ask early for the faces its formulas use, and a box fitted to its width (scrollable.ts)
 * is checked again only when a face it uses arrived after it was measured.
 *
 * Why: a KaTeX face is fetched only when the browser first lays out text in it. A face used in the
 * prose (off screen, laid out late) or in a big delimiter arrived seconds after the page's first
 * layout, and each arrival made every fitted box of the page be fitted again: on a phone, a long
 * task per face (quaternion-matrix: 110–200 ms each at a 4× slower CPU).
 *
 * The trap: the rule `.katex { font-family: KaTeX_Main }` matches every formula, and bold or italic
 * text can take KaTeX_Main's other faces through rules that set only a weight: a KaTeX_Main face is
 * counted as used by every formula, and so is a KaTeX face no rule names.
 */

/** What a CSS style rule says of fonts: the part of CSSStyleRule this module reads. */
export interface FontRule {
  readonly selectorText: string;
  readonly style: { readonly fontFamily: string; readonly fontWeight: string; readonly fontStyle: string };
}

/** A face's key: family, weight (400 or 700) and style (normal or italic), e.g. `KaTeX_Math 400 italic`. */
export function faceKey(family: string, weight: string, style: string): string {
  const name = family.split(',')[0]!.trim().replace(/^["']|["']$/g, '');
  const w = weight === 'bold' || weight === 'bolder' || Number(weight) >= 600 ? '700' : '400';
  const s = style === 'italic' || style.startsWith('oblique') ? 'italic' : 'normal';
  return `${name} ${w} ${s}`;
}

/**
 * The selectors that put text in each KaTeX face, from style rules: a rule whose first font family
 * is a KaTeX one gives its face (a weight or style it leaves unset counts as 400, normal), its
 * selectors joined with commas. Other rules are left out.
 */
export function mathFaceSelectors(rules: Iterable<FontRule>): Map<string, string> {
  const byFace = new Map<string, string[]>();
  for (const rule of rules) {
    const family = rule.style.fontFamily;
    if (!/^\s*["']?KaTeX_/.test(family)) continue;
    const key = faceKey(family, rule.style.fontWeight, rule.style.fontStyle);
    const list = byFace.get(key) ?? [];
    for (const selector of rule.selectorText.split(/\s*,\s*/)) if (!list.includes(selector)) list.push(selector);
    byFace.set(key, list);
  }
  return new Map([...byFace].map(([key, list]) => [key, list.join(', ')]));
}

/**
 * Where text in the face `key` may be: the selector of the rules that set it; for a KaTeX_Main
 * face, or a KaTeX face no rule names, any formula (`.katex`, see the header); null for a face
 * that is not KaTeX's (the kit knows nothing of it: anywhere).
 */
export function faceSelector(key: string, selectors: ReadonlyMap<string, string>): string | null {
  if (!key.startsWith('KaTeX_')) return null;
  if (key.startsWith('KaTeX_Main ')) return '.katex';
  return selectors.get(key) ?? '.katex';
}

/**
 * KaTeX 0.19.1's faces and where its style sheet puts them: `mathFaceSelectors` of
 * katex-swap.css, written out (reading the page's sheets cost 20–40 ms on a slow phone at each
 * load). A unit test holds it equal to the sheet, and a browser test to the page's rules: when
 * KaTeX changes, the test prints the new table.
 */
export const KATEX_FACE_SELECTORS: ReadonlyMap<string, string> = new Map([
  ['KaTeX_Main 400 normal', '.katex, .katex .textrm, .katex .mainrm'],
  ['KaTeX_SansSerif 400 normal', '.katex .textsf, .katex .mathsf'],
  ['KaTeX_Typewriter 400 normal', '.katex .texttt, .katex .mathtt'],
  ['KaTeX_Math 400 italic', '.katex .mathnormal'],
  ['KaTeX_Main 400 italic', '.katex .mathit'],
  ['KaTeX_Main 700 normal', '.katex .mathbf'],
  ['KaTeX_Math 700 italic', '.katex .boldsymbol'],
  ['KaTeX_AMS 400 normal', '.katex .amsrm, .katex .mathbb, .katex .textbb'],
  ['KaTeX_Caligraphic 400 normal', '.katex .mathcal'],
  ['KaTeX_Fraktur 400 normal', '.katex .mathfrak, .katex .textfrak'],
  ['KaTeX_Fraktur 700 normal', '.katex .mathboldfrak, .katex .textboldfrak'],
  ['KaTeX_Script 400 normal', '.katex .mathscr, .katex .textscr'],
  ['KaTeX_SansSerif 700 normal', '.katex .mathboldsf, .katex .textboldsf'],
  ['KaTeX_SansSerif 400 italic', '.katex .mathsfit, .katex .mathitsf, .katex .textitsf'],
  ['KaTeX_Size1 400 normal', '.katex .delimsizing.size1, .katex .delimsizing.mult .delim-size1 > span, .katex .op-symbol.small-op'],
  ['KaTeX_Size2 400 normal', '.katex .delimsizing.size2, .katex .op-symbol.large-op'],
  ['KaTeX_Size3 400 normal', '.katex .delimsizing.size3'],
  ['KaTeX_Size4 400 normal', '.katex .delimsizing.size4, .katex .delimsizing.mult .delim-size4 > span'],
]);

/**
 * Whether an element under `root` matches `selector` (a list of selectors ending in a class, as
 * KaTeX's are): the elements of that class, found by the browser's class lookup, are matched, about
 * 7× quicker than `querySelector`, which matches each selector against every element of the page.
 */
function anyMatch(root: Element | Document, selector: string): boolean {
  for (const part of selector.split(', ')) {
    const last = /\.([\w-]+)[.\w-]*$/.exec(part)?.[1];
    if (last === undefined) {
      if (root.querySelector(part)) return true;
      continue;
    }
    const found = root.getElementsByClassName(last); // live and lazy: item(i) looks no further than i
    for (let i = 0, el = found.item(0); el; el = found.item(++i)) if (el.matches(part)) return true;
  }
  return false;
}

/** The key of a FontFace of the page. */
export const keyOf = (face: FontFace): string => faceKey(face.family, face.weight, face.style);

/** Whether `el` (or something in it) may have text in the face `key`. */
export function usesFace(el: Element, key: string): boolean {
  const selector = faceSelector(key, KATEX_FACE_SELECTORS);
  return selector === null || el.matches(selector) || anyMatch(el, selector);
}

/**
 * Ask for the KaTeX faces that the formulas under `root` use and that are not loaded yet, now,
 * rather than when the browser first lays them out (for content off screen, seconds later). The
 * faces are fetched whether shown or not (no "preloaded but unused" warning, as with a preload link).
 */
export function loadMathFontsUsedIn(root: Element | Document): void {
  if (typeof document === 'undefined' || !document.fonts?.load) return;
  const asked = new Set<string>();
  for (const face of document.fonts) if (face.status !== 'unloaded') asked.add(keyOf(face));
  for (const [key, selector] of KATEX_FACE_SELECTORS) {
    if (asked.has(key) || !anyMatch(root, selector)) continue;
    const [family, weight, style] = key.split(' ');
    document.fonts.load(`${style} ${weight} 16px "${family}"`).catch(() => {}); // a face that fails keeps its fallback
  }
}
