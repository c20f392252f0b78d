/**
 * The page's keys: what the focused element is (for steps.ts's rules) and the two listeners. The
 * clicker's keys (PageDown, PageUp, Space, and anything while the screen is blank) are taken in
 * the capture phase, before the focused element sees them: a slider would take PageDown as a
 * large step, a button Space as a press. The others are read as the event bubbles up, so a
 * widget that used a key (a grid's arrows, an editor's) has said so with preventDefault.
 */
import { keyAction, takenFirst, type KeyAction, type KeyFocus, type KeyPress } from '../steps';

const BUTTON_INPUTS = new Set(['checkbox', 'button', 'submit', 'reset', 'color', 'file', 'image']);
// elements and roles that own their arrows, Space, Home and End
const WIDGETS = '[data-own-keys], select, [role="grid"], [role="slider"], [role="application"], [role="listbox"], [role="radiogroup"], [role="tablist"], [role="menu"], [role="tree"], [role="spinbutton"]';

/** What kind of focus `target` is, as far as keys go (steps.ts, KeyFocus). */
export function keyFocus(target: EventTarget | null): KeyFocus {
  if (!(target instanceof Element) || target === document.body || target === document.documentElement) return 'none';
  if (target.closest('textarea, [contenteditable=""], [contenteditable="true"]')) return 'text';
  if (target instanceof HTMLInputElement) {
    const type = target.type;
    if (type === 'range' || type === 'radio') return 'widget';
    return BUTTON_INPUTS.has(type) ? 'button' : 'text'; // every other input types
  }
  if (target.closest(WIDGETS)) return 'widget';
  if (target.closest('button, a[href], summary, [role="button"], [role="link"], [role="checkbox"], [role="switch"]')) return 'button';
  return 'none';
}

export interface KeyState {
  readonly steps: number;
  readonly dialogOpen: () => boolean;
  readonly blanked: () => boolean;
  readonly presenting: () => boolean;
  readonly drawerOpen: () => boolean;
  readonly act: (action: KeyAction) => void;
}

/** Listen for the page's keys on `win` (the lesson's window). */
export function listenForKeys(win: Window, state: KeyState): void {
  // Whether the focused element got the focus from the keyboard (Tab), not from a click: Space
  // presses a button a keyboard user reached, and steps after a click on it. (`:focus-visible`
  // cannot tell: a key pressed after a click makes the clicked button match it.)
  let pointerAt = -Infinity;
  let clicked: EventTarget | null = null;
  win.addEventListener('pointerdown', () => (pointerAt = performance.now()), { capture: true });
  win.addEventListener('focusin', (e) => (clicked = performance.now() - pointerAt < 1000 ? e.target : null), { capture: true });
  const pressOf = (e: KeyboardEvent): KeyPress => {
    const target = e.target as Element | null;
    return {
      key: e.key,
      modified: e.ctrlKey || e.metaKey || e.altKey,
      shift: e.shiftKey,
      handled: e.defaultPrevented,
      focus: keyFocus(target),
      focusVisible: target !== null && target !== clicked,
      dialogOpen: state.dialogOpen(),
      blanked: state.blanked(),
      presenting: state.presenting(),
      drawerOpen: state.drawerOpen(),
    };
  };
  const run = (e: KeyboardEvent, press: KeyPress) => {
    const action = keyAction(press, state.steps);
    if (action === null) return;
    e.preventDefault();
    state.act(action);
  };
  win.addEventListener('keydown', (e) => {
    const press = pressOf(e);
    if (!takenFirst(press, state.steps)) return;
    e.stopPropagation();
    run(e, press);
  }, { capture: true });
  // what the capture took stopped there: this one sees the rest
  win.addEventListener('keydown', (e) => run(e, pressOf(e)));
}
