/**
 * The exercises section: each exercise's question, its options (a radio group, for a choice
 * exercise) and its feedback, read from the lesson's text; whether it is met comes from
 * exercises.ts.
 */
import type { Lang, UiStrings } from '../i18n';
import type { ExerciseSpec } from '../lesson';
import { exerciseFeedback, type ExerciseOutcome, type Givens, type LessonEntries, type LessonTargets, type PredictHost } from '../exercises';
import { h } from './html';
import type { EntryExerciseView, KeptAnswer } from './entry-exercise';
import type { TargetTaskView } from './target-task';

export interface ExerciseViews<P, M> {
  readonly boxes: readonly HTMLElement[];
  /** Show how each exercise stands for this state; true when some feedback's text was rewritten. */
  refresh(params: P, model: M): boolean;
  /** Redraw every text (a language switch). */
  setText(text: Readonly<Record<string, string>>, strings: UiStrings, lang: Lang): void;
}

export interface ExerciseHooks {
  /** Hears of every feedback rewritten (an answer chosen included): the exercise and the feedback's HTML. */
  readonly onWrite?: (id: string, html: string) => void;
  /** Hears of what the learner did: a state exercise met, an option chosen, an answer checked. */
  readonly onOutcome?: (outcome: ExerciseOutcome) => void;
  /** The lesson's entry exercises (`LessonSpec.entries`), for a list that refers to some. */
  readonly loadEntries?: () => Promise<LessonEntries>;
  /** The learner's last typed answer kept for an entry exercise (progress/kept.ts), to put back in its fields. */
  readonly keptAnswer?: KeptAnswer;
  /** The page's controls and panels, for an entry exercise's predict mode (EntryExerciseSpec.predict). */
  readonly predict?: PredictHost;
  /** The lesson's target tasks (`LessonSpec.targets`), loaded when the learner first shows a target (a list with one needs this, `response` and `onTarget`: page/views.ts gives them; every task listed is in the module: tests/unit/kit/target-task.test.ts). */
  readonly loadTargets?: () => Promise<LessonTargets<never, never>>;
  /** The values of the named parameters as the URL writes them: a target task's response. */
  readonly response?: (names: readonly string[], params: unknown) => string;
  /** A target task's target to draw in the 3D view, or none (null). */
  readonly onTarget?: (target: Givens | null) => void;
  /** A feedback was rewritten outside an update (a target shown or hidden): its live values are to be filled now. */
  readonly onWroteAside?: () => void;
}

/** Build one box per exercise (data-exercise = its id). */
export function buildExercises<P, M>(exercises: readonly ExerciseSpec<P, M>[], initial: { params: P; model: M }, hooks: ExerciseHooks = {}): ExerciseViews<P, M> {
  const onWrite = hooks.onWrite ?? (() => undefined);
  const onOutcome = hooks.onOutcome ?? (() => undefined);
  let text: Readonly<Record<string, string>> = {};
  let strings: UiStrings | null = null;
  let latest = initial;
  let lang: Lang = 'fr';
  // entry exercises' code (their fields, the seed's PRNG) and the lesson's entries are loaded only on a page that has one
  const hasEntry = exercises.some((e) => e.kind === 'entry');
  if (hasEntry && !hooks.loadEntries) throw new Error('a lesson that lists an entry exercise needs its entries module (LessonSpec.entries)');
  // ...and only once an entry exercise comes near the screen: not part of the page's load (its
  // JavaScript budget), and a projected lesson (its exercises hidden) never loads them
  let entryCode: Promise<[typeof import('./entry-exercise'), LessonEntries]> | null = null;
  const builds: ((code: [typeof import('./entry-exercise'), LessonEntries]) => void)[] = [];
  const loadEntryCode = () => {
    entryCode ??= Promise.all([import('./entry-exercise'), hooks.loadEntries!()]);
    void entryCode.then((code) => builds.splice(0).forEach((build) => build(code)));
  };
  const near = hasEntry && typeof IntersectionObserver === 'function'
    ? new IntersectionObserver((seen) => {
        if (!seen.some((e) => e.isIntersecting)) return;
        near!.disconnect();
        loadEntryCode();
      }, { rootMargin: '600px' })
    : null;
  // the query as the page opened: the URL writer may rewrite it before that module is here
  const openedWith = location.search;
  const views = exercises.map((ex) => {
    if (ex.kind === 'entry') {
      const form = h('form', { class: 'exercise exercise--entry', 'data-exercise': ex.id, novalidate: true });
      let view: EntryExerciseView | null = null;
      const setText = () => {
        if (view && strings) view.setText(text[`exercise-${ex.id}`]!, strings, lang);
      };
      builds.push(([m, { entries }]) => {
        const full = entries.find((e) => e.id === ex.id);
        if (!full) throw new Error(`the lesson's entries module has no entry exercise "${ex.id}"`);
        view = m.buildEntryExercise(full, m.entrySeed(openedWith), form, onOutcome, hooks.predict, hooks.keptAnswer);
        setText();
      });
      near?.observe(form);
      return { box: form as HTMLElement, refresh: () => false, setText };
    }
    const question = h('div', { class: 'exercise__question' });
    const feedback = h('div', { class: 'exercise__feedback', 'aria-live': 'polite' });
    if (ex.kind === 'target') {
      // the task's code (its seed, its check) and the lesson's targets module load at the first "show the target"
      const button = h('button', { type: 'button', class: 'exercise__target', 'aria-pressed': 'false' });
      const box = h('section', { class: 'exercise exercise--target', 'data-exercise': ex.id, 'data-target': 'hidden' }, question, button, feedback);
      let task: TargetTaskView | null = null;
      let loading: Promise<TargetTaskView> | null = null;
      const setText = () => {
        question.innerHTML = text[`exercise-${ex.id}`]!;
        if (!strings) return;
        if (task) task.setText(text, strings, lang);
        else button.textContent = strings.targetShow;
      };
      button.addEventListener('click', () => {
        loading ??= Promise.all([import('./target-task'), import('./entry-exercise'), hooks.loadTargets!()]).then(([m, entry, { targets }]) => {
          task = m.buildTargetTask(targets.find((t) => t.id === ex.id)!, { seed: openedWith, entry, box, button, feedback, response: hooks.response!, onOutcome, onWrite, onTarget: hooks.onTarget! });
          setText();
          return task;
        });
        void loading.then((t) => {
          t.toggle();
          t.refresh(latest.params, latest.model);
          hooks.onWroteAside?.();
        });
      });
      return { box, refresh: () => task?.refresh(latest.params, latest.model) ?? false, setText };
    }
    const box = h('section', { class: 'exercise', 'data-exercise': ex.id }, question);
    let answered: string | null = null;
    let shown: string | null = null;
    let met = false;
    const options = ex.kind === 'choice'
      ? ex.options.map((o) => {
          const input = h('input', { type: 'radio', name: `exercise-${ex.id}`, value: o, id: `exercise-${ex.id}-${o}` });
          const label = h('label', { for: input.id, class: 'exercise__option' }, input, h('span'));
          input.addEventListener('change', () => {
            answered = o;
            refresh();
            onOutcome({ exercise: ex.id, kind: 'choice', right: o === ex.answer, response: o });
          });
          return { o, label };
        })
      : [];
    if (options.length) box.append(h('div', { class: 'exercise__options', role: 'radiogroup' }, ...options.map((x) => x.label)));
    box.append(feedback);
    const refresh = () => {
      const f = exerciseFeedback(ex, latest.params, latest.model, answered);
      box.classList.toggle('is-done', f.done);
      // a state exercise is told once each time it becomes met
      if (ex.kind === 'state' && f.done !== met) {
        met = f.done;
        if (met) onOutcome({ exercise: ex.id, kind: 'state', right: true, response: 'met' });
      }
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
  if (hasEntry && !near) loadEntryCode();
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
