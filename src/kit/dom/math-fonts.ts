/**
 * KaTeX's fonts, face by face: which CSS rules set each face (read once from the page's style
 * sheets), so that a page can ask early for the faces its formulas use, and a box fitted to its
 * width (scrollable.ts) is checked again only when a face it uses arrived after it was measured.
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
    list.push(rule.selectorText);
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

let pageSelectors: Map<string, string> | null = null;

/** The page's KaTeX faces and their selectors (read from its style sheets once they hold KaTeX's). */
function pageFaceSelectors(): Map<string, string> {
  if (pageSelectors) return pageSelectors;
  const rules: FontRule[] = [];
  for (const sheet of Array.from(document.styleSheets)) {
    let list: CSSRuleList;
    try {
      list = sheet.cssRules;
    } catch {
      continue; // another origin's sheet: not KaTeX's
    }
    for (const rule of Array.from(list)) if (rule instanceof CSSStyleRule) rules.push(rule);
  }
  const found = mathFaceSelectors(rules);
  if (found.size) pageSelectors = found; // KaTeX's sheet not yet there: read again next time
  return found;
}

/** The key of a FontFace of the page. */
export const keyOf = (face: FontFace): string => faceKey(face.family, face.weight, face.style);

/** Whether `el` (or something in it) may have text in the face `key`. */
export function usesFace(el: Element, key: string): boolean {
  const selector = faceSelector(key, pageFaceSelectors());
  return selector === null || el.matches(selector) || el.querySelector(selector) !== null;
}

/**
 * Ask for the KaTeX faces that the formulas under `root` use and that are not loaded yet, now,
 * rather than when the browser first lays them out (for content off screen, seconds later). The
 * faces are fetched whether shown or not (no "preloaded but unused" warning, as with a preload link).
 */
export function loadMathFontsUsedIn(root: ParentNode): void {
  if (typeof document === 'undefined' || !document.fonts?.load) return;
  const selectors = pageFaceSelectors();
  const asked = new Set<string>();
  for (const face of document.fonts) if (face.status !== 'unloaded') asked.add(keyOf(face));
  for (const [key, selector] of selectors) {
    if (asked.has(key) || root.querySelector(selector) === null) continue;
    const [family, weight, style] = key.split(' ');
    document.fonts.load(`${style} ${weight} 16px "${family}"`).catch(() => {}); // a face that fails keeps its fallback
  }
}
