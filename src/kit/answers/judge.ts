/**
 * An entry exercise's answer judged: each field read (expression.ts), the whole checked
 * (check.ts) and, when wrong, diagnosed (mistakes.ts), with the words to say it (words.ts).
 * The page loads this module when a learner first checks an answer (dom/entry-exercise.ts), so
 * the parser is not in the JavaScript a lesson loads before its 3D view. Pure: no DOM.
 */
import type { EntryExerciseSpec, Givens } from '../exercises';
import type { Lang } from '../i18n';
import { checkAnswer } from './check';
import { evaluateExpression, type ExpressionError } from './expression';
import { diagnose, type MistakeName } from './mistakes';
import { answerWords } from './words';

export type Judged =
  /** Some fields could not be read: which (value order) and why; nothing is judged. */
  | { readonly kind: 'unread'; readonly errors: readonly { readonly index: number; readonly error: ExpressionError['error'] }[] }
  | { readonly kind: 'judged'; readonly right: boolean; readonly wrong: readonly boolean[]; readonly mistake: MistakeName | null };

/**
 * Judges what the fields hold.
 * @param ex the exercise
 * @param given its givens (for the page's seed)
 * @param texts each field's text, in the value's order (check.ts's `entryNames`)
 */
export function judge(ex: EntryExerciseSpec, given: Givens, texts: readonly string[]): Judged {
  const read = texts.map((t) => evaluateExpression(t));
  const errors = read.flatMap((r, index) => ('error' in r ? [{ index, error: r.error }] : []));
  if (errors.length) return { kind: 'unread', errors };
  const typed = read.map((r) => ('value' in r ? r.value : NaN));
  const right = ex.right(given);
  const checked = checkAnswer(ex.answer, right, typed);
  const mistake = checked.right ? null : diagnose(ex.answer, right, typed, ex.mistakes, given);
  return { kind: 'judged', right: checked.right, wrong: checked.wrong, mistake };
}

/**
 * What the feedback says, as plain text: the verdict, how many entries are off, the mistake in
 * words; or, for fields not read, each one's name (from `fieldName`) and why.
 */
export function feedbackText(judged: Judged, lang: Lang, fieldName: (index: number) => string, fieldError: (field: string, error: string) => string, order: readonly number[] = []): string[] {
  const w = answerWords[lang];
  if (judged.kind === 'unread') {
    // in reading order (a matrix row by row); the empty fields counted in one line, not named one by one
    const rank = (i: number) => (order.includes(i) ? order.indexOf(i) : i);
    const named = judged.errors.filter((e) => e.error !== 'empty').sort((a, b) => rank(a.index) - rank(b.index));
    const empty = judged.errors.length - named.length;
    const capital = (t: string) => t.charAt(0).toUpperCase() + t.slice(1);
    const lines = named.map(({ index, error }) => fieldError(capital(fieldName(index)), w.fieldErrors[error]));
    if (empty === 1 && judged.errors.length === 1) return [fieldError(capital(fieldName(judged.errors[0]!.index)), w.fieldErrors.empty)];
    return empty > 0 ? [...lines, w.emptyFields(empty)] : lines;
  }
  if (judged.right) return [w.right];
  const off = judged.wrong.filter(Boolean).length;
  return [w.wrong, ...(judged.mistake ? [w.mistakes[judged.mistake]] : []), ...(judged.wrong.length > 1 && off > 0 ? [w.entriesOff(off)] : [])];
}
