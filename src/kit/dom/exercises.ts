/**
 * The exercises section: each exercise's question, its options (a radio group, for a choice
 * exercise) and its feedback, read from the lesson's text; whether it is met comes from
 * exercises.ts.
 */
import type { UiStrings } from '../i18n';
import type { ExerciseSpec } from '../lesson';
import { exerciseFeedback } from '../exercises';
import { h } from './html';

export interface ExerciseViews<P, M> {
  readonly boxes: readonly HTMLElement[];
  /** Show how each exercise stands for this state; true when some feedback's text was rewritten. */
  refresh(params: P, model: M): boolean;
  /** Redraw every text (a language switch). */
  setText(text: Readonly<Record<string, string>>, strings: UiStrings): void;
}

/** Build one box per exercise (data-exercise = its id); `onWrite` hears of every feedback rewritten (an answer chosen included): the exercise and the feedback's HTML. */
export function buildExercises<P, M>(exercises: readonly ExerciseSpec<P, M>[], initial: { params: P; model: M }, onWrite: (id: string, html: string) => void = () => undefined): ExerciseViews<P, M> {
  let text: Readonly<Record<string, string>> = {};
  let strings: UiStrings | null = null;
  let latest = initial;
  const views = exercises.map((ex) => {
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
    setText(t, s) {
      text = t;
      strings = s;
      views.forEach((v) => v.setText());
    },
  };
}
