/**
 * Diagnosis (issue 21): an exercise lists the mistakes a student is likely to make, each as a
 * function of the right answer and the exercise's givens; the kit computes each wrong answer and
 * names the one the student's answer matches (by the exercise's own check: its tolerance and
 * equivalences). Pure: no DOM.
 *
 * The generic ones, functions of the right answer alone, are here (`transposed`, `inverse`,
 * `negated`, `storageAsRows`); the others need the givens and are written by the exercise with
 * src/math (`order`: the product taken the other way, `sign`: one sine's sign, `half-angle`: θ for
 * θ/2 or the reverse, `degrees`: the degrees read as radians).
 */
import type { Mat3, Mat4 } from '../../math/types';
import { invert, transpose } from '../../math/mat4';
import { invert3, transpose3 } from '../../math/mat3';
import { checkAnswer, type AnswerSpec } from './check';

export const MISTAKES = ['transposed', 'inverse', 'order', 'sign', 'half-angle', 'degrees', 'storage', 'negated'] as const;
export type MistakeName = (typeof MISTAKES)[number];

/** A likely mistake: its name and the answer it gives; null when it gives none (e.g. no inverse). */
export interface Mistake<G> {
  readonly name: MistakeName;
  readonly answer: (right: readonly number[], given: G) => readonly number[] | null;
}

const asMatrix = (right: readonly number[]): Mat3 | Mat4 => Float64Array.from(right);

/** The transpose of a matrix answer (rows and columns swapped). */
export function transposedOf(right: readonly number[]): number[] {
  const m = asMatrix(right);
  return Array.from(right.length === 9 ? transpose3(m) : transpose(m));
}

/** The inverse of a matrix answer, or null for a singular one. */
export function inverseOf(right: readonly number[]): number[] | null {
  const m = asMatrix(right);
  const inv = right.length === 9 ? invert3(m) : invert(m);
  return inv ? Array.from(inv) : null;
}

/** The generic mistakes (functions of the right answer alone), to list in an exercise. */
export const generic = {
  transposed: { name: 'transposed', answer: (r) => (r.length === 9 || r.length === 16 ? transposedOf(r) : null) } as Mistake<unknown>,
  inverse: { name: 'inverse', answer: (r) => (r.length === 9 || r.length === 16 ? inverseOf(r) : null) } as Mistake<unknown>,
  negated: { name: 'negated', answer: (r) => r.map((x) => -x) } as Mistake<unknown>,
  /**
   * The 16 (or 9) stored floats, column-major, read as rows: the transpose written from the
   * memory array. For an exercise that shows the array (the matrices' "memory" reading).
   */
  storageAsRows: { name: 'storage', answer: (r) => (r.length === 9 || r.length === 16 ? transposedOf(r) : null) } as Mistake<unknown>,
} as const;

/**
 * The mistake a wrong answer matches, or null.
 * A mistake that gives the right answer itself (a symmetric matrix's transpose, the sign of a zero
 * vector) cannot be told apart and is skipped; the first listed wins among the others.
 * @param spec the exercise's check (tolerance, equivalences)
 * @param right the right answer
 * @param typed the student's answer
 * @param mistakes the exercise's likely mistakes, most likely first
 * @param given the exercise's givens, passed to each mistake
 */
export function diagnose<G>(spec: AnswerSpec, right: readonly number[], typed: readonly number[], mistakes: readonly Mistake<G>[], given: G): MistakeName | null {
  if (checkAnswer(spec, right, typed).right) return null;
  for (const m of mistakes) {
    const wrong = m.answer(right, given);
    if (!wrong || wrong.length !== spec.size || !wrong.every(Number.isFinite)) continue;
    if (checkAnswer(spec, right, wrong).right) continue;
    if (checkAnswer(spec, wrong, typed).right) return m.name;
  }
  return null;
}
