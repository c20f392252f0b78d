// The `lattice` parameter kind (src/kit/params/lattice.ts): the moved control points of a lattice,
// `P=i,j,k,dx,dy,dz;…` in the URL, each displacement fitted like a scalar; unreadable entries are
// dropped with a notice, points at rest are left out, and the list is kept sorted.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lattice } from '../../../../src/kit/params/lattice';
import {
  clampValue, isDefault, latticeMoveAt, parseParam, parseParams, paramToString, serializeParams, withLatticeMove,
  type LatticeMoves,
} from '../../../../src/kit/params';

const L = { fr: 'points', en: 'points' };
const spec = lattice('P', L, { maxIndex: [5, 5, 5], range: 10, step: 0.001 });
const parse = (text: string) => parseParam(spec, text);
const move = (i: number, j: number, k: number, d: [number, number, number]) => ({ i, j, k, d });

describe('lattice: reading the URL', () => {
  it('reads the moved points, sorted by (i, j, k)', () => {
    const { value, notice } = parse('3,3,3,0.1,0,0;1,2,0,0,0,0.5');
    expect(notice).toBeNull();
    expect(value).toEqual([move(1, 2, 0, [0, 0, 0.5]), move(3, 3, 3, [0.1, 0, 0])]);
  });

  it('is the rest lattice when absent or empty, silently', () => {
    expect(parse('')).toEqual({ value: [], notice: null });
    expect(parseParam(spec, null)).toEqual({ value: [], notice: null });
  });

  it('leaves out a point moved by zero, and keeps the last entry of a point given twice', () => {
    expect(parse('1,1,1,0,0,0').value).toEqual([]);
    expect(parse('1,1,1,0.5,0,0;1,1,1,0,0,2').value).toEqual([move(1, 1, 1, [0, 0, 2])]);
    expect(parse('1,1,1,0.5,0,0;1,1,1,0,0,0').value).toEqual([]);
  });

  it('drops entries that are not six numbers or not a point of the lattice, and says so', () => {
    const { value, notice } = parse('1,1,1,0.5,0,0;9,0,0,1,1,1;1.5,0,0,1,0,0;-1,0,0,1,0,0;x;1,2,3');
    expect(value).toEqual([move(1, 1, 1, [0.5, 0, 0])]);
    expect(notice).toEqual({ param: 'P', kind: 'invalid', given: expect.any(String), used: '1,1,1,0.5,0,0' });
  });

  it('takes the default when no entry can be read', () => {
    expect(parse('nothing;here')).toEqual({ value: [], notice: { param: 'P', kind: 'invalid', given: 'nothing;here', used: '' } });
    expect(parse('1,1,1,NaN,0,0').value).toEqual([]);
    expect(parse('1,1,1,Infinity,0,0').notice?.kind).toBe('invalid');
  });

  it('clamps a displacement beyond the range and snaps onto the grid', () => {
    const { value, notice } = parse('0,0,0,25,-0.00049,0.12345');
    expect(value).toEqual([move(0, 0, 0, [10, 0, 0.123])]);
    expect(notice?.kind).toBe('clamped');
    expect(Object.is(value[0]!.d[1], 0)).toBe(true); // never −0
  });

  it('keeps at most maxMoves points (the latest ones)', () => {
    const few = lattice('P', L, { maxIndex: [3, 3, 3], range: 1, step: 0.1, maxMoves: 2 });
    const { value, notice } = parseParam(few, '0,0,0,1,0,0;1,0,0,1,0,0;2,0,0,1,0,0');
    expect(value.map((m) => m.i)).toEqual([1, 2]);
    expect(notice?.kind).toBe('invalid');
  });
});

describe('lattice: writing the URL', () => {
  it('writes shortest numbers, with readable commas and semicolons', () => {
    const value = [move(1, 2, 0, [0, 0, 0.5]), move(3, 3, 3, [-0.125, 0, 1])];
    expect(paramToString(spec, value)).toBe('1,2,0,0,0,0.5;3,3,3,-0.125,0,1');
    expect(serializeParams([spec], { P: value })).toBe('P=1,2,0,0,0,0.5;3,3,3,-0.125,0,1');
    expect(serializeParams([spec], { P: [] })).toBe('P=');
  });

  const arbMoves = fc.uniqueArray(
    fc.record({
      i: fc.integer({ min: 0, max: 5 }), j: fc.integer({ min: 0, max: 5 }), k: fc.integer({ min: 0, max: 5 }),
      d: fc.tuple(fc.integer({ min: -10000, max: 10000 }), fc.integer({ min: -10000, max: 10000 }), fc.integer({ min: -10000, max: 10000 }))
        .map((t) => t.map((x) => x / 1000) as [number, number, number]),
    }),
    { selector: (m) => `${m.i},${m.j},${m.k}`, maxLength: 20 },
  );

  it('round-trips every valid lattice through the URL', () => {
    fc.assert(fc.property(arbMoves, (moves) => {
      const value = clampValue(spec, moves as unknown as LatticeMoves);
      expect(parseParams([spec], serializeParams([spec], { P: value }))).toEqual({ values: { P: value }, notices: [] });
    }));
  });

  it('fits idempotently, sorted, none at rest, every component in range', () => {
    fc.assert(fc.property(arbMoves, (moves) => {
      const once = clampValue(spec, moves as unknown as LatticeMoves);
      expect(clampValue(spec, once)).toEqual(once);
      for (let n = 1; n < once.length; n++) {
        const a = once[n - 1]!;
        const b = once[n]!;
        expect(a.i * 36 + a.j * 6 + a.k).toBeLessThan(b.i * 36 + b.j * 6 + b.k);
      }
      for (const m of once) {
        expect(m.d.some((x) => x !== 0)).toBe(true);
        for (const x of m.d) expect(Math.abs(x)).toBeLessThanOrEqual(10);
      }
    }));
  });
});

describe('lattice: values', () => {
  it('finds a moved point and sets or removes one, staying sorted', () => {
    let moves: LatticeMoves = [];
    moves = withLatticeMove(moves, 2, 0, 0, [0, 1, 0]);
    moves = withLatticeMove(moves, 0, 3, 1, [1, 0, 0]);
    expect(moves).toEqual([move(0, 3, 1, [1, 0, 0]), move(2, 0, 0, [0, 1, 0])]);
    expect(latticeMoveAt(moves, 2, 0, 0)).toEqual([0, 1, 0]);
    expect(latticeMoveAt(moves, 1, 1, 1)).toBeUndefined();
    moves = withLatticeMove(moves, 2, 0, 0, [0, 0, 0]);
    expect(moves).toEqual([move(0, 3, 1, [1, 0, 0])]);
    expect(isDefault(spec, moves)).toBe(false);
    expect(isDefault(spec, withLatticeMove(moves, 0, 3, 1, [0, 0, 0]))).toBe(true);
  });

  it('refuses a bad declaration', () => {
    expect(() => lattice('P', L, { maxIndex: [0, 5, 5], range: 10, step: 0.01 })).toThrow(RangeError);
    expect(() => lattice('P', L, { maxIndex: [5, 5, 5], range: 0, step: 0.01 })).toThrow(RangeError);
    expect(() => lattice('P', L, { maxIndex: [5, 5, 5], range: 1, step: 0 })).toThrow(RangeError);
    expect(() => lattice('P', L, { maxIndex: [2, 2, 2], range: 1, step: 0.1, default: [move(3, 0, 0, [1, 0, 0])] })).toThrow(RangeError);
    expect(() => lattice('P', L, { maxIndex: [2, 2, 2], range: 1, step: 0.1, default: [move(1, 0, 0, [0.5, 0, 0])] })).not.toThrow();
  });
});
