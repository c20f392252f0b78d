// Tests of src/math/frames.ts. References: three.js 0.187 `Matrix4.makeBasis(U, V, N)
// .setPosition(O)` (columns U, V, N, O: the frame → world matrix) and its `.invert()`; gl-matrix
// 3.4.4 `mat4.set` (column-major arguments) times `mat4.fromTranslation(−O)`, the slide's
// "rotation then translation" written independently; random orthonormal frames are the
// columns of three.js rotation matrices of random unit quaternions.
import fc from 'fast-check';
import { mat3 as glMat3, mat4 as glMat4 } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { frameMatrix, frameToWorld, orthonormality } from '../../../src/math/frames';
import { identity, invert, multiply, transformPoint } from '../../../src/math/mat4';
import type { Vec3 } from '../../../src/math/types';
import { add, dot, scale, sub } from '../../../src/math/vec3';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const small = fc.double({ min: -10, max: 10, noNaN: true });
const smallVec: fc.Arbitrary<Vec3> = fc.tuple(small, small, small);

interface Frame {
  U: Vec3;
  V: Vec3;
  N: Vec3;
}
/** A random direct orthonormal frame: the columns of a three.js rotation matrix. */
const orthonormalFrame: fc.Arbitrary<Frame> = fc
  .tuple(small, small, small, small)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map(([x, y, z, w]) => {
    const m = new Matrix4().makeRotationFromQuaternion(new Quaternion(x, y, z, w).normalize());
    const [U, V, N] = [new Vector3(), new Vector3(), new Vector3()];
    m.extractBasis(U, V, N);
    return { U: U.toArray(), V: V.toArray(), N: N.toArray() };
  });
/** Any three vectors: the map is defined for non-orthonormal (even flat) triads too. */
const anyFrame: fc.Arbitrary<Frame> = fc.tuple(smallVec, smallVec, smallVec).map(([U, V, N]) => ({ U, V, N }));

const v3 = (v: Vec3) => new Vector3(...v);
const threeFrameToWorld = (f: Frame, O: Vec3) => new Matrix4().makeBasis(v3(f.U), v3(f.V), v3(f.N)).setPosition(v3(O));
const i: Vec3 = [1, 0, 0], j: Vec3 = [0, 1, 0], k: Vec3 = [0, 0, 1];

describe('frameMatrix', () => {
  it('equals R·T(−O) built with gl-matrix (R with rows U, V, N), for any vectors', () => {
    fc.assert(
      fc.property(anyFrame, vec, ({ U, V, N }, O) => {
        // mat4.set takes the entries column by column: column 1 is (U₁, V₁, N₁, 0), …
        const R = glMat4.set(new Float64Array(16), U[0], V[0], N[0], 0, U[1], V[1], N[1], 0, U[2], V[2], N[2], 0, 0, 0, 0, 1);
        const T = glMat4.fromTranslation(new Float64Array(16), [-O[0], -O[1], -O[2]]);
        expect(frameMatrix(U, V, N, O)).toBeCloseToArray(glMat4.multiply(new Float64Array(16), R, T), { abs: 1e-11, rel: 1e-13 });
      }),
    );
  });
  it('equals the three.js inverse of makeBasis(U, V, N).setPosition(O) for orthonormal frames', () => {
    fc.assert(
      fc.property(orthonormalFrame, vec, (f, O) => {
        const ref = threeFrameToWorld(f, O).invert().elements;
        expect(frameMatrix(f.U, f.V, f.N, O)).toBeCloseToArray(ref, 1e-12);
      }),
    );
  });
  it('gives a point the coordinates (U·(P − O), V·(P − O), N·(P − O)), for any vectors', () => {
    fc.assert(
      fc.property(anyFrame, vec, vec, ({ U, V, N }, O, P) => {
        const d = sub(P, O);
        expect(transformPoint(frameMatrix(U, V, N, O), P)!).toBeCloseToArray([dot(U, d), dot(V, d), dot(N, d)], { abs: 1e-10, rel: 1e-12 });
      }),
    );
  });
  it('sends O to 0 and O + U, O + V, O + N to the unit points when the frame is orthonormal', () => {
    fc.assert(
      fc.property(orthonormalFrame, vec, ({ U, V, N }, O) => {
        const m = frameMatrix(U, V, N, O);
        expect([O, add(O, U), add(O, V), add(O, N)].map((p) => transformPoint(m, p)!)).toBeCloseToArray(
          [[0, 0, 0], i, j, k],
          1e-12,
        );
      }),
    );
  });
  it('frameMatrix · frameToWorld = frameToWorld · frameMatrix = I₄ for orthonormal frames', () => {
    fc.assert(
      fc.property(orthonormalFrame, vec, ({ U, V, N }, O) => {
        expect(multiply(frameMatrix(U, V, N, O), frameToWorld(U, V, N, O))).toBeCloseToArray(identity(), 1e-13);
        expect(multiply(frameToWorld(U, V, N, O), frameMatrix(U, V, N, O))).toBeCloseToArray(identity(), 1e-12);
      }),
    );
  });
  it('slide "Transformation de repères": the rows are (c11 c12 c13), (c21 …), (c31 …) of U, V, N', () => {
    const [U, V, N]: Vec3[] = [[1, 2, 3], [4, 5, 6], [7, 8, 10]];
    const m = frameMatrix(U, V, N, [0, 0, 0]);
    // column-major: entry (row r, column c) is m[(c-1)*4 + (r-1)]
    const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r]));
    expect(rows).toBeCloseToArray([[1, 2, 3, 0], [4, 5, 6, 0], [7, 8, 10, 0], [0, 0, 0, 1]], 0);
  });
  it('slide "Matrice de Caméra": with the rows U, V, N of [C] and O = the camera, it is the printed [C]', () => {
    const rho = fc.double({ min: 0.1, max: 100, noNaN: true });
    const a = fc.double({ min: -7, max: 7, noNaN: true });
    fc.assert(
      fc.property(rho, a, a, (r, t, p) => {
        const [st, ct, sp, cp] = [Math.sin(t), Math.cos(t), Math.sin(p), Math.cos(p)];
        const U: Vec3 = [-st, ct, 0], V: Vec3 = [-cp * ct, -cp * st, sp], N: Vec3 = [-sp * ct, -sp * st, -cp];
        const C: Vec3 = [r * sp * ct, r * sp * st, r * cp]; // ρ(sin φ cos θ, sin φ sin θ, cos φ)
        // the slide's [C], row by row, typed into three.js Matrix4.set (which takes rows)
        const printed = new Matrix4().set(-st, ct, 0, 0, -cp * ct, -cp * st, sp, 0, -sp * ct, -sp * st, -cp, r, 0, 0, 0, 1);
        expect(frameMatrix(U, V, N, C)).toBeCloseToArray(printed.elements, { abs: 1e-13, rel: 1e-13 });
      }),
    );
  });
  it('is always finite and never null; a flat triad gives a singular matrix, which invert rejects', () => {
    fc.assert(fc.property(anyFrame, vec, ({ U, V, N }, O) => Array.from(frameMatrix(U, V, N, O)).every(Number.isFinite)));
    expect(invert(frameMatrix([1, 0, 0], [0, 1, 0], [1, 1, 0], [1, 2, 3]))).toBeNull();
    expect(invert(frameMatrix([0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, 3]))).toBeNull();
  });
});

describe('frameToWorld', () => {
  it('equals three.js makeBasis(U, V, N).setPosition(O), for any vectors', () => {
    fc.assert(
      fc.property(anyFrame, vec, (f, O) => {
        expect(frameToWorld(f.U, f.V, f.N, O)).toBeCloseToArray(threeFrameToWorld(f, O).elements, 0);
      }),
    );
  });
  it('sends the frame point (u, v, n) to O + u·U + v·V + n·N, for any vectors', () => {
    fc.assert(
      fc.property(anyFrame, vec, smallVec, ({ U, V, N }, O, [u, v, n]) => {
        const expected = add(add(add(O, scale(U, u)), scale(V, v)), scale(N, n));
        expect(transformPoint(frameToWorld(U, V, N, O), [u, v, n])!).toBeCloseToArray(expected, { abs: 1e-10, rel: 1e-12 });
      }),
    );
  });
  it('is NOT the inverse of frameMatrix once an axis is not unit: then use invert(frameMatrix(…))', () => {
    fc.assert(
      fc.property(orthonormalFrame, vec, fc.double({ min: 1.1, max: 3, noNaN: true }), ({ U, V, N }, O, s) => {
        const U2 = scale(U, s); // stretched axis: R is no longer orthogonal, R⁻¹ ≠ Rᵀ
        const back = multiply(frameMatrix(U2, V, N, O), frameToWorld(U2, V, N, O));
        expect(Math.abs(back[0]! - 1)).toBeGreaterThan(0.2); // (U2·U2) = s² ≠ 1
        expect(multiply(frameMatrix(U2, V, N, O), invert(frameMatrix(U2, V, N, O))!)).toBeCloseToArray(identity(), 1e-11);
      }),
    );
  });
  it('slide "Repères usuels: WCS, OCS, CCS": WCS is I₄; an object turned by π/2 about k at (1, 2, 3)', () => {
    expect(frameToWorld(i, j, k, [0, 0, 0])).toEqual(identity());
    // OCS with U = j, V = −i, N = k at (1, 2, 3): the object's point (1, 0, 0) is the world point (1, 3, 3)
    const ocs = frameToWorld(j, [-1, 0, 0], k, [1, 2, 3]);
    expect(transformPoint(ocs, [1, 0, 0])!).toBeCloseToArray([1, 3, 3], 0);
    expect(transformPoint(frameMatrix(j, [-1, 0, 0], k, [1, 2, 3]), [1, 3, 3])!).toBeCloseToArray([1, 0, 0], 0);
  });
  it('is always finite, last row (0, 0, 0, 1), never null', () => {
    fc.assert(
      fc.property(anyFrame, vec, ({ U, V, N }, O) => {
        const m = frameToWorld(U, V, N, O);
        expect(Array.from(m).every(Number.isFinite)).toBe(true);
        expect([m[3], m[7], m[11], m[15]]).toEqual([0, 0, 0, 1]);
      }),
    );
  });
});

describe('orthonormality', () => {
  it('measures norms with three.js Vector3.length, dots with Vector3.dot, and handedness by the sign of gl-matrix mat3.determinant', () => {
    fc.assert(
      fc.property(anyFrame, ({ U, V, N }) => {
        const o = orthonormality(U, V, N);
        expect(o.norms).toBeCloseToArray([v3(U).length(), v3(V).length(), v3(N).length()], 1e-12);
        expect([o.dots.UV, o.dots.UN, o.dots.VN]).toBeCloseToArray([v3(U).dot(v3(V)), v3(U).dot(v3(N)), v3(V).dot(v3(N))], 1e-12);
        const det = glMat3.determinant([...U, ...V, ...N]);
        if (Math.abs(det) > 1e-6 * o.norms[0] * o.norms[1] * o.norms[2]) {
          expect(o.handedness).toBe(det > 0 ? 'direct' : 'indirect');
        }
      }),
    );
  });
  it('accepts random rotations (direct) and their mirrors (indirect); rejects a stretch or a tilt above 1e-9', () => {
    fc.assert(
      fc.property(orthonormalFrame, fc.double({ min: 1e-8, max: 0.5, noNaN: true }), ({ U, V, N }, e) => {
        expect(orthonormality(U, V, N)).toMatchObject({ isOrthonormal: true, handedness: 'direct' });
        expect(orthonormality(U, V, scale(N, -1))).toMatchObject({ isOrthonormal: true, handedness: 'indirect' });
        const stretched = orthonormality(scale(U, 1 + e), V, N);
        expect(stretched.isOrthonormal).toBe(false);
        expect(stretched.norms[0]).toBeCloseTo(1 + e, 12);
        const tilted = orthonormality(U, add(V, scale(U, e)), N); // V leans towards U: U·V = e
        expect(tilted.isOrthonormal).toBe(false);
        expect(tilted.dots.UV).toBeCloseTo(e, 12);
        // rounding-sized errors are tolerated
        expect(orthonormality(scale(U, 1 + 1e-12), V, N).isOrthonormal).toBe(true);
      }),
    );
  });
  it('slide "Repère orthonormé": (i, j, k) has ‖·‖ = 1, dots 0, is direct; the camera frame of [C] is orthonormal, indirect', () => {
    expect(orthonormality(i, j, k)).toEqual({ norms: [1, 1, 1], dots: { UV: 0, UN: 0, VN: 0 }, isOrthonormal: true, handedness: 'direct' });
    const [t, p] = [0.7, 1.2];
    const U: Vec3 = [-Math.sin(t), Math.cos(t), 0];
    const V: Vec3 = [-Math.cos(p) * Math.cos(t), -Math.cos(p) * Math.sin(t), Math.sin(p)];
    const N: Vec3 = [-Math.sin(p) * Math.cos(t), -Math.sin(p) * Math.sin(t), -Math.cos(p)];
    expect(orthonormality(U, V, N)).toMatchObject({ isOrthonormal: true, handedness: 'indirect' });
  });
  it('reports a zero or repeated axis as not orthonormal with handedness null, never NaN', () => {
    const zero = orthonormality([0, 0, 0], j, k);
    expect(zero).toEqual({ norms: [0, 1, 1], dots: { UV: 0, UN: 0, VN: 0 }, isOrthonormal: false, handedness: null });
    const repeated = orthonormality(i, i, k);
    expect(repeated).toMatchObject({ isOrthonormal: false, handedness: null });
    expect(repeated.dots.UV).toBe(1);
    fc.assert(
      fc.property(anyFrame, ({ U, V, N }) => {
        const o = orthonormality(U, V, N);
        return [...o.norms, o.dots.UV, o.dots.UN, o.dots.VN].every(Number.isFinite);
      }),
    );
  });
});
