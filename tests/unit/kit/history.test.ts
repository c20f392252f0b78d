// Undo and redo of the parameters (src/kit/history.ts): after any sequence of settled changes,
// undo gives the earlier states back exactly, in order; redo after undo is the identity; a new
// change clears redo; rapid changes of one parameter are one entry; the stack is bounded; the
// keys. Time is given, never waited for.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createUndoHistory, historyKey, samePlain } from '../../../src/kit/history';

type P = { a: number; b: number; v: readonly number[]; mode: string };
const start: P = { a: 0, b: 0, v: [0, 0, 1], mode: 'x' };
const names = ['a', 'b', 'v', 'mode'] as const;

/** One change: some parameters set to new values. */
const change = fc.record(
  {
    a: fc.integer({ min: -5, max: 5 }),
    b: fc.double({ min: -1, max: 1, noNaN: true }),
    v: fc.array(fc.integer({ min: -2, max: 2 }), { minLength: 3, maxLength: 3 }),
    mode: fc.constantFrom('x', 'y', 'z'),
  },
  { requiredKeys: [] },
).filter((c) => Object.keys(c).length > 0);

/** Apply a change to a state: the new state and the names that changed. */
function apply(s: P, c: Partial<P>): { next: P; changed: Set<string> } {
  const next = { ...s, ...c };
  return { next, changed: new Set(names.filter((n) => !samePlain(s[n], next[n]))) };
}

/**
 * Settled changes: each one after a pause longer than the coalescing window. Returns the
 * history and the distinct states it went through, oldest first (changes that change nothing
 * are not states).
 */
function settled(changes: readonly Partial<P>[], limit = 1000) {
  const h = createUndoHistory<P>(start, { limit });
  const states: P[] = [start];
  let t = 0;
  for (const c of changes) {
    const { next, changed } = apply(states.at(-1)!, c);
    t += 501 + (t % 7);
    const r = h.record(next, changed, t);
    if (changed.size === 0) expect(r).toBe('same');
    else {
      expect(r).toBe('new');
      states.push(next);
    }
  }
  return { h, states };
}

describe('createUndoHistory', () => {
  it('after any sequence of settled changes, undo gives back each earlier state exactly, newest first, then null', () => {
    fc.assert(
      fc.property(fc.array(change, { maxLength: 20 }), (changes) => {
        const { h, states } = settled(changes);
        expect(h.position).toBe(states.length - 1);
        for (let k = states.length - 2; k >= 0; k--) {
          expect(h.canUndo).toBe(true);
          expect(h.undo()).toEqual(states[k]);
          expect(h.present()).toEqual(states[k]);
          expect(h.position).toBe(k);
        }
        expect(h.canUndo).toBe(false);
        expect(h.undo()).toBeNull();
        expect(h.present()).toEqual(start);
      }),
    );
  });

  it('redo after undo is the identity: k undos then k redos come back to the same state, through the same states', () => {
    fc.assert(
      fc.property(fc.array(change, { minLength: 1, maxLength: 15 }), fc.nat(), (changes, kSeed) => {
        const { h, states } = settled(changes);
        const k = kSeed % states.length;
        for (let i = 0; i < k; i++) h.undo();
        for (let i = k - 1; i >= 0; i--) expect(h.redo()).toEqual(states[states.length - 1 - i]);
        expect(h.canRedo).toBe(false);
        expect(h.redo()).toBeNull();
        expect(h.present()).toEqual(states.at(-1));
        expect(h.position).toBe(states.length - 1);
      }),
    );
  });

  it('a new change after undo clears redo, and undo from there goes back through the undone-to state', () => {
    fc.assert(
      fc.property(fc.array(change, { minLength: 2, maxLength: 12 }), fc.nat(), change, (changes, kSeed, fresh) => {
        const { h, states } = settled(changes);
        fc.pre(states.length >= 2);
        const k = 1 + (kSeed % (states.length - 1));
        for (let i = 0; i < k; i++) h.undo();
        const at = states[states.length - 1 - k]!;
        const { next, changed } = apply(at, fresh);
        fc.pre(changed.size > 0);
        // however soon it comes: an undone-to state is settled
        expect(h.record(next, changed, 1e9)).toBe('new');
        expect(h.canRedo).toBe(false);
        expect(h.redo()).toBeNull();
        expect(h.undo()).toEqual(at);
      }),
    );
  });

  it('rapid changes of the same parameter are one entry; undo goes back to before the burst', () => {
    fc.assert(
      // each tick moves the value (a store reports only changes), each within 500 ms of the one before
      fc.property(fc.array(fc.integer({ min: 1, max: 9 }), { minLength: 1, maxLength: 30 }), fc.array(fc.integer({ min: 0, max: 500 }), { minLength: 30, maxLength: 30 }), (moves, gaps) => {
        const h = createUndoHistory<P>(start);
        let t = 1000;
        let s = start;
        const results = moves.map((m, k) => {
          t += gaps[k]!;
          const { next, changed } = apply(s, { a: s.a + (k % 2 ? -m : 2 * m) });
          s = next;
          return h.record(next, changed, t);
        });
        expect(results.filter((r) => r === 'new')).toHaveLength(1);
        expect(h.present()).toEqual(s);
        expect(h.undo()).toEqual(start);
        expect(h.canUndo).toBe(false);
      }),
    );
  });

  it('a pause longer than the window, or another parameter, starts a new entry', () => {
    const h = createUndoHistory<P>(start);
    const s1 = { ...start, a: 1 }, s2 = { ...start, a: 2 }, s3 = { ...s2, b: 0.5 }, s4 = { ...s3, b: 0.7 };
    expect(h.record(s1, new Set(['a']), 0)).toBe('new');
    expect(h.record(s2, new Set(['a']), 500)).toBe('merged');
    expect(h.record(s3, new Set(['b']), 600)).toBe('new'); // another parameter, at once
    expect(h.record(s4, new Set(['b']), 1101)).toBe('new'); // the same one, after 501 ms
    expect([h.undo(), h.undo(), h.undo()]).toEqual([s3, s2, start]);
  });

  it('keeps at most `limit` states to go back to, and numbers entries on', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 8 }), fc.integer({ min: 0, max: 20 }), (limit, n) => {
        const h = createUndoHistory<P>(start, { limit });
        for (let k = 1; k <= n; k++) h.record({ ...start, a: k }, new Set(['a']), k * 1000);
        expect(h.position).toBe(n);
        expect([h.oldest, h.newest]).toEqual([Math.max(0, n - limit), n]);
        let undone = 0;
        while (h.undo()) undone++;
        expect(undone).toBe(Math.min(limit, n));
        expect(h.position).toBe(n - undone);
        expect(h.present()).toEqual(n > limit ? { ...start, a: n - limit } : start);
      }),
    );
  });

  it('goTo moves to an entry by its number, several at once, as as many undos or redos; a number out of reach moves nothing', () => {
    fc.assert(
      fc.property(fc.array(change, { maxLength: 12 }), fc.nat(), fc.nat(), (changes, i, j) => {
        const { h, states } = settled(changes);
        const to = i % states.length, then = j % states.length;
        expect(h.goTo(to)).toEqual(states[to]);
        expect(h.position).toBe(to);
        expect([h.oldest, h.newest]).toEqual([0, states.length - 1]);
        expect(h.goTo(then)).toEqual(states[then]);
        expect(h.goTo(states.length)).toBeNull();
        expect(h.goTo(-1)).toBeNull();
        expect(h.goTo(0.5)).toBeNull();
        expect(h.position).toBe(then);
        expect(h.present()).toEqual(states[then]);
      }),
    );
  });

  it('adopt replaces the present snapshot (what the store settled on) and settles it; a change equal to the present is nothing', () => {
    const h = createUndoHistory<P>(start);
    h.record({ ...start, a: 1 }, new Set(['a']), 0);
    h.undo();
    h.adopt({ ...start, b: 0.25 });
    expect(h.present()).toEqual({ ...start, b: 0.25 });
    expect(h.record({ ...start, b: 0.25 }, new Set(['b']), 1)).toBe('same');
    expect(h.canRedo).toBe(true); // nothing changed: redo is still there
    expect(h.record({ ...start, b: 0.5 }, new Set(['b']), 2)).toBe('new');
    const sealed = createUndoHistory<P>(start);
    sealed.record({ ...start, a: 1 }, new Set(['a']), 0);
    sealed.seal();
    expect(sealed.record({ ...start, a: 2 }, new Set(['a']), 1)).toBe('new');
  });
});

describe('samePlain', () => {
  it('compares plain data by value', () => {
    expect(samePlain({ a: [1, 2], b: 'x' }, { b: 'x', a: [1, 2] })).toBe(true);
    expect(samePlain({ a: [1, 2] }, { a: [1, 3] })).toBe(false);
    expect(samePlain({ a: 1 }, { a: 1, b: undefined })).toBe(false);
    expect(samePlain(new Float64Array([1, 2]), new Float64Array([1, 2]))).toBe(true);
    expect(samePlain(new Float64Array([1, 2]), [1, 2])).toBe(false);
    expect(samePlain(NaN, NaN)).toBe(true);
    expect(samePlain(null, {})).toBe(false);
  });
});

describe('historyKey', () => {
  const key = (k: string, o: Partial<Parameters<typeof historyKey>[0]> = {}) =>
    historyKey({ key: k, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, typing: false, handled: false, ...o });
  it('Ctrl+Z and ⌘Z undo; Ctrl+Shift+Z, ⌘⇧Z and Ctrl+Y redo', () => {
    expect(key('z', { ctrlKey: true })).toBe('undo');
    expect(key('z', { metaKey: true })).toBe('undo');
    expect(key('Z', { ctrlKey: true, shiftKey: true })).toBe('redo');
    expect(key('Z', { metaKey: true, shiftKey: true })).toBe('redo');
    expect(key('y', { ctrlKey: true })).toBe('redo');
  });
  it('nothing while typing in a text field, with Alt, without Ctrl or ⌘, or for a key already handled', () => {
    expect(key('z', { ctrlKey: true, typing: true })).toBeNull();
    expect(key('z', { ctrlKey: true, altKey: true })).toBeNull();
    expect(key('z')).toBeNull();
    expect(key('y', { ctrlKey: true, shiftKey: true })).toBeNull();
    expect(key('z', { ctrlKey: true, handled: true })).toBeNull();
    expect(key('x', { ctrlKey: true })).toBeNull();
  });
});
