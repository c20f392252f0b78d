// The language switch of the pages rendered at build time with both languages in their HTML (the
// home page, the course page): the <head> script already showed one; the buttons swap them.
import { isLang, type Lang } from '../kit/i18n';

/**
 * Shows the page's language from <html data-lang> (set by the head script), then wires every
 * `[data-switch-to]` button: it shows the other language, keeps the choice in the URL and in
 * localStorage, and leaves the keyboard focus on the switch of the language now shown.
 * @param titleOf the page's <title> in a language
 */
export function startLanguageSwitch(titleOf: (lang: Lang) => string): void {
  const show = (lang: Lang): void => {
    document.documentElement.lang = lang;
    document.documentElement.dataset.lang = lang;
    document.title = titleOf(lang);
  };
  const initial = document.documentElement.dataset.lang;
  show(isLang(initial) ? initial : 'fr');
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-switch-to]')) {
    button.addEventListener('click', () => {
      const lang = button.dataset.switchTo as Lang;
      show(lang);
      const url = new URL(location.href);
      url.searchParams.set('lang', lang);
      history.replaceState(null, '', url);
      try {
        localStorage.setItem('lang', lang);
      } catch {
        /* private mode: the URL keeps the choice */
      }
      // keep the keyboard where it was: on the switch, now in the other language
      document.querySelector<HTMLButtonElement>(`[data-lang-block="${lang}"] [data-switch-to]`)?.focus();
    });
  }
}
