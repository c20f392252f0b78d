import { keyOf, usesFace } from './math-fonts';
import { fittingSize, overflows, setSize, shrink } from './font-fit';
import { cancelIdleCheck, checkWhenIdle, type Step } from './idle-checks';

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


/** Fit each box to its width (see above); a box still too wide scrolls, focusable and named by `label`. */
export function focusableWhileOverflowing(elements: Iterable<HTMLElement>, label: (el: HTMLElement) => string, options: FitOptions = {}): void {
  if (typeof ResizeObserver === 'undefined') return;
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
  // the faces that had loaded when each box was last measured (a face that arrives later and that
  // the box uses makes it be measured again)
  const facesAtCheck = new WeakMap<HTMLElement, ReadonlySet<FontFace>>();
  const measuredWith = (list: readonly HTMLElement[]) => {
    if (!list.length || !document.fonts) return;
    const loaded = new Set<FontFace>();
    for (const face of document.fonts) if (face.status === 'loaded') loaded.add(face);
    for (const el of list) facesAtCheck.set(el, loaded);
  };
  // Many boxes at once (the observer's batch, a font): each step is done for all of them together,
  // their reads in one layout and then their writes, where fitting each in turn cost a layout per
  // box and per shrinking step (on a phone, most of a lesson's load time went there).
  const checkAll = (list: HTMLElement[]) => {
    measuredWith(list);
    const fontsBefore = list.map((el) => el.style.fontSize);
    const widened = new Set<HTMLElement>();
    // only a box shrunk before is given its font back (most never are): a write to every box's
    // style would make all of them, and their thousands of KaTeX spans, to be styled and laid out again
    for (const el of list) {
      if (el.style.fontSize) el.style.fontSize = '';
      if ('squeezed' in el.dataset) delete el.dataset.squeezed;
    }
    let over = list.filter(overflows);
    for (const el of list) if (!over.includes(el)) settle(el, false);
    const tooWide = new Set(over);
    if (options.minFont) {
      // width goes with the font: each box at the size that fits its width, all of them per round
      for (let round = 0; round < 4 && over.length; round++) {
        const sizes = over.map((el) => fittingSize(el, options.minFont!(el)));
        if (sizes.every((x) => x === null)) break;
        over.forEach((el, k) => {
          if (sizes[k] !== null) setSize(el, sizes[k]!);
        });
        over = over.filter(overflows);
      }
    }
    for (const el of tooWide) if (!over.includes(el)) settle(el, false);
    // still too wide at the smallest font (rare): more room, or, presenting, smaller still; one by one
    for (const el of over) {
      if (options.minFont && options.widen?.(el)) {
        el.style.fontSize = '';
        widened.add(el);
        continue; // its new width triggers another check
      }
      if (options.minFont && options.mustFit?.(el)) {
        shrink(el, 1);
        el.dataset.squeezed = ''; // under its smallest font: a layout that can give it more room should (dom/present.ts)
      }
      settle(el, overflows(el));
    }
    // a box whose font this check changed resizes, and its content too: the observer will report
    // the sizes this check gave them, which need no check (it would give the box its font back and
    // fit it again: twice the layouts of the biggest formulas on a phone)
    list.forEach((el, k) => {
      if (el.style.fontSize === fontsBefore[k] || widened.has(el)) return;
      for (const target of [el, el.firstElementChild]) {
        if (!target) continue;
        const { width, height } = target.getBoundingClientRect(); // laid out already: by the last overflow read
        ownSize.set(target, { width, height });
      }
    });
  };
  // A box in skipped content: measuring it would lay out its whole section (its inline formulas
  // too), tens of milliseconds on a phone. A copy of it is measured instead, alone, in a hidden
  // copy of its parent as wide as the parent's content; and in steps of one layout each (the
  // copy's natural size, then each shrinking step), run in idle periods: a big formula's layout
  // alone takes 25–50 ms on a phone, and the steps of one check in one task made it a long one.
  const copies = new WeakMap<HTMLElement, HTMLElement>(); // box → the holder of its copy, while measured
  const dropCopy = (el: HTMLElement) => {
    copies.get(el)?.remove();
    copies.delete(el);
  };
  const checkApart = (el: HTMLElement): Step | void => {
    dropCopy(el);
    const parent = el.parentElement;
    // a parent with no width is not laid out (display: none): the observer reports the box when it is
    if (!el.isConnected || !parent?.parentElement || parent.clientWidth === 0) return;
    const style = getComputedStyle(parent);
    const holder = parent.cloneNode(false) as HTMLElement;
    holder.removeAttribute('id');
    holder.setAttribute('aria-hidden', 'true');
    const width = parent.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
    holder.style.cssText = `position: fixed; left: 0; top: 0; visibility: hidden; content-visibility: visible; contain: strict; padding: 0; border: 0; width: ${width}px; height: 0`;
    const copy = el.cloneNode(true) as HTMLElement;
    copy.style.fontSize = ''; // measured from its natural size
    // KaTeX's MathML (for screen readers, out of the flow: no width) doubles the copy's elements,
    // their styling and its layout
    for (const mathml of Array.from(copy.querySelectorAll('.katex-mathml'))) mathml.remove();
    holder.append(copy);
    parent.parentElement.append(holder);
    copies.set(el, holder);
    measuredWith([el]);
    const floor = options.minFont?.(el);
    let round = 0;
    const finish = (over: boolean) => {
      el.style.fontSize = copy.style.fontSize;
      dropCopy(el);
      settle(el, over);
    };
    const step = (): Step | void => {
      if (copies.get(el) !== holder) return; // checked since (by the observer, or a newer copy)
      if (!el.isConnected) return dropCopy(el);
      if (!overflows(copy)) return finish(false); // the step's one layout
      if (floor === undefined) return finish(true);
      // the size that fits, then a look at it in the next step
      const size = round < 4 ? fittingSize(copy, floor) : null;
      if (size !== null) {
        round++;
        setSize(copy, size);
        return step;
      }
      if (options.mustFit?.(el)) shrink(copy, 1); // rare: too wide at the smallest font, presenting
      finish(overflows(copy));
    };
    return step();
  };
  // boxes the observer has reported: laid out at least once (asking the browser whether a box is
  // skipped, checkVisibility, costs a style and layout pass of the skipped content)
  const reported = new WeakSet<HTMLElement>();
  // the box and its content are both watched: live numbers can widen a matrix inside a box of fixed size
  const boxOf = new WeakMap<Element, HTMLElement>();
  // the border-box sizes a check gave its boxes and their contents (see checkAll's end)
  const ownSize = new WeakMap<Element, { width: number; height: number }>();
  const isOwnSize = (e: ResizeObserverEntry) => {
    const own = ownSize.get(e.target);
    if (!own) return false;
    ownSize.delete(e.target);
    const size = e.borderBoxSize?.[0];
    return size !== undefined && Math.abs(size.inlineSize - own.width) < 0.01 && Math.abs(size.blockSize - own.height) < 0.01;
  };
  const observer = new ResizeObserver((entries) => {
    const boxes = [...new Set(entries.filter((e) => !isOwnSize(e)).map((e) => boxOf.get(e.target)!))];
    if (!boxes.length) return;
    for (const el of boxes) {
      cancelIdleCheck(el); // checked now: no need to wait for an idle period
      dropCopy(el);
      reported.add(el);
    }
    checkAll(boxes);
  });
  const boxes: HTMLElement[] = [];
  // A web font that arrives later (KaTeX's, font-display: swap) widens the content but resizes no
  // box the observer watches: the boxes measured before a face arrived, and that use it, are
  // checked again (the ones in skipped content when the browser is idle, see below). Faces that
  // arrive one after another are checked for once, at the frame after the last of them.
  // Only those boxes: each check lays out what it measures, and a face most boxes do not use
  // (the prose's big delimiters) made every box of the page be fitted again (math-fonts.ts).
  let fontCheck = 0;
  const arrived = new Set<FontFace>();
  document.fonts?.addEventListener?.('loadingdone', (event) => {
    for (const face of (event as FontFaceSetLoadEvent).fontfaces ?? []) arrived.add(face);
    cancelAnimationFrame(fontCheck);
    fontCheck = requestAnimationFrame(() => {
      if (document.fonts.status === 'loading') return; // another loadingdone follows
      const faces = [...arrived];
      arrived.clear();
      const stale = (el: HTMLElement) => {
        const seen = facesAtCheck.get(el);
        return faces.some((face) => !seen?.has(face) && usesFace(el, keyOf(face)));
      };
      const live = boxes.filter((el) => el.isConnected);
      checkAll(live.filter((el) => reported.has(el) && stale(el)));
      const apart = live.filter((el) => !reported.has(el) && stale(el));
      if (apart.length) checkWhenIdle(apart, checkApart);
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
