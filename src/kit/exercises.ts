/**
 * Exercises: whether one is met and which text slot says so. Pure; src/kit/dom/exercises.ts
 * draws them. A 'state' exercise is met by the current parameters and model; a 'choice'
 * exercise by the option the learner picked.
 */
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
    };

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
  if (answered === null) return { done: false, wrong: false, slot: null };
  const right = answered === ex.answer;
  return { done: right, wrong: !right, slot: `exercise-${ex.id}-${right ? 'right' : 'wrong'}` };
}

/** The slots an exercise reads: its question, its options, its feedback. */
export function exerciseSlots<P, M>(ex: ExerciseSpec<P, M>): string[] {
  if (ex.kind === 'state') return [`exercise-${ex.id}`, `exercise-${ex.id}-done`];
  return [`exercise-${ex.id}`, ...ex.options.map((o) => `exercise-${ex.id}-${o}`), `exercise-${ex.id}-right`, `exercise-${ex.id}-wrong`];
}
