/**
 * Steps and keys: which page action a key press means. Pure (the page hands it what it knows
 * of the event), so the rules are tested in Node; src/kit/dom/steps.ts draws the step bar.
 */

/** What a key does on a lesson page. */
export type KeyAction = 'present' | 'next' | 'previous' | 'fullscreen' | 'help';

/** What the page knows of a key press. */
export interface KeyPress {
  readonly key: string;
  /** Ctrl, Meta or Alt held: the browser's or the system's shortcut, not ours. */
  readonly modified: boolean;
  /** A widget (a grid, a lesson's table) used the key already. */
  readonly handled: boolean;
  /** The focus is in a field, where keys type. */
  readonly typing: boolean;
  /** The shortcuts dialog is open (it has its own keys). */
  readonly dialogOpen: boolean;
}

/** The action of a key press on a lesson of `steps` steps, or null (the key is left alone). */
export function keyAction(press: KeyPress, steps: number): KeyAction | null {
  if (press.modified || press.handled || press.typing || press.dialogOpen) return null;
  switch (press.key) {
    case 'p':
    case 'P':
      return 'present';
    case 'ArrowRight':
      return steps > 1 ? 'next' : null;
    case 'ArrowLeft':
      return steps > 1 ? 'previous' : null;
    case 'f':
    case 'F':
      return 'fullscreen';
    case '?':
      return 'help';
    default:
      return null;
  }
}
