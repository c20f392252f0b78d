/**
 * A matrix answer, 3×3 or 4×4: the value column-major as src/math stores it (`m[c·n + r]`), the
 * fields named as the slide writes a matrix, `e<row><column>` from 1, and laid out row by row.
 * So e12 is m[n] (row 1, column 2), not m[1]: the trap of the column-major reading
 * (src/math/types.ts). Equivalence: `homogeneous-scale`, a homogeneous matrix up to a non-zero
 * factor (M_P and d·M_P are the same projection).
 */
import { offBy, upToScale, type AnswerKindModule } from './kind';

/** The side of a square matrix of `size` entries (3 or 4). */
export const sideOf = (size: number): number => Math.round(Math.sqrt(size));

export const matrixAnswer: AnswerKindModule = {
  kind: 'matrix',
  fits: (size) => size === 9 || size === 16,
  equivalences: ['homogeneous-scale'],
  names(size) {
    const n = sideOf(size);
    return Array.from({ length: size }, (_, i) => `e${(i % n) + 1}${Math.floor(i / n) + 1}`);
  },
  readingOrder(size) {
    const n = sideOf(size);
    return Array.from({ length: size }, (_, k) => (k % n) * n + Math.floor(k / n));
  },
  marks: (right, typed, tolerance, equivalences) => [
    offBy(typed, right, tolerance),
    ...(equivalences.includes('homogeneous-scale') ? upToScale(right, typed, tolerance) : []),
  ],
};
