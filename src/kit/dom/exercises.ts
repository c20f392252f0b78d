/**
 * The exercises section: each exercise's question, its options (a radio group, for a choice
 * exercise) and its feedback, read from the lesson's text; whether it is met comes from
 * exercises.ts.
 */
import type { Lang, UiStrings } from '../i18n';
import type { ExerciseSpec } from '../lesson';
import { exerciseFeedback } from '../exercises';
import { h } from './html';
import type { EntryExerciseView } from './entry-exercise';

export interface ExerciseViews<P, M> {
  readonly boxes: readonly HTMLElement[];
  /** Show how each exercise stands for this state; true when some feedback's text was rewritten. */
  refresh(params: P, model: M): boolean;
  /** Redraw every text (a language switch). */
  setText(text: Readonly<Record<string, string>>, strings: UiStrings, lang: Lang): void;
}

/** Build one box per exercise (data-exercise = its id); `onWrite` hears of every feedback rewritten (an answer chosen included): the exercise and the feedback's HTML. */
export function buildExercises<P, M>(exercises: readonly ExerciseSpec<P, M>[], initial: { params: P; model: M }, onWrite: (id: string, html: string) => void = () => undefined): ExerciseViews<P, M> {
  let text: Readonly<Record<string, string>> = {};
  let strings: UiStrings | null = null;
  let latest = initial;
  let lang: Lang = 'fr';
  // entry exercises' code (their fields, the seed's PRNG) is loaded only on a page that has one
  const entryModule = exercises.some((e) => e.kind === 'entry') ? import('./entry-exercise') : null;
  // the query as the page opened: the URL writer may rewrite it before that module is here
  const openedWith = location.search;
  const views = exercises.map((ex) => {
    if (ex.kind === 'entry') {
      const form = h('form', { class: 'exercise exercise--entry', 'data-exercise': ex.id, 'data-answer-kind': ex.answer.kind, 'data-quantity': ex.quantity, novalidate: true });
      let view: EntryExerciseView | null = null;
      const setText = () => {
        if (view && strings) view.setText(text[`exercise-${ex.id}`]!, strings, lang);
      };
      void entryModule!.then((m) => {
        view = m.buildEntryExercise(ex, m.entrySeed(openedWith), form);
        setText();
      });
      return { box: form as HTMLElement, refresh: () => false, setText };
    }
    const question = h('div', { class: 'exercise__question' });
    const feedback = h('div', { class: 'exercise__feedback', 'aria-live': 'polite' });
    const box = h('section', { class: 'exercise', 'data-exercise': ex.id }, question);
    let answered: string | null = null;
    let shown: string | null = null;
    const options = ex.kind === 'choice'
      ? ex.options.map((o) => {
          const input = h('input', { type: 'radio', name: `exercise-${ex.id}`, value: o, id: `exercise-${ex.id}-${o}` });
          const label = h('label', { for: input.id, class: 'exercise__option' }, input, h('span'));
          input.addEventListener('change', () => {
            answered = o;
            refresh();
          });
          return { o, label };
        })
      : [];
    if (options.length) box.append(h('div', { class: 'exercise__options', role: 'radiogroup' }, ...options.map((x) => x.label)));
    box.append(feedback);
    const refresh = () => {
      const f = exerciseFeedback(ex, latest.params, latest.model, answered);
      box.classList.toggle('is-done', f.done);
      if (ex.kind === 'choice') box.classList.toggle('is-wrong', f.wrong);
      const html = f.slot ? text[f.slot]! : ex.kind === 'state' && strings ? `<p>${strings.exerciseWaiting}</p>` : '';
      // only a new word is written: a polite live region announces each write, and parsing costs
      if (html === shown) return false;
      feedback.innerHTML = shown = html;
      onWrite(ex.id, html);
      return true;
    };
    const setText = () => {
      question.innerHTML = text[`exercise-${ex.id}`]!;
      options.forEach(({ o, label }) => {
        const span = label.lastElementChild!;
        span.innerHTML = text[`exercise-${ex.id}-${o}`]!;
        // An option's name for assistive technology: its words with each formula's visible glyphs (not
        // the LaTeX source nor the MathML); only the source's spaces collapse, French no-break spaces stay.
        const named = span.cloneNode(true) as HTMLElement;
        for (const k of named.querySelectorAll('.katex')) k.replaceWith(k.querySelector('.katex-html')?.textContent ?? '');
        label.firstElementChild!.setAttribute('aria-label', (named.textContent || o).replace(/[\u200b \t\n\r\f]+/g, ' ').trim());
      });
      refresh();
    };
    return { box, refresh, setText };
  });
  return {
    boxes: views.map((v) => v.box),
    refresh(params, model) {
      latest = { params, model };
      let rewrote = false;
      for (const v of views) rewrote = v.refresh() || rewrote;
      return rewrote;
    },
    setText(t, s, l) {
      text = t;
      strings = s;
      lang = l;
      views.forEach((v) => v.setText());
    },
  };
}
