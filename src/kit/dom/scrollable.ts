/**
 * A formula wider than its box scrolls sideways; a scrolling region must be reachable from the
 * keyboard, so it is focusable (a named group) exactly while it overflows, and only then: no
 * extra tab stops. A ResizeObserver checks each element after the browser lays it out, so this
 * never forces a layout (and content skipped by content-visibility is checked when it is shown).
 */
export function focusableWhileOverflowing(elements: Iterable<HTMLElement>, label: (el: HTMLElement) => string): void {
  if (typeof ResizeObserver === 'undefined') return;
  const check = (el: HTMLElement) => {
    if (el.scrollWidth > el.clientWidth + 1) {
      el.tabIndex = 0;
      el.setAttribute('role', 'group');
      el.setAttribute('aria-label', label(el));
    } else {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
  };
  const observer = new ResizeObserver((entries) => entries.forEach((e) => check(e.target as HTMLElement)));
  for (const el of elements) observer.observe(el);
}
