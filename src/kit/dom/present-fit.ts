/**
 * Presenting's side column width (dom/present.ts): it takes the narrowest share of the width
 * (SIDE_SHARES) at which its content fits its height, as long as the view keeps at least
 * VIEW_SHARE of the screen; where none fits, the share that hides least. Chosen again from the
 * narrowest whenever the side's content is laid out again (panels shown, fitted fonts, web fonts),
 * on a new step, size, language or mode: the result only changes when the content does, so the
 * observer settles. main[data-present-fitting] is there while a search runs.
 */
import type { Layout } from './layout';
import { unsqueeze } from './font-fit';

/** The side column's shares of the width, tried in order. */
export const SIDE_SHARES = [0.36, 0.4, 0.44, 0.48, 0.52, 0.56] as const;
/** The 3D view's least share of the screen's area, presenting. */
export const VIEW_SHARE = 0.4;

export interface SideFit {
  /** Watch the side's content and search its width again (when presenting). */
  refit(): void;
  /** Presenting ends: stop watching, and give the side its width back. */
  stop(): void;
}

/** `on`: whether the page is presenting; `onResize`: the side's share changed. */
export function fitSide(L: Layout, on: () => boolean, onResize: () => void): SideFit {
  // A search, one level a frame: each level is measured in the frame after it was applied, once the
  // boxes that fit their content (scrollable.ts) have fitted it. Then the layout is watched: a
  // change of the side's content at the width chosen (a panel shown, a font) starts a new search;
  // the layout's own consequences (the width chosen, fitted again) are waited for, not searched.
  let level = 0;
  let phase: 'idle' | 'search' | 'confirm' = 'idle';
  let best = { level: 0, badness: Infinity };
  let settled = '';
  let reopened = false;
  const apply = (k: number) => {
    // a box squeezed at a narrower side is as wide as its squeezed content: its size would not
    // change with the side's, and it would not be fitted again
    if (k > level) unsqueeze(L.side);
    const changed = k !== level || !L.main.style.getPropertyValue('--side-share');
    level = k;
    L.main.style.setProperty('--side-share', `${SIDE_SHARES[k]! * 100}%`);
    if (changed) onResize();
  };
  const viewShare = () => {
    const b = L.viewportBox.getBoundingClientRect();
    return (b.width * b.height) / (window.innerWidth * window.innerHeight);
  };
  // the view's share at level k, told from the present one (the view loses what the side gains)
  const viewShareAt = (k: number) => {
    const b = L.viewportBox.getBoundingClientRect();
    const width = b.width - (SIDE_SHARES[k]! - SIDE_SHARES[level]!) * L.main.clientWidth;
    return (width * b.height) / (window.innerWidth * window.innerHeight);
  };
  // what the side hides: the height it would scroll, and a box squeezed under its smallest font or scrolling sideways
  const badness = () => Math.max(0, L.side.scrollHeight - L.side.clientHeight - 1) + 1000 * L.side.querySelectorAll('[data-squeezed], .is-overflowing').length;
  const signature = () => `${L.side.clientWidth} ${L.side.scrollHeight} ${badness()}`;
  const evaluate = () => {
    if (!on()) return;
    if (phase === 'idle') {
      if (signature() !== settled) choose();
      return;
    }
    if (phase === 'confirm') {
      // a box fitted in the frame after the measure may overflow now (a table that scrolls):
      // searching goes on from here while there are wider shares to try (once: the measure of a
      // level may change only so often)
      const bad = badness();
      if (!reopened && bad > best.badness && level + 1 < SIDE_SHARES.length && viewShareAt(level + 1) >= VIEW_SHARE) {
        reopened = true;
        phase = 'search';
        best = { level, badness: bad };
        apply(level + 1);
        return;
      }
      phase = 'idle';
      settled = signature();
      delete L.main.dataset.presentFitting;
      return;
    }
    const bad = badness();
    if (bad < best.badness) best = { level, badness: bad };
    if (bad > 0 && level + 1 < SIDE_SHARES.length) {
      apply(level + 1);
      if (viewShare() >= VIEW_SHARE) return; // measured in a later frame
    }
    if (bad > 0 || level !== best.level) apply(best.level);
    phase = 'confirm';
  };
  let frame = 0;
  const later = () => {
    if (frame || !on()) return;
    frame = requestAnimationFrame(() => {
      frame = 0;
      evaluate();
      if (phase !== 'idle') later();
    });
  };
  const choose = () => {
    if (!on()) return;
    phase = 'search';
    reopened = false;
    L.main.dataset.presentFitting = ''; // tests wait for the search's end (main[data-present-fitting] gone)
    best = { level: 0, badness: Infinity };
    apply(0);
    later();
  };
  const observer = typeof ResizeObserver !== 'undefined' ? new ResizeObserver(() => later()) : null;
  const observeSide = () => {
    if (!observer) return;
    observer.disconnect();
    for (const child of L.side.children) observer.observe(child);
    const list = L.panelsSection.querySelector('.panels__list');
    if (list) for (const child of list.children) observer.observe(child);
  };
  window.addEventListener('resize', () => choose());

  return {
    refit() {
      if (!on()) return;
      observeSide();
      choose();
    },
    stop() {
      observer?.disconnect();
      phase = 'idle';
      delete L.main.dataset.presentFitting;
      L.main.style.removeProperty('--side-share');
    },
  };
}
