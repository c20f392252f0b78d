/**
 * Steps and keys: which page action a key press means. Pure (the page hands it what it knows
 * of the event), so the rules are tested in Node; src/kit/dom/steps.ts draws the step bar and
 * src/kit/dom/keys.ts listens.
 *
 * The lecture hall's rules (DESIGN.md, "The lecture hall"): a presentation clicker sends
 * PageDown / PageUp (some send → ←, a few Space, and B or . to blank the screen). They change
 * the step **whatever has focus**, so a click on a slider or on an editor's button never leaves
 * the clicker dead: PageDown / PageUp always; Space unless the focus types (a text field) or was
 * reached from the keyboard on a button (there Space presses it, as a keyboard user expects);
 * → ← unless the focus is a field or a widget that owns its arrows (a slider, a select, radio
 * buttons, a grid, an editor's own key surface) or a widget already used the key.
 */

/** What a key does on a lesson page. */
export type KeyAction = 'present' | 'next' | 'previous' | 'first' | 'last' | 'fullscreen' | 'help' | 'blank' | 'drawer';

/**
 * Where the focus is, as far as keys go:
 * - `text`: a field where keys type (text, number, textarea, contenteditable): its keys are its own;
 * - `widget`: a control that owns its arrows, Space, Home and End (range, select, radio, a grid,
 *   an element marked `data-own-keys`, such as a lattice editor's key surface);
 * - `button`: something Space or Enter presses (a button, a link, a checkbox, a summary);
 * - `none`: the page itself.
 */
export type KeyFocus = 'text' | 'widget' | 'button' | 'none';

/** What the page knows of a key press. */
export interface KeyPress {
  readonly key: string;
  /** Ctrl, Meta or Alt held: the browser's or the system's shortcut, not ours. */
  readonly modified: boolean;
  readonly shift: boolean;
  /** A widget (a grid, a lesson's table) used the key already. */
  readonly handled: boolean;
  readonly focus: KeyFocus;
  /** The focus was reached from the keyboard (Tab), not by a click. */
  readonly focusVisible: boolean;
  /** The shortcuts dialog is open (it has its own keys). */
  readonly dialogOpen: boolean;
  /** The screen is blanked (B): any of B, ., Escape or a step key brings the lesson back. */
  readonly blanked: boolean;
  /** Presenting, with the controls' drawer open or not. */
  readonly presenting: boolean;
  readonly drawerOpen: boolean;
}

const STEP_KEYS: Readonly<Record<string, KeyAction>> = {
  PageDown: 'next', PageUp: 'previous', ArrowRight: 'next', ArrowLeft: 'previous', ' ': 'next', Home: 'first', End: 'last',
};

/** The action of a key press on a lesson of `steps` steps, or null (the key is left alone). */
export function keyAction(press: KeyPress, steps: number): KeyAction | null {
  if (press.modified || press.dialogOpen) return null;
  const key = press.key;
  if (press.blanked) return key === 'b' || key === 'B' || key === '.' || key === 'Escape' || key in STEP_KEYS ? 'blank' : null;
  if (key === 'Escape') return press.presenting && press.drawerOpen ? 'drawer' : null;
  if (key in STEP_KEYS) {
    if (steps <= 1) return null;
    const step = key === ' ' && press.shift ? 'previous' : STEP_KEYS[key]!;
    if (key === 'PageDown' || key === 'PageUp') return step;
    if (press.handled || press.focus === 'text') return null;
    if (key === ' ') return press.focus === 'widget' || (press.focus === 'button' && press.focusVisible) ? null : step;
    return press.focus === 'widget' ? null : step;
  }
  if (press.handled || press.focus === 'text') return null;
  switch (key) {
    case 'p':
    case 'P':
      return 'present';
    case 'f':
    case 'F':
      return 'fullscreen';
    case 'b':
    case 'B':
    case '.':
      return 'blank';
    case 'c':
    case 'C':
      return press.presenting ? 'drawer' : null;
    case '?':
      return 'help';
    default:
      return null;
  }
}

/**
 * Whether a key press must be taken before the focused element sees it (the capture phase): a
 * slider would otherwise take PageDown as "a large step", a button Space as a press.
 */
export function takenFirst(press: KeyPress, steps: number): boolean {
  const k = press.key;
  return (k === 'PageDown' || k === 'PageUp' || k === ' ' || press.blanked) && keyAction({ ...press, handled: false }, steps) !== null;
}
