/**
 * A number answer: one field, e1. Equivalences: an angle up to whole turns, 360° (`angle-360`)
 * or 2π (`angle-2pi`): 390° is 30°.
 */
import { listNames, listOrder, offBy, type AnswerKindModule } from './kind';

export const numberAnswer: AnswerKindModule = {
  kind: 'number',
  fits: (size) => size === 1,
  equivalences: ['angle-360', 'angle-2pi'],
  names: listNames,
  readingOrder: listOrder,
  marks(right, typed, tolerance, equivalences) {
    const out = [offBy(typed, right, tolerance)];
    const turn = equivalences.includes('angle-360') ? 360 : equivalences.includes('angle-2pi') ? 2 * Math.PI : 0;
    if (turn > 0) {
      // the whole turns between them removed: the difference brought into (−turn/2, turn/2]
      const d = typed[0]! - right[0]!;
      out.push([!(Math.abs(d - turn * Math.round(d / turn)) <= tolerance)]);
    }
    return out;
  },
};
