/**
 * A typed answer checked by value (issue 21, "Answer kinds"): a number, a vector, a quaternion
 * (q0 first, scalar first as everywhere here) or a 3×3 / 4×4 matrix, within the tolerance the
 * exercise states, up to the equivalences the maths allows where the exercise says so:
 * - `angle-360` / `angle-2pi`: an angle (a number) up to whole turns;
 * - `quaternion-sign`: q and −q are the same rotation (slide "Quaternion et rotation");
 * - `homogeneous-scale`: a homogeneous matrix or point up to a non-zero factor (P_h ~ w·P_h).
 * Each kind is a module of its own (kinds/: its sizes, fields, reading order, equivalences);
 * this one holds them. Marks are entry-wise: which entries are wrong, never what they should be.
 * Pure: no DOM.
 *
 * Values are flat arrays in the order src/math stores them: a matrix column-major (`m[c*n + r]`),
 * as `Mat3`/`Mat4`; the fields are named as the slide writes a matrix, `e<row><column>` from 1
 * (`entryNames`), so e12 is m[n] (row 1, column 2), not m[1]: the trap of the column-major reading.
 */
import type { AnswerKind, AnswerKindModule, Equivalence } from './kinds/kind';
import { numberAnswer } from './kinds/number';
import { vectorAnswer } from './kinds/vector';
import { quaternionAnswer } from './kinds/quaternion';
import { matrixAnswer, sideOf } from './kinds/matrix';

export type { AnswerKind, Equivalence } from './kinds/kind';

/** Every answer kind, by name. */
export const ANSWER_KINDS: Readonly<Record<AnswerKind, AnswerKindModule>> = {
  number: numberAnswer,
  vector: vectorAnswer,
  quaternion: quaternionAnswer,
  matrix: matrixAnswer,
};

/** What an entry exercise asks for and how it is checked. */
export interface AnswerSpec {
  readonly kind: AnswerKind;
  /** Entries: 1 for a number, 2–4 for a vector, 4 for a quaternion, 9 or 16 for a matrix. */
  readonly size: number;
  /** The largest difference accepted on each entry (absolute; after the equivalence is applied). */
  readonly tolerance: number;
  readonly equivalences?: readonly Equivalence[];
}

/** The verdict on an answer: right or not, and, entry by entry (in the value's order), which are off. */
export interface Checked {
  readonly right: boolean;
  readonly wrong: readonly boolean[];
}

/**
 * An answer's spec, its size and equivalences checked against its kind.
 * @throws when the size does not fit the kind (a matrix is 3×3 or 4×4, a quaternion has 4
 * entries), when the tolerance is not finite and ≥ 0, or an equivalence is not the kind's
 */
export function answerSpec(kind: AnswerKind, size: number, tolerance: number, equivalences: readonly Equivalence[] = []): AnswerSpec {
  const k = ANSWER_KINDS[kind];
  if (!k.fits(size)) throw new Error(`an answer of kind ${kind} cannot have ${size} entries`);
  if (!(tolerance >= 0) || !Number.isFinite(tolerance)) throw new Error(`tolerance must be finite and non-negative, got ${tolerance}`);
  for (const e of equivalences) if (!k.equivalences.includes(e)) throw new Error(`${e} is no equivalence of a ${kind} answer (${k.equivalences.join(', ')})`);
  return { kind, size, tolerance, equivalences };
}

/** The side of a square matrix answer of `size` entries (3 or 4); 0 for the other kinds. */
export function matrixSide(spec: AnswerSpec): number {
  return spec.kind === 'matrix' ? sideOf(spec.size) : 0;
}

/**
 * The fields' names, in the value's order: `e1`…`e4` for a vector or a quaternion (q0 is e1),
 * `e<row><col>` for a matrix (so the name of value index c·n + r is `e${r+1}${c+1}`), `e1` for a number.
 */
export function entryNames(spec: AnswerSpec): string[] {
  return ANSWER_KINDS[spec.kind].names(spec.size);
}

/** The value's indices in reading order: row by row for a matrix (as the fields are laid out), else 0…size−1. */
export function readingOrder(spec: AnswerSpec): number[] {
  return ANSWER_KINDS[spec.kind].readingOrder(spec.size);
}

/**
 * Checks an answer.
 * @param spec what is asked
 * @param right the right answer (flat, in the value's order)
 * @param typed what the student's fields read (finite numbers, as many as `spec.size`)
 * @returns right or not, and which entries are off (after the closest equivalent is chosen)
 * @throws when the arrays do not have `spec.size` entries
 */
export function checkAnswer(spec: AnswerSpec, right: readonly number[], typed: readonly number[]): Checked {
  if (right.length !== spec.size || typed.length !== spec.size) throw new Error(`an answer has ${spec.size} entries`);
  const candidates = ANSWER_KINDS[spec.kind].marks(right, typed, spec.tolerance, spec.equivalences ?? []);
  const count = (w: readonly boolean[]) => w.filter(Boolean).length;
  const best = candidates.reduce((a, b) => (count(b) < count(a) ? b : a));
  return { right: count(best) === 0, wrong: best };
}
