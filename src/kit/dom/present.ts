/**
 * Presenting (`present=1` or P): a layout of its own for a lecture hall, the same on every lesson
 * (DESIGN.md, "The lecture hall"). The 3D view fills the left of the screen, full height; beside
 * it the current step (its bar and text), the status and the step's own panels and figures, all
 * in sight without scrolling; the controls and editors wait in a drawer the presenter opens (the
 * header's button, C, Escape to close). B blanks the screen.
 *
 * Elements are moved, not copied: on entering, the step box goes to the top of the side column,
 * the tools (the controls section, parts placed under the view or after the controls) into the
 * drawer, the step figures (parts given `steps`) after the panels; each leaves a comment where it
 * was, and goes back there on leaving. Their listeners and state go with them.
 *
 * Fitting: the side column takes the narrowest share of the width (SIDE_SHARES) at which its
 * content fits its height, as long as the view keeps at least VIEW_SHARE of the screen; where none
 * fits, the share that hides least. Chosen again from the narrowest whenever the side's content
 * is laid out again (panels shown, fitted fonts, web fonts), on a new step, size, language or
 * mode: the result only changes when the content does, so the observer settles.
 */
import type { Layout } from './layout';
import { unsqueeze } from './scrollable';

/** The side column's shares of the width, tried in order. */
export const SIDE_SHARES = [0.36, 0.4, 0.44, 0.48, 0.52, 0.56] as const;
/** The 3D view's least share of the screen's area, presenting. */
export const VIEW_SHARE = 0.4;

export interface Presenting {
  /** A tool (controls, an editor): in the drawer while presenting. */
  addTool(element: HTMLElement): void;
  /** A figure of some steps: after the panels while presenting, shown only at those steps. */
  addFigure(element: HTMLElement, steps: readonly number[]): void;
  /** A part that follows a panel: shown with it while presenting. */
  addPanelPart(element: HTMLElement, panel: string): void;
  set(on: boolean): void;
  readonly on: boolean;
  drawer(open: boolean): void;
  readonly drawerOpen: boolean;
  blank(on: boolean): void;
  readonly blanked: boolean;
  /** The step shown, and the panels current at it (by name). */
  setStep(step: number, currentPanels: ReadonlySet<string>): void;
  /** Choose the side's width again (a new step, language or content). */
  refit(): void;
}

interface Moved {
  readonly element: HTMLElement;
  mark: Comment | null;
}

/** `onResize`: the side's share changed (its panels may fit fewer or more columns). */
export function buildPresenting(L: Layout, onResize: () => void = () => undefined): Presenting {
  let on = false;
  let drawerOpen = false;
  let blanked = false;
  const tools: Moved[] = [];
  const figures: (Moved & { steps: readonly number[] })[] = [];
  const panelParts: { element: HTMLElement; panel: string }[] = [];
  const stepBox: Moved = { element: L.steps, mark: null };

  const moveOut = (m: Moved, into: (e: HTMLElement) => void) => {
    if (m.mark) return;
    m.mark = document.createComment('presenting');
    m.element.replaceWith(m.mark);
    into(m.element);
  };
  const moveBack = (m: Moved) => {
    if (!m.mark) return;
    m.mark.replaceWith(m.element);
    m.mark = null;
  };

  // ---- the side column's width ------------------------------------------------------------------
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
    if (!on) return;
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
    if (frame || !on) return;
    frame = requestAnimationFrame(() => {
      frame = 0;
      evaluate();
      if (phase !== 'idle') later();
    });
  };
  const choose = () => {
    if (!on) return;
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

  const showCurrent = (step: number, current: ReadonlySet<string>) => {
    for (const f of figures) f.element.classList.toggle('is-current', f.steps.includes(step));
    for (const p of panelParts) p.element.classList.toggle('is-current', current.has(p.panel));
    L.panelsSection.classList.toggle('has-current', current.size > 0 || panelParts.some((p) => current.has(p.panel)));
  };
  let shownStep = 0;
  let shownPanels: ReadonlySet<string> = new Set();

  const presenting: Presenting = {
    addTool(element) {
      const m = { element, mark: null };
      tools.push(m);
      if (on) moveOut(m, (e) => L.drawerBody.append(e));
    },
    addFigure(element, steps) {
      const m = { element, mark: null, steps };
      element.classList.add('present-figure');
      figures.push(m);
      if (on) moveOut(m, (e) => L.side.append(e));
      showCurrent(shownStep, shownPanels);
    },
    addPanelPart(element, panel) {
      element.classList.add('present-panel-part');
      panelParts.push({ element, panel });
      showCurrent(shownStep, shownPanels);
    },
    set(next) {
      on = next;
      document.body.classList.toggle('present', on);
      L.drawerButton.hidden = !on;
      if (on) {
        moveOut(stepBox, (e) => L.side.prepend(e));
        for (const t of tools) moveOut(t, (e) => L.drawerBody.append(e));
        for (const f of figures) moveOut(f, (e) => L.side.append(e));
        observeSide();
        choose();
      } else {
        presenting.drawer(false);
        presenting.blank(false);
        moveBack(stepBox);
        for (const t of tools) moveBack(t);
        for (const f of figures) moveBack(f);
        observer?.disconnect();
        phase = 'idle';
        delete L.main.dataset.presentFitting;
        L.main.style.removeProperty('--side-share');
      }
    },
    get on() {
      return on;
    },
    drawer(open) {
      const was = drawerOpen;
      drawerOpen = open && on;
      L.drawer.hidden = !drawerOpen;
      L.drawerButton.setAttribute('aria-expanded', String(drawerOpen));
      if (drawerOpen && !was) L.drawerTitle.focus();
      else if (!drawerOpen && was && L.drawer.contains(document.activeElement)) L.drawerButton.focus();
    },
    get drawerOpen() {
      return drawerOpen;
    },
    blank(next) {
      blanked = next;
      L.blank.hidden = !blanked;
    },
    get blanked() {
      return blanked;
    },
    setStep(step, current) {
      shownStep = step;
      shownPanels = current;
      showCurrent(step, current);
      if (on) {
        observeSide();
        choose();
      }
    },
    refit: () => {
      if (on) {
        observeSide();
        choose();
      }
    },
  };
  L.drawerButton.addEventListener('click', () => presenting.drawer(!drawerOpen));
  L.drawerClose.addEventListener('click', () => presenting.drawer(false));
  L.blank.addEventListener('click', () => presenting.blank(false));
  return presenting;
}
