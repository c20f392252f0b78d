/**
 * A lesson page's words: the lesson's text in each language (loaded when first shown, checked for
 * its slots), the language the page opens in, and the kit's own words on the page, set from one
 * table (`UI_TEXT`: which element shows which string of the dictionary, i18n.ts).
 */
import { chooseLang, type Lang, type UiKey, type UiStrings } from '../i18n';
import type { LessonTextLoader } from '../lesson';
import type { Layout } from '../dom/layout';
import type { MatrixView } from '../dom/panels';
import { lessonTitle } from '../dom/lesson-title';
import { frenchTypography } from '../typography';
import { h } from '../dom/html';

/** One language's slots of the lesson's text (HTML). */
export type Slots = Readonly<Record<string, string>>;

export interface LessonTexts {
  /** The text in `lang`, loaded and checked on the first call; throws on missing slots. */
  load(lang: Lang): Promise<Slots>;
  /** The text in `lang`, once loaded. */
  get(lang: Lang): Slots;
  /** A slot of `lang`'s text as plain text (its HTML's text), parsed once. */
  words(lang: Lang, slot: string): string;
}

/** `missing(lang, loaded)`: the problems of a loaded text (lesson.ts, missingSlots); `slug` names the lesson in the error. */
export function lessonTexts(slug: string, loaders: Readonly<Record<Lang, LessonTextLoader>>, missing: (lang: Lang, text: { readonly slots: Slots }) => string[]): LessonTexts {
  const texts: Partial<Record<Lang, Slots>> = {};
  const plain: Partial<Record<Lang, Map<string, string>>> = {};
  return {
    async load(lang) {
      if (!texts[lang]) {
        const loaded = (await loaders[lang]()).default;
        const problems = missing(lang, loaded);
        if (problems.length) throw new Error(`lesson ${slug}: ${problems.join('; ')}`);
        texts[lang] = loaded.slots;
      }
      return texts[lang]!;
    },
    get: (lang) => texts[lang]!,
    words(lang, slot) {
      const known = (plain[lang] ??= new Map());
      let words = known.get(slot);
      if (words === undefined) known.set(slot, (words = plainText(texts[lang]?.[slot] ?? '')));
      return words;
    },
  };
}

// A slot's HTML as the text it shows (a template parses without running or loading anything).
// Only the source's line breaks and spaces collapse: French's no-break spaces (U+202F, U+00A0) stay.
function plainText(html: string): string {
  const t = document.createElement('template');
  t.innerHTML = html;
  return (t.content.textContent ?? '').replace(/[ \t\n\r\f]+/g, ' ').trim();
}

/** The language a page opens in: the URL's, else the learner's stored choice, else the browser's. */
export function openingLang(fromUrl: Lang | null): Lang {
  return fromUrl ?? chooseLang(null, storedLang(), navigator.languages);
}

/** Remember the learner's choice of language (the URL keeps it where storage is refused). */
export function storeLang(lang: Lang): void {
  try {
    localStorage.setItem('lang', lang);
  } catch {
    /* the URL keeps the choice */
  }
}

function storedLang(): string | null {
  try {
    return localStorage.getItem('lang');
  } catch {
    return null;
  }
}

/** The page's elements whose words the table sets. */
export type TextTargets = Pick<
  Layout,
  | 'homeLink' | 'langButton' | 'helpButton' | 'controlsHeading' | 'resetButton' | 'precisionLabel' | 'viewLegend' | 'formulasHeading'
  | 'dialogTitle' | 'dialogNote' | 'dialogLessonTitle' | 'drawerButton' | 'scrollToggle' | 'drawerTitle' | 'drawerClose' | 'dialogClose' | 'copyLinkButton'
> & { readonly exercisesHeading: HTMLElement };

/** Where a string goes: the element's text, or one of its attributes. */
export type TextPlace = 'text' | 'title' | 'aria-label';

/** Which element shows which string of the dictionary, and where. */
export const UI_TEXT: readonly { readonly target: keyof TextTargets; readonly key: UiKey; readonly place: TextPlace }[] = [
  { target: 'homeLink', key: 'siteTitle', place: 'text' },
  { target: 'langButton', key: 'switchTo', place: 'text' },
  { target: 'copyLinkButton', key: 'copyLink', place: 'text' },
  { target: 'helpButton', key: 'shortcutsTitle', place: 'aria-label' },
  { target: 'helpButton', key: 'shortcutsTitle', place: 'title' },
  { target: 'controlsHeading', key: 'controlsHeading', place: 'text' },
  { target: 'resetButton', key: 'reset', place: 'text' },
  { target: 'precisionLabel', key: 'precision', place: 'text' },
  { target: 'viewLegend', key: 'viewMode', place: 'text' },
  { target: 'formulasHeading', key: 'formulasHeading', place: 'text' },
  { target: 'exercisesHeading', key: 'exercisesHeading', place: 'text' },
  { target: 'dialogTitle', key: 'shortcutsTitle', place: 'text' },
  { target: 'dialogNote', key: 'shortcutClicker', place: 'text' },
  { target: 'dialogLessonTitle', key: 'shortcutLesson', place: 'text' },
  { target: 'drawerButton', key: 'drawerButton', place: 'text' },
  { target: 'scrollToggle', key: 'swipeScrolls', place: 'text' },
  { target: 'scrollToggle', key: 'swipeScrollsHelp', place: 'title' },
  { target: 'drawerTitle', key: 'drawerTitle', place: 'text' },
  { target: 'drawerClose', key: 'close', place: 'text' },
  { target: 'dialogClose', key: 'close', place: 'text' },
];

/** The kit's keys, in the order the `?` dialog lists them. */
export const KIT_SHORTCUTS: readonly UiKey[] = [
  'shortcutNext', 'shortcutPrevious', 'shortcutFirstLast', 'shortcutPresent', 'shortcutDrawer', 'shortcutBlank', 'shortcutFullscreen', 'shortcutUndo', 'shortcutHelp', 'shortcutEscape',
];

/** Each matrix reading's name and its sentence of help. */
export const VIEW_TEXT: Readonly<Record<MatrixView, { readonly name: UiKey; readonly help: UiKey }>> = {
  written: { name: 'viewWritten', help: 'viewWrittenHelp' },
  transposed: { name: 'viewTransposed', help: 'viewTransposedHelp' },
  memory: { name: 'viewMemory', help: 'viewMemoryHelp' },
};

/** What the table needs of an element. */
export interface TextTarget {
  textContent: string | null;
  setAttribute(name: string, value: string): void;
}

/** Write the table's strings into `targets`. */
export function writeUiText(targets: Readonly<Record<keyof TextTargets, TextTarget>>, strings: UiStrings): void {
  for (const { target, key, place } of UI_TEXT) {
    if (place === 'text') targets[target].textContent = strings[key];
    else targets[target].setAttribute(place, strings[key]);
  }
}

export interface PageWords {
  readonly lang: Lang;
  readonly strings: UiStrings;
  /** The lines of the lesson's own keys in the `?` dialog (its editors'), in `lang`. */
  readonly lessonShortcuts: readonly string[];
  /** The 3D view's accessible description in `lang`. */
  readonly viewLabel: string;
}

/** The page's words in a language: its title and language, the table, the dialog's lists, the readings' names. */
export function writePageWords(L: Layout, exercisesHeading: HTMLElement, w: PageWords): void {
  const { lang, strings } = w;
  document.documentElement.lang = lang;
  document.title = `${lessonTitle(lang)} — ${strings.siteTitle}`;
  L.title.textContent = lessonTitle(lang);
  L.homeLink.setAttribute('href', `../../?lang=${lang}`);
  L.langButton.setAttribute('lang', lang === 'fr' ? 'en' : 'fr');
  writeUiText({ ...L, exercisesHeading }, strings);
  L.viewRadios.forEach((r) => (r.label.lastElementChild!.textContent = strings[VIEW_TEXT[r.v].name]));
  L.dialogList.replaceChildren(...KIT_SHORTCUTS.map((key) => h('li', {}, strings[key])));
  // the lesson's editors' own keys (they act only while the editor has the focus)
  L.dialogLessonTitle.hidden = L.dialogLesson.hidden = !w.lessonShortcuts.length;
  L.dialogLesson.replaceChildren(...w.lessonShortcuts.map((line) => h('li', {}, lang === 'fr' ? frenchTypography(line) : line)));
  L.viewportBox.setAttribute('aria-label', w.viewLabel);
}
