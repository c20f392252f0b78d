// Steps and keys: which key does what, and when the page leaves a key alone.
import { describe, expect, it } from 'vitest';
import { keyAction, type KeyPress } from '../../../src/kit/steps';

const press = (key: string, o: Partial<KeyPress> = {}): KeyPress => ({ key, modified: false, handled: false, typing: false, dialogOpen: false, ...o });

describe('keyAction', () => {
  it('maps P, F, ?, ← and → to their actions', () => {
    expect(['p', 'P', 'f', 'F', '?', 'ArrowLeft', 'ArrowRight', 'x'].map((k) => keyAction(press(k), 3))).toEqual(
      ['present', 'present', 'fullscreen', 'fullscreen', 'help', 'previous', 'next', null],
    );
  });

  it('leaves a key alone when modified, already handled, typed into a field, or the dialog is open', () => {
    for (const o of [{ modified: true }, { handled: true }, { typing: true }, { dialogOpen: true }]) expect(keyAction(press('ArrowRight', o), 3), JSON.stringify(o)).toBeNull();
  });

  it('arrows do nothing on a lesson of one step', () => {
    expect(keyAction(press('ArrowRight'), 1)).toBeNull();
    expect(keyAction(press('ArrowLeft'), 1)).toBeNull();
  });
});
