// The home page's script: the content of both languages is already in the HTML (rendered at
// build time, one language shown by the <head> script); this only switches between them.
import '../styles/base.css';
import './home.css';
import { isLang, ui, type Lang } from '../kit/i18n';

function show(lang: Lang): void {
  document.documentElement.lang = lang;
  document.documentElement.dataset.lang = lang;
  document.title = ui[lang].siteTitle;
}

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
