// When the page writes the view in words (src/kit/view-words.ts): the description at once on the
// first state, a new step or a new language, never said then; after the parameters move, said at
// most once a period, the first change at once and one more after the period with the state as it
// then is; the string made only when something is written. A clock and a timer driven by hand.
import { describe, expect, it } from 'vitest';
import { ANNOUNCE_PERIOD, viewText, viewWords } from '../../../src/kit/view-words';
import { NNBSP } from '../../../src/kit/typography';

function page() {
  let now = 0;
  let timers: { at: number; fn: () => void }[] = [];
  let state = 'A';
  const built: string[] = [];
  const described: string[] = [];
  const announced: string[] = [];
  const words = viewWords({
    text: () => {
      built.push(state);
      return state;
    },
    describe: (t) => described.push(t),
    announce: (t) => announced.push(t),
    now: () => now,
    later: (fn, ms) => timers.push({ at: now + ms, fn }),
  });
  /** Let `ms` pass, running the timers that come due. */
  const wait = (ms: number) => {
    const end = now + ms;
    for (;;) {
      const next = timers.filter((t) => t.at <= end).sort((a, b) => a.at - b.at)[0];
      if (!next) break;
      now = next.at;
      timers = timers.filter((t) => t !== next);
      next.fn();
    }
    now = end;
  };
  return {
    words, wait, built, described, announced,
    set: (s: string) => (state = s),
    pending: () => timers.length,
  };
}

describe('the view in words: when it is written and said', () => {
  it('the first state and a new language or step: the description at once, nothing said', () => {
    const p = page();
    p.words.changed(false);
    expect(p.described).toEqual(['A']);
    p.set('B'); // another language, the same state
    p.words.changed(false);
    expect(p.described).toEqual(['A', 'B']);
    expect(p.announced).toEqual([]);
    expect(p.pending()).toBe(0);
  });

  it('ten changes within a second: said twice, at once and after the period, the second time the last state', () => {
    const p = page();
    p.words.changed(false);
    for (let k = 1; k <= 10; k++) {
      p.set(`S${k}`);
      p.words.changed(true);
      p.wait(90); // 10 changes over 900 ms
    }
    expect(p.announced).toEqual(['S1']);
    p.wait(ANNOUNCE_PERIOD);
    expect(p.announced).toEqual(['S1', 'S10']);
    expect(p.described.at(-1)).toBe('S10');
    // the string was made for the first state, the first change and the last: not for each change
    expect(p.built).toEqual(['A', 'S1', 'S10']);
  });

  it('changes a period apart are each said at once; the same words are not said twice', () => {
    const p = page();
    p.set('S1');
    p.words.changed(true);
    p.wait(ANNOUNCE_PERIOD);
    p.set('S2');
    p.words.changed(true);
    expect(p.announced).toEqual(['S1', 'S2']);
    p.wait(ANNOUNCE_PERIOD);
    p.words.changed(true); // a change that leaves the view's words as they were (an animation's angle)
    expect(p.announced).toEqual(['S1', 'S2']);
    expect(p.described.at(-1)).toBe('S2');
  });

  it('a new step while a change waits: described at once, and the waiting change still says the state it then finds', () => {
    const p = page();
    p.words.changed(true); // A, said
    p.set('B');
    p.words.changed(true); // waits
    p.set('C');
    p.words.changed(false); // a step: described, the live region emptied
    expect(p.described.at(-1)).toBe('C');
    expect(p.announced).toEqual(['A', '']);
    p.wait(ANNOUNCE_PERIOD);
    expect(p.announced).toEqual(['A', '', 'C']);
  });
});

describe('viewText: the lesson’s words as the page prints them', () => {
  it('French gets its typography (narrow no-break spaces, the apostrophe), English is left as written', () => {
    const say = (_m: unknown, lang: 'fr' | 'en') => (lang === 'fr' ? "L'axe : (1 ; 2) ; c'est tout !" : "The axis: (1, 2); that's all!");
    expect(viewText(say, null, 'fr', 0)).toBe(`L’axe${NNBSP}: (1${NNBSP}; 2)${NNBSP}; c’est tout${NNBSP}!`);
    expect(viewText(say, null, 'en', 0)).toBe("The axis: (1, 2); that's all!");
  });
});
