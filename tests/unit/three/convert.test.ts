// Tests of src/three/convert.ts against three.js 0.187's own math: Matrix4.applyMatrix4 /
// multiply, Quaternion.setFromAxisAngle / applyQuaternion, Object3D.updateMatrixWorld,
// PerspectiveCamera.matrixWorldInverse and Vector3.project.
// References: the slides' closed-form camera matrix (slide "Matrice de Caméra", rows
// [−sin θ, cos θ, 0, 0], [−cos φ cos θ, −cos φ sin θ, sin φ, 0], [−sin φ cos θ, −sin φ sin θ, −cos φ, ρ])
// written out here, not imported, and the annex's example rotation of (1,1,1) by π about
// (0, −√2/2, √2/2), which gives (−1,−1,−1).
import fc from 'fast-check';
import { Matrix4, Object3D, PerspectiveCamera, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { fromRows, multiply, rotationX, rotationZ, scaling, toRows, transformPoint, translation } from '../../../src/math/mat4';
import type { Mat4, Quat, Vec3 } from '../../../src/math/types';
import {
  fromMatrix4, fromThreeQuaternion, fromVector3, setCameraFromFrame, setCameraFromViewMatrix, setObjectMatrix,
  toMatrix4, toThreeQuaternion, toVector3,
} from '../../../src/three/convert';

const entry = fc.double({ min: -10, max: 10, noNaN: true });
const mat: fc.Arbitrary<Mat4> = fc.array(entry, { minLength: 16, maxLength: 16 }).map((a) => Float64Array.from(a));
const point: fc.Arbitrary<Vec3> = fc.tuple(entry, entry, entry);
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

/** The slide's closed-form camera matrix C(ρ, θ, φ), world -> camera, rows U, V, N. */
function slideCamera(rho: number, theta: number, phi: number): Mat4 {
  const st = Math.sin(theta), ct = Math.cos(theta), sp = Math.sin(phi), cp = Math.cos(phi);
  return fromRows([
    [-st, ct, 0, 0],
    [-cp * ct, -cp * st, sp, 0],
    [-sp * ct, -sp * st, -cp, rho],
    [0, 0, 0, 1],
  ]);
}
const S = fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]);
const rows3 = (C: Mat4): [Vec3, Vec3, Vec3] => {
  const r = toRows(C);
  return [r[0]!.slice(0, 3) as unknown as Vec3, r[1]!.slice(0, 3) as unknown as Vec3, r[2]!.slice(0, 3) as unknown as Vec3];
};
const cameraPositionOf = (rho: number, theta: number, phi: number): Vec3 => [
  rho * Math.sin(phi) * Math.cos(theta), rho * Math.sin(phi) * Math.sin(theta), rho * Math.cos(phi),
];

describe('toMatrix4 / fromMatrix4', () => {
  it('copies the column-major entries straight into .elements (no transpose)', () => {
    const m = Float64Array.from({ length: 16 }, (_, k) => k + 1);
    expect(toMatrix4(m).elements).toEqual(Array.from(m));
  });

  it('equals Matrix4.set() given the slide rows (set takes ROWS: the trap)', () => {
    fc.assert(
      fc.property(mat, (m) => {
        expect(toMatrix4(m).elements).toEqual(new Matrix4().set(...(toRows(m).flat() as Parameters<Matrix4['set']>)).elements);
      }),
    );
  });

  it("three's applyMatrix4 on a point equals our transformPoint (divides by w likewise)", () => {
    fc.assert(
      fc.property(mat, point, (m, p) => {
        const ours = transformPoint(m, p);
        const w = m[3]! * p[0] + m[7]! * p[1] + m[11]! * p[2] + m[15]!;
        fc.pre(ours !== null && Math.abs(w) > 1e-3);
        expect(fromVector3(toVector3(p).applyMatrix4(toMatrix4(m)))).toBeCloseToArray(ours!, { rel: 1e-9, abs: 1e-9 });
      }),
    );
  });

  it("products agree: toMatrix4(A·B) = toMatrix4(A).multiply(toMatrix4(B))", () => {
    fc.assert(
      fc.property(mat, mat, (a, b) => {
        expect(toMatrix4(multiply(a, b)).elements).toBeCloseToArray(toMatrix4(a).multiply(toMatrix4(b)).elements, { rel: 1e-12 });
      }),
    );
  });

  it('writes into and returns the target; leaves the input unchanged', () => {
    const m = translation(1, 2, 3);
    const before = Float64Array.from(m);
    const target = new Matrix4();
    expect(toMatrix4(m, target)).toBe(target);
    expect(target.elements.slice(12, 15)).toEqual([1, 2, 3]);
    expect(m).toEqual(before);
    const out = new Float64Array(16);
    expect(fromMatrix4(target, out)).toBe(out);
  });

  it('round-trips, and reads three.js-built matrices correctly', () => {
    fc.assert(fc.property(mat, (m) => void expect(fromMatrix4(toMatrix4(m))).toEqual(m)));
    expect(fromMatrix4(new Matrix4().makeTranslation(4, 5, 6))).toEqual(translation(4, 5, 6));
    expect(fromMatrix4(new Matrix4().makeRotationZ(0.7))).toBeCloseToArray(rotationZ(0.7), 1e-15);
  });

  it('rejects an array that is not 16 entries', () => {
    expect(() => toMatrix4(new Float64Array(9))).toThrow(RangeError);
  });
});

describe('toVector3 / fromVector3', () => {
  it('copies x, y, z both ways and reuses a target', () => {
    const v = new Vector3();
    expect(toVector3([1, -2, 3], v)).toBe(v);
    expect(v.toArray()).toEqual([1, -2, 3]);
    expect(fromVector3(v)).toEqual([1, -2, 3]);
  });
});

describe('toThreeQuaternion / fromThreeQuaternion (scalar first vs x, y, z, w)', () => {
  it('maps [q0, q1, q2, q3] to (x, y, z, w) = (q1, q2, q3, q0) and back', () => {
    const q = toThreeQuaternion([1, 2, 3, 4]);
    expect([q.x, q.y, q.z, q.w]).toEqual([2, 3, 4, 1]);
    expect(fromThreeQuaternion(q)).toEqual([1, 2, 3, 4]);
    const target = new Quaternion();
    expect(toThreeQuaternion([1, 0, 0, 0], target)).toBe(target);
  });

  it("our axis-angle quaternion [cos θ/2, sin θ/2 · n] is three's setFromAxisAngle(n, θ)", () => {
    fc.assert(
      fc.property(angle, fc.tuple(entry, entry, entry), (theta, a) => {
        const n = new Vector3(...a);
        fc.pre(n.length() > 1e-3);
        n.normalize();
        const ours: Quat = [Math.cos(theta / 2), ...(n.clone().multiplyScalar(Math.sin(theta / 2)).toArray() as [number, number, number])];
        const theirs = new Quaternion().setFromAxisAngle(n, theta);
        expect(toThreeQuaternion(ours).toArray()).toBeCloseToArray(theirs.toArray(), 1e-15);
      }),
    );
  });

  it("the annex's example: (1,1,1) turned by π about (0, −√2/2, √2/2) is (−1,−1,−1)", () => {
    const h = Math.SQRT2 / 2;
    const q: Quat = [Math.cos(Math.PI / 2), 0, -h * Math.sin(Math.PI / 2), h * Math.sin(Math.PI / 2)];
    const p = new Vector3(1, 1, 1).applyQuaternion(toThreeQuaternion(q));
    expect(fromVector3(p)).toBeCloseToArray([-1, -1, -1], 1e-15);
  });
});

describe('setObjectMatrix', () => {
  it("makes the object's world matrix our matrix (matrixAutoUpdate off)", () => {
    const m = multiply(translation(1, -2, 0.5), multiply(rotationX(0.4), scaling(2, 1, 3)));
    const o = new Object3D();
    o.position.set(9, 9, 9); // ignored from now on
    setObjectMatrix(o, m);
    o.updateMatrixWorld();
    expect(o.matrixAutoUpdate).toBe(false);
    expect(fromMatrix4(o.matrixWorld)).toBeCloseToArray(m, 1e-15);
  });
});

describe('setCameraFromFrame / setCameraFromViewMatrix (left-handed slide frame -> three.js camera)', () => {
  const rhoArb = fc.double({ min: 0.5, max: 50, noNaN: true });
  const thetaArb = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
  const phiArb = fc.double({ min: 0.01, max: Math.PI - 0.01, noNaN: true });

  it("the camera's view matrix is S·C, S = diag(1, 1, −1, 1), for the slide's closed form", () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const C = slideCamera(rho, theta, phi);
        const [U, V, N] = rows3(C);
        const camera = new PerspectiveCamera();
        expect(setCameraFromFrame(camera, cameraPositionOf(rho, theta, phi), U, V, N)).toBe(true);
        expect(fromMatrix4(camera.matrixWorldInverse)).toBeCloseToArray(multiply(S, C), 1e-9 * Math.max(1, rho));
        const viaC = new PerspectiveCamera();
        expect(setCameraFromViewMatrix(viaC, C)).toBe(true);
        expect(viaC.matrixWorld.elements).toBeCloseToArray(camera.matrixWorld.elements, 1e-9 * Math.max(1, rho));
      }),
    );
  });

  it('U is to the right of the image, V up, and the aimed point O in the middle, in front', () => {
    const rho = 6, theta = 0.5, phi = 1.1;
    const C = slideCamera(rho, theta, phi);
    const [U, V] = rows3(C);
    const camera = new PerspectiveCamera(50, 1, 0.1, 100);
    setCameraFromViewMatrix(camera, C);
    const ndc = (p: Vec3): number[] => new Vector3(...p).project(camera).toArray();
    const o = ndc([0, 0, 0]);
    expect(o.slice(0, 2)).toBeCloseToArray([0, 0], 1e-12);
    expect(Math.abs(o[2]!)).toBeLessThan(1); // between near and far: visible
    expect(ndc(U)[0]).toBeGreaterThan(0.1); // right
    expect(Math.abs(ndc(U)[1]!)).toBeLessThan(1e-9);
    expect(ndc(V)[1]).toBeGreaterThan(0.1); // up
    expect(Math.abs(ndc(V)[0]!)).toBeLessThan(1e-9);
  });

  it('refuses, and leaves the camera alone, for a right-handed or skewed frame', () => {
    const C = slideCamera(5, 0.3, 0.9);
    const [U, V, N] = rows3(C);
    const camera = new PerspectiveCamera();
    camera.position.set(1, 2, 3);
    const before = camera.matrixWorld.clone();
    const down: Vec3 = [-V[0], -V[1], -V[2]]; // the look-at slide's V = N ∧ U as written
    expect(setCameraFromFrame(camera, [0, 0, 5], U, down, N)).toBe(false);
    expect(setCameraFromFrame(camera, [0, 0, 5], U, [V[0] + 0.1, V[1], V[2]], N)).toBe(false);
    expect(setCameraFromFrame(camera, [0, 0, 5], [0, 0, 0], V, N)).toBe(false);
    expect(camera.position.toArray()).toEqual([1, 2, 3]);
    expect(camera.matrixWorld.equals(before)).toBe(true);
  });

  it('accepts non-unit vectors of a valid frame, normalising them', () => {
    const [U, V, N] = rows3(slideCamera(5, 0.3, 0.9));
    const a = new PerspectiveCamera(), b = new PerspectiveCamera();
    setCameraFromFrame(a, [1, 1, 1], U, V, N);
    expect(setCameraFromFrame(b, [1, 1, 1], [U[0] * 3, U[1] * 3, U[2] * 3], V, [N[0] / 2, N[1] / 2, N[2] / 2])).toBe(true);
    expect(b.matrixWorld.elements).toBeCloseToArray(a.matrixWorld.elements, 1e-12);
  });

  it('setCameraFromViewMatrix refuses a scaled or projective matrix', () => {
    const C = slideCamera(5, 0.3, 0.9);
    const camera = new PerspectiveCamera();
    expect(setCameraFromViewMatrix(camera, multiply(scaling(2, 2, 2), C))).toBe(false);
    const projective = Float64Array.from(C);
    projective[11] = 0.2; // last row 0 0 0.2 1
    expect(setCameraFromViewMatrix(camera, projective)).toBe(false);
  });
});
