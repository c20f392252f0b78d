// Tests of src/math/mat4.ts. References: gl-matrix 3.4.4 `mat4` / `vec3` / `vec4` (into
// Float64Array outputs, so nothing is rounded to float32) and three.js 0.187 `Matrix4`
// (trap: `Matrix4.set()` takes ROWS, `.elements` is column-major, so `set(...rows.flat())`
// is compared with `fromRows(rows)`); the slides' printed matrices (camera factors and their
// closed form, [T] and its inverse, [M_P]) written row by row with `fromRows`.
import fc from 'fast-check';
import { mat4 as glMat4, vec3 as glVec3, vec4 as glVec4 } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3, Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  at,
  determinant,
  fromRows,
  identity,
  invert,
  multiply,
  multiplyInto,
  product,
  rotationX,
  rotationY,
  rotationZ,
  scaling,
  toRows,
  transformHomogeneous,
  transformPoint,
  translation,
  transpose,
} from '../../../src/math/mat4';
import type { Mat4, Vec3, Vec4 } from '../../../src/math/types';

// ---------------------------------------------------------------- arbitraries and helpers
const entry = fc.double({ min: -10, max: 10, noNaN: true });
const rowsArb = fc.array(fc.array(entry, { minLength: 4, maxLength: 4 }), { minLength: 4, maxLength: 4 });
const mat: fc.Arbitrary<Mat4> = fc.array(entry, { minLength: 16, maxLength: 16 }).map((a) => Float64Array.from(a));
// Diagonally dominant (|diagonal| ≥ 40 > 30 ≥ sum of the other |entries| of its row): far from singular.
const diagonallyDominant: fc.Arbitrary<Mat4> = mat.map((m) => {
  const c = Float64Array.from(m);
  for (const d of [0, 5, 10, 15]) c[d] = 50 + c[d]!;
  return c;
});
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const vec4: fc.Arbitrary<Vec4> = fc.tuple(coord, coord, coord, coord);
// A random rotation from three.js (independent of our rotationX/Y/Z): a random unit quaternion.
const threeRotation: fc.Arbitrary<Mat4> = fc
  .tuple(entry, entry, entry, entry)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map(([x, y, z, w]) => Float64Array.from(new Matrix4().makeRotationFromQuaternion(new Quaternion(x, y, z, w).normalize()).elements));
// A rigid motion T·Rz·Ry·Rx with a translation up to 100.
const rigid: fc.Arbitrary<Mat4> = fc
  .tuple(angle, angle, angle, vec)
  .map(([a, b, c, t]) => product(translation(...t), rotationZ(a), rotationY(b), rotationX(c)));
const wellConditioned = fc.oneof(diagonallyDominant, rigid, threeRotation);
const nonZero = fc.double({ min: 0.1, max: 10, noNaN: true }).chain((x) => fc.constantFrom(x, -x));

/** gl-matrix writing into a fresh Float64Array of n entries. */
function gl(n: number, f: (out: Float64Array) => unknown): Float64Array {
  const out = new Float64Array(n);
  f(out);
  return out;
}
const fromThree = (m: Matrix4): Mat4 => Float64Array.from(m.elements);
const threeOf = (m: Mat4): Matrix4 => new Matrix4().fromArray(Array.from(m));
const allFinite = (v: ArrayLike<number>) => Array.from(v).every(Number.isFinite);

// The slides' camera factors, "transformation inverse" forms, typed from the slides row by row.
const slideT = (x0: number, y0: number, z0: number) => fromRows([[1, 0, 0, -x0], [0, 1, 0, -y0], [0, 0, 1, -z0], [0, 0, 0, 1]]);
const slideRz = (t: number) =>
  fromRows([[Math.sin(t), -Math.cos(t), 0, 0], [Math.cos(t), Math.sin(t), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
const slideRu = (p: number) =>
  fromRows([[1, 0, 0, 0], [0, -Math.cos(p), Math.sin(p), 0], [0, -Math.sin(p), -Math.cos(p), 0], [0, 0, 0, 1]]);
const slideMu = fromRows([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
const slideC = (r: number, t: number, p: number) => {
  const [st, ct, sp, cp] = [Math.sin(t), Math.cos(t), Math.sin(p), Math.cos(p)];
  return [[-st, ct, 0, 0], [-cp * ct, -cp * st, sp, 0], [-sp * ct, -sp * st, -cp, r], [0, 0, 0, 1]];
};
const slideMP = (d: number) => fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1 / d, 0]]);

// ---------------------------------------------------------------- tests
describe('identity', () => {
  it('matches gl-matrix mat4.identity and three.js new Matrix4()', () => {
    expect(identity()).toBeCloseToArray(gl(16, (o) => glMat4.identity(o)), 0);
    expect(identity()).toBeCloseToArray(new Matrix4().elements, 0);
  });
  it('is the neutral element of the product, exactly, and returns a fresh matrix each time', () => {
    fc.assert(
      fc.property(mat, (m) => {
        expect(multiply(identity(), m)).toBeCloseToArray(m, 0);
        expect(multiply(m, identity())).toBeCloseToArray(m, 0);
      }),
    );
    expect(identity()).not.toBe(identity());
  });
  it('slides "Matrices homogènes": I₄ leaves every point where it is (x\' = x, …, w\' = w)', () => {
    expect(transformHomogeneous(identity(), [1, -2, 3, 4])).toBeCloseToArray([1, -2, 3, 4], 0);
  });
  it('is invertible, its own inverse, with determinant 1 (no degeneracy)', () => {
    expect(invert(identity())!).toBeCloseToArray(identity(), 0);
    expect(determinant(identity())).toBe(1);
  });
});

describe('fromRows', () => {
  it('matches three.js Matrix4.set, which also takes rows (its .elements are column-major)', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const t = new Matrix4();
        t.set(...(rows.flat() as Parameters<Matrix4['set']>));
        expect(fromRows(rows)).toBeCloseToArray(t.elements, 0);
      }),
    );
  });
  it('is undone by toRows, exactly', () => {
    fc.assert(fc.property(rowsArb, (rows) => {
      expect(toRows(fromRows(rows))).toEqual(rows);
    }));
  });
  it('slide "Translation au point d\'observation": [T] typed row by row has x₀, y₀, z₀ in column 4', () => {
    // column-major storage: column 4 is entries 12..14 (gl-matrix's fromTranslation layout)
    const T = fromRows([[1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 1, 4], [0, 0, 0, 1]]);
    expect(Array.from(T.subarray(12, 16))).toEqual([2, 3, 4, 1]);
    expect(T).toBeCloseToArray(gl(16, (o) => glMat4.fromTranslation(o, [2, 3, 4])), 0);
  });
  it('throws RangeError on the wrong shape (a programming error, not a degeneracy)', () => {
    expect(() => fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])).toThrow(RangeError);
    expect(() => fromRows([[1, 0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])).toThrow(RangeError);
  });
});

describe('toRows', () => {
  it('gives back the rows handed to three.js Matrix4.set', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const t = new Matrix4();
        t.set(...(rows.flat() as Parameters<Matrix4['set']>));
        expect(toRows(fromThree(t))).toEqual(rows);
      }),
    );
  });
  it('inverts fromRows, exactly, and toRows(m)[i-1][j-1] = at(m, i, j)', () => {
    fc.assert(
      fc.property(mat, (m) => {
        expect(fromRows(toRows(m))).toBeCloseToArray(m, 0);
        const viaAt = [1, 2, 3, 4].map((i) => [1, 2, 3, 4].map((j) => at(m, i, j)));
        expect(toRows(m)).toBeCloseToArray(viaAt, 0);
      }),
    );
  });
  it('slide "Matrice de Caméra": the closed form C reads back as printed', () => {
    const C = slideC(5, 0.3, 1.1);
    expect(toRows(fromRows(C))).toEqual(C);
  });
  it('returns finite rows for finite matrices (no NaN)', () => {
    fc.assert(fc.property(mat, (m) => allFinite(toRows(m).flat())));
  });
});

describe('at', () => {
  it('reads the argument n_ij of three.js Matrix4.set(n11, n12, …, n44) from its .elements', () => {
    fc.assert(
      fc.property(rowsArb, (rows) => {
        const args = rows.flat();
        const m = fromThree(new Matrix4().set(...(args as Parameters<Matrix4['set']>)));
        const viaAt = [1, 2, 3, 4].flatMap((i) => [1, 2, 3, 4].map((j) => at(m, i, j)));
        expect(viaAt).toBeCloseToArray(args, 0); // viaAt[(i-1)*4 + (j-1)] against n_ij
      }),
    );
  });
  it('at(m, i, j) = toRows(m)[i-1][j-1] for random m, i, j', () => {
    const ij = fc.integer({ min: 1, max: 4 });
    fc.assert(fc.property(mat, ij, ij, (m, i, j) => at(m, i, j) === toRows(m)[i - 1]![j - 1]));
  });
  it('slide "Transformation inverse résultante": C₃₄ = ρ, C₁₃ = 0, C₂₃ = sin φ', () => {
    const [rho, theta, phi] = [7, 0.4, 0.9];
    const C = product(slideMu, slideRu(phi), slideRz(theta), slideT(...cameraPosition(rho, theta, phi)));
    expect([at(C, 3, 4), at(C, 1, 3), at(C, 2, 3)]).toBeCloseToArray([rho, 0, Math.sin(phi)], 1e-14);
  });
  it('throws RangeError for an index outside 1..4 or not an integer', () => {
    const m = identity();
    for (const [i, j] of [[0, 1], [5, 1], [1, 0], [1, 5], [1.5, 2], [Number.NaN, 1]] as const) {
      expect(() => at(m, i, j)).toThrow(RangeError);
    }
  });
});

/** The camera position ρ(sin φ cos θ, sin φ sin θ, cos φ), re-derived here for the slide tests. */
function cameraPosition(rho: number, theta: number, phi: number): Vec3 {
  return [rho * Math.sin(phi) * Math.cos(theta), rho * Math.sin(phi) * Math.sin(theta), rho * Math.cos(phi)];
}

describe('multiplyInto', () => {
  it('matches gl-matrix mat4.multiply(out, a, b) and three.js multiplyMatrices', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        const out = new Float64Array(16);
        expect(multiplyInto(out, a, b)).toBe(out);
        expect(out).toBeCloseToArray(gl(16, (o) => glMat4.multiply(o, a, b)), { abs: 1e-12, rel: 1e-14 });
        expect(out).toBeCloseToArray(new Matrix4().multiplyMatrices(threeOf(a), threeOf(b)).elements, { abs: 1e-12, rel: 1e-14 });
      }),
    );
  });
  it('equals multiply when out aliases a, b or both, and leaves the other input unchanged', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        const expected = multiply(a, b);
        const a1 = Float64Array.from(a), b1 = Float64Array.from(b);
        expect(multiplyInto(a1, a1, b1)).toBe(a1); // out = a
        expect(a1).toEqual(expected);
        expect(b1).toEqual(b);
        const a2 = Float64Array.from(a), b2 = Float64Array.from(b);
        expect(multiplyInto(b2, a2, b2)).toBe(b2); // out = b
        expect(b2).toEqual(expected);
        expect(a2).toEqual(a);
        const sq = Float64Array.from(a);
        multiplyInto(sq, sq, sq); // out = a = b
        expect(sq).toEqual(multiply(a, a));
      }),
    );
  });
  it('does not touch its inputs when out is separate', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        const a0 = Float64Array.from(a), b0 = Float64Array.from(b);
        multiplyInto(new Float64Array(16), a, b);
        expect(a).toEqual(a0);
        expect(b).toEqual(b0);
      }),
    );
  });
  it('slide "Matrice de Caméra": [M_u]·[R_u] flips the sign of row 1 of [R_u]', () => {
    const Ru = slideRu(0.7);
    const rows = toRows(multiplyInto(new Float64Array(16), slideMu, Ru));
    expect(rows).toBeCloseToArray([toRows(Ru)[0]!.map((x) => -x), ...toRows(Ru).slice(1)], 0);
  });
});

describe('multiply', () => {
  it('matches gl-matrix mat4.multiply and three.js multiplyMatrices', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        expect(multiply(a, b)).toBeCloseToArray(gl(16, (o) => glMat4.multiply(o, a, b)), { abs: 1e-12, rel: 1e-14 });
        expect(multiply(a, b)).toBeCloseToArray(new Matrix4().multiplyMatrices(threeOf(a), threeOf(b)).elements, { abs: 1e-12, rel: 1e-14 });
      }),
    );
  });
  it('is the triple sum (AB)_ij = Σₖ A_ik B_kj, applies B first, and is associative', () => {
    fc.assert(
      fc.property(mat, mat, mat, vec, (a, b, c, p) => {
        const [ra, rb] = [toRows(a), toRows(b)];
        const sums = [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => [0, 1, 2, 3].reduce((s, k) => s + ra[i]![k]! * rb[k]![j]!, 0)));
        expect(toRows(multiply(a, b))).toBeCloseToArray(sums, { abs: 1e-12, rel: 1e-14 });
        const v: Vec4 = [...p, 1];
        expect(transformHomogeneous(multiply(a, b), v)).toBeCloseToArray(transformHomogeneous(a, transformHomogeneous(b, v)), {
          abs: 1e-9,
          rel: 1e-12,
        });
        expect(multiply(multiply(a, b), c)).toBeCloseToArray(multiply(a, multiply(b, c)), { abs: 1e-10, rel: 1e-12 });
      }),
    );
  });
  it('slide "Transposés de vecteurs et produit matriciel": products do not commute (Rz·T ≠ T·Rz)', () => {
    const [R, T] = [rotationZ(Math.PI / 2), translation(1, 0, 0)];
    // rotate then translate: (1,0,0) → (0,1,0) → (1,1,0); translate then rotate: → (2,0,0) → (0,2,0)
    expect(transformPoint(multiply(T, R), [1, 0, 0])!).toBeCloseToArray([1, 1, 0], 1e-15);
    expect(transformPoint(multiply(R, T), [1, 0, 0])!).toBeCloseToArray([0, 2, 0], 1e-15);
  });
  it('returns a new matrix and never NaN for finite inputs', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        const m = multiply(a, b);
        expect(m).not.toBe(a);
        expect(m).not.toBe(b);
        expect(allFinite(m)).toBe(true);
      }),
    );
  });
});

describe('product', () => {
  it('matches a chain of gl-matrix mat4.multiply in the order written', () => {
    fc.assert(
      fc.property(mat, mat, mat, (a, b, c) => {
        const bc = gl(16, (o) => glMat4.multiply(o, b, c));
        expect(product(a, b, c)).toBeCloseToArray(gl(16, (o) => glMat4.multiply(o, a, bc)), { abs: 1e-10, rel: 1e-12 });
      }),
    );
  });
  it('product(A, B, C) = A·(B·C); product(A) is a copy of A; product() = I₄', () => {
    fc.assert(
      fc.property(mat, mat, mat, (a, b, c) => {
        expect(product(a, b, c)).toEqual(multiply(a, multiply(b, c)));
        const p = product(a);
        expect(p).toEqual(a);
        expect(p).not.toBe(a);
        const a0 = Float64Array.from(a), b0 = Float64Array.from(b), c0 = Float64Array.from(c);
        product(a, b, c);
        expect([a, b, c]).toEqual([a0, b0, c0]); // inputs unchanged
      }),
    );
    expect(product()).toEqual(identity());
  });
  it('slide "Matrice de Caméra": [M_u][R_u][R_z][T] equals the printed closed form [C]', () => {
    const radius = fc.double({ min: 0.1, max: 100, noNaN: true });
    fc.assert(
      fc.property(radius, angle, angle, (rho, theta, phi) => {
        const C = product(slideMu, slideRu(phi), slideRz(theta), slideT(...cameraPosition(rho, theta, phi)));
        expect(toRows(C)).toBeCloseToArray(slideC(rho, theta, phi), { abs: 1e-13, rel: 1e-13 });
      }),
    );
  });
  it('never returns NaN for finite inputs', () => {
    fc.assert(fc.property(mat, mat, mat, (a, b, c) => allFinite(product(a, b, c))));
  });
});

describe('transpose', () => {
  it('matches gl-matrix mat4.transpose and three.js Matrix4.transpose', () => {
    fc.assert(
      fc.property(mat, (m) => {
        expect(transpose(m)).toBeCloseToArray(gl(16, (o) => glMat4.transpose(o, m)), 0);
        expect(transpose(m)).toBeCloseToArray(threeOf(m).transpose().elements, 0);
      }),
    );
  });
  it('is an involution, (AB)ᵀ = BᵀAᵀ, and leaves its input unchanged', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        const a0 = Float64Array.from(a);
        expect(transpose(transpose(a))).toEqual(a);
        expect(a).toEqual(a0);
        expect(transpose(multiply(a, b))).toBeCloseToArray(multiply(transpose(b), transpose(a)), { abs: 1e-12, rel: 1e-14 });
      }),
    );
  });
  it('slide "Transposés de vecteurs": the row-vector form [P\']ᵀ = [P]ᵀ[M₁]ᵀ…[Mₙ]ᵀ gives the same point', () => {
    fc.assert(
      fc.property(mat, mat, vec, (m1, m2, p) => {
        const P: Vec4 = [...p, 1];
        const column = transformHomogeneous(multiply(m2, m1), P);
        // row vector times matrix: (Pᵀ A)_j = Σᵢ Pᵢ A_ij, with A = M₁ᵀ M₂ᵀ
        const A = toRows(multiply(transpose(m1), transpose(m2)));
        const row = [0, 1, 2, 3].map((j) => P.reduce((s, Pi, i) => s + Pi * A[i]![j]!, 0));
        expect(row).toBeCloseToArray(column, { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('of a rotation is its inverse (no degeneracy: the transpose always exists)', () => {
    fc.assert(fc.property(threeRotation, (r) => {
      expect(multiply(transpose(r), r)).toBeCloseToArray(identity(), 1e-14);
    }));
  });
});

describe('determinant', () => {
  it('matches gl-matrix mat4.determinant and three.js Matrix4.determinant', () => {
    fc.assert(
      fc.property(mat, (m) => {
        expect(determinant(m)).toBeCloseToArray([glMat4.determinant(m)], { abs: 1e-9, rel: 1e-12 });
        expect(determinant(m)).toBeCloseToArray([threeOf(m).determinant()], { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('det(AB) = det A · det B, det(Mᵀ) = det M, and a row swap changes its sign', () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        expect(determinant(multiply(a, b))).toBeCloseToArray([determinant(a) * determinant(b)], { abs: 1e-6, rel: 1e-9 });
        expect(determinant(transpose(a))).toBeCloseToArray([determinant(a)], { abs: 1e-9, rel: 1e-12 });
        const r = toRows(a);
        expect(determinant(fromRows([r[1]!, r[0]!, r[2]!, r[3]!]))).toBeCloseToArray([-determinant(a)], { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('slides: det of a rotation is 1, of a scaling eₓe_ye_z, of [M_u] −1 (passage à un trièdre indirect)', () => {
    fc.assert(
      fc.property(angle, angle, (a, b) => {
        expect(determinant(multiply(rotationZ(a), rotationX(b)))).toBeCloseTo(1, 14);
      }),
    );
    expect(determinant(scaling(2, 3, 4))).toBe(24);
    expect(determinant(slideMu)).toBe(-1);
    expect(determinant(fromRows(slideC(5, 0.3, 1.1)))).toBeCloseTo(-1, 14); // the camera frame is indirect
  });
  it('is exactly 0 for singular matrices with exact entries, never NaN for finite ones', () => {
    expect(determinant(new Float64Array(16))).toBe(0);
    expect(determinant(fromRows([[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]]))).toBe(0);
    expect(determinant(slideMP(2))).toBe(0);
    fc.assert(fc.property(mat, (m) => Number.isFinite(determinant(m))));
  });
});

describe('invert', () => {
  it('matches gl-matrix mat4.invert and three.js Matrix4.invert on well-conditioned matrices', () => {
    fc.assert(
      fc.property(wellConditioned, (m) => {
        const inv = invert(m);
        expect(inv).not.toBeNull();
        expect(inv!).toBeCloseToArray(gl(16, (o) => glMat4.invert(o, m)), { abs: 1e-12, rel: 1e-12 });
        expect(inv!).toBeCloseToArray(threeOf(m).invert().elements, { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('invert(m)·m = m·invert(m) = I₄ and invert(invert(m)) = m, for well-conditioned m', () => {
    fc.assert(
      fc.property(wellConditioned, (m) => {
        const inv = invert(m)!;
        expect(multiply(inv, m)).toBeCloseToArray(identity(), 1e-12);
        expect(multiply(m, inv)).toBeCloseToArray(identity(), 1e-12);
        expect(invert(inv)!).toBeCloseToArray(m, { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('leaves its input unchanged', () => {
    fc.assert(
      fc.property(mat, (m) => {
        const m0 = Float64Array.from(m);
        invert(m);
        expect(m).toEqual(m0);
      }),
    );
  });
  it('slides "Transformation inverse": [T(x₀,y₀,z₀)]⁻¹ = [T(−x₀,−y₀,−z₀)], [R_z(θ − π/2)]⁻¹ is the printed inverse', () => {
    fc.assert(
      fc.property(vec, angle, (t, theta) => {
        expect(invert(translation(...t))!).toBeCloseToArray(slideT(...t), 1e-13);
        expect(invert(rotationZ(theta - Math.PI / 2))!).toBeCloseToArray(slideRz(theta), 1e-14);
        expect(invert(rotationX(Math.PI - theta))!).toBeCloseToArray(slideRu(theta), 1e-14);
      }),
    );
  });
  it('returns null for singular matrices with exact entries: zero, rank 3, [M_P], parallel, zero last row', () => {
    expect(invert(new Float64Array(16))).toBeNull();
    expect(invert(fromRows([[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]]))).toBeNull(); // rank 2
    expect(invert(fromRows([[1, 2, 0, 1], [0, 1, 3, 2], [1, 3, 3, 3], [4, 0, 1, 2]]))).toBeNull(); // row3 = row1 + row2
    expect(invert(slideMP(2))).toBeNull(); // rows 3 and 4 parallel: (0 0 1 0) and (0 0 1/2 0)
    expect(invert(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]]))).toBeNull(); // parallel projection
    expect(invert(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0]]))).toBeNull(); // zero last row
    expect(invert(scaling(0, 1, 1))).toBeNull();
  });
  it('still inverts regular matrices that are badly scaled (a tiny factor is not a singularity)', () => {
    for (const m of [scaling(1e-13, 1, 1), scaling(1e-8, 1e8, 1), multiply(scaling(1e-13, 1, 1), rotationZ(0.3)), multiply(rotationX(0.3), scaling(1e-13, 1, 1))]) {
      const inv = invert(m);
      expect(inv).not.toBeNull();
      expect(multiply(inv!, m)).toBeCloseToArray(identity(), 1e-12);
    }
  });
  it('returns null for random rank-3 matrices (row 4 = s·row 1 + t·row 2), whose det is rounding noise', () => {
    // In floating point the determinant of such a matrix is ~1e-16, rarely exactly 0: a test
    // on det === 0 alone returns a huge, meaningless "inverse" instead of null.
    const s = fc.double({ min: -2, max: 2, noNaN: true });
    fc.assert(
      fc.property(rowsArb, s, s, (rows, a, b) => {
        const r4 = rows[0]!.map((x, k) => a * x + b * rows[1]![k]!);
        expect(invert(fromRows([rows[0]!, rows[1]!, rows[2]!, r4]))).toBeNull();
      }),
    );
  });
  it('returns null (never NaN or Infinity entries) for non-finite matrices', () => {
    const withNaN = identity();
    withNaN[5] = Number.NaN;
    const withInf = identity();
    withInf[12] = Infinity;
    expect(invert(withNaN)).toBeNull();
    expect(invert(withInf)).toBeNull();
    fc.assert(
      fc.property(mat, (m) => {
        const inv = invert(m);
        return inv === null || allFinite(inv);
      }),
    );
  });
});

describe('translation', () => {
  it('matches gl-matrix mat4.fromTranslation and three.js makeTranslation', () => {
    fc.assert(
      fc.property(vec, (t) => {
        expect(translation(...t)).toBeCloseToArray(gl(16, (o) => glMat4.fromTranslation(o, t)), 0);
        expect(translation(...t)).toBeCloseToArray(new Matrix4().makeTranslation(...t).elements, 0);
      }),
    );
  });
  it('moves a point by (x, y, z), leaves directions (w = 0) alone, and composes by adding', () => {
    fc.assert(
      fc.property(vec, vec, vec, (t, u, p) => {
        expect(transformPoint(translation(...t), p)!).toBeCloseToArray([p[0] + t[0], p[1] + t[1], p[2] + t[2]], 0);
        expect(transformHomogeneous(translation(...t), [...p, 0])).toBeCloseToArray([...p, 0], 0);
        expect(multiply(translation(...t), translation(...u))).toBeCloseToArray(
          translation(t[0] + u[0], t[1] + u[1], t[2] + u[2]),
          0,
        );
      }),
    );
  });
  it('slide "Translation au point d\'observation": rows [1 0 0 x₀; 0 1 0 y₀; 0 0 1 z₀; 0 0 0 1]', () => {
    expect(toRows(translation(2, 3, 4))).toEqual([[1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 1, 4], [0, 0, 0, 1]]);
  });
  it('is always invertible (det 1) and finite for finite offsets', () => {
    fc.assert(
      fc.property(vec, (t) => {
        expect(determinant(translation(...t))).toBe(1);
        expect(invert(translation(...t))).not.toBeNull();
      }),
    );
  });
});

describe.each([
  ['rotationX', rotationX, glMat4.fromXRotation, 'makeRotationX', [1, 0, 0]],
  ['rotationY', rotationY, glMat4.fromYRotation, 'makeRotationY', [0, 1, 0]],
  ['rotationZ', rotationZ, glMat4.fromZRotation, 'makeRotationZ', [0, 0, 1]],
] as const)('%s', (name, rot, glRot, threeName, axis) => {
  it(`matches gl-matrix mat4.from${name[8]}Rotation and three.js ${threeName}`, () => {
    fc.assert(
      fc.property(angle, (a) => {
        expect(rot(a)).toBeCloseToArray(gl(16, (o) => glRot(o, a)), 1e-15);
        expect(rot(a)).toBeCloseToArray(new Matrix4()[threeName](a).elements, 1e-15);
      }),
    );
  });
  it('preserves lengths and the axis, has det 1, R(a)R(b) = R(a + b) and R(a)ᵀ = R(−a)', () => {
    fc.assert(
      fc.property(angle, angle, vec, (a, b, p) => {
        expect(glVec3.length(transformPoint(rot(a), p)!)).toBeCloseTo(Math.hypot(...p), 11);
        expect(transformPoint(rot(a), axis)!).toBeCloseToArray(axis, 1e-15);
        expect(determinant(rot(a))).toBeCloseTo(1, 14);
        expect(multiply(rot(a), rot(b))).toBeCloseToArray(rot(a + b), 1e-14);
        expect(transpose(rot(a))).toBeCloseToArray(rot(-a), 1e-15);
      }),
    );
  });
  it('turns the next axis towards the one after it by +π/2 (i → j about k, j → k about i, k → i about j)', () => {
    // right-hand rule in the direct triad (i, j, k)
    const next: Record<string, [Vec3, Vec3]> = {
      rotationX: [[0, 1, 0], [0, 0, 1]],
      rotationY: [[0, 0, 1], [1, 0, 0]],
      rotationZ: [[1, 0, 0], [0, 1, 0]],
    };
    const [from, to] = next[name]!;
    expect(transformPoint(rot(Math.PI / 2), from)!).toBeCloseToArray(to, 1e-15);
  });
  it('is finite, orthogonal and invertible for every finite angle', () => {
    fc.assert(
      fc.property(angle, (a) => {
        expect(allFinite(rot(a))).toBe(true);
        expect(invert(rot(a))!).toBeCloseToArray(transpose(rot(a)), 1e-15);
      }),
    );
  });
});

describe('rotation matrices on the slides', () => {
  it('"Rotation autour de l\'axe k": rotationZ(θ − π/2) is the printed [R_z]; rotationX(π − φ) the printed [R_u]', () => {
    fc.assert(
      fc.property(angle, (t) => {
        const c = Math.cos, s = Math.sin;
        const a = t - Math.PI / 2, b = Math.PI - t;
        expect(toRows(rotationZ(a))).toBeCloseToArray([[c(a), -s(a), 0, 0], [s(a), c(a), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], 0);
        expect(toRows(rotationX(b))).toBeCloseToArray([[1, 0, 0, 0], [0, c(b), -s(b), 0], [0, s(b), c(b), 0], [0, 0, 0, 1]], 0);
        // their "transformation inverse" forms are the inverses R(−a) = R(a)ᵀ; the slide writes
        // them with sin θ, cos θ instead of cos(θ − π/2) …, equal up to rounding of θ − π/2
        expect(rotationZ(-a)).toBeCloseToArray(slideRz(t), 1e-14);
        expect(rotationX(-b)).toBeCloseToArray(slideRu(t), 1e-14);
      }),
    );
  });
});

describe('scaling', () => {
  it('matches gl-matrix mat4.fromScaling and three.js makeScale', () => {
    fc.assert(
      fc.property(vec, (e) => {
        expect(scaling(...e)).toBeCloseToArray(gl(16, (o) => glMat4.fromScaling(o, e)), 0);
        expect(scaling(...e)).toBeCloseToArray(new Matrix4().makeScale(...e).elements, 0);
      }),
    );
  });
  it('multiplies coordinates one by one, det = eₓe_ye_z, and composes by multiplying factors', () => {
    fc.assert(
      fc.property(vec, vec, vec, (e, f, p) => {
        expect(transformPoint(scaling(...e), p)!).toBeCloseToArray([e[0] * p[0], e[1] * p[1], e[2] * p[2]], 0);
        expect(determinant(scaling(...e))).toBeCloseToArray([e[0] * e[1] * e[2]], { rel: 1e-15 });
        expect(multiply(scaling(...e), scaling(...f))).toBeCloseToArray(scaling(e[0] * f[0], e[1] * f[1], e[2] * f[2]), 0);
      }),
    );
  });
  it('slide "Transformation d\'échelle": (X, Y, Z) = (eₓx, e_yy, e_zz), e.g. diag(2, 3, 4)·(1, 1, 1) = (2, 3, 4)', () => {
    expect(toRows(scaling(2, 3, 4))).toEqual([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [0, 0, 0, 1]]);
    expect(transformPoint(scaling(2, 3, 4), [1, 1, 1])!).toBeCloseToArray([2, 3, 4], 0);
  });
  it('with a zero factor is singular: invert gives null, not NaN', () => {
    expect(invert(scaling(1, 0, 1))).toBeNull();
    expect(invert(scaling(0, 0, 0))).toBeNull();
  });
});

describe('transformHomogeneous', () => {
  it('matches gl-matrix vec4.transformMat4 and three.js Vector4.applyMatrix4', () => {
    fc.assert(
      fc.property(mat, vec4, (m, v) => {
        expect(transformHomogeneous(m, v)).toBeCloseToArray(gl(4, (o) => glVec4.transformMat4(o, v, m)), { abs: 1e-11, rel: 1e-14 });
        expect(transformHomogeneous(m, v)).toBeCloseToArray(new Vector4(...v).applyMatrix4(threeOf(m)).toArray(), {
          abs: 1e-11,
          rel: 1e-14,
        });
      }),
    );
  });
  it('is linear: M(u + s·v) = Mu + s·Mv, and leaves its inputs unchanged', () => {
    const s = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(mat, vec4, vec4, s, (m, u, v, k) => {
        const m0 = Float64Array.from(m);
        const lhs = transformHomogeneous(m, [0, 1, 2, 3].map((i) => u[i]! + k * v[i]!) as unknown as Vec4);
        const [mu, mv] = [transformHomogeneous(m, u), transformHomogeneous(m, v)];
        expect(lhs).toBeCloseToArray(mu.map((x, i) => x + k * mv[i]!), { abs: 1e-8, rel: 1e-12 });
        expect(m).toEqual(m0);
      }),
    );
  });
  it('slide "Coordonnées homogènes": x\'_i = Σⱼ C_ij x_j, the printed product, evaluated directly', () => {
    fc.assert(
      fc.property(rowsArb, vec4, (C, v) => {
        const direct = C.map((row) => row[0]! * v[0] + row[1]! * v[1] + row[2]! * v[2] + row[3]! * v[3]);
        expect(transformHomogeneous(fromRows(C), v)).toBeCloseToArray(direct, { abs: 1e-11, rel: 1e-14 });
      }),
    );
  });
  it('returns finite values for finite inputs (no degeneracy: no divide)', () => {
    fc.assert(fc.property(mat, vec4, (m, v) => allFinite(transformHomogeneous(m, v))));
    expect(transformHomogeneous(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0]]), [1, 2, 3, 1])).toEqual([1, 2, 3, 0]);
  });
});

describe('transformPoint', () => {
  it('matches gl-matrix vec3.transformMat4 and three.js Vector3.applyMatrix4 (both divide by w)', () => {
    fc.assert(
      fc.property(mat, vec, (m, p) => {
        const w = m[3]! * p[0] + m[7]! * p[1] + m[11]! * p[2] + m[15]!;
        fc.pre(Math.abs(w) > 1e-3); // gl-matrix replaces w = 0 by 1; compare only away from it
        const tol = { abs: 1e-9, rel: 1e-9 };
        expect(transformPoint(m, p)!).toBeCloseToArray(gl(3, (o) => glVec3.transformMat4(o, p, m)), tol);
        expect(transformPoint(m, p)!).toBeCloseToArray(new Vector3(...p).applyMatrix4(threeOf(m)).toArray(), tol);
      }),
    );
  });
  it('preserves lengths under a rotation; is unchanged when M is multiplied by s ≠ 0 (projective)', () => {
    fc.assert(
      fc.property(threeRotation, vec, (r, p) => {
        expect(Math.hypot(...transformPoint(r, p)!)).toBeCloseTo(Math.hypot(...p), 11);
      }),
    );
    fc.assert(
      fc.property(diagonallyDominant, vec, nonZero, (m, p, s) => {
        const scaled = m.map((x) => s * x);
        expect(transformPoint(scaled, p)!).toBeCloseToArray(transformPoint(m, p)!, { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('slide "Matrice de projection": [M_P] sends (x₀, y₀, z) to (d·x₀/z, d·y₀/z, d) (Thalès)', () => {
    expect(transformPoint(slideMP(2), [3, 6, 4])!).toBeCloseToArray([1.5, 3, 2], 0);
  });
  it('returns null when w\' = 0 or the divide overflows, never NaN', () => {
    expect(transformPoint(slideMP(2), [1, 1, 0])).toBeNull(); // w' = z/d = 0
    expect(transformPoint(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0]]), [1, 2, 3])).toBeNull();
    expect(transformPoint(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1e-310]]), [1e10, 0, 0])).toBeNull();
    const withNaN = identity();
    withNaN[0] = Number.NaN;
    expect(transformPoint(withNaN, [1, 2, 3])).toBeNull();
    fc.assert(
      fc.property(mat, vec, (m, p) => {
        const q = transformPoint(m, p);
        return q === null || allFinite(q);
      }),
    );
  });
});
