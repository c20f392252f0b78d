// Exercises: met or not, and which slot gives the feedback.
import { describe, expect, it } from 'vitest';
import { exerciseFeedback, exerciseSlots } from '../../../src/kit/exercises';
import type { ExerciseSpec } from '../../../src/kit/lesson';

const state: ExerciseSpec<{ x: number }, { y: number }> = { id: 'big', kind: 'state', check: (p, m) => p.x + m.y > 10 };
const pick: ExerciseSpec<unknown, unknown> = { id: 'which', kind: 'choice', options: ['a', 'b'], answer: 'b' };

describe('exerciseFeedback', () => {
  it('a state exercise is met by the parameters and the model', () => {
    expect(exerciseFeedback(state, { x: 5 }, { y: 6 }, null)).toEqual({ done: true, wrong: false, slot: 'exercise-big-done' });
    expect(exerciseFeedback(state, { x: 5 }, { y: 5 }, null)).toEqual({ done: false, wrong: false, slot: null });
  });

  it('a choice exercise: nothing before an answer, then right or wrong', () => {
    expect(exerciseFeedback(pick, null, null, null)).toEqual({ done: false, wrong: false, slot: null });
    expect(exerciseFeedback(pick, null, null, 'a')).toEqual({ done: false, wrong: true, slot: 'exercise-which-wrong' });
    expect(exerciseFeedback(pick, null, null, 'b')).toEqual({ done: true, wrong: false, slot: 'exercise-which-right' });
  });
});

describe('exerciseSlots', () => {
  it('lists the question, the options and the feedback slots', () => {
    expect(exerciseSlots(state)).toEqual(['exercise-big', 'exercise-big-done']);
    expect(exerciseSlots(pick)).toEqual(['exercise-which', 'exercise-which-a', 'exercise-which-b', 'exercise-which-right', 'exercise-which-wrong']);
  });
});
