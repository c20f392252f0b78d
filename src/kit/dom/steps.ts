/**
 * The step bar: ← and → buttons, one dot a step (aria-current on the shown one), the "step n of
 * m" label and the step's text. It reports clicks; the store decides the step (store.setStep).
 */
import { fill, type UiStrings } from '../i18n';
import { h } from './html';

export interface StepBar {
  /** Draw step `step` with its text (HTML of the lesson's slot). */
  render(step: number, html: string): void;
  setLang(strings: UiStrings): void;
}

/** Fill the `section` element with the bar for `count` steps; a dot calls `go(k)`, ← and → `move(∓1)`. */
export function buildStepBar(section: HTMLElement, count: number, go: (k: number) => void, move: (delta: number) => void): StepBar {
  let strings: UiStrings | null = null;
  const prev = h('button', { type: 'button', class: 'button button--step', id: 'step-prev' }, '←');
  const next = h('button', { type: 'button', class: 'button button--step', id: 'step-next' }, '→');
  const label = h('p', { class: 'steps__label', 'aria-live': 'polite' });
  const text = h('div', { class: 'steps__text', 'data-step-text': '' });
  const dots = h('ol', { class: 'steps__dots' });
  const heading = h('h2', { class: 'visually-hidden', id: 'steps-heading' });
  section.append(heading, h('div', { class: 'steps__bar' }, prev, dots, next), label, text);
  prev.addEventListener('click', () => move(-1));
  next.addEventListener('click', () => move(1));

  return {
    render(step, html) {
      prev.disabled = step <= 0;
      next.disabled = step >= count - 1;
      if (strings) label.textContent = fill(strings.stepOf, { n: step + 1, total: count });
      text.innerHTML = html;
      [...dots.children].forEach((li, k) => li.firstElementChild!.setAttribute('aria-current', k === step ? 'step' : 'false'));
    },
    setLang(s) {
      strings = s;
      heading.textContent = s.stepsHeading;
      prev.setAttribute('aria-label', s.stepPrevious);
      next.setAttribute('aria-label', s.stepNext);
      dots.replaceChildren(
        ...Array.from({ length: count }, (_, k) => {
          const b = h('button', { type: 'button', class: 'steps__dot', 'data-step': k, 'aria-label': fill(s.stepOf, { n: k + 1, total: count }) }, String(k + 1));
          b.addEventListener('click', () => go(k));
          return h('li', {}, b);
        }),
      );
    },
  };
}
