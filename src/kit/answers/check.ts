/**
 * A typed answer checked by value (issue 21, "Answer kinds"): a number, a vector, a quaternion
 * (q0 first, scalar first as everywhere here) or a 3×3 / 4×4 matrix, within the tolerance the
 * exercise states, up to the equivalences the maths allows where the exercise says so:
 * - `angle-360` / `angle-2pi`: an angle (a number) up to whole turns;
 * - `quaternion-sign`: q and −q are the same rotation (slide "Quaternion et rotation");
 * - `homogeneous-scale`: a homogeneous matrix or point up to a non-zero factor (P_h ~ w·P_h).
 * Marks are entry-wise: which entries are wrong, never what they should be. Pure: no DOM.
 *
 * Values are flat arrays in the order src/math stores them: a matrix column-major (`m[c*n + r]`),
 * as `Mat3`/`Mat4`; the fields are named as the slide writes a matrix, `e<row><column>` from 1
 * (`entryNames`), so e12 is m[n] (row 1, column 2), not m[1]: the trap of the column-major reading.
 */

export type AnswerKind = 'number' | 'vector' | 'quaternion' | 'matrix';
export type Equivalence = 'angle-360' | 'angle-2pi' | 'quaternion-sign' | 'homogeneous-scale';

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
 * An answer's spec, its size checked against its kind.
 * @throws when the size does not fit the kind (a matrix is 3×3 or 4×4, a quaternion has 4 entries)
 */
export function answerSpec(kind: AnswerKind, size: number, tolerance: number, equivalences: readonly Equivalence[] = []): AnswerSpec {
  const fits =
    kind === 'number' ? size === 1 : kind === 'vector' ? size >= 2 && size <= 4 : kind === 'quaternion' ? size === 4 : size === 9 || size === 16;
  if (!fits) throw new Error(`an answer of kind ${kind} cannot have ${size} entries`);
  if (!(tolerance >= 0) || !Number.isFinite(tolerance)) throw new Error(`tolerance must be finite and non-negative, got ${tolerance}`);
  if (equivalences.some((e) => e.startsWith('angle')) && kind !== 'number') throw new Error('an angle equivalence is for a number');
  if (equivalences.includes('quaternion-sign') && kind !== 'quaternion') throw new Error('quaternion-sign is for a quaternion');
  return { kind, size, tolerance, equivalences };
}

/** The side of a square matrix answer of `size` entries (3 or 4); 0 for the other kinds. */
export function matrixSide(spec: AnswerSpec): number {
  return spec.kind === 'matrix' ? Math.round(Math.sqrt(spec.size)) : 0;
}

/**
 * The fields' names, in the value's order: `e1`…`e4` for a vector or a quaternion (q0 is e1),
 * `e<row><col>` for a matrix (so the name of value index c·n + r is `e${r+1}${c+1}`), `e1` for a number.
 */
export function entryNames(spec: AnswerSpec): string[] {
  const n = matrixSide(spec);
  if (n === 0) return Array.from({ length: spec.size }, (_, i) => `e${i + 1}`);
  return Array.from({ length: spec.size }, (_, i) => `e${(i % n) + 1}${Math.floor(i / n) + 1}`);
}

/** The value's indices in reading order: row by row for a matrix (as the fields are laid out), else 0…size−1. */
export function readingOrder(spec: AnswerSpec): number[] {
  const n = matrixSide(spec);
  if (n === 0) return Array.from({ length: spec.size }, (_, i) => i);
  return Array.from({ length: spec.size }, (_, k) => (k % n) * n + Math.floor(k / n));
}

const offBy = (typed: readonly number[], right: readonly number[], tolerance: number): boolean[] =>
  typed.map((t, i) => !(Math.abs(t - right[i]!) <= tolerance));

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
  const tol = spec.tolerance;
  const eq = spec.equivalences ?? [];
  const candidates: boolean[][] = [offBy(typed, right, tol)];
  const turn = eq.includes('angle-360') ? 360 : eq.includes('angle-2pi') ? 2 * Math.PI : 0;
  if (turn > 0) {
    // the whole turns between them removed: the difference brought into (−turn/2, turn/2]
    const d = typed[0]! - right[0]!;
    const reduced = d - turn * Math.round(d / turn);
    candidates.push([!(Math.abs(reduced) <= tol)]);
  }
  if (eq.includes('quaternion-sign')) candidates.push(offBy(typed, right.map((x) => -x), tol));
  if (eq.includes('homogeneous-scale')) {
    // the factor s that brings the right answer closest to the typed one (least squares); s = 0 is
    // no equivalence (the zero matrix is no homogeneous matrix)
    const rr = right.reduce((s, x) => s + x * x, 0);
    const s = rr > 0 ? right.reduce((acc, x, i) => acc + x * typed[i]!, 0) / rr : 0;
    if (Math.abs(s) > 1e-9) candidates.push(offBy(typed.map((t) => t / s), right, tol));
  }
  const count = (w: readonly boolean[]) => w.filter(Boolean).length;
  const best = candidates.reduce((a, b) => (count(b) < count(a) ? b : a));
  return { right: count(best) === 0, wrong: best };
}
