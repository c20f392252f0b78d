// Tests of src/math/projection.ts. References: the slides' matrices typed row by row into
// three.js 0.187 `Matrix4.set` / `Matrix3.set` (which take rows; their `.elements` are
// column-major); gl-matrix 3.4.4 `vec3.transformMat4` / `vec4.transformMat4` (Float64Array
// outputs) and three.js `Vector3.applyMatrix4` for the projected point; Thalès re-derived
// (x_d = d·x₀/z); vanishing points as the limit of the projection far along a line.
import fc from 'fast-check';
import { mat4 as glMat4, vec3 as glVec3, vec4 as glVec4 } from 'gl-matrix';
import { Matrix3, Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { identity, invert, multiply, product, rotationZ, toRows, translation } from '../../../src/math/mat4';
import {
  divideByW,
  fromBlocks,
  parallel,
  perspective,
  perspective3,
  project,
  projectSteps,
  vanishingPoint,
} from '../../../src/math/projection';
import type { Mat3, Mat4, Vec3, Vec4 } from '../../../src/math/types';
import { add, length, scale } from '../../../src/math/vec3';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
// a distance d ≠ 0: |d| in [0.1, 50], either sign
const distance = fc.double({ min: 0.1, max: 50, noNaN: true }).chain((d) => fc.constantFrom(d, -d));
// a perspective3 argument: a finite non-zero distance or ±Infinity (no vanishing point on that axis)
const distanceOrInf = fc.oneof(distance, fc.constantFrom(Infinity, -Infinity));
// points off the plane z = 0 of the centre
const offPlane = vec.filter((p) => Math.abs(p[2]) > 1e-3);
const entry = fc.double({ min: -10, max: 10, noNaN: true });
const row3 = fc.tuple(entry, entry, entry);

/** The slide's rows typed into three.js Matrix4.set, as a column-major Float64Array. */
const threeRows = (...rows: number[][]): Mat4 => Float64Array.from(new Matrix4().set(...(rows.flat() as Parameters<Matrix4['set']>)).elements);
const gl = (n: number, f: (out: Float64Array) => unknown) => {
  const out = new Float64Array(n);
  f(out);
  return out;
};
const inv = (d: number) => (Number.isFinite(d) ? 1 / d : 0);

describe('perspective', () => {
  it('is the slide\'s [M_P] = [1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 1/d 0] typed into three.js Matrix4.set', () => {
    fc.assert(
      fc.property(distance, (d) => {
        expect(perspective(d)!).toBeCloseToArray(threeRows([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1 / d, 0]), 0);
      }),
    );
  });
  it('Thalès: project(perspective(d), p) = (d·x/z, d·y/z, d); points on one ray through O share an image', () => {
    fc.assert(
      fc.property(distance, offPlane, fc.double({ min: 0.01, max: 100, noNaN: true }), (d, p, s) => {
        const [x, y, z] = p;
        const image = project(perspective(d)!, p)!;
        expect(image).toBeCloseToArray([(d * x) / z, (d * y) / z, d], { abs: 1e-9, rel: 1e-12 });
        expect(project(perspective(d)!, scale(p, s))!).toBeCloseToArray(image, { abs: 1e-9, rel: 1e-11 });
        // a point already on the image plane z = d stays where it is
        expect(project(perspective(d)!, [x, y, d])!).toBeCloseToArray([x, y, d], { abs: 1e-12, rel: 1e-14 });
      }),
    );
  });
  it('slide "Calcul de projections sur un axe": d = 2, (x₀, y₀, z) = (3, 6, 4) gives x_d = 2·3/4 = 1.5, y_d = 2·6/4 = 3', () => {
    expect(project(perspective(2)!, [3, 6, 4])!).toBeCloseToArray([1.5, 3, 2], 0);
    // similar triangles P_dQ/OQ = P₀P/OP: x_d/d = x₀/z
    const [xd] = project(perspective(5)!, [7, 0, 10])!;
    expect(xd / 5).toBeCloseTo(7 / 10, 15);
  });
  it('returns null for d = 0, ±0, NaN or ±Infinity; the projected point at z = 0 is null, never NaN', () => {
    for (const d of [0, -0, Number.NaN, Infinity, -Infinity]) expect(perspective(d)).toBeNull();
    fc.assert(
      fc.property(distance, coord, coord, (d, x, y) => {
        expect(project(perspective(d)!, [x, y, 0])).toBeNull();
        expect(project(perspective(d)!, [x, y, -0])).toBeNull();
      }),
    );
    expect(invert(perspective(2)!)).toBeNull(); // rows 3 and 4 are parallel: a projection loses depth
  });
});

describe('perspective3', () => {
  it('is the slide\'s three-axis [M_P] with last row 1/dx 1/dy 1/dz 0, typed into three.js Matrix4.set', () => {
    fc.assert(
      fc.property(distanceOrInf, distanceOrInf, distanceOrInf, (dx, dy, dz) => {
        const ref = threeRows([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [inv(dx), inv(dy), inv(dz), 0]);
        expect(perspective3(dx, dy, dz)!).toBeCloseToArray(ref, 0);
      }),
    );
  });
  it('with two infinities equals perspective(d): one vanishing point', () => {
    fc.assert(
      fc.property(distance, (d) => {
        expect(perspective3(Infinity, Infinity, d)!).toEqual(perspective(d)!);
        expect(perspective3(-Infinity, Infinity, d)!).toEqual(perspective(d)!); // −∞ gives +0, not −0
      }),
      { numRuns: 50 }, // typed-array toEqual is slow, and d only scales one entry
    );
  });
  it('sends lines along i, j, k to the vanishing points (dx, 0, 0), (0, dy, 0), (0, 0, dz) (limit far along each line)', () => {
    fc.assert(
      fc.property(distance, distance, distance, vec, (dx, dy, dz, p0) => {
        const m = perspective3(dx, dy, dz)!;
        const far = 1e12; // the image is vp·(1 + O(w(P₀)/(t·w(u)))): with |P₀| ≤ 100, |d| ≥ 0.1 that is ≤ 1e-7
        const expected: Vec3[] = [[dx, 0, 0], [0, dy, 0], [0, 0, dz]];
        [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((u, a) => {
          expect(project(m, add(p0, scale(u as unknown as Vec3, far)))!).toBeCloseToArray(expected[a]!, { abs: 1e-6, rel: 1e-6 });
        });
      }),
    );
  });
  it('slide "Projections sur trois axes": dx = 2, dy = 4, dz = 8 puts 1/2, 1/4, 1/8 in row 4 and w\' = x/2 + y/4 + z/8', () => {
    const m = perspective3(2, 4, 8)!;
    expect(toRows(m)[3]).toEqual([0.5, 0.25, 0.125, 0]);
    expect(projectSteps(m, [2, 4, 8]).homogeneous).toEqual([2, 4, 8, 3]);
    expect(project(m, [2, 4, 8])!).toBeCloseToArray([2 / 3, 4 / 3, 8 / 3], 1e-15);
  });
  it('returns null when an argument is 0, −0 or NaN; three infinities give a zero last row and only null images', () => {
    for (const args of [[0, 1, 1], [1, -0, 1], [1, 1, 0], [Number.NaN, 1, 1], [1, 1, Number.NaN]] as [number, number, number][]) {
      expect(perspective3(...args)).toBeNull();
    }
    const none = perspective3(Infinity, -Infinity, Infinity)!;
    expect(toRows(none)[3]).toEqual([0, 0, 0, 0]);
    expect(Object.is(none[7], 0)).toBe(true); // exactly +0
    fc.assert(fc.property(vec, (p) => project(none, p) === null));
  });
});

describe('parallel', () => {
  it('is the orthographic projection along k: three.js makeScale(1, 1, 0) and gl-matrix fromScaling([1, 1, 0])', () => {
    expect(parallel()).toBeCloseToArray(new Matrix4().makeScale(1, 1, 0).elements, 0);
    expect(parallel()).toBeCloseToArray(gl(16, (o) => glMat4.fromScaling(o, [1, 1, 0])), 0);
  });
  it('sends (x, y, z) to (x, y, 0), is idempotent (P·P = P), and keeps parallel lines parallel (no vanishing point)', () => {
    fc.assert(
      fc.property(vec, vec, (p, u) => {
        expect(project(parallel(), p)!).toBeCloseToArray([p[0], p[1], 0], 0);
        expect(multiply(parallel(), parallel())).toEqual(parallel());
        expect(vanishingPoint(parallel(), u)).toBeNull();
      }),
    );
  });
  it('slide "Projections": the parallel projection is the perspective with its centre sent to infinity', () => {
    // centre (0, 0, −D), image plane z = 0: T(0,0,−D)·M_P(D)·T(0,0,D), and D → ∞
    const D = 1e9;
    const central = product(translation(0, 0, -D), perspective(D)!, translation(0, 0, D));
    fc.assert(
      fc.property(vec, (p) => {
        expect(project(central, p)!).toBeCloseToArray(project(parallel(), p)!, { abs: 1e-5, rel: 1e-6 });
      }),
    );
  });
  it('always has an image (w\' = 1), but is singular: invert gives null', () => {
    fc.assert(fc.property(vec, (p) => project(parallel(), p) !== null));
    expect(invert(parallel())).toBeNull();
  });
});

describe('fromBlocks', () => {
  it('equals [R T; Pᵀ E] typed into three.js Matrix4.set, with R made by three.js Matrix3.set (rows)', () => {
    fc.assert(
      fc.property(row3, row3, row3, row3, row3, entry, (r1, r2, r3, T, P, E) => {
        const R: Mat3 = Float64Array.from(new Matrix3().set(...r1, ...r2, ...r3).elements);
        const ref = threeRows([...r1, T[0]], [...r2, T[1]], [...r3, T[2]], [...P, E]);
        expect(fromBlocks(R, T, P, E)).toBeCloseToArray(ref, 0);
      }),
    );
  });
  it('round-trips with toRows; with P = 0, E = 1 it is the affine map p → R p + T', () => {
    fc.assert(
      fc.property(row3, row3, row3, row3, row3, entry, vec, (r1, r2, r3, T, P, E, p) => {
        const R: Mat3 = Float64Array.from(new Matrix3().set(...r1, ...r2, ...r3).elements);
        expect(toRows(fromBlocks(R, T, P, E))).toEqual([[...r1, T[0]], [...r2, T[1]], [...r3, T[2]], [...P, E]]);
        const Rp = [r1, r2, r3].map((r) => r[0] * p[0] + r[1] * p[1] + r[2] * p[2]);
        expect(project(fromBlocks(R, T, [0, 0, 0], 1), p)!).toBeCloseToArray(
          Rp.map((x, a) => x + T[a]!),
          { abs: 1e-10, rel: 1e-13 },
        );
      }),
    );
  });
  it('rebuilds the slides\' matrices from their blocks: [M_P], parallel, T·R_z', () => {
    const I3: Mat3 = Float64Array.from([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    fc.assert(
      fc.property(distance, vec, fc.double({ min: -7, max: 7, noNaN: true }), (d, t, a) => {
        expect(fromBlocks(I3, [0, 0, 0], [0, 0, 1 / d], 0)).toEqual(perspective(d)!);
        // the rotation block of R_z(a), column-major
        const Rz: Mat3 = Float64Array.from([Math.cos(a), Math.sin(a), 0, -Math.sin(a), Math.cos(a), 0, 0, 0, 1]);
        expect(fromBlocks(Rz, t, [0, 0, 0], 1)).toBeCloseToArray(multiply(translation(...t), rotationZ(a)), 1e-15);
      }),
    );
    expect(fromBlocks(Float64Array.from([1, 0, 0, 0, 1, 0, 0, 0, 0]), [0, 0, 0], [0, 0, 0], 1)).toEqual(parallel());
    expect(fromBlocks(I3, [0, 0, 0], [0, 0, 0], 1)).toEqual(identity());
  });
  it('slide "Matrice Homogène et transformations affines": R_ij, T_i4, P_4j, E_44 land where printed', () => {
    // R rows (1 2 3), (4 5 6), (7 8 9), column-major: R_ij = R[(j-1)*3 + (i-1)]
    const R: Mat3 = Float64Array.from([1, 4, 7, 2, 5, 8, 3, 6, 9]);
    expect(toRows(fromBlocks(R, [10, 11, 12], [13, 14, 15], 16))).toEqual([
      [1, 2, 3, 10],
      [4, 5, 6, 11],
      [7, 8, 9, 12],
      [13, 14, 15, 16],
    ]);
  });
  it('throws RangeError when R does not have 9 entries (wrong kind), never returns NaN for finite blocks', () => {
    expect(() => fromBlocks(new Float64Array(16), [0, 0, 0], [0, 0, 0], 1)).toThrow(RangeError);
    expect(() => fromBlocks(new Float64Array(8), [0, 0, 0], [0, 0, 0], 1)).toThrow(RangeError);
    fc.assert(
      fc.property(row3, row3, row3, row3, row3, entry, (r1, r2, r3, T, P, E) =>
        Array.from(fromBlocks(Float64Array.from([...r1, ...r2, ...r3]), T, P, E)).every(Number.isFinite),
      ),
    );
  });
});

describe('divideByW', () => {
  it('matches three.js: Vector3.applyMatrix4 of the identity-padded point divides by w the same way', () => {
    // a homogeneous (x, y, z, w) is the image of (x, y, z) under diag(1, 1, 1, 0) + w·e₄₄
    fc.assert(
      fc.property(vec, distance, ([x, y, z], w) => {
        const m = new Matrix4().set(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, w);
        expect(divideByW([x, y, z, w])!).toBeCloseToArray(new Vector3(x, y, z).applyMatrix4(m).toArray(), { abs: 1e-12, rel: 1e-14 });
      }),
    );
  });
  it('is invariant under scaling the homogeneous vector by s ≠ 0', () => {
    fc.assert(
      fc.property(vec, distance, distance, (p, w, s) => {
        const h: Vec4 = [...p, w];
        expect(divideByW(h.map((c) => c * s) as unknown as Vec4)!).toBeCloseToArray(divideByW(h)!, { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('slide "Coordonnées homogènes": (2, 4, 6, 2) is the point (1, 2, 3)', () => {
    expect(divideByW([2, 4, 6, 2])).toEqual([1, 2, 3]);
  });
  it('returns null for w = 0 (a direction), an overflowing divide, or NaN', () => {
    expect(divideByW([1, 2, 3, 0])).toBeNull();
    expect(divideByW([1, 2, 3, -0])).toBeNull();
    expect(divideByW([1e300, 0, 0, 1e-300])).toBeNull();
    expect(divideByW([Number.NaN, 0, 0, 1])).toBeNull();
  });
});

describe('project', () => {
  it('matches gl-matrix vec3.transformMat4 and three.js Vector3.applyMatrix4 (both divide by w) when w\' ≠ 0', () => {
    fc.assert(
      fc.property(distanceOrInf, distanceOrInf, distance, vec, (dx, dy, dz, p) => {
        const m = perspective3(dx, dy, dz)!;
        const w = p[0] * inv(dx) + p[1] * inv(dy) + p[2] * inv(dz);
        fc.pre(Math.abs(w) > 1e-3); // gl-matrix replaces w = 0 by 1
        const tol = { abs: 1e-9, rel: 1e-10 };
        expect(project(m, p)!).toBeCloseToArray(gl(3, (o) => glVec3.transformMat4(o, p, m)), tol);
        expect(project(m, p)!).toBeCloseToArray(new Vector3(...p).applyMatrix4(new Matrix4().fromArray(Array.from(m))).toArray(), tol);
      }),
    );
  });
  it('equals projectSteps(m, p).divided and is unchanged when m is multiplied by s ≠ 0', () => {
    fc.assert(
      fc.property(distance, distance, distance, offPlane, distance, (dx, dy, dz, p, s) => {
        const m = perspective3(dx, dy, dz)!;
        expect(project(m, p)).toEqual(projectSteps(m, p).divided);
        // away from w' ≈ 0, where the image is huge and cancellation makes it ill-conditioned
        fc.pre(Math.abs(projectSteps(m, p).homogeneous[3]) > 1e-2);
        expect(project(m.map((x) => x * s), p)!).toBeCloseToArray(project(m, p)!, { abs: 1e-9, rel: 1e-9 });
      }),
    );
  });
  it('slide "Projection sur un axe": the camera looks along z, so d·x₀/z shrinks with distance', () => {
    const near = project(perspective(1)!, [1, 0, 2])!, far = project(perspective(1)!, [1, 0, 4])!;
    expect([near[0], far[0]]).toBeCloseToArray([0.5, 0.25], 0);
  });
  it('returns null when w\' = 0 or the divide overflows, never NaN', () => {
    expect(project(perspective(3)!, [1, 2, 0])).toBeNull();
    expect(project(perspective3(1, 1, 1)!, [1, -1, 0])).toBeNull(); // w' = 1 − 1 + 0
    expect(project(perspective(1)!, [1e300, 0, 1e-300])).toBeNull(); // x'/w' = 1e600 overflows
    fc.assert(
      fc.property(distanceOrInf, distanceOrInf, distanceOrInf, vec, (dx, dy, dz, p) => {
        const q = project(perspective3(dx, dy, dz)!, p);
        return q === null || q.every(Number.isFinite);
      }),
    );
  });
});

describe('projectSteps', () => {
  it('homogeneous is gl-matrix vec4.transformMat4 of (x, y, z, 1); divided is its xyz over its w', () => {
    fc.assert(
      fc.property(distanceOrInf, distanceOrInf, distance, vec, (dx, dy, dz, p) => {
        const m = perspective3(dx, dy, dz)!;
        const ref = gl(4, (o) => glVec4.transformMat4(o, [...p, 1], m));
        const steps = projectSteps(m, p);
        expect(steps.homogeneous).toBeCloseToArray(ref, { abs: 1e-12, rel: 1e-14 });
        fc.pre(Math.abs(ref[3]!) > 1e-6);
        expect(steps.divided!).toBeCloseToArray([ref[0]! / ref[3]!, ref[1]! / ref[3]!, ref[2]! / ref[3]!], { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('under perspective(d): homogeneous = (x, y, z, z/d), and divided·w\' gives back (x, y, z)', () => {
    fc.assert(
      fc.property(distance, offPlane, (d, p) => {
        const { homogeneous, divided } = projectSteps(perspective(d)!, p);
        expect(homogeneous).toBeCloseToArray([...p, p[2] / d], { abs: 0, rel: 1e-15 }); // z·(1/d) vs z/d: one rounding
        expect(scale(divided!, homogeneous[3])).toBeCloseToArray(p, { abs: 1e-10, rel: 1e-12 });
      }),
    );
  });
  it('slide "Matrice de projection": d = 2, P = (3, 6, 4): M_P P = (3, 6, 4, 2), then (1.5, 3, 2)', () => {
    expect(projectSteps(perspective(2)!, [3, 6, 4])).toEqual({ homogeneous: [3, 6, 4, 2], divided: [1.5, 3, 2] });
  });
  it('at z = 0 keeps the homogeneous step (x, y, 0, 0) and gives divided = null', () => {
    const steps = projectSteps(perspective(2)!, [1, 2, 0]);
    expect(steps.homogeneous).toBeCloseToArray([1, 2, 0, 0], 0);
    expect(steps.divided).toBeNull();
  });
});

describe('vanishingPoint', () => {
  it('is the limit of project along a line P₀ + t·u (t = 1e12), for any base point', () => {
    fc.assert(
      fc.property(distanceOrInf, distanceOrInf, distance, vec, vec, (dx, dy, dz, p0, u0) => {
        const m = perspective3(dx, dy, dz)!;
        fc.pre(length(u0) > 1e-3);
        const u = scale(u0, 1 / length(u0));
        const wu = u[0] * inv(dx) + u[1] * inv(dy) + u[2] * inv(dz);
        fc.pre(Math.abs(wu) > 0.05); // the lines are not (nearly) parallel to the image plane
        const vp = vanishingPoint(m, u)!;
        expect(project(m, add(p0, scale(u, 1e12)))!).toBeCloseToArray(vp, { abs: 1e-5, rel: 1e-6 });
        // the same for the lines the other way, and for u of any length
        expect(vanishingPoint(m, scale(u0, -3))!).toBeCloseToArray(vp, { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('under perspective3 is u / (uₓ/dx + u_y/dy + u_z/dz): the axes vanish at (dx,0,0), (0,dy,0), (0,0,dz)', () => {
    fc.assert(
      fc.property(distance, distance, distance, vec, (dx, dy, dz, u) => {
        const m = perspective3(dx, dy, dz)!;
        expect([vanishingPoint(m, [1, 0, 0])!, vanishingPoint(m, [0, 1, 0])!, vanishingPoint(m, [0, 0, 1])!]).toBeCloseToArray(
          [[dx, 0, 0], [0, dy, 0], [0, 0, dz]],
          { abs: 1e-14, rel: 1e-14 },
        );
        const w = u[0] / dx + u[1] / dy + u[2] / dz;
        fc.pre(Math.abs(w) > 1e-3);
        expect(vanishingPoint(m, u)!).toBeCloseToArray(scale(u, 1 / w), { abs: 1e-9, rel: 1e-9 });
      }),
    );
  });
  it('slides: under perspective(d) lines along k vanish at (0, 0, d), the principal vanishing point', () => {
    expect(vanishingPoint(perspective(3)!, [0, 0, 1])!).toBeCloseToArray([0, 0, 3], 0);
    expect(vanishingPoint(perspective(3)!, [1, 1, 2])!).toBeCloseToArray([1.5, 1.5, 3], 1e-15);
  });
  it('returns null for directions parallel to the image plane, the zero direction, and under parallel()', () => {
    fc.assert(
      fc.property(distance, coord, coord, (d, x, y) => {
        expect(vanishingPoint(perspective(d)!, [x, y, 0])).toBeNull();
      }),
    );
    expect(vanishingPoint(perspective3(1, 2, 3)!, [0, 0, 0])).toBeNull();
    expect(vanishingPoint(perspective3(1, 1, Infinity)!, [1, -1, 5])).toBeNull(); // w' = 1 − 1 + 0
    expect(vanishingPoint(parallel(), [1, 2, 3])).toBeNull();
  });
});
