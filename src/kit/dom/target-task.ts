/**
 * A target task on the page (issue 21), loaded at the learner's first "Show the target": the
 * target drawn for the page's seed (answers/seed.ts), shown in the 3D view or hidden again by the
 * task's button (`aria-pressed`), and checked on every update while it is shown. The task's box
 * carries `data-target="shown|hidden"`, `data-met="true|false"` and, once shown, `data-given` (the
 * target as JSON). Its outcome is told once each time it becomes met, its response the task's
 * parameters as the URL writes them (`rho=5&theta=120&phi=45`).
 */
import type { ExerciseOutcome, Givens, TargetTaskSpec } from '../exercises';
import type { UiStrings } from '../i18n';
import type { ParamSpec } from '../params';
import { serializeParams } from '../params/query';
import { seededGivens } from '../answers/seed';
import { entrySeed } from './entry-exercise';

export interface TargetTaskView {
  /** Show the target, or hide it again. */
  toggle(): void;
  /** Check the state while the target is shown; true when the feedback's text was rewritten. */
  refresh(params: unknown, model: unknown): boolean;
  /** The lesson's text and the page's words in the language shown. */
  setText(text: Readonly<Record<string, string>>, strings: UiStrings): void;
}

export interface TargetTaskParts {
  /** The query the page opened with: its `seed=`, else the learner's own (entry-exercise.ts, `entrySeed`). */
  readonly seed: string;
  readonly box: HTMLElement;
  readonly button: HTMLButtonElement;
  readonly feedback: HTMLElement;
  /** The lesson's parameters (for the response). */
  readonly params: readonly ParamSpec[];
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
  const seed = entrySeed(parts.seed);
  const target = seededGivens(seed, spec.id, spec.target);
  const specs = parts.params.filter((p) => spec.params.includes(p.name));
  let shown = false;
  let met = false;
  let written: string | null = null;
  let text: Readonly<Record<string, string>> = {};
  let strings: UiStrings | null = null;
  let latest: { params: unknown; model: unknown } | null = null;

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
        const response = serializeParams(specs, latest!.params as never);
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
      parts.onTarget(shown ? target : null);
      check();
    },
    refresh(params, model) {
      latest = { params, model };
      return check();
    },
    setText(t, s) {
      text = t;
      strings = s;
      label();
      written = null; // the new language's words
      write();
    },
  };
}
