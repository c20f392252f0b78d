/**
 * Predict, then reveal (issue 21), for an entry exercise with `predict` (EntryExerciseSpec):
 * - "Predict" puts the lesson in the givens' state (its controls set to `params(given)`, so the 3D
 *   view shows the situation) and hides the panels that would answer, behind a cover saying why;
 *   the form's `data-predict` is then `on`, and focus goes to the first box;
 * - a right answer shows them (`data-predict="revealed"`): the learner compares;
 * - after two wrong tries a "Reveal" button is offered, which shows them too;
 * - "Leave predict mode" puts the controls back as they were and shows the panels (no answer seen).
 * One exercise predicts at a time: starting another leaves the first. Loaded only by a page with
 * such an exercise (dom/entry-exercise.ts imports it then).
 */
import type { Givens, PredictHost, PredictSpec } from '../exercises';
import type { Lang } from '../i18n';
import { h } from './html';

const NNBSP = '\u202f';

interface PredictWords {
  readonly start: string;
  readonly again: string;
  readonly leave: string;
  readonly reveal: string;
  /** The notes, for one hidden panel and for several; `{panels}`: their names. */
  readonly on: readonly [string, string];
  readonly right: readonly [string, string];
  readonly revealed: readonly [string, string];
  readonly cover: string;
  /** The last two names of a list are joined by this. */
  readonly and: string;
}

/** The words of predict mode, both languages, the same keys (French as printed: U+202F before ; : ! ?). */
export const predictWords: Readonly<Record<Lang, PredictWords>> = {
  fr: {
    start: 'Prédire',
    again: 'Prédire à nouveau',
    leave: 'Quitter la prédiction',
    reveal: 'Révéler la réponse',
    on: [
      `Mode prédiction${NNBSP}: les réglages montrent ces données${NNBSP}; {panels} reste masqué jusqu’à votre réponse.`,
      `Mode prédiction${NNBSP}: les réglages montrent ces données${NNBSP}; {panels} restent masqués jusqu’à votre réponse.`,
    ],
    right: [`Juste${NNBSP}! {panels} est de nouveau affiché${NNBSP}: comparez.`, `Juste${NNBSP}! {panels} sont de nouveau affichés${NNBSP}: comparez.`],
    revealed: [`{panels} est affiché${NNBSP}: la réponse s’y lit.`, `{panels} sont affichés${NNBSP}: la réponse s’y lit.`],
    cover: 'Masqué jusqu’à votre réponse (mode prédiction).',
    and: ' et ',
  },
  en: {
    start: 'Predict',
    again: 'Predict again',
    leave: 'Leave predict mode',
    reveal: 'Reveal the answer',
    on: ['Predict mode: the controls show these givens; {panels} stays hidden until you answer.', 'Predict mode: the controls show these givens; {panels} stay hidden until you answer.'],
    right: ['Right! {panels} is shown again: compare.', 'Right! {panels} are shown again: compare.'],
    revealed: ['{panels} is shown: the answer is there.', '{panels} are shown: the answer is there.'],
    cover: 'Hidden until you answer (predict mode).',
    and: ' and ',
  },
};

/** Names as a list in words: `C`, `C and M`, `A, B and C`. */
export function listOf(names: readonly string[], and: string): string {
  return names.length < 2 ? (names[0] ?? '') : `${names.slice(0, -1).join(', ')}${and}${names[names.length - 1]}`;
}

/** How many wrong tries before the reveal is offered. */
export const WRONG_BEFORE_REVEAL = 2;

export interface PredictView {
  /** An answer was judged (right or wrong). */
  judged(right: boolean): void;
  setLang(lang: Lang): void;
}

// the exercise predicting now, if any (one page, one at a time)
let active: { leave(): void } | null = null;

/**
 * Adds predict mode to an entry exercise's form.
 * @param after the element the buttons go after (the givens' line)
 */
export function attachPredict(spec: PredictSpec, given: Givens, box: HTMLFormElement, after: HTMLElement, host: PredictHost): PredictView {
  let lang: Lang = 'fr';
  let state: 'off' | 'on' | 'right' | 'revealed' = 'off';
  let wrong = 0;
  let before: Readonly<Record<string, unknown>> | null = null;
  let concealed = false;
  const start = h('button', { type: 'button', class: 'entry__predict-start' });
  const reveal = h('button', { type: 'button', class: 'entry__predict-reveal', hidden: true });
  const leave = h('button', { type: 'button', class: 'entry__predict-leave', hidden: true });
  const note = h('p', { class: 'entry__predict-note', 'aria-live': 'polite' });
  after.after(h('div', { class: 'entry__predict' }, start, reveal, leave), note);
  const self = { leave: () => stop(true) };

  const draw = () => {
    const w = predictWords[lang];
    box.dataset.predict = state;
    start.hidden = state === 'on';
    start.textContent = state === 'off' ? w.start : w.again;
    leave.hidden = state !== 'on';
    leave.textContent = w.leave;
    reveal.hidden = !(state === 'on' && wrong >= WRONG_BEFORE_REVEAL);
    reveal.textContent = w.reveal;
    // the note names the hidden panels the page shows: one another value of the lesson's groups shows is hidden too, unnamed
    const named = spec.panels.filter((p) => !document.getElementById(`panel-${p}`)?.closest('.is-other-group'));
    const names = named.length ? named : spec.panels;
    note.textContent = state === 'off' ? '' : w[state][names.length > 1 ? 1 : 0].replace('{panels}', listOf(names, w.and));
    // another exercise's cover is left alone: this one shows the panels only if it hid them
    if (state === 'on' || concealed) host.conceal(state === 'on' ? spec.panels : null, w.cover);
    concealed = state === 'on';
  };
  /** Out of predict mode: back to the controls as they were (leave), or staying on the givens (shown). */
  const stop = (restore: boolean) => {
    if (restore && before) host.setParams(before);
    if (active === self) active = null;
    state = 'off';
    before = null;
    draw();
  };
  const show = (how: 'right' | 'revealed') => {
    if (active === self) active = null;
    state = how;
    draw();
  };

  start.addEventListener('click', () => {
    if (active !== self) active?.leave(); // (its cover goes, its controls are put back, then set again here)
    active = self;
    const patch = spec.params(given);
    const now = host.params();
    // what leaving puts back: only what predicting changes (kept from a first "Predict", not from an "again")
    if (state === 'off') before = Object.fromEntries(Object.keys(patch).map((k) => [k, now[k]]));
    host.setParams(patch);
    state = 'on';
    wrong = 0;
    draw();
    box.querySelector<HTMLInputElement>('input')?.focus();
  });
  leave.addEventListener('click', () => {
    stop(true);
    start.focus();
  });
  reveal.addEventListener('click', () => {
    show('revealed');
    // the answer, read out where it is: the first revealed panel's first number
    document.querySelector<HTMLElement>(`#panel-${CSS.escape(spec.panels[0]!)} td`)?.focus();
  });

  draw();
  return {
    judged(right) {
      if (state !== 'on') return;
      if (right) show('right');
      else {
        wrong++;
        draw();
      }
    },
    setLang(l) {
      lang = l;
      draw();
    },
  };
}
