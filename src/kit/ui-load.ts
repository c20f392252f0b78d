/**
 * A lesson page's interface words, one language at a time: the one it opens in before its first
 * draw, the other when the learner switches (with the lesson's text, mount.ts), so a page carries
 * one dictionary, not two (about 1.5 KB of gzipped JavaScript).
 */
import type { Lang, UiStrings } from './i18n';

const loaded: Partial<Record<Lang, UiStrings>> = {};

/** Loads a language's words (once); resolves when `uiWords(lang)` can be read. */
export async function loadUi(lang: Lang): Promise<UiStrings> {
  const words = loaded[lang] ?? (await (lang === 'fr' ? import('./ui-fr') : import('./ui-en'))).default;
  loaded[lang] = words;
  return words;
}

/**
 * A loaded language's words.
 * @throws when `loadUi(lang)` has not resolved yet (a programming error: the page loads its
 *   language before it draws, and the other one before it switches)
 */
export function uiWords(lang: Lang): UiStrings {
  const words = loaded[lang];
  if (!words) throw new Error(`the ${lang} interface words are not loaded yet (loadUi)`);
  return words;
}
