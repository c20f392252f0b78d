/**
 * The lesson page's side of progress, what every page runs: a listener for the outcomes the
 * exercises tell (OUTCOME_EVENT) that loads the recorder (page.ts) at the first one, or at once
 * when some progress is kept (to mark the exercises done before). A page where nothing was ever
 * answered loads none of it (the lesson pages' JavaScript budget).
 */
import { OUTCOME_EVENT, type OutcomeDetail } from '../exercises';
import { PROGRESS_KEY } from './key';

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
    kept = localStorage.getItem(PROGRESS_KEY) !== null;
  } catch {
    // storage refused: the recorder says so at the first outcome
  }
  if (kept) void load();
}
