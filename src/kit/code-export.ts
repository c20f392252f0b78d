/**
 * "Copy as code": the current matrix as a snippet for four libraries, each in ITS storage
 * order — the trap the snippets' comments point out:
 * - gl-matrix `mat4.fromValues(…)`: arguments COLUMN-major (column 1 first), like its storage;
 * - GLSL `mat4(…)`: the constructor also fills column by column;
 * - three.js `new THREE.Matrix4().set(…)`: arguments ROW-major, rows as written
 *   (its `.elements` are column-major all the same);
 * - NumPy `np.array([[…], …])`: rows as written (row-major).
 * Works for a Mat4 or a Mat3 (column-major, as src/math stores them). Numbers are written
 * at full precision, shortest round-trip, with −0 written 0. Pure: no DOM.
 */
import { shortest } from './format';
import { asWritten, matrixSize, rowVectorForm, type MatrixLike } from './matrix-views';

import type { CodeTarget } from './code-targets';

export { CODE_TARGETS, type CodeTarget } from './code-targets';

/**
 * The snippet for one target (see the module header for each library's order).
 * @param m the matrix, column-major (Mat4 or Mat3)
 * @param target the library
 * @param name the variable to declare (default 'M'), made an identifier by codeIdentifier
 * @throws RangeError for a non-finite entry (GLSL has no literal for it; src/math returns null
 *   rather than NaN, so this is a programming error) or a size other than 9 or 16 entries
 */
export function matrixCode(m: MatrixLike, target: CodeTarget, name = 'M'): string {
  switch (target) {
    case 'gl-matrix':
      return glMatrixCode(m, name);
    case 'glsl':
      return glslCode(m, name);
    case 'three':
      return threeCode(m, name);
    case 'numpy':
      return numpyCode(m, name);
  }
}

/**
 * TypeScript for gl-matrix 3.x: `const M = mat4.fromValues(…)` with the arguments in
 * COLUMN-major order, one column per line (M11, M21, M31, M41 first).
 * @throws RangeError for a non-finite entry or a size other than 9 or 16 entries
 */
export function glMatrixCode(m: MatrixLike, name = 'M'): string {
  const n = checkedSize(m);
  const id = codeIdentifier(name);
  return [
    `import { mat${n} } from 'gl-matrix';`,
    '',
    `// gl-matrix takes the arguments in COLUMN-major order: each line below is one column`,
    `// (M11, M21, …, M${n}1 first), the order of its storage and of WebGL.`,
    `const ${id} = mat${n}.fromValues(`,
    matrixArguments(m, 'gl-matrix'),
    ');',
  ].join('\n');
}

/**
 * GLSL: `mat4 M = mat4(…);` — the constructor fills COLUMN by column, one column per line.
 * Numbers are float literals (`1.0`, `-0.5`, `1e-7`).
 * @throws RangeError for a non-finite entry or a size other than 9 or 16 entries
 */
export function glslCode(m: MatrixLike, name = 'M'): string {
  const n = checkedSize(m);
  const id = codeIdentifier(name);
  return [
    `// GLSL's mat${n}(…) is filled COLUMN by column: each line below is one column.`,
    `mat${n} ${id} = mat${n}(`,
    matrixArguments(m, 'glsl'),
    ');',
  ].join('\n');
}

/**
 * three.js: `const M = new THREE.Matrix4().set(…)` with ROW-major arguments, rows as written.
 * @throws RangeError for a non-finite entry or a size other than 9 or 16 entries
 */
export function threeCode(m: MatrixLike, name = 'M'): string {
  const n = checkedSize(m);
  const id = codeIdentifier(name);
  return [
    `import * as THREE from 'three';`,
    '',
    `// Matrix${n}.set() takes ROW-major arguments, rows as written on the slide`,
    `// (its .elements are stored column-major all the same).`,
    `const ${id} = new THREE.Matrix${n}().set(`,
    matrixArguments(m, 'three'),
    ');',
  ].join('\n');
}

/**
 * Python: `M = np.array([[…], …], dtype=float)`, rows as written (NumPy is row-major:
 * M[i-1, j-1] is the slide's M_ij). dtype=float so an all-integer matrix is not int64.
 * @throws RangeError for a non-finite entry or a size other than 9 or 16 entries
 */
export function numpyCode(m: MatrixLike, name = 'M'): string {
  const id = codeIdentifier(name);
  return [
    'import numpy as np',
    '',
    `# rows as written on the slide: ${id}[i-1, j-1] = ${id}_ij`,
    `${id} = np.array([`,
    matrixArguments(m, 'numpy'),
    '], dtype=float)',
  ].join('\n');
}

/**
 * The entries of one matrix as a target's constructor takes them, one group a line, each line
 * indented by `indent`: COLUMNS for gl-matrix `fromValues` and GLSL `mat4(…)` (GLSL as float
 * literals), ROWS for three.js `set` (comma-separated, the last line without a comma) and for
 * NumPy (`[…],` lines, to go between `np.array([` and `])`). For snippets that declare several
 * matrices (a lesson's whole chain), so every export writes a matrix alike.
 * @param indent the lines' indent (default two spaces; four for NumPy)
 * @throws RangeError for a non-finite entry or a size other than 9 or 16 entries
 */
export function matrixArguments(m: MatrixLike, target: CodeTarget, indent = target === 'numpy' ? '    ' : '  '): string {
  checkedSize(m);
  switch (target) {
    case 'gl-matrix':
      return argumentLines(rowVectorForm(m), shortest, indent);
    case 'glsl':
      return argumentLines(rowVectorForm(m), glslFloat, indent);
    case 'three':
      return argumentLines(asWritten(m), shortest, indent);
    case 'numpy':
      return asWritten(m).map((row) => `${indent}[${row.map(shortest).join(', ')}],`).join('\n');
  }
}

/**
 * A variable name every target accepts, from a panel's name as the slide writes it:
 * characters other than ASCII letters, digits and _ become _ (`M'` → `M_`), a leading digit
 * gets a _ in front, and an empty name is `M`.
 */
export function codeIdentifier(name: string): string {
  const id = name.replace(/[^A-Za-z0-9_]/g, '_');
  return id === '' ? 'M' : /^\d/.test(id) ? `_${id}` : id;
}

function checkedSize(m: MatrixLike): 3 | 4 {
  for (let k = 0; k < m.length; k++) {
    if (!Number.isFinite(m[k]!)) throw new RangeError(`entry m[${k}] is ${m[k]}: cannot export a non-finite matrix`);
  }
  return matrixSize(m);
}

// One line per group, comma-separated, the last line without a trailing comma.
function argumentLines(groups: number[][], write: (x: number) => string, indent: string): string {
  return groups.map((g, k) => `${indent}${g.map(write).join(', ')}${k < groups.length - 1 ? ',' : ''}`).join('\n');
}

/** A GLSL float literal, full precision: 1 → `1.0`; 0.5, -2.5 and 1e-7 are floats already; −0 is `0.0`. */
export function glslFloat(x: number): string {
  const s = shortest(x);
  return /[.e]/.test(s) ? s : `${s}.0`;
}
