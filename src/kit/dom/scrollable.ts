/**
 * Boxes whose content may be wider than they are (a formula, a live matrix). Each box first fits:
 * its font shrinks until the content fits its width, but never under `minFont` (a matrix must stay
 * readable); if it still overflows, `widen` may give it more room (a panel takes the whole row), and
 * where the layout allows no more, `mustFit` boxes shrink further rather than be cut. A box that
 * still overflows scrolls sideways: it gets the class `is-overflowing` (the CSS shows a cue that
 * more is there) and, as a scrolling region must be reachable from the keyboard, it is focusable
 * (a named group) exactly while it overflows, and only then: no extra tab stops. A ResizeObserver
 * checks each box after the browser lays it out, so nothing is measured before the page has its
 * layout. A box inside content that `content-visibility: auto` skips (a prose section off screen)
 * gets no ResizeObserver notification until it is shown, yet a keyboard user tabs past it before
 * then: such boxes are checked when the browser is idle, a few at a time, once registered, after
 * the window is resized and after a font arrives, each on a copy measured alone (laying out its
 * section would cost more than the check).
 */
export interface FitOptions {
  /** The smallest font size, in CSS px, the box may be shrunk to (read at each check: it depends on presentation mode). */
  minFont?: (el: HTMLElement) => number;
  /** Give a box that overflows at its smallest font more room; true when it did (the box is checked again once resized). */
  widen?: (el: HTMLElement) => boolean;
  /** True where the box must never be cut nor scroll (a projector): it then shrinks below minFont as a last resort. */
  mustFit?: (el: HTMLElement) => boolean;
}

const overflows = (el: HTMLElement) => el.scrollWidth > el.clientWidth + 1;

/** Shrink the box's font towards `floor` until its content fits (a few proportional steps: width goes with the font). */
function shrink(el: HTMLElement, floor: number): void {
  let size = parseFloat(getComputedStyle(el).fontSize);
  for (let i = 0; i < 4 && overflows(el) && size > floor + 0.05; i++) {
    size = Math.max(floor, (size * el.clientWidth) / el.scrollWidth - 0.1);
    el.style.fontSize = `${size.toFixed(2)}px`;
  }
}

/** Fit each box to its width (see above); a box still too wide scrolls, focusable and named by `label`. */
export function focusableWhileOverflowing(elements: Iterable<HTMLElement>, label: (el: HTMLElement) => string, options: FitOptions = {}): void {
  if (typeof ResizeObserver === 'undefined') return;
  /** Fit `box` (the element itself, or a copy of it: see checkApart) to its width; whether it still overflows, or null when it was widened. */
  const fit = (box: HTMLElement, el: HTMLElement, canWiden: boolean): boolean | null => {
    if (box.style.fontSize) box.style.fontSize = '';
    if (overflows(box) && options.minFont) {
      shrink(box, options.minFont(el));
      if (canWiden && overflows(box) && options.widen?.(el)) {
        box.style.fontSize = '';
        return null; // its new width triggers another check
      }
      if (overflows(box) && options.mustFit?.(el)) shrink(box, 1);
    }
    return overflows(box);
  };
  const settle = (el: HTMLElement, over: boolean) => {
    el.classList.toggle('is-overflowing', over);
    if (over) {
      el.tabIndex = 0;
      el.setAttribute('role', 'group');
      el.setAttribute('aria-label', label(el));
    } else {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
  };
  // Many boxes at once (the observer's batch, a font): each step is done for all of them together,
  // their reads in one layout and then their writes, where fitting each in turn cost a layout per
  // box and per shrinking step (on a phone, most of a lesson's load time went there).
  const checkAll = (list: HTMLElement[]) => {
    // only a box shrunk before is given its font back (most never are): a write to every box's
    // style would make all of them, and their thousands of KaTeX spans, to be styled and laid out again
    for (const el of list) if (el.style.fontSize) el.style.fontSize = '';
    let over = list.filter(overflows);
    for (const el of list) if (!over.includes(el)) settle(el, false);
    const tooWide = new Set(over);
    if (options.minFont) {
      // width goes with the font: each box at the size that fits its width, all of them per round
      for (let round = 0; round < 4 && over.length; round++) {
        const sizes = over.map((el) => {
          const size = parseFloat(getComputedStyle(el).fontSize), floor = options.minFont!(el);
          return size > floor + 0.05 ? Math.max(floor, (size * el.clientWidth) / el.scrollWidth - 0.1) : null;
        });
        if (sizes.every((x) => x === null)) break;
        over.forEach((el, k) => {
          if (sizes[k] !== null) el.style.fontSize = `${sizes[k]!.toFixed(2)}px`;
        });
        over = over.filter(overflows);
      }
    }
    for (const el of tooWide) if (!over.includes(el)) settle(el, false);
    // still too wide at the smallest font (rare): more room, or, presenting, smaller still; one by one
    for (const el of over) {
      if (options.minFont && options.widen?.(el)) {
        el.style.fontSize = '';
        continue; // its new width triggers another check
      }
      if (options.minFont && options.mustFit?.(el)) shrink(el, 1);
      settle(el, overflows(el));
    }
  };
  // A box in skipped content: measuring it would lay out its whole section (its inline formulas
  // too), tens of milliseconds on a phone. A copy of it is measured instead, alone, in a hidden
  // copy of its parent as wide as the parent's content.
  const checkApart = (el: HTMLElement) => {
    const parent = el.parentElement;
    // a parent with no width is not laid out (display: none): the observer reports the box when it is
    if (!parent?.parentElement || parent.clientWidth === 0) return;
    const style = getComputedStyle(parent);
    const holder = parent.cloneNode(false) as HTMLElement;
    holder.removeAttribute('id');
    holder.setAttribute('aria-hidden', 'true');
    const width = parent.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
    holder.style.cssText = `position: fixed; left: 0; top: 0; visibility: hidden; content-visibility: visible; contain: strict; padding: 0; border: 0; width: ${width}px; height: 0`;
    const copy = el.cloneNode(true) as HTMLElement;
    holder.append(copy);
    parent.parentElement.append(holder);
    const over = fit(copy, el, false)!;
    el.style.fontSize = copy.style.fontSize;
    holder.remove();
    settle(el, over);
  };
  // boxes the observer has reported: laid out at least once (asking the browser whether a box is
  // skipped, checkVisibility, costs a style and layout pass of the skipped content)
  const reported = new WeakSet<HTMLElement>();
  // the box and its content are both watched: live numbers can widen a matrix inside a box of fixed size
  const boxOf = new WeakMap<Element, HTMLElement>();
  const observer = new ResizeObserver((entries) => {
    const boxes = [...new Set(entries.map((e) => boxOf.get(e.target)!))];
    for (const el of boxes) {
      waiting.delete(el); // checked now: no need to wait for an idle period
      reported.add(el);
    }
    checkAll(boxes);
  });
  const boxes: HTMLElement[] = [];
  // a web font that arrives later (KaTeX's, font-display: swap) widens the content but resizes no
  // box the observer watches: check again once fonts have loaded
  // (the ones in skipped content when the browser is idle, see below)
  // Fonts that arrive one after another (a page's maths fonts) are checked for once, at the frame
  // after the last of them: each check lays out the page, with its thousands of KaTeX boxes.
  let fontCheck = 0;
  document.fonts?.addEventListener?.('loadingdone', () => {
    cancelAnimationFrame(fontCheck);
    fontCheck = requestAnimationFrame(() => {
      if (document.fonts.status === 'loading') return; // another loadingdone follows
      const shown = boxes.filter((el) => el.isConnected && reported.has(el));
      checkAll(shown);
      if (shown.length < boxes.length) checkWhenIdle(boxes.filter((el) => !reported.has(el)), checkApart);
    });
  });
  for (const el of elements) {
    boxes.push(el);
    boxOf.set(el, el);
    observer.observe(el);
    const content = el.firstElementChild;
    if (content) {
      boxOf.set(content, el);
      observer.observe(content);
    }
  }
  // The boxes the observer has not reported by the time the browser is idle (it reports the laid
  // out ones at the next frame) are in skipped content: check them then, apart. A resize changes
  // their width too, unreported: check them again after it.
  const queue = () => checkWhenIdle(boxes, checkApart);
  requestAnimationFrame(queue);
  let resized = 0;
  addEventListener('resize', () => {
    cancelAnimationFrame(resized);
    if (boxes.some((el) => el.isConnected)) resized = requestAnimationFrame(queue);
  });
}

// Boxes waiting for the browser to be idle, with their checks; body[data-fitting] is there while
// some wait (a test waits for it to go, as for body[data-pending]).
const waiting = new Map<HTMLElement, () => void>();
let draining = false;

function checkWhenIdle(boxes: readonly HTMLElement[], check: (el: HTMLElement) => void): void {
  for (const el of boxes) if (el.isConnected) waiting.set(el, () => check(el));
  document.body.toggleAttribute('data-fitting', waiting.size > 0);
  if (draining || !waiting.size) return;
  draining = true;
  whenIdle(function drain(deadline) {
    // as many as the idle period allows, and at least one (Safari's stand-in gives a short slice)
    for (const [el, check] of waiting) {
      waiting.delete(el);
      if (el.isConnected) check();
      if (waiting.size && deadline.timeRemaining() < 2) return whenIdle(drain);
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
