// Each snippet is checked by what it MEANS: the gl-matrix and three.js snippets are run against
// the real libraries, the GLSL and NumPy ones are parsed back, and the matrices compared entry
// by entry with ours. One exact text per target shows what a learner copies.
import fc from 'fast-check';
import { glMatrix, mat3, mat4 } from 'gl-matrix';
import * as THREE from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { fromRows, translation } from '../../../src/math/mat4';
import { CODE_TARGETS, codeIdentifier, glMatrixCode, glslCode, glslFloat, matrixArguments, matrixCode, numpyCode, threeCode } from '../../../src/kit/code-export';
import { asWritten, memoryOrder } from '../../../src/kit/matrix-views';

const finite = fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: -10, max: 10 }), fc.constant(-0));
const anyMat4 = fc.array(finite, { minLength: 16, maxLength: 16 }).map((xs) => Float64Array.from(xs));
const anyMat3 = fc.array(finite, { minLength: 9, maxLength: 9 }).map((xs) => Float64Array.from(xs));
const anyMatrix = fc.oneof(anyMat4, anyMat3);

// A snippet without its import line, run as a function of the library it imports.
function run(code: string, libraryName: string, library: unknown): unknown {
  const body = code.replace(/^import .*$/m, '');
  return new Function(libraryName, `${body}\nreturn M;`)(library);
}

// The numbers between the outermost parentheses of `call(`, comments removed.
function argumentsOf(code: string, call: string): string[] {
  const start = code.indexOf(`${call}(`) + call.length + 1;
  const inner = code.slice(start, code.lastIndexOf(')')).replace(/\/\/.*$/gm, '');
  return inner.split(',').map((s) => s.trim());
}

// Same value, with -0 and 0 counted equal (the snippets write -0 as 0 on purpose).
const plain = (xs: ArrayLike<number>) => Array.from(xs, (x) => (x === 0 ? 0 : x));

// A matrix whose entries name their slide position, M_ij = 10i + j, plus a translation column.
const NAMED = fromRows([[11, 12, 13, 14], [21, 22, 23, 24], [31, 32, 33, 34], [41, 42, 43, 44]]);

describe('gl-matrix', () => {
  beforeAll(() => glMatrix.setMatrixArrayType(Array)); // plain numbers: compare at full double precision
  afterAll(() => glMatrix.setMatrixArrayType(Float32Array));

  it('runs in gl-matrix and gives our matrix (arguments column-major)', () => {
    fc.assert(fc.property(anyMatrix, (m) => {
      const code = glMatrixCode(m);
      const theirs = run(code, m.length === 16 ? 'mat4' : 'mat3', m.length === 16 ? mat4 : mat3) as Float64Array;
      expect(plain(theirs)).toEqual(plain(m));
      // the same by parsing the arguments and calling fromValues directly
      const args = argumentsOf(code, 'fromValues').map(Number);
      const direct = m.length === 16
        ? mat4.fromValues(...(args as Parameters<typeof mat4.fromValues>))
        : mat3.fromValues(...(args as Parameters<typeof mat3.fromValues>));
      expect(plain(direct)).toEqual(plain(m));
    }));
  });

  it('reads as one column a line, with a comment saying so', () => {
    expect(glMatrixCode(translation(1, 2, 3), 'T')).toBe([
      "import { mat4 } from 'gl-matrix';",
      '',
      '// gl-matrix takes the arguments in COLUMN-major order: each line below is one column',
      '// (M11, M21, …, M41 first), the order of its storage and of WebGL.',
      'const T = mat4.fromValues(',
      '  1, 0, 0, 0,',
      '  0, 1, 0, 0,',
      '  0, 0, 1, 0,',
      '  1, 2, 3, 1',
      ');',
    ].join('\n'));
  });
});

describe('three.js', () => {
  it('runs in three.js and gives our matrix (set() takes rows, elements are columns)', () => {
    fc.assert(fc.property(anyMatrix, (m) => {
      const code = threeCode(m);
      const theirs = run(code, 'THREE', THREE) as THREE.Matrix4 | THREE.Matrix3;
      expect(theirs).toBeInstanceOf(m.length === 16 ? THREE.Matrix4 : THREE.Matrix3);
      expect(plain(theirs.elements)).toEqual(plain(m));
    }));
  });

  it('writes the rows as on the slide', () => {
    const code = threeCode(translation(1, 2, 3));
    expect(code).toContain('const M = new THREE.Matrix4().set(\n  1, 0, 0, 1,\n  0, 1, 0, 2,\n  0, 0, 1, 3,\n  0, 0, 0, 1\n);');
    expect(code).toMatch(/ROW-major/);
  });
});

describe('GLSL', () => {
  const FLOAT_LITERAL = /^-?(\d+\.\d*|\d+(\.\d*)?e[+-]?\d+)$/;

  it('passes the entries column by column as float literals', () => {
    fc.assert(fc.property(anyMatrix, (m) => {
      const n = m.length === 16 ? 4 : 3;
      const code = glslCode(m);
      expect(code).toContain(`mat${n} M = mat${n}(`);
      const args = argumentsOf(code, `= mat${n}`);
      for (const a of args) expect(a).toMatch(FLOAT_LITERAL);
      expect(plain(args.map(Number))).toEqual(plain(memoryOrder(m)));
    }));
  });

  it('puts column 1 on the first line: the translation is the last line', () => {
    const lines = glslCode(translation(1, 2, 3)).split('\n');
    expect(lines[1]).toBe('mat4 M = mat4(');
    expect(lines[2]).toBe('  1.0, 0.0, 0.0, 0.0,');
    expect(lines[5]).toBe('  1.0, 2.0, 3.0, 1.0');
    expect(glslCode(NAMED).split('\n')[2]).toBe('  11.0, 21.0, 31.0, 41.0,');
  });
});

describe('NumPy', () => {
  it('lists the rows as written, parsed back', () => {
    fc.assert(fc.property(anyMatrix, (m) => {
      const code = numpyCode(m);
      const list = code.slice(code.indexOf('np.array(') + 'np.array('.length, code.lastIndexOf(', dtype=float)'));
      const rows = JSON.parse(list.replace(/,\s*\]/g, ']')) as number[][]; // Python's trailing commas
      expect(rows.map(plain)).toEqual(asWritten(m).map(plain));
    }));
  });

  it('reads like the slide', () => {
    expect(numpyCode(translation(1, 2, 3))).toBe([
      'import numpy as np',
      '',
      '# rows as written on the slide: M[i-1, j-1] = M_ij',
      'M = np.array([',
      '    [1, 0, 0, 1],',
      '    [0, 1, 0, 2],',
      '    [0, 0, 1, 3],',
      '    [0, 0, 0, 1],',
      '], dtype=float)',
    ].join('\n'));
  });
});

describe('every target', () => {
  it('prints full precision and never -0', () => {
    const m = fromRows([[Math.PI, -0, 0.1 + 0.2, 1e-7], [-0.5, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    for (const { id } of CODE_TARGETS) {
      const code = matrixCode(m, id);
      expect(code).toContain('3.141592653589793');
      expect(code).toContain('0.30000000000000004');
      expect(code).toContain('1e-7');
      expect(code).toContain('-0.5');
      expect(code).not.toMatch(/-0(?![.\d])|-0\.0(?!\d)/);
    }
  });

  it('dispatches by target', () => {
    expect(matrixCode(NAMED, 'gl-matrix', 'C')).toBe(glMatrixCode(NAMED, 'C'));
    expect(matrixCode(NAMED, 'glsl')).toBe(glslCode(NAMED));
    expect(matrixCode(NAMED, 'three')).toBe(threeCode(NAMED));
    expect(matrixCode(NAMED, 'numpy')).toBe(numpyCode(NAMED));
    expect(CODE_TARGETS.map((t) => t.id)).toEqual(['gl-matrix', 'glsl', 'three', 'numpy']);
  });

  it('refuses a non-finite entry or a bad size', () => {
    for (const { id } of CODE_TARGETS) {
      expect(() => matrixCode(fromRows([[NaN, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]), id)).toThrow(/non-finite/);
      expect(() => matrixCode(translation(Infinity, 0, 0), id)).toThrow(/non-finite/);
      expect(() => matrixCode(new Float64Array(4), id)).toThrow(/9 or 16/);
    }
  });

  it('writes a matrix’s arguments alike alone and in a snippet (matrixArguments, for the snippets of a whole chain)', () => {
    fc.assert(fc.property(anyMatrix, (m) => {
      for (const { id } of CODE_TARGETS) expect(matrixCode(m, id)).toContain(`(\n${matrixArguments(m, id)}\n`.replace('(\n    [', '[\n    ['));
    }));
    expect(matrixArguments(translation(1, 2, 3), 'glsl', '')).toBe('1.0, 0.0, 0.0, 0.0,\n0.0, 1.0, 0.0, 0.0,\n0.0, 0.0, 1.0, 0.0,\n1.0, 2.0, 3.0, 1.0');
    expect([1, -0, 0.5, -2.5, 1e-7, 1e21].map(glslFloat)).toEqual(['1.0', '0.0', '0.5', '-2.5', '1e-7', '1e+21']);
    expect(() => matrixArguments(new Float64Array(4), 'numpy')).toThrow(/9 or 16/);
  });

  it('makes any panel name a variable name', () => {
    expect(codeIdentifier('Rz')).toBe('Rz');
    expect(codeIdentifier('M_P')).toBe('M_P');
    expect(codeIdentifier("M'")).toBe('M_');
    expect(codeIdentifier('Mᵀ')).toBe('M_');
    expect(codeIdentifier('2D')).toBe('_2D');
    expect(codeIdentifier('')).toBe('M');
    const code = glMatrixCode(NAMED, 'M; alert(1)');
    expect(code).toContain('const M__alert_1_ = mat4.fromValues(');
    expect(numpyCode(NAMED, 'Rz')).toContain('# rows as written on the slide: Rz[i-1, j-1] = Rz_ij\nRz = np.array([');
  });
});
