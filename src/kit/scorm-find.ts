/**
 * A lesson inside an LMS: the SCORM 2004 API (`API_1484_11`) looked for as the standard's finder
 * does (SCORM 2004 4th edition, RTE 3.1.3.2: the window, then up its parents, then its opener's),
 * a bounded number of levels; a parent of another origin cannot be read (it throws) and is passed.
 * Outside an LMS nothing is found and nothing else happens: no request, no message. Inside, the
 * reporting (scorm.ts) is loaded then, and the outcomes told meanwhile are handed to it.
 */
import { OUTCOME_EVENT, type OutcomeDetail } from './exercises';
import type { ScormApi } from './scorm';

/** How many windows up the finder looks, as the standard's sample does. */
export const FIND_LEVELS = 500;

/** The API in `win` or one of its parents, else null. */
function findUp(win: Window | null | undefined): ScormApi | null {
  for (let w = win, level = 0; w && level <= FIND_LEVELS; level++) {
    try {
      const api = (w as Window & { API_1484_11?: ScormApi }).API_1484_11;
      if (api) return api;
    } catch {
      // a window of another origin: its API is out of reach, its parents may not be
    }
    let up: Window | null = null;
    try {
      up = w.parent;
    } catch {
      up = null;
    }
    if (!up || up === w) return null;
    w = up;
  }
  return null;
}

/** The SCORM 2004 API of the LMS the page runs in (its frames, then its opener's), else null. */
export function findScormApi(win: Window = window): ScormApi | null {
  const found = findUp(win);
  if (found) return found;
  try {
    return findUp(win.opener as Window | null);
  } catch {
    return null;
  }
}

/** Reports the lesson's outcomes to the LMS the page runs in, if any (scorm.ts, loaded then). */
export function reportToLms(): void {
  const api = findScormApi();
  if (!api) return;
  const early: OutcomeDetail[] = [];
  const keep = (e: Event) => early.push((e as CustomEvent<OutcomeDetail>).detail);
  addEventListener(OUTCOME_EVENT, keep);
  void import('./scorm').then((m) => {
    removeEventListener(OUTCOME_EVENT, keep);
    m.startScorm(api, early);
  });
}
