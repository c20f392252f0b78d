/**
 * A vector answer: 2 to 4 fields, e1…e4 in order (a point, a direction, a homogeneous point).
 * Equivalence: `homogeneous-scale`, a homogeneous point up to a non-zero factor (P_h ~ w·P_h).
 */
import { listNames, listOrder, offBy, upToScale, type AnswerKindModule } from './kind';

export const vectorAnswer: AnswerKindModule = {
  kind: 'vector',
  fits: (size) => size >= 2 && size <= 4,
  equivalences: ['homogeneous-scale'],
  names: listNames,
  readingOrder: listOrder,
  marks: (right, typed, tolerance, equivalences) => [
    offBy(typed, right, tolerance),
    ...(equivalences.includes('homogeneous-scale') ? upToScale(right, typed, tolerance) : []),
  ],
};
