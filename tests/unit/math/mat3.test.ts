import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3 } from 'gl-matrix';
import { Matrix3, Vector3 } from 'three';
import {
  cofactor3,
  determinant3,
  fromRows3,
  identity3,
  invert3,
  multiply3,
  toRows3,
  transformVec3,
  transpose3,
} from '../../../src/math/mat3';
import type { Mat3, Vec3 } from '../../../src/math/types';

// Entries in [−10, 10] on a 1e-9 grid: random enough, without the subnormal corner cases
// (1e-215 next to 1) where every determinant is underflow noise.
const num = fc.integer({ min: -10e9, max: 10e9 }).map((k) => k / 1e9);
const vec: fc.Arbitrary<Vec3> = fc.tuple(num, num, num);
const rowsArb = fc.tuple(vec, vec, vec);
const matArb = rowsArb.map((rows) => fromRows3(rows));

/** three.js Matrix3 from the same rows (its set() takes rows; its elements are column-major). */
function threeFromRows(rows: readonly Vec3[]): Matrix3 {
  const [a, b, c] = rows as [Vec3, Vec3, Vec3];
  return new Matrix3().set(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]);
}

/** Frobenius scale used for relative tolerances. */
function size(m: ArrayLike<number>): number {
  let s = 0;
  for (let k = 0; k < m.length; k++) s = Math.max(s, Math.abs(m[k]!));
  return Math.max(1, s);
}

describe('fromRows3 / toRows3 / identity3', () => {
  it('puts M_ij at m[(j-1)*3 + (i-1)], like three.js Matrix3.set(rows).elements', () => {
    const rows: Vec3[] = [[1, 2, 3], [4, 5, 6], [7, 8, 9]];
    const m = fromRows3(rows);
    expect(m).toBeCloseToArray(threeFromRows(rows).elements, 0);
    // reference written by hand from the convention: column 1 is (1, 4, 7)
    expect(m).toBeCloseToArray([1, 4, 7, 2, 5, 8, 3, 6, 9], 0);
    expect(toRows3(m)).toBeCloseToArray(rows, 0);
  });

  it('round-trips and matches three.js for random rows', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        expect(fromRows3(rows)).toBeCloseToArray(threeFromRows(rows).elements, 0);
        expect(toRows3(fromRows3(rows))).toBeCloseToArray(rows, 0);
      }),
    );
  });

  it('identity3 equals gl-matrix mat3.create() and is neutral', () => {
    expect(identity3()).toBeCloseToArray(mat3.identity(new Float64Array(9)), 0);
    fc.assert(
      fc.property(matArb, (m) => {
        expect(multiply3(identity3(), m)).toBeCloseToArray(m, 0);
        expect(multiply3(m, identity3())).toBeCloseToArray(m, 0);
      }),
    );
  });

  it('fromRows3 throws on a wrong shape (programming error)', () => {
    expect(() => fromRows3([[1, 2, 3], [4, 5, 6]])).toThrow(RangeError);
    expect(() => fromRows3([[1, 2], [3, 4], [5, 6]])).toThrow(RangeError);
  });
});

describe('multiply3 / transpose3 / transformVec3', () => {
  it('multiply3 matches gl-matrix and three.js', () => {
    fc.assert(
      fc.property(rowsArb, rowsArb, (ra, rb) => {
        const a = fromRows3(ra), b = fromRows3(rb);
        const tol = { abs: 1e-12, rel: 1e-13 };
        expect(multiply3(a, b)).toBeCloseToArray(mat3.multiply(new Float64Array(9), a, b), tol);
        const t = new Matrix3().multiplyMatrices(threeFromRows(ra), threeFromRows(rb));
        expect(multiply3(a, b)).toBeCloseToArray(t.elements, tol);
      }),
    );
  });

  it('multiply3 is associative and does not modify its inputs', () => {
    fc.assert(
      fc.property(matArb, matArb, matArb, (a, b, c) => {
        const a0 = Float64Array.from(a), b0 = Float64Array.from(b);
        const left = multiply3(multiply3(a, b), c);
        const right = multiply3(a, multiply3(b, c));
        expect(left).toBeCloseToArray(right, 1e-9 * size(left));
        expect(a).toBeCloseToArray(a0, 0);
        expect(b).toBeCloseToArray(b0, 0);
      }),
    );
  });

  it('transpose3 matches gl-matrix and swaps rows and columns', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const m = fromRows3(rows);
        expect(transpose3(m)).toBeCloseToArray(mat3.transpose(new Float64Array(9), m), 0);
        expect(transpose3(transpose3(m))).toBeCloseToArray(m, 0);
        const cols = [0, 1, 2].map((j) => rows.map((r) => r[j]!));
        expect(toRows3(transpose3(m))).toBeCloseToArray(cols, 0);
      }),
    );
  });

  it('transformVec3 matches three.js Vector3.applyMatrix3 and is linear', () => {
    fc.assert(
      fc.property(rowsArb, vec, vec, num, (rows, u, v, s) => {
        const m = fromRows3(rows);
        const ref = new Vector3(...u).applyMatrix3(threeFromRows(rows));
        expect(transformVec3(m, u)).toBeCloseToArray([ref.x, ref.y, ref.z], 1e-12);
        const lhs = transformVec3(m, [u[0] + s * v[0], u[1] + s * v[1], u[2] + s * v[2]]);
        const mu = transformVec3(m, u), mv = transformVec3(m, v);
        expect(lhs).toBeCloseToArray([mu[0] + s * mv[0], mu[1] + s * mv[1], mu[2] + s * mv[2]], 1e-9);
      }),
    );
  });

  it('transformVec3 of the basis vectors gives the columns', () => {
    const m = fromRows3([[1, 2, 3], [4, 5, 6], [7, 8, 10]]);
    expect(transformVec3(m, [1, 0, 0])).toBeCloseToArray([1, 4, 7], 0);
    expect(transformVec3(m, [0, 1, 0])).toBeCloseToArray([2, 5, 8], 0);
    expect(transformVec3(m, [0, 0, 1])).toBeCloseToArray([3, 6, 10], 0);
  });
});

describe('determinant3', () => {
  it('matches gl-matrix and three.js', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const m = fromRows3(rows);
        const ref = mat3.determinant(m);
        expect(determinant3(m)).toBeCloseTo(ref, 9);
        expect(determinant3(m)).toBeCloseTo(threeFromRows(rows).determinant(), 9);
      }),
    );
  });

  it('is multiplicative and transpose-invariant', () => {
    fc.assert(
      fc.property(matArb, matArb, (a, b) => {
        const lhs = determinant3(multiply3(a, b));
        const rhs = determinant3(a) * determinant3(b);
        expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(rhs)) * 1e3);
        expect(determinant3(transpose3(a))).toBeCloseTo(determinant3(a), 9);
      }),
    );
  });

  it('a worked example by hand: rows [2 0 1; 1 3 2; 1 1 1] has det 2(1) − 0 + 1(−2) = 0', () => {
    expect(determinant3(fromRows3([[2, 0, 1], [1, 3, 2], [1, 1, 1]]))).toBe(0);
    expect(determinant3(fromRows3([[2, 0, 0], [0, 3, 0], [0, 0, 4]]))).toBe(24);
  });
});

describe('cofactor3', () => {
  it('is the transpose of gl-matrix mat3.adjoint (the adjugate)', () => {
    fc.assert(
      fc.property(matArb, (m) => {
        const adj = mat3.adjoint(new Float64Array(9), m);
        expect(cofactor3(m)).toBeCloseToArray(mat3.transpose(new Float64Array(9), adj), 1e-12);
      }),
    );
  });

  it('equals det(M)·ᵗ[M⁻¹] from three.js when M is invertible', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const m = fromRows3(rows);
        const det = determinant3(m);
        fc.pre(Math.abs(det) > 1e-3);
        const invT = threeFromRows(rows).invert().transpose().elements.map((x) => x * det);
        expect(cofactor3(m)).toBeCloseToArray(invT, { abs: 1e-9, rel: 1e-9 });
      }),
    );
  });

  it('entries are the signed minors (Laplace: Σⱼ M_1j J̃_1j = det M), also when singular', () => {
    fc.assert(
      fc.property(matArb, (m) => {
        const r = toRows3(m), c = toRows3(cofactor3(m));
        for (let i = 0; i < 3; i++) {
          const expansion = r[i]![0]! * c[i]![0]! + r[i]![1]! * c[i]![1]! + r[i]![2]! * c[i]![2]!;
          expect(expansion).toBeCloseTo(determinant3(m), 8);
        }
        // M·ᵗJ̃ = det(M)·I, which holds for singular M too (then it is the zero matrix)
        const d = determinant3(m);
        expect(multiply3(m, transpose3(cofactor3(m)))).toBeCloseToArray(
          [d, 0, 0, 0, d, 0, 0, 0, d],
          1e-9 * size(m) ** 3,
        );
      }),
    );
  });

  it('maps a∧b to (Ma)∧(Mb) for every M, singular or not', () => {
    const cross = (u: Vec3, v: Vec3): Vec3 => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const singular = fc.tuple(vec, vec, num, num).map(([a, b, s, t]) =>
      fromRows3([a, b, [s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]]]),
    );
    fc.assert(
      fc.property(fc.oneof(matArb, singular), vec, vec, (m, a, b) => {
        const lhs = transformVec3(cofactor3(m), cross(a, b));
        const rhs = cross(transformVec3(m, a), transformVec3(m, b));
        expect(lhs).toBeCloseToArray(rhs, 1e-8 * size(m) ** 2 * 100);
      }),
    );
  });

  it('of a rank-1 matrix is zero (every 2×2 minor vanishes), finite, no NaN', () => {
    const m = fromRows3([[1, 2, 3], [2, 4, 6], [-1, -2, -3]]);
    expect(cofactor3(m)).toBeCloseToArray(new Float64Array(9), 0);
  });
});

describe('invert3', () => {
  it('matches gl-matrix mat3.invert and three.js Matrix3.invert', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const m = fromRows3(rows);
        fc.pre(Math.abs(determinant3(m)) > 1e-3);
        const inv = invert3(m);
        expect(inv).not.toBeNull();
        const gl = mat3.invert(new Float64Array(9), m)!;
        const tol = { abs: 1e-9, rel: 1e-9 };
        expect(inv!).toBeCloseToArray(gl, tol);
        expect(inv!).toBeCloseToArray(threeFromRows(rows).invert().elements, tol);
      }),
    );
  });

  it('M·M⁻¹ = M⁻¹·M = I for well-conditioned M', () => {
    // rotations times positive diagonal scalings times shears: well-conditioned by construction
    const wellConditioned = fc
      .tuple(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
      .map(([a, s, h]) =>
        multiply3(
          fromRows3([[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [0, 0, 1]]),
          fromRows3([[s, h, 0], [0, 1 / s, h], [0, 0, 1.5]]),
        ),
      );
    fc.assert(
      fc.property(wellConditioned, (m) => {
        const inv = invert3(m)!;
        expect(multiply3(m, inv)).toBeCloseToArray(identity3(), 1e-12);
        expect(multiply3(inv, m)).toBeCloseToArray(identity3(), 1e-12);
      }),
    );
  });

  it('a worked example by hand: diag(2, 4, −5) inverts to diag(1/2, 1/4, −1/5)', () => {
    expect(invert3(fromRows3([[2, 0, 0], [0, 4, 0], [0, 0, -5]]))!).toBeCloseToArray([0.5, 0, 0, 0, 0.25, 0, 0, 0, -0.2], 0);
  });

  it('returns null for singular matrices (and gl-matrix agrees), never NaN', () => {
    const cases: Mat3[] = [
      new Float64Array(9),
      fromRows3([[2, 0, 1], [1, 3, 2], [1, 1, 1]]), // det 0 by hand above
      fromRows3([[1, 2, 3], [2, 4, 6], [0, 0, 1]]), // two proportional rows
      fromRows3([[0, 0, 0.5], [0, 0, -1], [0, 0, 1]]), // the taper Jacobian at r = 0
    ];
    for (const m of cases) {
      expect(invert3(m)).toBeNull();
      expect(mat3.invert(new Float64Array(9), m)).toBeNull();
    }
    // an overflowing inverse (1/1e-310 = Infinity) is not finite: null rather than Infinity
    expect(invert3(fromRows3([[1e-310, 0, 0], [0, 1, 0], [0, 0, 1]]))).toBeNull();
    // but a merely small, well-conditioned matrix is invertible: singularity is relative
    expect(invert3(fromRows3([[1e-100, 0, 0], [0, 1e-100, 0], [0, 0, 1e-100]]))!).toBeCloseToArray(
      [1e100, 0, 0, 0, 1e100, 0, 0, 0, 1e100],
      { rel: 1e-15 },
    );
  });

  it('returns null for every matrix with two equal rows (property)', () => {
    fc.assert(
      fc.property(vec, vec, fc.integer({ min: 0, max: 2 }), (a, b, which) => {
        const rows = [a, a, b];
        [rows[which], rows[2]] = [rows[2]!, rows[which]!];
        expect(invert3(fromRows3(rows))).toBeNull();
      }),
    );
  });
});
