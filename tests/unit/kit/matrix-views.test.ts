import fc from 'fast-check';
import { Matrix3, Matrix4 } from 'three';
import { fullPrecision } from '../../../src/kit/format';
import { describe, expect, it } from 'vitest';
import { at, fromRows, toRows, translation, transpose } from '../../../src/math/mat4';
import {
  asWritten, dataValues, entryAt, entryLabel, matrixSize, memoryIndex, memoryLabels, memoryOrder, rowVectorForm,
  vectorDataValues,
} from '../../../src/kit/matrix-views';

// M_ij = 10·i + j: every entry names its own row and column.
const NAMED_ROWS = [[11, 12, 13, 14], [21, 22, 23, 24], [31, 32, 33, 34], [41, 42, 43, 44]];
const NAMED = fromRows(NAMED_ROWS);
// The same for a 3×3, stored column-major by hand.
const NAMED3 = new Float64Array([11, 21, 31, 12, 22, 32, 13, 23, 33]);

const anyMat4 = fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 16, maxLength: 16 }).map((xs) => Float64Array.from(xs));

describe('the three views of a matrix', () => {
  it('writes rows as on the slide (column vectors, P\' = M P)', () => {
    expect(asWritten(NAMED)).toEqual(NAMED_ROWS);
    expect(asWritten(translation(1, 2, 3))).toEqual([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]);
    expect(asWritten(NAMED3)).toEqual([[11, 12, 13], [21, 22, 23], [31, 32, 33]]);
  });

  it('gives the row-vector form as the transpose', () => {
    expect(rowVectorForm(NAMED)).toEqual([[11, 21, 31, 41], [12, 22, 32, 42], [13, 23, 33, 43], [14, 24, 34, 44]]);
    expect(rowVectorForm(NAMED3)).toEqual([[11, 21, 31], [12, 22, 32], [13, 23, 33]]);
    fc.assert(fc.property(anyMat4, (m) => {
      expect(rowVectorForm(m)).toEqual(toRows(transpose(m)));
      expect(asWritten(m)).toEqual(toRows(m));
    }));
  });

  it('lists memory column by column, as WebGL receives it', () => {
    expect(memoryOrder(NAMED)).toEqual([11, 21, 31, 41, 12, 22, 32, 42, 13, 23, 33, 43, 14, 24, 34, 44]);
    expect(memoryOrder(translation(1, 2, 3)).slice(12)).toEqual([1, 2, 3, 1]); // the translation is m[12..14]
    expect(memoryOrder(NAMED3)).toEqual([11, 21, 31, 12, 22, 32, 13, 23, 33]);
  });

  it('agrees with three.js: Matrix.set(rows as written).elements is the memory order', () => {
    fc.assert(fc.property(anyMat4, (m) => {
      const three = new Matrix4().set(...(asWritten(m).flat() as Parameters<Matrix4['set']>));
      expect(three.elements).toEqual(memoryOrder(m));
    }));
    const three3 = new Matrix3().set(...(asWritten(NAMED3).flat() as Parameters<Matrix3['set']>));
    expect(three3.elements).toEqual(memoryOrder(NAMED3));
  });

  it('rejects an array that is not 9 or 16 entries', () => {
    expect(() => asWritten(new Float64Array(12))).toThrow(/9 or 16/);
    expect(() => memoryOrder([])).toThrow(/9 or 16/);
    expect(matrixSize(new Float64Array(9))).toBe(3);
    expect(matrixSize(NAMED)).toBe(4);
  });

  it('does not change its input', () => {
    const before = Float64Array.from(NAMED);
    asWritten(NAMED); rowVectorForm(NAMED); memoryOrder(NAMED).fill(0); dataValues(NAMED);
    expect(NAMED).toEqual(before);
  });
});

describe('indices and labels', () => {
  it('maps the slide\'s M_ij to its storage index, as src/math does', () => {
    expect(memoryIndex(1, 2)).toBe(4);
    expect(memoryIndex(1, 4)).toBe(12);
    expect(memoryIndex(4, 4)).toBe(15);
    expect(memoryIndex(1, 2, 3)).toBe(3);
    for (let i = 1; i <= 4; i++) {
      for (let j = 1; j <= 4; j++) {
        expect(NAMED[memoryIndex(i, j)]).toBe(at(NAMED, i, j));
        expect(entryAt(memoryIndex(i, j))).toEqual({ i, j });
      }
    }
    for (let k = 0; k < 9; k++) expect(memoryIndex(entryAt(k, 3).i, entryAt(k, 3).j, 3)).toBe(k);
  });

  it('rejects indices outside the matrix', () => {
    expect(() => memoryIndex(0, 1)).toThrow(RangeError);
    expect(() => memoryIndex(1, 5)).toThrow(RangeError);
    expect(() => memoryIndex(4, 1, 3)).toThrow(RangeError);
    expect(() => memoryIndex(1.5, 1)).toThrow(RangeError);
    expect(() => entryAt(16)).toThrow(RangeError);
    expect(() => entryAt(-1)).toThrow(RangeError);
  });

  it('labels entries as the slides name them', () => {
    expect(entryLabel(1, 2)).toBe('M_{12}');
    expect(entryLabel(3, 4, 'R')).toBe('R_{34}');
    const labels = memoryLabels();
    expect(labels).toHaveLength(16);
    expect(labels[0]).toBe('m[0] = M_{11}');
    expect(labels[4]).toBe('m[4] = M_{12}');
    expect(labels[14]).toBe('m[14] = M_{34}');
    expect(memoryLabels(3)[3]).toBe('m[3] = M_{12}');
  });
});

describe('data-values', () => {
  it('is the JSON of the rows as written, at full precision', () => {
    const m = fromRows([[Math.PI, 0.1 + 0.2, 1e-300, -1e300], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    expect(JSON.parse(dataValues(m))).toEqual(toRows(m));
    expect(dataValues(NAMED)).toBe('[[11,12,13,14],[21,22,23,24],[31,32,33,34],[41,42,43,44]]');
    fc.assert(fc.property(anyMat4, (m) => {
      expect(JSON.parse(dataValues(m))).toEqual(toRows(m).map((r) => r.map((x) => (x === 0 ? 0 : x))));
    }));
  });

  it('writes -0 as 0 and a non-finite entry as null', () => {
    const m = fromRows([[-0, NaN, Infinity, -Infinity], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    expect(dataValues(m).startsWith('[[0,null,null,null],')).toBe(true);
    expect(vectorDataValues([-0, NaN, 0.5, 1])).toBe('[0,null,0.5,1]');
  });

  it('is, to the character, JSON.stringify of the rows as written with fullPrecision (any doubles, −0, NaN, ±Infinity)', () => {
    const anyDouble = fc.oneof(fc.double(), fc.constantFrom(-0, 0, NaN, Infinity, -Infinity, 5e-324, 1e21, 0.1 + 0.2));
    fc.assert(fc.property(fc.array(anyDouble, { minLength: 16, maxLength: 16 }), fc.array(anyDouble, { minLength: 9, maxLength: 9 }), (a, b) => {
      for (const xs of [a, b]) {
        const m = Float64Array.from(xs), n = Math.sqrt(xs.length);
        const rows = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => fullPrecision(m[j * n + i]!)));
        expect(dataValues(m)).toBe(JSON.stringify(rows));
        expect(vectorDataValues(xs)).toBe(JSON.stringify(xs.map(fullPrecision)));
      }
    }));
  });

  it('writes a vector or quaternion flat', () => {
    expect(vectorDataValues([1, 0, 0, 0])).toBe('[1,0,0,0]');
    expect(JSON.parse(vectorDataValues(new Float64Array([Math.SQRT1_2, 0, -Math.SQRT1_2])))).toEqual([Math.SQRT1_2, 0, -Math.SQRT1_2]);
  });
});
