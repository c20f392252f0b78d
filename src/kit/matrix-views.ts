/**
 * The three views of one matrix — the most common confusion of the course, shown side by side:
 * 1. as written on the slides: rows, column vectors, P' = M P (`asWritten`);
 * 2. the row-vector form P'ᵀ = Pᵀ Mᵀ, whose matrix is the transpose (`rowVectorForm`);
 * 3. memory order: the 16 (or 9) floats in COLUMN-MAJOR order, what gl-matrix, three.js
 *    `.elements` and WebGL's uniformMatrix4fv receive (`memoryOrder`): m[(j−1)·n + (i−1)] = M_ij.
 * Accepts a Mat4 (16 entries) or a Mat3 (9 entries), column-major as everywhere in src/math.
 * Pure: no DOM.
 */
import type { Mat3, Mat4 } from '../math/types';

/** A matrix in column-major storage: Mat4, Mat3, or any 16- or 9-number array in that order. */
export type MatrixLike = Mat4 | Mat3 | ArrayLike<number>;

/**
 * The size n of an n×n matrix from its entry count: 16 → 4, 9 → 3.
 * @throws RangeError for any other length (a programming error)
 */
export function matrixSize(m: MatrixLike): 3 | 4 {
  if (m.length === 16) return 4;
  if (m.length === 9) return 3;
  throw new RangeError(`a matrix has 9 or 16 entries, not ${m.length}`);
}

/**
 * The index in column-major storage of the slide's entry M_ij (1-based row i, column j):
 * (j − 1)·size + (i − 1). memoryIndex(1, 2, 4) = 4.
 * @throws RangeError when i or j is not an integer in 1..size
 */
export function memoryIndex(i: number, j: number, size: 3 | 4 = 4): number {
  if (!(Number.isInteger(i) && Number.isInteger(j) && i >= 1 && j >= 1 && i <= size && j <= size)) {
    throw new RangeError(`entry (${i}, ${j}) of a ${size}×${size} matrix: i and j are 1..${size}`);
  }
  return (j - 1) * size + (i - 1);
}

/** The slide's entry (i, j), 1-based, stored at column-major index k: the inverse of memoryIndex. */
export function entryAt(k: number, size: 3 | 4 = 4): { i: number; j: number } {
  if (!(Number.isInteger(k) && k >= 0 && k < size * size)) throw new RangeError(`index ${k} of a ${size}×${size} matrix`);
  return { i: (k % size) + 1, j: Math.floor(k / size) + 1 };
}

/** The TeX name of entry (i, j), 1-based: entryLabel(1, 2) = 'M_{12}' (name defaults to M). */
export function entryLabel(i: number, j: number, name = 'M'): string {
  return `${name}_{${i}${j}}`;
}

/** Labels of the memory view, one per stored float: memoryLabels(4)[4] = 'm[4] = M_{12}'. */
export function memoryLabels(size: 3 | 4 = 4): string[] {
  return Array.from({ length: size * size }, (_, k) => {
    const { i, j } = entryAt(k, size);
    return `m[${k}] = ${entryLabel(i, j)}`;
  });
}

/** The rows as a slide writes them (column vectors, P' = M P): asWritten(m)[i−1][j−1] = M_ij. */
export function asWritten(m: MatrixLike): number[][] {
  const n = matrixSize(m);
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => m[j * n + i]!));
}

/**
 * The rows of Mᵀ, the matrix of the row-vector form P'ᵀ = Pᵀ Mᵀ (row i of Mᵀ is column i of M).
 * The same numbers as `memoryOrder`, read row by row — why a row-major reader of
 * column-major memory sees the transpose.
 */
export function rowVectorForm(m: MatrixLike): number[][] {
  const n = matrixSize(m);
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => m[i * n + j]!));
}

/** The stored floats in column-major order, as WebGL receives them (label them with memoryLabels). */
export function memoryOrder(m: MatrixLike): number[] {
  matrixSize(m);
  return Array.from(m);
}

/**
 * The page contract's `data-values` of a matrix: the JSON array of its rows as written,
 * `[[m11,m12,m13,m14],…]`, at full precision; −0 is 0 and a non-finite entry is null.
 */
export function dataValues(m: MatrixLike): string {
  // written out, not JSON.stringify of rows made for it: it runs for every panel on every update
  const n = matrixSize(m);
  let out = '[';
  for (let i = 0; i < n; i++) {
    out += i ? ',[' : '[';
    for (let j = 0; j < n; j++) out += (j ? ',' : '') + jsonNumber(m[j * n + i]!);
    out += ']';
  }
  return out + ']';
}

// A number as JSON.stringify(fullPrecision(x)) writes it: shortest round trip, −0 as 0, null for NaN, ±Infinity.
const jsonNumber = (x: number): string => (Number.isFinite(x) ? (x === 0 ? '0' : String(x)) : 'null');

/**
 * The `data-values` of a vector or quaternion: a flat JSON array, `[q0,q1,q2,q3]`, at full
 * precision; −0 is 0 and a non-finite entry is null.
 */
export function vectorDataValues(v: ArrayLike<number>): string {
  let out = '[';
  for (let k = 0; k < v.length; k++) out += (k ? ',' : '') + jsonNumber(v[k]!);
  return out + ']';
}
