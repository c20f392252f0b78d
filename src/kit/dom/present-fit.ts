/**
 * Presenting, the current step's panels are all in sight without scrolling (issue 10). Where the
 * even split of the screen leaves them below the fold (a step with four panels at 1280×720), the
 * side column takes more of the width, one level at a time (`lesson--side-wide`, then
 * `lesson--side-wider` on the page's main element; the CSS is in src/styles/lesson.css): panels
 * then pair up, and a matrix sits beside its formula. It is checked whenever the side column is
 * laid out again (panels shown, fitted fonts, web fonts), on a new step, window size, language or
 * mode, each time from the even split. A level that would push the step box (its dots and text)
 * further down than the even split does is not taken: the instructor's way through the steps must
 * stay where it was. (The step box's top, not the stage's bottom: a narrower stage has a shorter
 * view and longer lines of text, and only where the box starts says whether it is in sight.)
 * Where no level shows them all, the one that shows most of them stays.
 */
const LEVELS = ['lesson--side-wide', 'lesson--side-wider'] as const;

export interface PresentFit {
  /** Choose again, from the even split (a new step, size, language or mode). */
  reset(): void;
}

/** Watch `side` (which holds the panels) and widen it inside `main` while the current panels are below the fold and `stage` stays in sight. */
export function fitCurrentPanels(main: HTMLElement, side: HTMLElement, stage: HTMLElement, presenting: () => boolean): PresentFit {
  let level = 0;
  const apply = (k: number) => {
    level = k;
    LEVELS.forEach((c, j) => main.classList.toggle(c, j + 1 === k));
  };
  const bottom = (e: Element) => e.getBoundingClientRect().bottom + window.scrollY;
  const panelsBottom = () => Math.max(0, ...[...side.querySelectorAll<HTMLElement>('.panel.is-current')].filter((p) => p.offsetHeight > 0).map(bottom));
  const fits = () => panelsBottom() <= window.innerHeight + 1;
  // The narrowest side where the current panels fit and the stage reaches no lower than at the
  // even split; else the one that shows most of them. Searched from the even split each time (the
  // panels appear one per frame and fonts arrive late: an early choice must not stick); the
  // result only changes when the content does, so the observer settles.
  const choose = () => {
    if (!presenting()) {
      if (level !== 0) apply(0);
      return;
    }
    const before = level;
    apply(0);
    if (fits()) return;
    const stepsTop = () => (stage.querySelector('.steps') ?? stage).getBoundingClientRect().top + window.scrollY;
    const stepsLimit = Math.max(window.innerHeight, stepsTop()) + 1;
    let best = { level: 0, bottom: panelsBottom() };
    for (let k = 1; k <= LEVELS.length; k++) {
      apply(k);
      if (stepsTop() > stepsLimit) continue;
      if (fits()) return;
      const b = panelsBottom();
      // a tie keeps what was shown
      if (b < best.bottom - 1 || (Math.abs(b - best.bottom) <= 1 && k === before)) best = { level: k, bottom: b };
    }
    apply(best.level);
  };
  if (typeof ResizeObserver !== 'undefined') new ResizeObserver(choose).observe(side);
  window.addEventListener('resize', choose);
  return { reset: choose };
}
