// Steps and keys: which key does what, and when the page leaves a key alone (DESIGN.md, "The
// lecture hall": a clicker's PageDown / PageUp change the step whatever has focus).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { keyAction, takenFirst, type KeyFocus, type KeyPress } from '../../../src/kit/steps';

const press = (key: string, o: Partial<KeyPress> = {}): KeyPress => ({
  key, modified: false, shift: false, handled: false, focus: 'none', focusVisible: false, dialogOpen: false, blanked: false, presenting: false, drawerOpen: false, ...o,
});
const FOCUSES: KeyFocus[] = ['none', 'button', 'widget', 'text'];

describe('keyAction', () => {
  it('maps the page keys to their actions', () => {
    const keys = ['p', 'P', 'f', 'F', '?', 'ArrowLeft', 'ArrowRight', 'PageDown', 'PageUp', ' ', 'Home', 'End', 'b', 'B', '.', 'x', 'ArrowUp'];
    expect(keys.map((k) => keyAction(press(k), 3))).toEqual(
      ['present', 'present', 'fullscreen', 'fullscreen', 'help', 'previous', 'next', 'next', 'previous', 'next', 'first', 'last', 'blank', 'blank', 'blank', null, null],
    );
    expect(keyAction(press(' ', { shift: true }), 3)).toBe('previous');
  });

  it('PageDown and PageUp change the step whatever has focus, even after a widget used them', () => {
    for (const focus of FOCUSES) {
      for (const handled of [false, true]) {
        expect(keyAction(press('PageDown', { focus, handled }), 3), `${focus} ${handled}`).toBe('next');
        expect(keyAction(press('PageUp', { focus, handled, focusVisible: true }), 3), `${focus} ${handled}`).toBe('previous');
      }
    }
  });

  it('→ and ← change the step on the page and on a clicked or tabbed button, not in a field or a widget that owns its arrows', () => {
    expect(FOCUSES.map((focus) => keyAction(press('ArrowRight', { focus }), 3))).toEqual(['next', 'next', null, null]);
    expect(keyAction(press('ArrowRight', { focus: 'button', focusVisible: true }), 3)).toBe('next');
    expect(keyAction(press('ArrowLeft', { handled: true }), 3)).toBeNull();
  });

  it('Space steps unless it types, belongs to a widget, or presses a button reached from the keyboard', () => {
    expect(FOCUSES.map((focus) => keyAction(press(' ', { focus }), 3))).toEqual(['next', 'next', null, null]);
    expect(keyAction(press(' ', { focus: 'button', focusVisible: true }), 3)).toBeNull();
  });

  it('leaves every key alone when modified or while the dialog is open', () => {
    fc.assert(
      fc.property(fc.constantFrom('PageDown', 'ArrowRight', ' ', 'p', 'b', '?', 'Escape'), fc.constantFrom(...FOCUSES), fc.boolean(), (key, focus, modified) => {
        expect(keyAction(press(key, { focus, modified, dialogOpen: !modified, presenting: true, drawerOpen: true }), 3)).toBeNull();
      }),
    );
  });

  it('letters do nothing while typing', () => {
    for (const k of ['p', 'f', 'b', '.', '?', 'c']) expect(keyAction(press(k, { focus: 'text', presenting: true }), 3), k).toBeNull();
  });

  it('C and Escape open and close the drawer only while presenting', () => {
    expect(keyAction(press('c'), 3)).toBeNull();
    expect(keyAction(press('c', { presenting: true }), 3)).toBe('drawer');
    expect(keyAction(press('Escape', { presenting: true, drawerOpen: true }), 3)).toBe('drawer');
    expect(keyAction(press('Escape', { presenting: true }), 3)).toBeNull();
    expect(keyAction(press('Escape', { presenting: true, drawerOpen: true, focus: 'text' }), 3)).toBe('drawer');
  });

  it('on a blank screen, B, ., Escape and the step keys bring the lesson back; other keys do nothing', () => {
    for (const k of ['b', 'B', '.', 'Escape', 'PageDown', 'ArrowRight', ' ']) expect(keyAction(press(k, { blanked: true, focus: 'text' }), 3), k).toBe('blank');
    for (const k of ['p', 'f', 'x']) expect(keyAction(press(k, { blanked: true }), 3), k).toBeNull();
  });

  it('step keys do nothing on a lesson of one step', () => {
    for (const k of ['ArrowRight', 'ArrowLeft', 'PageDown', 'PageUp', ' ', 'Home', 'End']) expect(keyAction(press(k), 1), k).toBeNull();
  });
});

describe('takenFirst', () => {
  it('takes the clicker keys before the focused element sees them, and nothing else', () => {
    expect(takenFirst(press('PageDown', { focus: 'widget' }), 3)).toBe(true);
    expect(takenFirst(press(' ', { focus: 'button' }), 3)).toBe(true);
    expect(takenFirst(press(' ', { focus: 'button', focusVisible: true }), 3)).toBe(false);
    expect(takenFirst(press(' ', { focus: 'text' }), 3)).toBe(false);
    expect(takenFirst(press('ArrowRight'), 3)).toBe(false);
    expect(takenFirst(press('x', { blanked: true }), 3)).toBe(false);
    expect(takenFirst(press('ArrowRight', { blanked: true }), 3)).toBe(true);
  });
});
