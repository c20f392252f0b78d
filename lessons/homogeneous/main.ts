import { mountLesson } from '../../src/kit/mount';
import './homogeneous.css';
import lesson from './lesson';

await mountLesson(lesson);

// A display formula of the prose wider than the column (the elementary matrices on a phone)
// scrolls; a scrolling region must be reachable from the keyboard, so it becomes focusable
// exactly while it overflows, as the kit does for its panels (src/kit/dom/panels.ts).
const prose = document.querySelector<HTMLElement>('.prose');
if (prose) {
  const resize = typeof ResizeObserver !== 'undefined' ? new ResizeObserver(() => mark()) : null;
  const mark = () => {
    for (const el of prose.querySelectorAll<HTMLElement>('div.formula')) {
      resize?.observe(el);
      if (el.scrollWidth > el.clientWidth + 1) {
        el.tabIndex = 0;
        el.setAttribute('role', 'group');
        el.setAttribute('aria-label', document.documentElement.lang === 'fr' ? 'Formule (défile horizontalement)' : 'Formula (scrolls sideways)');
      } else {
        el.removeAttribute('tabindex');
        el.removeAttribute('role');
        el.removeAttribute('aria-label');
      }
    }
  };
  // the prose is rewritten on a language switch
  new MutationObserver(mark).observe(prose, { childList: true });
  mark();
}
