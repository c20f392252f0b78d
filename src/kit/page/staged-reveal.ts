/**
 * The page's lower parts laid out one per frame after the first paint, so that no single task lays
 * out the whole page: each waits with the class `is-pending` (hidden by the CSS), below what is
 * already on screen, so nothing moves when it comes.
 */

export interface StagedReveal {
  /** One per frame and in order: run `before(el)`, then show `el`. Resolves once all are shown. */
  reveal(before: (el: HTMLElement) => void): Promise<void>;
}

/** Mark `elements` pending now. */
export function stageReveal(elements: readonly HTMLElement[]): StagedReveal {
  for (const el of elements) el.classList.add('is-pending');
  return {
    async reveal(before) {
      for (const el of elements) {
        await new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
        before(el);
        el.classList.remove('is-pending');
      }
    },
  };
}
