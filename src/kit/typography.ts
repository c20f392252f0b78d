/**
 * French typography, so authors type plain text: a narrow no-break space (U+202F) before
 * ; : ! ? and inside « », and the curly apostrophe ’ for the ASCII '. Applied to the lessons'
 * French text at build time (build/markdown.ts, text tokens only: never inside math, code or a
 * link's address) and to the French strings of i18n.ts and catalogue.ts.
 * Pure; no DOM.
 *
 * Left alone: a colon with no space on either side (12:30, http://, a:b), a mark right after an
 * opening bracket or another mark (?!), and a text that already has the right spaces.
 */

/** The narrow no-break space French puts before ; : ! ? and inside « ». */
export const NNBSP = '\u202F';

// any space an author may type there: plain, no-break, narrow no-break, thin
const SPACES = '[ \\u00A0\\u202F\\u2009]';
const BEFORE_MARK = new RegExp(`${SPACES}+([;:!?])`, 'g');
// a mark glued to a word and followed by a space or the end: "Pourquoi?" (not "12:30", not "http://")
const GLUED_MARK = /([^\s\u00A0\u202F\u2009([{«;:!?])([;:!?])(?=\s|$)/g;
const AFTER_OPEN_QUOTE = new RegExp(`«${SPACES}*`, 'g');
const BEFORE_CLOSE_QUOTE = new RegExp(`${SPACES}*»`, 'g');

/**
 * One run of French prose with its typography fixed.
 * @param text plain text (no markup that holds ; : ! ? ' « » of its own, such as a URL or code)
 * @param startsAfterWord true when the run follows a word, formula or value on the same line (a
 *   Markdown text token after `$x$`): a mark or » at its very start then gets its space too
 */
export function frenchTypography(text: string, startsAfterWord = false): string {
  let out = text
    .replace(/'/g, '’')
    .replace(BEFORE_MARK, `${NNBSP}$1`)
    .replace(GLUED_MARK, `$1${NNBSP}$2`)
    .replace(AFTER_OPEN_QUOTE, `«${NNBSP}`)
    .replace(BEFORE_CLOSE_QUOTE, `${NNBSP}»`);
  if (startsAfterWord && /^([;!?»]|:(?=\s|$))/.test(out)) out = NNBSP + out;
  return out;
}

/**
 * What French prose must not hold, for tests over the built text: a mark ; : ! ? or a » after a
 * plain space or glued to a word, a « not followed by the narrow space, an ASCII apostrophe.
 * @returns each fault with a few characters around it; [] when the text is right
 */
export function frenchTypographyFaults(text: string): string[] {
  const faults: string[] = [];
  const around = (i: number) => text.slice(Math.max(0, i - 12), i + 12);
  const rules: [RegExp, string][] = [
    [/[ \u00A0\u2009][;:!?»]/g, 'a plain space before'],
    [/[^\s\u00A0\u202F\u2009([{«;:!?][;!?»]/g, 'no space before'],
    [/[^\s\u00A0\u202F\u2009([{«;:!?]:(?=\s|$)/g, 'no space before'],
    [/«(?!\u202F)/g, 'no narrow space after'],
    [/'/g, 'an ASCII apostrophe'],
  ];
  for (const [re, what] of rules) for (const m of text.matchAll(re)) faults.push(`${what}: «${around(m.index)}»`);
  return faults;
}
