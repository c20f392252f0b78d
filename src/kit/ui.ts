/**
 * Both languages' interface words at once, for the pages that hold both (home, course, guide:
 * small pages), the build and the tests. A lesson page loads only the language it shows
 * (ui-load.ts).
 */
import type { Lang, UiStrings } from './i18n';
import fr from './ui-fr';
import en from './ui-en';

export const ui: Readonly<Record<Lang, UiStrings>> = { fr, en };
