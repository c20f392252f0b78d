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
 * The side column's width is chosen by present-fit.ts.
 */
import type { Layout } from './layout';
import { fitSide } from './present-fit';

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

  const fit = fitSide(L, () => on, onResize);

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
        fit.refit();
      } else {
        presenting.drawer(false);
        presenting.blank(false);
        moveBack(stepBox);
        for (const t of tools) moveBack(t);
        for (const f of figures) moveBack(f);
        fit.stop();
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
      fit.refit();
    },
    refit: () => fit.refit(),
  };
  L.drawerButton.addEventListener('click', () => presenting.drawer(!drawerOpen));
  L.drawerClose.addEventListener('click', () => presenting.drawer(false));
  L.blank.addEventListener('click', () => presenting.blank(false));
  return presenting;
}
