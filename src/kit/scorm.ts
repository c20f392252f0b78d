/**
 * What a lesson tells the LMS it runs in, through its SCORM 2004 API (found by scorm-find.ts,
 * which loads this module only then), from the page's outcomes (`OUTCOME_EVENT`):
 * - `Initialize("")` at once; `cmi.completion_status` "incomplete" (unless the LMS kept
 *   "completed"), then "completed" once every exercise of the lesson is done (answered right, or
 *   for a state exercise met, at least once);
 * - `cmi.score`: raw = the exercises done, min 0, max = the lesson's exercises, scaled = raw / max
 *   (and `cmi.progress_measure` the same);
 * - `cmi.success_status`: "passed" once the scaled score reaches the passing score (the LMS's
 *   `cmi.scaled_passing_score` when it gives one, else 1: every exercise done); "failed" when
 *   every exercise has been tried and the score is below it; "unknown" until then;
 * - each outcome as the next `cmi.interactions.n` (a journal: an exercise answered three times is
 *   three interactions with its id), `Commit("")` after each;
 * - what was done and tried in `cmi.suspend_data`, read back when the LMS resumes the attempt
 *   (`cmi.entry` "resume"), so the score and the completion go on from there;
 * - on `pagehide`: `cmi.exit` ("suspend" while incomplete, so the LMS keeps the attempt; "normal"
 *   once completed), `cmi.session_time`, `Terminate("")`.
 */
import { OUTCOME_EVENT, type OutcomeDetail } from './exercises';
import { evaluateExpression } from './answers/expression';

/** The part of the SCORM 2004 API a lesson calls (RTE 3.1: every call takes and returns strings). */
export interface ScormApi {
  Initialize(empty: ''): string;
  Terminate(empty: ''): string;
  GetValue(element: string): string;
  SetValue(element: string, value: string): string;
  Commit(empty: ''): string;
  GetLastError(): string;
}

/** What `cmi.suspend_data` holds: the exercises done and tried, by id. */
interface Kept {
  readonly v: 1;
  readonly done: readonly string[];
  readonly tried: readonly string[];
}

/** `cmi.suspend_data` read back: its ids, or none if it is not ours or broken. */
export function readKept(text: string): { done: string[]; tried: string[] } {
  try {
    const k = JSON.parse(text) as Partial<Kept>;
    const ids = (a: unknown) => (Array.isArray(a) ? a.filter((x): x is string => typeof x === 'string') : []);
    return k && k.v === 1 ? { done: ids(k.done), tried: ids(k.tried) } : { done: [], tried: [] };
  } catch {
    return { done: [], tried: [] };
  }
}

/** A number as SCORM's real(10,7) writes it: fixed notation, at most 7 decimals. */
export function scormDecimal(v: number): string {
  const fixed = (Math.round(v * 1e7) / 1e7).toFixed(7).replace(/\.?0+$/, '');
  return fixed === '-0' ? '0' : fixed;
}

/** A time as SCORM's time(second,10,0): ISO 8601 to the hundredth of a second, in UTC. */
export function scormTime(d: Date): string {
  return d.toISOString().replace(/(\.\d\d)\dZ$/, '$1Z');
}

/** A duration as SCORM's timeinterval(second,10,2): `PT…H…M…S`. */
export function scormDuration(ms: number): string {
  const s = Math.max(0, ms) / 1000;
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = s - h * 3600 - m * 60;
  return `PT${h}H${m}M${(Math.floor(sec * 100) / 100).toFixed(2)}S`;
}

/**
 * An outcome as an interaction's type and learner response, in that type's format:
 * a choice's option (`choice`); a number's value (`numeric`; `fill-in` with the text if it does
 * not evaluate); a vector's or quaternion's fields (`fill-in`, one string each, in reading order);
 * a matrix's fields as typed, `;` between them (`other`: 16 fields are more than a fill-in's 10);
 * a state met (`other`, "met").
 */
export function interactionOf(o: OutcomeDetail): { type: 'choice' | 'numeric' | 'fill-in' | 'other'; response: string } {
  if (o.kind === 'choice') return { type: 'choice', response: o.response };
  if (o.kind === 'state') return { type: 'other', response: o.response };
  const fields = o.response.split(';');
  if (o.answerKind === 'number') {
    const v = evaluateExpression(o.response);
    return 'value' in v && Number.isFinite(v.value) ? { type: 'numeric', response: scormDecimal(v.value) } : { type: 'fill-in', response: o.response.slice(0, 250) };
  }
  if (o.answerKind === 'matrix' || fields.length > 10) return { type: 'other', response: o.response.slice(0, 4000) };
  return { type: 'fill-in', response: fields.map((f) => f.slice(0, 250)).join('[,]') };
}

/** An interaction's id: the lesson's and the exercise's, as a URN. */
export const interactionId = (o: OutcomeDetail): string => `urn:transformations:${o.lesson}:${o.exercise}`;

/**
 * Reports to the LMS from now on.
 * @param api the LMS's API
 * @param early the outcomes told before this module was loaded
 * @param clock the time (tests hand in their own)
 */
export function startScorm(api: ScormApi, early: readonly OutcomeDetail[] = [], clock: () => Date = () => new Date()): void {
  const started = clock().getTime();
  if (api.Initialize('') !== 'true') return; // no session: the page works as outside an LMS
  const set = (element: string, value: string) => api.SetValue(element, value);
  const kept = api.GetValue('cmi.entry') === 'resume' ? readKept(api.GetValue('cmi.suspend_data')) : { done: [], tried: [] };
  const done = new Set(kept.done), tried = new Set(kept.tried);
  let count = Number(api.GetValue('cmi.interactions._count')) || 0;
  const passing = Number.parseFloat(api.GetValue('cmi.scaled_passing_score'));
  const threshold = Number.isFinite(passing) && passing >= -1 && passing <= 1 ? passing : 1;
  let completed = api.GetValue('cmi.completion_status') === 'completed';
  if (!completed) set('cmi.completion_status', 'incomplete');
  api.Commit('');

  let ended = false;
  const record = (o: OutcomeDetail) => {
    if (ended) return;
    tried.add(o.exercise);
    if (o.right) done.add(o.exercise);
    const n = `cmi.interactions.${count++}`;
    const { type, response } = interactionOf(o);
    set(`${n}.id`, interactionId(o));
    set(`${n}.type`, type);
    set(`${n}.learner_response`, response);
    set(`${n}.result`, o.right ? 'correct' : 'incorrect');
    set(`${n}.timestamp`, scormTime(clock()));
    const all = o.exercises.length;
    const raw = o.exercises.filter((id) => done.has(id)).length;
    const scaled = all ? raw / all : 0;
    set('cmi.score.min', '0');
    set('cmi.score.max', String(all));
    set('cmi.score.raw', String(raw));
    set('cmi.score.scaled', scormDecimal(scaled));
    set('cmi.progress_measure', scormDecimal(scaled));
    completed = all > 0 && raw === all;
    set('cmi.completion_status', completed ? 'completed' : 'incomplete');
    set('cmi.success_status', scaled >= threshold ? 'passed' : o.exercises.every((id) => tried.has(id)) ? 'failed' : 'unknown');
    set('cmi.suspend_data', JSON.stringify({ v: 1, done: [...done], tried: [...tried] } satisfies Kept));
    api.Commit('');
  };
  for (const o of early) record(o);
  addEventListener(OUTCOME_EVENT, (e) => record((e as CustomEvent<OutcomeDetail>).detail));

  addEventListener('pagehide', () => {
    if (ended) return;
    ended = true;
    set('cmi.exit', completed ? 'normal' : 'suspend');
    set('cmi.session_time', scormDuration(clock().getTime() - started));
    api.Terminate('');
  });
}
