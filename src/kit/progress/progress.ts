/**
 * A learner's progress (issue 21, "progress, kept and never lost"): per lesson, per exercise,
 * whether it was ever done (a state met, the right option chosen, a right answer typed), how many
 * outcomes were told, and the last answer with its verdict (for a typed answer, the seed and the
 * givens it answered). Kept in localStorage as JSON under a versioned schema (storage.ts) and
 * exported or imported as the same JSON. Pure: no DOM, no storage; the time is handed in.
 *
 * Reading is strict: a text that is not exactly this schema's (broken JSON, a field of the wrong
 * kind, another version) is never half-read: `parseProgress` says why, and the caller sets the
 * text aside (storage.ts keeps it under another key) and starts afresh, so nothing is lost and
 * nothing crashes.
 */
import type { Givens, OutcomeDetail } from '../exercises';
import { isSeed } from '../seed-rule';

/** What the JSON says it is: a stray file of another kind is told apart from ours. */
export const PROGRESS_SCHEMA = 'transformations-progress';
/** This schema's version: a text of another one is set aside, not read (there is no older one to migrate). */
export const PROGRESS_VERSION = 1;

/** The last answer given to an exercise and its verdict. */
export interface LastAnswer {
  readonly right: boolean;
  /** As the page told it (OutcomeDetail.response): the option, the fields' texts joined by ';', or 'met'. */
  readonly response: string;
  /** When (ms since 1970, UTC). */
  readonly at: number;
  /** A typed answer's seed and the givens it was for. */
  readonly seed?: string;
  readonly given?: Givens;
}

export interface ExerciseProgress {
  /** Ever right (or met). */
  readonly done: boolean;
  /** How many outcomes were told: answers judged, options picked, times a state was met. */
  readonly attempts: number;
  readonly last: LastAnswer;
}

export interface LessonProgress {
  /** The lesson's exercise ids, in order, as its page last told them. */
  readonly ids: readonly string[];
  readonly exercises: Readonly<Record<string, ExerciseProgress>>;
}

export interface Progress {
  readonly schema: typeof PROGRESS_SCHEMA;
  readonly version: typeof PROGRESS_VERSION;
  readonly lessons: Readonly<Record<string, LessonProgress>>;
}

/** Why a text is not a progress of this schema. */
export type Unreadable = 'json' | 'schema' | 'version' | 'shape';

export type Parsed = { readonly ok: true; readonly progress: Progress } | { readonly ok: false; readonly why: Unreadable };

/** Bounds that keep a record small and a hostile file harmless. */
export const LIMITS = { name: 64, response: 500, seed: 32, givens: 16, ids: 100, lessons: 100 } as const;

export const emptyProgress = (): Progress => ({ schema: PROGRESS_SCHEMA, version: PROGRESS_VERSION, lessons: {} });

const NAME = /^[A-Za-z0-9_-]{1,64}$/;
const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
// (`__proto__` is no lesson's or exercise's name: as a key it would reach an object's prototype)
const isName = (v: unknown): v is string => typeof v === 'string' && NAME.test(v) && v !== '__proto__';
const isCount = (v: unknown): v is number => typeof v === 'number' && Number.isSafeInteger(v) && v >= 0;
const isTime = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v) && v >= 0;
/** A record's own value (a lesson named `toString` is not the prototype's function). */
export const own = <T>(o: Readonly<Record<string, T>>, k: string): T | undefined => (Object.hasOwn(o, k) ? o[k] : undefined);
const only = (o: Record<string, unknown>, keys: readonly string[]) => Object.keys(o).every((k) => keys.includes(k));

function isGivens(v: unknown): v is Givens {
  if (!isObject(v)) return false;
  const entries = Object.entries(v);
  return entries.length <= LIMITS.givens && entries.every(([k, x]) => isName(k) && typeof x === 'number' && Number.isFinite(x));
}

function readLast(v: unknown): LastAnswer | null {
  if (!isObject(v) || !only(v, ['right', 'response', 'at', 'seed', 'given'])) return null;
  if (typeof v.right !== 'boolean' || typeof v.response !== 'string' || v.response.length > LIMITS.response || !isTime(v.at)) return null;
  if (v.seed !== undefined && !isSeed(v.seed)) return null;
  if (v.given !== undefined && !isGivens(v.given)) return null;
  return lastAnswer(v.right, v.response, v.at, v.seed as string | undefined, v.given as Givens | undefined);
}

/** A LastAnswer with its optional fields only when they are there (so a round trip is exact). */
function lastAnswer(right: boolean, response: string, at: number, seed?: string, given?: Givens): LastAnswer {
  return { right, response, at, ...(seed !== undefined ? { seed } : {}), ...(given !== undefined ? { given: { ...given } } : {}) };
}

function readExercise(v: unknown): ExerciseProgress | null {
  if (!isObject(v) || !only(v, ['done', 'attempts', 'last'])) return null;
  if (typeof v.done !== 'boolean' || !isCount(v.attempts) || v.attempts < 1) return null;
  const last = readLast(v.last);
  // a done exercise may have a wrong last answer; a right last answer means done
  if (!last || (last.right && !v.done)) return null;
  return { done: v.done, attempts: v.attempts, last };
}

function readLesson(v: unknown): LessonProgress | null {
  if (!isObject(v) || !only(v, ['ids', 'exercises'])) return null;
  if (!Array.isArray(v.ids) || v.ids.length > LIMITS.ids || !v.ids.every(isName) || new Set(v.ids).size !== v.ids.length) return null;
  if (!isObject(v.exercises) || Object.keys(v.exercises).length > LIMITS.ids) return null;
  const exercises: Record<string, ExerciseProgress> = {};
  for (const [id, e] of Object.entries(v.exercises)) {
    const read = isName(id) ? readExercise(e) : null;
    if (!read) return null;
    exercises[id] = read;
  }
  return { ids: [...(v.ids as string[])], exercises };
}

/** A value (JSON already parsed) read as a progress, or why it is not one. */
export function readProgress(v: unknown): Parsed {
  if (!isObject(v) || v.schema !== PROGRESS_SCHEMA) return { ok: false, why: 'schema' };
  if (v.version !== PROGRESS_VERSION) return { ok: false, why: 'version' };
  if (!only(v, ['schema', 'version', 'lessons']) || !isObject(v.lessons) || Object.keys(v.lessons).length > LIMITS.lessons) return { ok: false, why: 'shape' };
  const lessons: Record<string, LessonProgress> = {};
  for (const [slug, l] of Object.entries(v.lessons)) {
    const read = isName(slug) ? readLesson(l) : null;
    if (!read) return { ok: false, why: 'shape' };
    lessons[slug] = read;
  }
  return { ok: true, progress: { schema: PROGRESS_SCHEMA, version: PROGRESS_VERSION, lessons } };
}

/** A text (what storage or a file holds) read as a progress, or why it is not one. Never throws. */
export function parseProgress(text: string): Parsed {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return { ok: false, why: 'json' };
  }
  return readProgress(v);
}

/** The text kept and exported: JSON, indented so a curious student can read the file. */
export const serialiseProgress = (p: Progress): string => JSON.stringify(p, null, 1);

const clip = (s: string, n: number) => (s.length > n ? s.slice(0, n) : s);

/**
 * The progress with one outcome recorded.
 * @param p the progress so far
 * @param o what the page told (OUTCOME_EVENT's detail)
 * @param at the time, ms since 1970
 * @returns the new progress (p unchanged), or p itself when the outcome cannot be kept (a name out of this schema)
 */
export function recordOutcome(p: Progress, o: OutcomeDetail, at: number): Progress {
  if (!isName(o.lesson) || !isName(o.exercise) || !isTime(at)) return p;
  const lesson = own(p.lessons, o.lesson);
  if (!lesson && Object.keys(p.lessons).length >= LIMITS.lessons) return p;
  const ids = o.exercises.every(isName) && o.exercises.length <= LIMITS.ids && new Set(o.exercises).size === o.exercises.length ? [...o.exercises] : [...(lesson?.ids ?? [])];
  const before = lesson ? own(lesson.exercises, o.exercise) : undefined;
  if (!before && Object.keys(lesson?.exercises ?? {}).length >= LIMITS.ids) return p;
  const seed = isSeed(o.seed) ? o.seed : undefined;
  const given = o.given !== undefined && isGivens(o.given) ? o.given : undefined;
  const exercise: ExerciseProgress = {
    done: (before?.done ?? false) || o.right,
    attempts: Math.min((before?.attempts ?? 0) + 1, Number.MAX_SAFE_INTEGER),
    last: lastAnswer(o.right, clip(o.response, LIMITS.response), at, seed, given),
  };
  return { ...p, lessons: { ...p.lessons, [o.lesson]: { ids, exercises: { ...lesson?.exercises, [o.exercise]: exercise } } } };
}

/** The exercises of a lesson done before (the page marks them). */
export function doneIds(p: Progress, slug: string): string[] {
  const kept = own(p.lessons, slug)?.exercises ?? {};
  return Object.keys(kept).filter((id) => kept[id]!.done);
}


/**
 * A typed answer kept for an entry exercise, to put back in its fields after a reload: the
 * last answer's texts in reading order (as the page told them, joined by ';'), only when it was
 * typed for the same seed and the same givens (another seed's answer is not this exercise's),
 * and only when it splits into as many texts as the exercise has fields; else null.
 */
export function keptTexts(p: Progress, slug: string, exercise: string, seed: string, given: Givens, fields: number): string[] | null {
  const last = own(own(p.lessons, slug)?.exercises ?? {}, exercise)?.last;
  if (!last || last.seed !== seed || !last.given) return null;
  const a = Object.keys(last.given), b = Object.keys(given);
  if (a.length !== b.length || b.some((k) => own(last.given!, k) !== given[k])) return null;
  const texts = last.response.split(';');
  return texts.length === fields ? texts : null;
}
