/**
 * The lesson page's side of progress, what every page runs: a listener for the outcomes the
 * exercises tell (OUTCOME_EVENT) that loads the recorder (page.ts) at the first one, or, when
 * some progress is kept, once the exercises come near the screen (to mark those done before).
 * Until then the page loads none of it (the lesson pages' JavaScript budget).
 */
import { OUTCOME_EVENT, type OutcomeDetail } from '../exercises';

/** storage.ts's PROGRESS_KEY, written here again so this module imports nothing more (a unit test checks they agree). */
export const KEPT_KEY = 'transformations:progress';

/**
 * @param slug the lesson
 * @param section the page's exercises section (its boxes have `data-exercise`)
 */
export function keepProgress(slug: string, section: HTMLElement): void {
  let recorder: Promise<typeof import('./page')> | null = null;
  const load = () => (recorder ??= import('./page').then((m) => (m.startProgress(slug, section), m)));
  addEventListener(OUTCOME_EVENT, (e) => {
    const detail = (e as CustomEvent<OutcomeDetail>).detail;
    void load().then((m) => m.record(detail));
  });
  let kept = false;
  try {
    kept = localStorage.getItem(KEPT_KEY) !== null;
  } catch {
    // storage refused: the recorder says so at the first outcome
  }
  // the marks of exercises done before are drawn when the exercises come near the screen: the
  // recorder is not part of the page's load (its JavaScript budget)
  if (kept) {
    const near = new IntersectionObserver((seen) => {
      if (!seen.some((e) => e.isIntersecting)) return;
      near.disconnect();
      void load();
    }, { rootMargin: '300px' });
    near.observe(section);
  }
}
