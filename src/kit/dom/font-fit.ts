/**
 * A box's font fitted to its width: the content of a box (a formula, a live matrix) is as wide as
 * its font is large, so the size that fits is the present one times the width's ratio.
 */

export const overflows = (el: HTMLElement) => el.scrollWidth > el.clientWidth + 1;

/** The font size at which an overflowing box's content fits its width (width goes with the font), not under `floor`; null when it is at `floor` already. */
export function fittingSize(el: HTMLElement, floor: number): number | null {
  const size = parseFloat(getComputedStyle(el).fontSize);
  return size > floor + 0.05 ? Math.max(floor, (size * el.clientWidth) / el.scrollWidth - 0.1) : null;
}

export const setSize = (el: HTMLElement, size: number) => (el.style.fontSize = `${size.toFixed(2)}px`);

/** Shrink the box's font towards `floor` until its content fits (a few proportional steps). */
export function shrink(el: HTMLElement, floor: number): void {
  for (let i = 0, size; i < 4 && overflows(el) && (size = fittingSize(el, floor)) !== null; i++) setSize(el, size);
}

/**
 * Give the boxes under `root` that were squeezed under their smallest font (`data-squeezed`) their
 * font back, so that they are fitted again: a box as wide as its content keeps its squeezed size
 * when its column widens, and the observer would never report it.
 */
export function unsqueeze(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>('[data-squeezed]')) {
    el.style.fontSize = '';
    delete el.dataset.squeezed;
  }
}
