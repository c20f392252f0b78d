/**
 * What an answer kind is (issue 21, "Answer kinds in the kit, one module each"): the sizes it
 * takes, its fields' names and reading order, the equivalences it allows and how they widen
 * the check. One module per kind (number.ts, vector.ts, quaternion.ts, matrix.ts), as the
 * parameter kinds are (src/kit/params/); check.ts holds them and checks an answer through its
 * kind. The 'choice' kind of exercise needs none of this: its answer is an option's name
 * (src/kit/exercises.ts). Pure: no DOM.
 */

export type AnswerKind = 'number' | 'vector' | 'quaternion' | 'matrix';
export type Equivalence = 'angle-360' | 'angle-2pi' | 'quaternion-sign' | 'homogeneous-scale';

export interface AnswerKindModule {
  readonly kind: AnswerKind;
  /** Whether an answer of this kind can have `size` entries. */
  fits(size: number): boolean;
  /** The equivalences an exercise may ask for with this kind. */
  readonly equivalences: readonly Equivalence[];
  /** The fields' names, in the value's order. */
  names(size: number): string[];
  /** The value's indices in the order the fields are laid out and read. */
  readingOrder(size: number): number[];
  /**
   * The entry-wise marks of every reading the equivalences allow (the plain one first): check.ts
   * keeps the one with the fewest entries off.
   */
  marks(right: readonly number[], typed: readonly number[], tolerance: number, equivalences: readonly Equivalence[]): boolean[][];
}

/** Entry by entry, whether the typed value is off the right one by more than the tolerance. */
export const offBy = (typed: readonly number[], right: readonly number[], tolerance: number): boolean[] =>
  typed.map((t, i) => !(Math.abs(t - right[i]!) <= tolerance));

/** The fields e1…e<size>, read in order: a number, a vector, a quaternion. */
export const listNames = (size: number): string[] => Array.from({ length: size }, (_, i) => `e${i + 1}`);
export const listOrder = (size: number): number[] => Array.from({ length: size }, (_, i) => i);

/**
 * Up to a non-zero factor (homogeneous coordinates, P_h ~ w·P_h): the marks of the typed answer
 * divided by the factor s that brings the right one closest to it (least squares), or none when
 * s is 0 (the zero matrix or point is no homogeneous one).
 */
export function upToScale(right: readonly number[], typed: readonly number[], tolerance: number): boolean[][] {
  const rr = right.reduce((s, x) => s + x * x, 0);
  const s = rr > 0 ? right.reduce((acc, x, i) => acc + x * typed[i]!, 0) / rr : 0;
  return Math.abs(s) > 1e-9 ? [offBy(typed.map((t) => t / s), right, tolerance)] : [];
}
