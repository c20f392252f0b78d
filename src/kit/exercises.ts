/**
 * Exercises: whether one is met and which text slot says so. Pure; src/kit/dom/exercises.ts
 * draws them. A 'state' exercise is met by the current parameters and model; a 'choice'
 * exercise by the option the learner picked; an 'entry' exercise by the answer the learner types
 * (a number, vector, quaternion or matrix, checked and diagnosed by src/kit/answers/, drawn by
 * dom/entry-exercise.ts), from givens drawn for the page's seed; a 'target' task by reaching, with
 * the lesson's own controls, a target drawn for the page's seed and shown in the 3D view
 * (dom/target-task.ts, loaded when the learner shows the target).
 */
import type { AnswerSpec } from './answers/check';
import type { Mistake } from './answers/mistakes';
import type { Draw } from './answers/seed';

/** An entry exercise's givens: named numbers (angles in degrees, as the controls show them). */
export type Givens = Readonly<Record<string, number>>;

/** An exercise the learner answers by typing what the slides make them compute. */
export interface EntryExerciseSpec {
  /** Slot: `exercise-<id>` (the question; the givens are shown under it by the kit). */
  readonly id: string;
  readonly kind: 'entry';
  /** What it asks for, as the page says it to tests (`data-quantity`): 'C', 'q', 'M', 'MP'… */
  readonly quantity: string;
  readonly answer: AnswerSpec;
  /** The givens for a seed: integers and picks, so every one can be computed by hand. */
  readonly given: (draw: Draw) => Givens;
  /** How each given is written beside the question, in its order: its symbol and unit ('°' or ''). */
  readonly givenSymbols: Readonly<Record<string, { readonly symbol: string; readonly unit: string }>>;
  /** The right answer (flat, in src/math's order: a matrix column-major). */
  readonly right: (given: Givens) => readonly number[];
  /** The likely mistakes, most likely first (answers/mistakes.ts). */
  readonly mistakes: readonly Mistake<Givens>[];
  /** Predict, then reveal: the form offers to put the lesson in the givens' state with `panels` hidden until answered. */
  readonly predict?: PredictSpec;
}

/**
 * Predict, then reveal (dom/entry-predict.ts): "Predict" sets the lesson's controls to `params(given)`
 * (the 3D view shows the situation) and hides `panels`, every panel that would show the answer in
 * that state (tests/unit/lessons/exercises-unsolved.test.ts checks the others); a right answer
 * shows them, and after two wrong tries a "Reveal" button does.
 */
export interface PredictSpec {
  /** The panels hidden (their names, as `data-matrix`). */
  readonly panels: readonly string[];
  /** The lesson's parameters for these givens (a patch, in interface units, as the URL writes them). */
  readonly params: (given: Givens) => Readonly<Record<string, unknown>>;
}

/** What predict mode needs of the page (page/views.ts hands it to the exercises: ExerciseHooks.predict). */
export interface PredictHost {
  /** The lesson's parameters now. */
  readonly params: () => Readonly<Record<string, unknown>>;
  /** Set some (the store's setParams: validated and clamped as any input). */
  readonly setParams: (patch: Readonly<Record<string, unknown>>) => void;
  /** Hide these panels behind a cover saying `cover` (null: show every panel). */
  readonly conceal: (panels: readonly string[] | null, cover: string) => void;
}
/**
 * An entry exercise's place in its lesson's list (`LessonSpec.exercises`): the exercise itself
 * is in the lesson's entries module (`LessonSpec.entries`, lessons/<slug>/entries.ts), which the
 * page loads with the lesson's text, so its givens, answers and mistakes are not in the
 * JavaScript a lesson loads before its 3D view.
 */
export interface EntryRef {
  readonly id: string;
  readonly kind: 'entry';
}

/**
 * A target task (issue 21): reach a target with the lesson's own controls, within a tolerance the
 * task's text states; the target, drawn for the page's seed, is shown in the 3D view once the
 * learner asks for it (the task's button) and the task is met only while it is shown. It lives in
 * the lesson's targets module (`LessonSpec.targets`), loaded at that moment: the list keeps a
 * `TargetRef`. Slots: `exercise-<id>` (what to reach and the tolerance), `exercise-<id>-done` (met).
 */
export interface TargetTaskSpec<P = unknown, M = unknown> {
  readonly id: string;
  readonly kind: 'target';
  /** The target for a seed (named numbers; answers/seed.ts): never met by the defaults nor one click away (tests/unit/lessons/exercises-unsolved.test.ts). */
  readonly target: (draw: Draw) => Givens;
  /** Whether the state reaches the target within the task's tolerance; cheap: it runs on every update while the target is shown. */
  readonly met: (target: Givens, params: P, model: M) => boolean;
  /** The parameters the task is reached with: their values as the URL writes them are the outcome's response. */
  readonly params: readonly string[];
  /** The target's numbers the task states once it is shown (a target to see only: none), each with its symbol and unit. */
  readonly givenSymbols?: Readonly<Record<string, { readonly symbol: string; readonly unit: string }>>;
}

/** A target task's place in its lesson's list (`LessonSpec.exercises`). */
export interface TargetRef {
  readonly id: string;
  readonly kind: 'target';
}

/** A lesson's targets module: every target task its list refers to (`TargetRef`), by id. */
export interface LessonTargets<P = unknown, M = unknown> {
  readonly targets: readonly TargetTaskSpec<P, M>[];
}

/** A lesson's entries module: every entry exercise its list refers to (`EntryRef`), by id. */
export interface LessonEntries {
  readonly entries: readonly EntryExerciseSpec[];
}

/**
 * What a learner did with an exercise, as the page tells the rest of the page (progress, an
 * LMS: `OUTCOME_EVENT`): which exercise, right or not, and the answer as text.
 */
export interface ExerciseOutcome {
  readonly exercise: string;
  readonly kind: 'state' | 'choice' | 'entry' | 'target';
  readonly right: boolean;
  /**
   * The answer as the learner gave it: the option (choice), the fields' texts joined by ';' in
   * reading order (entry), 'met' (state), the task's parameters as the URL writes them (target,
   * e.g. `rho=5&theta=120&phi=45`).
   */
  readonly response: string;
  /** An entry exercise's quantity, answer kind, seed and givens (a target task: its seed and its target). */
  readonly quantity?: string;
  readonly answerKind?: AnswerSpec['kind'];
  readonly seed?: string;
  readonly given?: Givens;
}

/** The page's event for an outcome, on `window` (a CustomEvent whose detail is an `OutcomeDetail`). */
export const OUTCOME_EVENT = 'lesson-outcome';

/** An outcome with its lesson: the slug and every exercise id of the lesson, in order. */
export interface OutcomeDetail extends ExerciseOutcome {
  readonly lesson: string;
  readonly exercises: readonly string[];
}

/** An exercise of a lesson (`LessonSpec.exercises`). */
export type ExerciseSpec<P, M> =
  | {
      /** Slots: `exercise-<id>` (the question), `exercise-<id>-done` (shown once it is met). */
      readonly id: string;
      readonly kind: 'state';
      /** Met by the current state of the controls. */
      readonly check: (params: P, model: M) => boolean;
    }
  | {
      /** Slots: `exercise-<id>`, `exercise-<id>-<option>` per option, `exercise-<id>-right`, `exercise-<id>-wrong`. */
      readonly id: string;
      readonly kind: 'choice';
      readonly options: readonly string[];
      readonly answer: string;
    }
  | EntryRef
  | TargetRef;

/** How an exercise stands: met, wrong (a wrong option picked), and the feedback slot (null: none, or the kit's "waiting" line). */
export interface ExerciseFeedback {
  readonly done: boolean;
  readonly wrong: boolean;
  readonly slot: string | null;
}

/** The feedback of an exercise for this state; `answered` is the option picked (choice exercises), or null. */
export function exerciseFeedback<P, M>(ex: ExerciseSpec<P, M>, params: P, model: M, answered: string | null): ExerciseFeedback {
  if (ex.kind === 'state') {
    const done = ex.check(params, model);
    return { done, wrong: false, slot: done ? `exercise-${ex.id}-done` : null };
  }
  // an entry exercise's verdict is its form's (dom/entry-exercise.ts), a target task's its own (dom/target-task.ts)
  if (ex.kind === 'entry' || ex.kind === 'target' || answered === null) return { done: false, wrong: false, slot: null };
  const right = answered === ex.answer;
  return { done: right, wrong: !right, slot: `exercise-${ex.id}-${right ? 'right' : 'wrong'}` };
}

/** The slots an exercise reads: its question, its options, its feedback. */
export function exerciseSlots<P, M>(ex: ExerciseSpec<P, M>): string[] {
  if (ex.kind === 'state' || ex.kind === 'target') return [`exercise-${ex.id}`, `exercise-${ex.id}-done`];
  if (ex.kind === 'entry') return [`exercise-${ex.id}`];
  return [`exercise-${ex.id}`, ...ex.options.map((o) => `exercise-${ex.id}-${o}`), `exercise-${ex.id}-right`, `exercise-${ex.id}-wrong`];
}
