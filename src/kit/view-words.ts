/**
 * The 3D view in words: what a lesson's view shows, as one or a few sentences made from its model
 * (lesson.ts, `describeView`), and the rule of when a page writes them. Pure: no DOM (the page's
 * wiring is page/view-words.ts).
 *
 * The description is the canvas's accessible description, kept current; after a change of the
 * parameters it is also said in a polite live region, at most once a `period` (a second) while the
 * parameters move: the first change at once, then one more after the period with the state as it
 * then is, so the last state is always said. A new step or language rewrites the description
 * without saying it (and empties the live region), as does the page's first state.
 */
import type { Lang } from './i18n';
import { frenchTypography } from './typography';

/**
 * A lesson's view in words: what its 3D view shows of this model at this step, in 1 to 3 short
 * sentences of plain text, in `lang`, numbers as the page writes them (src/kit/format.ts). The
 * French is printed as French by `viewText` (narrow no-break spaces before ; : ! ?, the apostrophe ’):
 * write plain spaces.
 */
export type DescribeView<M> = (model: M, lang: Lang, step: number) => string;

/** The description as the page shows it: the lesson's words, French printed as French. */
export function viewText<M>(describe: DescribeView<M>, model: M, lang: Lang, step: number): string {
  const text = describe(model, lang, step);
  return lang === 'fr' ? frenchTypography(text) : text;
}

/** The live region is written at most once in this many milliseconds while the parameters move. */
export const ANNOUNCE_PERIOD = 1000;

export interface ViewWordsInputs {
  /** The description of the view as it is now; called only when something is written. */
  readonly text: () => string;
  /** Write the description (the element the canvas's aria-describedby names). */
  readonly describe: (text: string) => void;
  /** Write the live region. */
  readonly announce: (text: string) => void;
  /** The time in milliseconds, and a timer (`performance.now`, `setTimeout` in the page; by hand in tests). */
  readonly now: () => number;
  readonly later: (fn: () => void, ms: number) => void;
  readonly period?: number;
}

export interface ViewWords {
  /**
   * The view changed. `announce`: parameters moved (said in the live region, throttled); else a
   * new step, a new language or the first state (the description alone, at once).
   */
  changed(announce: boolean): void;
}

export function viewWords(i: ViewWordsInputs): ViewWords {
  const period = i.period ?? ANNOUNCE_PERIOD;
  let said = -Infinity; // when the live region was last written (or found already saying it)
  let waiting = false;
  let last = '';
  const write = (announce: boolean) => {
    const text = i.text();
    i.describe(text);
    if (!announce) {
      // what the live region last said is not left there in another language or for another step
      if (last) i.announce((last = ''));
      return;
    }
    said = i.now();
    if (text !== last) i.announce((last = text));
  };
  return {
    changed(announce) {
      if (!announce) return write(false);
      if (waiting) return; // the write already waiting will read the state as it is then
      const wait = said + period - i.now();
      if (wait <= 0) return write(true);
      waiting = true;
      i.later(() => {
        waiting = false;
        write(true);
      }, wait);
    },
  };
}
