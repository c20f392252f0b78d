/**
 * The boxes scrollable.ts checks when the browser is idle (those in content the browser skips),
 * with their checks; body[data-fitting] is there while some wait (a test waits for it to go, as
 * for body[data-pending]). A check may come in steps (scrollable.ts, checkApart): a step returns
 * the next one, run before any other box's check.
 */

/** One step of a box's check; it returns the next step, if any. */
export type Step = () => Step | void;
const IDLE_SLICE_MS = 8;
const waiting = new Map<HTMLElement, Step>();
let current: { el: HTMLElement; step: Step } | null = null;
let draining = false;

/** Forget the box's waiting check (it was checked another way). */
export function cancelIdleCheck(el: HTMLElement): void {
  waiting.delete(el);
  if (current?.el === el) current = null;
}

/** Check these boxes (again, from the start) when the browser is idle. */
export function checkWhenIdle(boxes: readonly HTMLElement[], check: (el: HTMLElement) => Step | void): void {
  for (const el of boxes) {
    if (!el.isConnected) continue;
    if (current?.el === el) current = null; // checked again from the start
    waiting.set(el, () => check(el));
  }
  document.body.toggleAttribute('data-fitting', waiting.size > 0 || current !== null);
  if (draining || (!waiting.size && !current)) return;
  draining = true;
  whenIdle(function drain(deadline) {
    // one step at least per idle period, then as many as what is left of it holds (a step can be
    // a big formula's layout: running past the period's end would make a long task), in slices of
    // about 8 ms at most: an input that comes meanwhile waits no longer than that
    const began = performance.now();
    let longest = 0;
    for (;;) {
      if (!current) {
        const next = waiting.entries().next();
        if (next.done) break;
        waiting.delete(next.value[0]);
        current = { el: next.value[0], step: next.value[1] };
      }
      if (longest && (deadline.timeRemaining() < longest + 1 || performance.now() - began + longest > IDLE_SLICE_MS)) return whenIdle(drain);
      const { el, step } = current;
      const start = performance.now();
      const then = step();
      if (current?.el === el) current = then ? { el, step: then } : null;
      longest = Math.max(longest, performance.now() - start);
    }
    draining = false;
    document.body.removeAttribute('data-fitting');
  });
}

/**
 * Run `task` when the browser is idle, with no timeout: an idle period comes after a frame, when
 * the page's layout is clean, so a check lays out only what it measures; run on a timeout in a
 * busy page, it would force the layout of everything pending into one long task. (Safari has no
 * requestIdleCallback: soon after, in a short slice.)
 */
function whenIdle(task: (deadline: { timeRemaining: () => number }) => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(task);
  else
    setTimeout(() => {
      const end = performance.now() + 8;
      task({ timeRemaining: () => end - performance.now() });
    }, 50);
}
