/**
 * Presenting, the current step's panels are all in sight without scrolling (issue 10). Where the
 * even split of the screen leaves them below the fold (a step with four panels at 1280×720), the
 * side column takes more of the width, one level at a time (`lesson--side-wide`, then
 * `lesson--side-wider` on the page's main element; the CSS is in src/styles/lesson.css): panels
 * then pair up, and a matrix sits beside its formula. It is checked whenever the side column is
 * laid out again (live numbers, fitted fonts, web fonts) and only ever widens within one state; a
 * new step, window size, language or mode starts again from the even split. A level that would push
 * the stage (the view, the step text) further down than the even split does is not taken: the step's
 * text must stay in sight. Where no level shows them all, the one that shows most of them stays.
 */
const LEVELS = ['lesson--side-wide', 'lesson--side-wider'] as const;

export interface PresentFit {
  /** Start again from the even split (a new step, size, language or mode) and widen as needed. */
  reset(): void;
}

/** Watch `side` (which holds the panels) and widen it inside `main` while the current panels are below the fold and `stage` stays in sight. */
export function fitCurrentPanels(main: HTMLElement, side: HTMLElement, stage: HTMLElement, presenting: () => boolean): PresentFit {
  let level = 0;
  // how far down the stage reaches at the even split: a wider side may not push it further
  let stageLimit = Infinity;
  const apply = (k: number) => {
    level = k;
    LEVELS.forEach((c, j) => main.classList.toggle(c, j + 1 === k));
  };
  const bottom = (e: Element) => e.getBoundingClientRect().bottom + window.scrollY;
  const panelsBottom = () => Math.max(0, ...[...side.querySelectorAll<HTMLElement>('.panel.is-current')].filter((p) => p.offsetHeight > 0).map(bottom));
  const fits = () => panelsBottom() <= window.innerHeight + 1;
  const raise = () => {
    if (!presenting()) {
      if (level !== 0) apply(0);
      return;
    }
    if (fits()) return;
    // the first wider level where they fit and the stage stays where it was; else the one that shows most of them
    let best = { level, bottom: panelsBottom() };
    for (let k = level + 1; k <= LEVELS.length; k++) {
      apply(k);
      if (bottom(stage) > stageLimit + 1) continue;
      if (fits()) return;
      const b = panelsBottom();
      if (b < best.bottom) best = { level: k, bottom: b };
    }
    apply(best.level);
  };
  const reset = () => {
    apply(0);
    stageLimit = presenting() ? Math.max(window.innerHeight, bottom(stage)) : Infinity;
    raise();
  };
  if (typeof ResizeObserver !== 'undefined') new ResizeObserver(raise).observe(side);
  window.addEventListener('resize', reset);
  return { reset };
}
