// The lattice editor's pure rules (src/kit/lattice-keys.ts): the key map and what it never takes,
// walking the points, a selection brought within the degrees, a move or a reset of the lattice.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyToMoves, boundSelection, boxNodes, EDITOR_ACTIONS, EDITOR_KEYS, EDITOR_STEP, EDITOR_WORDS, editorKeyAction, KIT_KEYS, stepNode,
  withinDegrees, type EditorKey, type LatticeNode,
} from '../../../src/kit/lattice-keys';
import { freezeMoves } from '../../../src/kit/params/lattice-spec';
import { frenchTypographyFaults } from '../../../src/kit/typography';

const key = (k: string, mods: Partial<EditorKey> = {}): EditorKey => ({ key: k, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...mods });

describe('editorKeyAction', () => {
  it('← → x, ↓ ↑ y, Shift+↓ Shift+↑ z, [ ] the points, Delete / Backspace / 0 reset', () => {
    const map: [EditorKey, string][] = [
      [key('ArrowLeft'), 'x-'], [key('ArrowRight'), 'x+'], [key('ArrowDown'), 'y-'], [key('ArrowUp'), 'y+'],
      [key('ArrowDown', { shiftKey: true }), 'z-'], [key('ArrowUp', { shiftKey: true }), 'z+'],
      [key('['), 'previous'], [key(']'), 'next'], [key('Delete'), 'reset'], [key('Backspace'), 'reset'], [key('0'), 'reset'],
    ];
    expect(map.map(([k]) => editorKeyAction(k))).toEqual(map.map(([, a]) => a));
  });

  it('never takes the kit’s keys (Page Up, Page Down, Space: a clicker’s; B, P, F, ?), with or without Shift', () => {
    for (const k of KIT_KEYS) for (const shiftKey of [false, true]) expect(editorKeyAction(key(k, { shiftKey })), k).toBeNull();
  });

  it('with Ctrl, Meta or Alt, no key is the editor’s (the browser’s and the system’s shortcuts)', () => {
    fc.assert(fc.property(
      fc.constantFrom('ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '[', ']', 'Delete', 'Backspace', '0'),
      fc.constantFrom('ctrlKey', 'metaKey', 'altKey'),
      fc.boolean(),
      (k, mod, shiftKey) => editorKeyAction(key(k, { [mod]: true, shiftKey })) === null,
    ));
  });

  it('every other key is left to the page', () => {
    fc.assert(fc.property(fc.string({ minLength: 1, maxLength: 12 }), fc.boolean(), (k, shiftKey) => {
      const known = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', '[', ']', 'Delete', 'Backspace', '0'];
      fc.pre(!known.includes(k));
      return editorKeyAction(key(k, { shiftKey })) === null;
    }));
  });
});

describe('stepNode', () => {
  const order = boxNodes(1, 1, 2); // 2 × 2 × 3 = 12 nodes, k fastest

  it('boxNodes lists (i, j, k) with k fastest: the order of the lattice’s points', () => {
    expect(order.slice(0, 4)).toEqual([[0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 1, 0]]);
    expect(order).toHaveLength(12);
    expect(boxNodes(3, 3, 3)).toHaveLength(64);
  });

  it('next and previous walk the list and wrap around; one is the other’s inverse', () => {
    expect(stepNode(order, [0, 0, 2], 1)).toEqual([0, 1, 0]);
    expect(stepNode(order, [1, 1, 2], 1)).toEqual([0, 0, 0]);
    expect(stepNode(order, [0, 0, 0], -1)).toEqual([1, 1, 2]);
    for (const p of order) expect(stepNode(order, stepNode(order, p, 1), -1)).toEqual(p);
    // the whole round comes back
    let p: LatticeNode = [0, 0, 0];
    for (let q = 0; q < order.length; q++) p = stepNode(order, p, 1);
    expect(p).toEqual([0, 0, 0]);
  });

  it('a point not in the list (a merged twin under another name) steps from where it would stand', () => {
    const handles: LatticeNode[] = [[0, 0, 0], [0, 2, 1], [3, 2, 1], [7, 2, 1]]; // (8, 2, 1) is (0, 2, 1): not listed
    expect(stepNode(handles, [8, 2, 1], 1)).toEqual([0, 0, 0]);
    expect(stepNode(handles, [8, 2, 1], -1)).toEqual([7, 2, 1]);
    expect(stepNode(handles, [5, 0, 0], 1)).toEqual([7, 2, 1]);
    expect(stepNode(handles, [5, 0, 0], -1)).toEqual([3, 2, 1]);
  });
});

describe('boundSelection', () => {
  it('select=5,5,5 on a lattice of degrees 3, 3, 3 is P333; in range it is left as it is', () => {
    expect(boundSelection([5, 5, 5], [3, 3, 3])).toEqual([3, 3, 3]);
    expect(boundSelection([1, 4, 2], [3, 3, 3])).toEqual([1, 3, 2]);
    expect(boundSelection([-1, 2.6, Number.NaN], [3, 3, 3])).toEqual([0, 3, 0]);
    expect(withinDegrees([5, 5, 5], [3, 3, 3])).toBe(false);
    expect(withinDegrees([3, 0, 3], [3, 3, 3])).toBe(true);
  });

  it('always within the degrees, and idempotent (fast-check)', () => {
    const degree = fc.integer({ min: 1, max: 8 });
    fc.assert(fc.property(fc.array(fc.integer({ min: -3, max: 12 }), { minLength: 3, maxLength: 3 }), degree, degree, degree, (s, l, m, n) => {
      const b = boundSelection(s, [l, m, n]);
      expect(b.every((x, a) => Number.isInteger(x) && x >= 0 && x <= [l, m, n][a]!)).toBe(true);
      expect(boundSelection(b, [l, m, n])).toEqual(b);
      expect(withinDegrees(b, [l, m, n])).toBe(true);
    }));
  });
});

describe('applyToMoves', () => {
  const moves = freezeMoves([{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] }]);

  it('a move adds one step along its axis to the point’s displacement; the other points stay', () => {
    expect(applyToMoves(moves, [1, 1, 1], 'x+')).toEqual([{ i: 1, j: 1, k: 1, d: [0.25, 0, 0] }, moves[1]]);
    expect(applyToMoves(moves, [1, 1, 1], 'z-')).toEqual([{ i: 1, j: 1, k: 1, d: [0.2, 0, -0.05] }, moves[1]]);
    expect(applyToMoves(moves, [0, 2, 1], 'y+')).toEqual([{ i: 0, j: 2, k: 1, d: [0, 0.05, 0] }, ...moves]);
    expect(EDITOR_STEP).toBe(0.05);
  });

  it('steps add up cleanly (0.05 + 0.05 + 0.05 = 0.15), and back to rest the point leaves the list', () => {
    let m = applyToMoves([], [2, 0, 1], 'x+');
    m = applyToMoves(m, [2, 0, 1], 'x+');
    m = applyToMoves(m, [2, 0, 1], 'x+');
    expect(m).toEqual([{ i: 2, j: 0, k: 1, d: [0.15, 0, 0] }]);
    for (let q = 0; q < 3; q++) m = applyToMoves(m, [2, 0, 1], 'x-');
    expect(m).toEqual([]);
  });

  it('reset puts only that point back at rest; previous / next leave the lattice as it is', () => {
    expect(applyToMoves(moves, [3, 0, 3], 'reset')).toEqual([moves[0]]);
    expect(applyToMoves(moves, [2, 2, 2], 'reset')).toEqual(moves);
    expect(applyToMoves(moves, [1, 1, 1], 'next')).toBe(moves);
  });
});

describe('the editor’s words', () => {
  it('both languages say the same keys; French as printed', () => {
    expect(EDITOR_KEYS.fr).toHaveLength(EDITOR_KEYS.en.length);
    expect(EDITOR_KEYS.fr.map((k) => k.keys.replace(/Maj/g, 'Shift').replace('Suppr, Retour arrière', 'Delete, Backspace')))
      .toEqual(EDITOR_KEYS.en.map((k) => k.keys));
    for (const text of [...Object.values(EDITOR_WORDS.fr), ...EDITOR_KEYS.fr.map((k) => k.does)]) expect(frenchTypographyFaults(text), text).toEqual([]);
    // what the help says is what the map does: no kit key named, every action offered as a button
    for (const w of [EDITOR_WORDS.fr.help, EDITOR_WORDS.en.help]) expect(w).not.toMatch(/Page|Espace|Space/);
    expect(EDITOR_ACTIONS).toEqual(['previous', 'next', 'x-', 'x+', 'y-', 'y+', 'z-', 'z+', 'reset']);
  });
});
