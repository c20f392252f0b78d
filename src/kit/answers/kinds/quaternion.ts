/**
 * A quaternion answer: 4 fields, e1…e4 = q0, q1, q2, q3 (scalar first, as everywhere here).
 * Equivalence: `quaternion-sign`, q and −q are the same rotation (slide "Quaternion et rotation").
 */
import { listNames, listOrder, offBy, type AnswerKindModule } from './kind';

export const quaternionAnswer: AnswerKindModule = {
  kind: 'quaternion',
  fits: (size) => size === 4,
  equivalences: ['quaternion-sign'],
  names: listNames,
  readingOrder: listOrder,
  marks: (right, typed, tolerance, equivalences) => [
    offBy(typed, right, tolerance),
    ...(equivalences.includes('quaternion-sign') ? [offBy(typed, right.map((x) => -x), tolerance)] : []),
  ],
};
