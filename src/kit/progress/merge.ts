/**
 * What the home page does with progresses (progress.ts), apart so a lesson page's recorder does
 * not load it: merging an import, a card's count, a file read for an import. Pure.
 */
import { PROGRESS_SCHEMA, PROGRESS_VERSION, own, parseProgress, type ExerciseProgress, type LastAnswer, type LessonProgress, type Progress, type Unreadable } from './progress';

const later = (a: LastAnswer, b: LastAnswer): LastAnswer => {
  if (a.at !== b.at) return a.at > b.at ? a : b;
  // the same moment: a fixed choice, so that merging is the same either way round
  return JSON.stringify(a) >= JSON.stringify(b) ? a : b;
};

function mergeExercise(a: ExerciseProgress | undefined, b: ExerciseProgress | undefined): ExerciseProgress {
  if (!a) return b!;
  if (!b) return a;
  return { done: a.done || b.done, attempts: Math.max(a.attempts, b.attempts), last: later(a.last, b.last) };
}

/**
 * Two progresses as one (an import into a browser that has its own): nothing either has is lost.
 * An exercise is done if done in either; its attempts are the larger count (not the sum: importing
 * the same file twice changes nothing); its last answer is the later one. A lesson's ids are the
 * ones its page told last of the two (the more recent record). Commutative, associative, idempotent.
 */
export function mergeProgress(a: Progress, b: Progress): Progress {
  const lessons: Record<string, LessonProgress> = {};
  for (const slug of [...new Set([...Object.keys(a.lessons), ...Object.keys(b.lessons)])].sort()) {
    const la = own(a.lessons, slug), lb = own(b.lessons, slug);
    if (!la || !lb) {
      lessons[slug] = (la ?? lb)!;
      continue;
    }
    const exercises: Record<string, ExerciseProgress> = {};
    for (const id of [...new Set([...Object.keys(la.exercises), ...Object.keys(lb.exercises)])].sort()) exercises[id] = mergeExercise(own(la.exercises, id), own(lb.exercises, id));
    const newest = (l: LessonProgress) => Math.max(-1, ...Object.values(l.exercises).map((e) => e.last.at));
    const na = newest(la), nb = newest(lb);
    const ids = na !== nb ? (na > nb ? la.ids : lb.ids) : JSON.stringify(la.ids) >= JSON.stringify(lb.ids) ? la.ids : lb.ids;
    lessons[slug] = { ids, exercises };
  }
  return { schema: PROGRESS_SCHEMA, version: PROGRESS_VERSION, lessons };
}

/**
 * A lesson's count for its card: how many of its exercises are done, of how many. Only the
 * exercises the lesson has now count (one since removed from it does not).
 * @param ids the lesson's exercise ids, as the build read them from the lesson (exercise-ids.ts)
 */
export function lessonCount(p: Progress, slug: string, ids: readonly string[]): { done: number; total: number } {
  const kept = own(p.lessons, slug)?.exercises ?? {};
  return { done: ids.filter((id) => own(kept, id)?.done === true).length, total: ids.length };
}

/** How much a progress holds: lessons with a record, exercises done. */
export function progressSize(p: Progress): { lessons: number; done: number } {
  const lessons = Object.values(p.lessons);
  return { lessons: lessons.length, done: lessons.reduce((n, l) => n + Object.values(l.exercises).filter((e) => e.done).length, 0) };
}

/** The largest file an import reads (a progress of every lesson is a few tens of kB). */
export const IMPORT_MAX_BYTES = 1_000_000;

/** Why an imported file is refused: too large, or not a progress of this schema (Unreadable). */
export type ImportRefusal = 'size' | Unreadable;

/** A file's text, read for an import: its progress, or why it is refused (nothing is changed then). */
export function readImport(text: string, bytes: number): { ok: true; progress: Progress } | { ok: false; why: ImportRefusal } {
  if (bytes > IMPORT_MAX_BYTES) return { ok: false, why: 'size' };
  return parseProgress(text);
}
