/**
 * A target task on the page (issue 21), loaded at the learner's first "Show the target": the
 * target drawn for the page's seed (answers/seed.ts), shown in the 3D view or hidden again by the
 * task's button (`aria-pressed`), and checked on every update while it is shown. The task's box
 * carries `data-target="shown|hidden"`, `data-met="true|false"` and, once shown, `data-given` (the
 * target as JSON). Its outcome is told once each time it becomes met, its response the task's
 * parameters as the URL writes them (`rho=5&theta=120&phi=45`).
 */
import type { ExerciseOutcome, Givens, TargetTaskSpec } from '../exercises';
import type { Lang, UiStrings } from '../i18n';
import { formatNumber } from '../format';
import { h } from './html';
import type * as EntryModule from './entry-exercise';

export interface TargetTaskView {
  /** Show the target, or hide it again. */
  toggle(): void;
  /** Check the state while the target is shown; true when the feedback's text was rewritten. */
  refresh(params: unknown, model: unknown): boolean;
  /** The lesson's text and the page's words in the language shown. */
  setText(text: Readonly<Record<string, string>>, strings: UiStrings, lang: Lang): void;
}

export interface TargetTaskParts {
  /** The query the page opened with: its `seed=`, else the learner's own (entry-exercise.ts, `entrySeed`). */
  readonly seed: string;
  /** entry-exercise.ts (the page's seed, the seeded draw, the words of the givens): loaded with this module. */
  readonly entry: Pick<typeof EntryModule, 'entrySeed' | 'seededGivens' | 'formWords'>;
  readonly box: HTMLElement;
  readonly button: HTMLButtonElement;
  readonly feedback: HTMLElement;
  /** The values of the named parameters as the URL writes them (`rho=5&theta=120`): the response. */
  readonly response: (names: readonly string[], params: unknown) => string;
  readonly onOutcome: (outcome: ExerciseOutcome) => void;
  /** Every feedback written (the slot renderer finds its live values). */
  readonly onWrite: (id: string, html: string) => void;
  /** The target to draw in the 3D view, or none. */
  readonly onTarget: (target: Givens | null) => void;
}

/**
 * Builds the task's behaviour on its box (made by dom/exercises.ts with its question, button and
 * feedback, so the page's layout does not wait for this module); the target starts hidden.
 */
export function buildTargetTask(spec: TargetTaskSpec<never, never>, parts: TargetTaskParts): TargetTaskView {
  const { box, button, feedback } = parts;
  const { entrySeed, seededGivens, formWords } = parts.entry;
  const seed = entrySeed(parts.seed);
  const target = seededGivens(seed, spec.id, spec.target);
  let shown = false;
  let met = false;
  let written: string | null = null;
  let text: Readonly<Record<string, string>> = {};
  let strings: UiStrings | null = null;
  let latest: { params: unknown; model: unknown } | null = null;
  // the target's numbers, when the task states them (shown with the target)
  const given = spec.givenSymbols ? h('p', { class: 'exercise__given', hidden: true }) : null;
  if (given) box.insertBefore(given, feedback);
  const writeGiven = (lang: Lang) => {
    if (!given || !spec.givenSymbols) return;
    const sep = lang === 'fr' ? '\u202f; ' : ', ';
    const givens = Object.entries(spec.givenSymbols).map(([k, { symbol, unit }]) => `${symbol} = ${formatNumber(target[k] ?? NaN, 2, lang)}${unit}`).join(sep);
    given.textContent = formWords[lang].given.replace('{givens}', givens);
  };

  const write = (): boolean => {
    const html = !shown || !strings ? '' : met ? text[`exercise-${spec.id}-done`]! : `<p>${strings.exerciseWaiting}</p>`;
    box.classList.toggle('is-done', met);
    box.dataset.met = String(met);
    if (html === written) return false;
    feedback.innerHTML = written = html;
    parts.onWrite(spec.id, html);
    return true;
  };

  const check = (): boolean => {
    const now = shown && latest !== null && spec.met(target, latest.params as never, latest.model as never);
    if (now !== met) {
      met = now;
      // told once each time it becomes met
      if (met) {
        const response = parts.response(spec.params, latest!.params);
        parts.onOutcome({ exercise: spec.id, kind: 'target', right: true, response, seed, given: target });
      }
    }
    return write();
  };

  const label = () => {
    button.setAttribute('aria-pressed', String(shown));
    if (strings) button.textContent = shown ? strings.targetHide : strings.targetShow;
  };

  return {
    toggle() {
      shown = !shown;
      box.dataset.target = shown ? 'shown' : 'hidden';
      box.dataset.given = JSON.stringify(target);
      label();
      if (given) given.hidden = !shown;
      parts.onTarget(shown ? target : null);
      check();
    },
    refresh(params, model) {
      latest = { params, model };
      return check();
    },
    setText(t, s, lang) {
      text = t;
      strings = s;
      writeGiven(lang);
      label();
      written = null; // the new language's words
      write();
    },
  };
}
