/**
 * An entry exercise on the page (issue 21's contract): a `form[data-exercise]` with
 * `data-answer-kind`, `data-quantity` and `data-given` (its givens as JSON), its fields named
 * `e1`…`e4` (a vector, a quaternion: q0 first) or `e11`…`e44` (a matrix: row, column, laid out
 * as the slide writes it), and after a check `data-verdict="right|wrong"` and, for a recognised
 * mistake, `data-mistake`. The judging code (answers/judge.ts, with the expression parser) is
 * loaded at the first check, not with the page. A field that cannot be read is marked and named,
 * its text stays as typed, and no verdict is given.
 */
import type { EntryExerciseSpec, ExerciseOutcome, Givens, PredictHost } from '../exercises';
import type { Lang, UiStrings } from '../i18n';
import type { Judged } from '../answers/judge';
import { entryNames, matrixSide, readingOrder } from '../answers/check';
import { freshSeed, seededGivens } from '../answers/seed';
import { givensText } from '../answers/givens-text';
import { formWords } from '../answers/form-words';
import { h } from './html';
import { isSeed } from '../seed-rule';

/** The learner's last typed answer kept for an exercise, its seed and givens, in reading order; null when none fits. */
export type KeptAnswer = (exercise: string, seed: string, given: Givens, fields: number) => Promise<readonly string[] | null>;

export interface EntryExerciseView {
  /** The question's HTML (its text slot) and the words of a language. */
  setText(question: string, strings: UiStrings, lang: Lang): void;
}

const fill = (template: string, values: Readonly<Record<string, string | number>>) => template.replace(/\{(\w+)\}/g, (m, k: string) => (k in values ? String(values[k]) : m));

/**
 * Builds an entry exercise's form in `box` (made by dom/exercises.ts with the exercise's id, kind
 * and quantity, so the page's layout does not wait for this module).
 * @param ex the exercise
 * @param seed the page's seed (answers/seed.ts): the givens are drawn for it
 * @param box the exercise's form, empty
 * @param onOutcome hears of each answer judged (not of one that could not be read)
 * @param host the page's controls and panels, for an exercise with a predict mode (loaded then: ./entry-predict.ts)
 * @param kept the learner's last typed answer for these givens (in reading order), kept in the browser, to put back
 */
export function buildEntryExercise(ex: EntryExerciseSpec, seed: string, box: HTMLFormElement, onOutcome: (o: ExerciseOutcome) => void = () => undefined, host?: PredictHost, kept?: KeptAnswer): EntryExerciseView {
  const given: Givens = seededGivens(seed, ex.id, ex.given);
  box.dataset.answerKind = ex.answer.kind;
  box.dataset.quantity = ex.quantity;
  const names = entryNames(ex.answer);
  const side = matrixSide(ex.answer);
  const question = h('div', { class: 'exercise__question' });
  const givenLine = h('p', { class: 'exercise__given' });
  const help = h('p', { class: 'entry__help', id: `entry-${ex.id}-help` });
  const feedback = h('div', { class: 'exercise__feedback', 'aria-live': 'polite' });
  const inputs = names.map((name) =>
    h('input', { type: 'text', name, class: 'entry__field', autocomplete: 'off', autocapitalize: 'off', spellcheck: 'false', 'aria-describedby': help.id }),
  );
  const order = readingOrder(ex.answer);
  const cells = order.map((i) => {
    if (ex.answer.kind !== 'quaternion') return inputs[i]!;
    return h('label', { class: 'entry__labelled' }, h('span', { 'aria-hidden': 'true' }, `q${'₀₁₂₃'[i]}`), inputs[i]!);
  });
  const grid = h('div', { class: `entry entry--${ex.answer.kind}${side ? ` entry--${side}` : ''}`, role: 'group' }, ...cells);
  const check = h('button', { type: 'submit', class: 'entry__check' });
  box.dataset.given = JSON.stringify(given);
  box.append(question, givenLine, grid, help, check, feedback);
  // nothing typed is lost on a reload: the last answer for these givens comes back, unjudged,
  // unless the learner has begun typing meanwhile
  void kept?.(ex.id, seed, given, inputs.length).then((texts) => {
    if (!texts || inputs.some((i) => i.value !== '')) return;
    order.forEach((index, k) => (inputs[index]!.value = texts[k]!));
  });
  const predict = ex.predict && host ? import('./entry-predict').then((m) => m.attachPredict(ex.predict!, given, box, givenLine, host)) : null;

  let strings: UiStrings | null = null;
  let lang: Lang = 'fr';
  let last: Judged | null = null;
  let judgeModule: Promise<typeof import('../answers/judge')> | null = null;

  const fieldName = (index: number): string => {
    const w = formWords[lang];
    if (side) return fill(w.cell, { row: names[index]![1]!, col: names[index]![2]! });
    if (ex.answer.kind === 'quaternion') return `q${index}`;
    return ex.answer.kind === 'number' ? w.number : fill(w.component, { i: index + 1 });
  };

  const showJudged = async () => {
    if (!last || !strings) return;
    const { feedbackText } = await (judgeModule ??= import('../answers/judge'));
    const lines = feedbackText(last, lang, fieldName, (field, error) => fill(formWords[lang].fieldError, { field, error }), order);
    feedback.replaceChildren(...lines.map((line) => h('p', {}, line)));
  };

  const render = (judged: Judged) => {
    last = judged;
    inputs.forEach((input) => {
      input.removeAttribute('aria-invalid');
      input.classList.remove('is-off', 'is-unread');
    });
    delete box.dataset.mistake;
    if (judged.kind === 'unread') {
      // no verdict on an answer that cannot be read; the texts stay as typed
      delete box.dataset.verdict;
      for (const { index } of judged.errors) {
        inputs[index]!.setAttribute('aria-invalid', 'true');
        inputs[index]!.classList.add('is-unread');
      }
    } else {
      box.dataset.verdict = judged.right ? 'right' : 'wrong';
      void predict?.then((p) => p.judged(judged.right));
      if (judged.mistake) box.dataset.mistake = judged.mistake;
      judged.wrong.forEach((off, i) => {
        if (!off) return;
        inputs[i]!.setAttribute('aria-invalid', 'true');
        inputs[i]!.classList.add('is-off');
      });
    }
    box.classList.toggle('is-done', judged.kind === 'judged' && judged.right);
    box.classList.toggle('is-wrong', judged.kind === 'judged' && !judged.right);
    return showJudged();
  };

  box.addEventListener('submit', (e) => {
    e.preventDefault();
    const texts = inputs.map((i) => i.value);
    void (judgeModule ??= import('../answers/judge')).then(({ judge }) => {
      const judged = judge(ex, given, texts);
      if (judged.kind === 'judged') {
        const response = order.map((i) => texts[i]!.trim()).join(';');
        onOutcome({ exercise: ex.id, kind: 'entry', right: judged.right, response, quantity: ex.quantity, answerKind: ex.answer.kind, seed, given });
      }
      return render(judged);
    });
  });

  return {
    setText(html, s, l) {
      strings = s;
      lang = l;
      question.innerHTML = html;
      givenLine.textContent = fill(formWords[l].given, { givens: givensText(ex, given, l) });
      help.textContent = formWords[l].help;
      check.textContent = s.exerciseCheck;
      grid.setAttribute('aria-label', `${ex.quantity}`);
      void predict?.then((p) => p.setLang(l));
      inputs.forEach((input, i) => input.setAttribute('aria-label', `${ex.quantity}, ${fieldName(i)}`));
      void showJudged();
    },
  };
}

/** Where a learner's own seed is kept (a class's comes from the URL's `seed=`). */
export const SEED_KEY = 'transformations:seed';

/** The page's seed, from the query it opened with and the learner's storage (`pageSeed`). */
export function entrySeed(search: string): string {
  let storage: Storage | null = null;
  try {
    storage = localStorage;
  } catch {
    // storage refused (a privacy setting): a fresh seed for this page
  }
  return pageSeed(search, storage, freshSeed);
}

/**
 * The page's seed: the URL's `seed=` (a class's shared set: letters, digits, - and _, at most 32),
 * else the learner's own, drawn once and kept in `storage`; where storage is refused, a fresh one
 * for this page.
 */
export function pageSeed(search: string, storage: Pick<Storage, 'getItem' | 'setItem'> | null, fresh: () => string): string {
  const fromUrl = new URLSearchParams(search).get('seed');
  if (isSeed(fromUrl)) return fromUrl;
  try {
    const kept = storage?.getItem(SEED_KEY);
    if (isSeed(kept)) return kept;
    const seed = fresh();
    storage?.setItem(SEED_KEY, seed);
    return seed;
  } catch {
    return fresh();
  }
}

// what a target task (target-task.ts) draws its target with, handed over where this module is loaded: imported there, these would be split into chunks of their own
export { formWords, seededGivens };
