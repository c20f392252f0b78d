// Tests of src/math/coordinates.ts. References: three.js 0.187 `Spherical`, `Cylindrical` and
// `Vector3.setFromSphericalCoords / setFromCylindricalCoords`, gl-matrix 3.4.4 `mat3.determinant`
// and three.js `Matrix3.determinant` for the triple product; the slides' triads and camera frame.
//
// Axis mapping with three.js. three is y-up: its Spherical has φ from +y and θ about y measured
// from +z towards +x: (X, Y, Z)_three = ρ(sin φ sin θ, cos φ, sin φ cos θ). Ours is z-up:
// (x, y, z) = ρ(sin φ cos θ, sin φ sin θ, cos φ). They coincide, with the SAME ρ, θ, φ, under
// the relabelling X_three = y, Y_three = z, Z_three = x (three's up axis is our z, its θ = 0 axis
// is our x, and its +x, a quarter turn further, is our y). Its Cylindrical (r, θ, y) likewise:
// (X, Y, Z)_three = (r sin θ, y, r cos θ) ↔ ours (r cos θ, r sin θ, z).
import fc from 'fast-check';
import { mat3 as glMat3 } from 'gl-matrix';
import { Cylindrical as ThreeCylindrical, Matrix3, Quaternion, Spherical as ThreeSpherical, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  cartesianToCylindrical,
  cartesianToSpherical,
  cylindricalToCartesian,
  handedness,
  sphericalToCartesian,
  tripleProduct,
} from '../../../src/math/coordinates';
import type { Vec3 } from '../../../src/math/types';
import { add, cross, dot, length, scale } from '../../../src/math/vec3';

// ours (x, y, z) → three's (X, Y, Z) = (y, z, x), and back
const toThreeAxes = ([x, y, z]: Vec3) => new Vector3(y, z, x);
const fromThreeAxes = (v: Vector3): Vec3 => [v.z, v.x, v.y];

const coord = fc.double({ min: -100, max: 100, noNaN: true });
// coordinates that are often exactly ±0, to hit the axes and the origin
const coordOrZero = fc.oneof(coord, fc.constantFrom(0, -0));
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
const vecWithZeros: fc.Arbitrary<Vec3> = fc.tuple(coordOrZero, coordOrZero, coordOrZero);
// coordinates with no subnormal-scale entries, for tests that scale vectors and must not
// underflow them onto another direction (5e-324 · 0.01 is 0)
const normalCoord = coord.map((x) => (Math.abs(x) < 1e-100 ? 0 : x));
const normalVec: fc.Arbitrary<Vec3> = fc.tuple(normalCoord, normalCoord, normalCoord);
const radius = fc.double({ min: 1e-3, max: 100, noNaN: true });
const azimuthArb = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }).filter((t) => t > -Math.PI);
const polar = fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true });
const anyAngle = fc.double({ min: -20, max: 20, noNaN: true });
const i: Vec3 = [1, 0, 0], j: Vec3 = [0, 1, 0], k: Vec3 = [0, 0, 1];

/** The angle difference folded into (−π, π], to compare azimuths modulo 2π. */
const wrap = (a: number) => a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
const noNaN = (o: object) => Object.values(o).every((x) => !Number.isNaN(x));

describe('sphericalToCartesian', () => {
  it('matches three.js Vector3.setFromSphericalCoords after the axis relabelling', () => {
    fc.assert(
      fc.property(radius, anyAngle, anyAngle, (rho, theta, phi) => {
        const ref = fromThreeAxes(new Vector3().setFromSphericalCoords(rho, phi, theta));
        expect(sphericalToCartesian(rho, theta, phi)).toBeCloseToArray(ref, 1e-12);
      }),
    );
  });
  it('has length ρ, height ρ cos φ, is 2π-periodic in θ, and is undone by cartesianToSpherical', () => {
    fc.assert(
      fc.property(radius, azimuthArb, polar, (rho, theta, phi) => {
        const p = sphericalToCartesian(rho, theta, phi);
        expect(length(p)).toBeCloseTo(rho, 12);
        expect(p[2]).toBeCloseTo(rho * Math.cos(phi), 12);
        expect(sphericalToCartesian(rho, theta + 2 * Math.PI, phi)).toBeCloseToArray(p, 1e-12);
        const s = cartesianToSpherical(p);
        expect([s.rho, wrap(s.theta - theta), s.phi]).toBeCloseToArray([rho, 0, phi], { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('slide "Coordonnées cartésiennes, sphériques, cylindriques": the axes and a worked point', () => {
    // p = ρ(sin φ cos θ, sin φ sin θ, cos φ): φ = π/2, θ = 0 is on x; θ = π/2 on y; φ = 0 on z
    expect(sphericalToCartesian(2, 0, Math.PI / 2)).toBeCloseToArray([2, 0, 0], 1e-15);
    expect(sphericalToCartesian(2, Math.PI / 2, Math.PI / 2)).toBeCloseToArray([0, 2, 0], 1e-15);
    expect(sphericalToCartesian(2, 1.234, 0)).toBeCloseToArray([0, 0, 2], 0);
    // ρ = 2, θ = π/4, φ = π/4: (2·(√2/2)(√2/2), same, 2·√2/2) = (1, 1, √2)
    expect(sphericalToCartesian(2, Math.PI / 4, Math.PI / 4)).toBeCloseToArray([1, 1, Math.SQRT2], 1e-15);
  });
  it('at ρ = 0 gives the origin whatever the angles, a negative ρ the opposite point, and throws on non-finite input', () => {
    fc.assert(
      fc.property(anyAngle, anyAngle, (theta, phi) => {
        expect(sphericalToCartesian(0, theta, phi)).toBeCloseToArray([0, 0, 0], 0);
        expect(sphericalToCartesian(-3, theta, phi)).toBeCloseToArray(scale(sphericalToCartesian(3, theta, phi), -1), 0);
      }),
    );
    for (const args of [[Number.NaN, 0, 0], [1, Infinity, 0], [1, 0, -Infinity]] as [number, number, number][]) {
      expect(() => sphericalToCartesian(...args)).toThrow(RangeError);
    }
  });
});

describe('cartesianToSpherical', () => {
  it('matches three.js Spherical.setFromVector3 after the axis relabelling', () => {
    fc.assert(
      fc.property(vec, (p) => {
        fc.pre(Math.hypot(p[0], p[1]) > 1e-6); // off the z axis, where three's θ = atan2(±0, ±0) is arbitrary
        const ref = new ThreeSpherical().setFromVector3(toThreeAxes(p));
        const s = cartesianToSpherical(p);
        expect(s.rho).toBeCloseTo(ref.radius, 12);
        expect(wrap(s.theta - ref.theta)).toBeCloseTo(0, 12);
        expect(s.phi).toBeCloseTo(ref.phi, 7); // three uses acos(y/ρ), which loses digits near the poles
      }),
    );
  });
  it('is undone by sphericalToCartesian, with ρ ≥ 0, θ ∈ (−π, π], φ ∈ [0, π], even on the axes', () => {
    fc.assert(
      fc.property(vecWithZeros, (p) => {
        const s = cartesianToSpherical(p);
        expect(s.rho).toBeGreaterThanOrEqual(0);
        expect(s.theta).toBeGreaterThan(-Math.PI);
        expect(s.theta).toBeLessThanOrEqual(Math.PI);
        expect(s.phi).toBeGreaterThanOrEqual(0);
        expect(s.phi).toBeLessThanOrEqual(Math.PI);
        expect(sphericalToCartesian(s.rho, s.theta, s.phi)).toBeCloseToArray(p, { abs: 1e-12, rel: 1e-13 });
      }),
    );
  });
  it('stays accurate next to the poles, where arccos(z/ρ) would round φ to 0', () => {
    // φ of (ε, 0, 1) is atan(ε) ≈ ε; arccos(1/√(1 + ε²)) evaluates arccos(1) = 0 for ε = 1e-10
    expect(cartesianToSpherical([1e-10, 0, 1]).phi).toBeCloseToArray([1e-10], { abs: 0, rel: 1e-12 });
    expect(cartesianToSpherical([0, -1e-10, -1]).phi).toBeCloseToArray([Math.PI - 1e-10], { abs: 0, rel: 1e-15 });
  });
  it('keeps the angles when the point is scaled by s > 0 and gives φ = π − φ for the mirror z → −z', () => {
    fc.assert(
      fc.property(vec, fc.double({ min: 0.01, max: 100, noNaN: true }), (p, s) => {
        fc.pre(Math.hypot(p[0], p[1]) > 1e-6); // off the z axis, where s·p could underflow onto it
        const [a, b, c] = [cartesianToSpherical(p), cartesianToSpherical(scale(p, s)), cartesianToSpherical([p[0], p[1], -p[2]])];
        expect([b.rho, b.theta, b.phi]).toBeCloseToArray([s * a.rho, a.theta, a.phi], { abs: 1e-12, rel: 1e-12 });
        expect([c.rho, c.phi]).toBeCloseToArray([a.rho, Math.PI - a.phi], { abs: 1e-12, rel: 1e-12 });
      }),
    );
  });
  it('slide "Coordonnées cartésiennes, sphériques, cylindriques": (1, 1, √2) is ρ = 2, θ = π/4, φ = π/4', () => {
    const s = cartesianToSpherical([1, 1, Math.SQRT2]);
    expect([s.rho, s.theta, s.phi]).toBeCloseToArray([2, Math.PI / 4, Math.PI / 4], 1e-15);
    const w = cartesianToSpherical([-1, -1, 0]); // below the x axis, on the equator
    expect([w.rho, w.theta, w.phi]).toBeCloseToArray([Math.SQRT2, -3 * Math.PI / 4, Math.PI / 2], 1e-15);
  });
  it('sets the undefined angles instead of NaN: origin θ = φ = 0; z axis θ = 0, φ = 0 or π; θ = π, not −π', () => {
    expect(cartesianToSpherical([0, 0, 0])).toEqual({ rho: 0, theta: 0, phi: 0 });
    expect(cartesianToSpherical([-0, -0, -0])).toEqual({ rho: 0, theta: 0, phi: 0 });
    expect(cartesianToSpherical([0, 0, 5])).toEqual({ rho: 5, theta: 0, phi: 0 });
    expect(cartesianToSpherical([-0, -0, -5])).toEqual({ rho: 5, theta: 0, phi: Math.PI });
    expect(cartesianToSpherical([-2, -0, 0]).theta).toBe(Math.PI); // atan2(−0, −2) = −π folded to π
    expect(Object.is(cartesianToSpherical([3, -0, 0]).theta, 0)).toBe(true); // not −0
    fc.assert(fc.property(vecWithZeros, (p) => noNaN(cartesianToSpherical(p))));
    expect(() => cartesianToSpherical([Number.NaN, 0, 0])).toThrow(RangeError);
    expect(() => cartesianToSpherical([0, Infinity, 0])).toThrow(RangeError);
  });
});

describe('cylindricalToCartesian', () => {
  it('matches three.js Vector3.setFromCylindricalCoords after the axis relabelling', () => {
    fc.assert(
      fc.property(radius, anyAngle, coord, (r, theta, z) => {
        const ref = fromThreeAxes(new Vector3().setFromCylindricalCoords(r, theta, z));
        expect(cylindricalToCartesian(r, theta, z)).toBeCloseToArray(ref, 1e-12);
      }),
    );
  });
  it('is at distance r from the z axis, at height z, 2π-periodic in θ, and undone by cartesianToCylindrical', () => {
    fc.assert(
      fc.property(radius, azimuthArb, coord, (r, theta, z) => {
        const p = cylindricalToCartesian(r, theta, z);
        expect([Math.hypot(p[0], p[1]), p[2]]).toBeCloseToArray([r, z], 1e-12);
        expect(cylindricalToCartesian(r, theta + 2 * Math.PI, z)).toBeCloseToArray(p, 1e-12);
        const c = cartesianToCylindrical(p);
        expect([c.r, wrap(c.theta - theta), c.z]).toBeCloseToArray([r, 0, z], { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('slide "Coordonnées cartésiennes, sphériques, cylindriques": (r cos θ, r sin θ, z) for r = 2, θ = π/2, z = 3', () => {
    expect(cylindricalToCartesian(2, Math.PI / 2, 3)).toBeCloseToArray([0, 2, 3], 1e-15);
    expect(cylindricalToCartesian(2, Math.PI, -1)).toBeCloseToArray([-2, 0, -1], 1e-15);
  });
  it('at r = 0 gives the axis point (0, 0, z), and throws on non-finite input', () => {
    fc.assert(
      fc.property(anyAngle, coord, (theta, z) => {
        expect(cylindricalToCartesian(0, theta, z)).toBeCloseToArray([0, 0, z], 0);
      }),
    );
    expect(() => cylindricalToCartesian(1, Number.NaN, 0)).toThrow(RangeError);
    expect(() => cylindricalToCartesian(1, 0, Infinity)).toThrow(RangeError);
  });
});

describe('cartesianToCylindrical', () => {
  it('matches three.js Cylindrical.setFromVector3 after the axis relabelling', () => {
    fc.assert(
      fc.property(vec, (p) => {
        fc.pre(Math.hypot(p[0], p[1]) > 1e-6);
        const ref = new ThreeCylindrical().setFromVector3(toThreeAxes(p));
        const c = cartesianToCylindrical(p);
        expect([c.r, wrap(c.theta - ref.theta), c.z]).toBeCloseToArray([ref.radius, 0, ref.y], 1e-12);
      }),
    );
  });
  it('is undone by cylindricalToCartesian, shares θ with the spherical form, and r = ρ sin φ', () => {
    fc.assert(
      fc.property(vecWithZeros, (p) => {
        const c = cartesianToCylindrical(p);
        const s = cartesianToSpherical(p);
        expect(c.theta).toBeGreaterThan(-Math.PI);
        expect(c.theta).toBeLessThanOrEqual(Math.PI);
        expect(cylindricalToCartesian(c.r, c.theta, c.z)).toBeCloseToArray(p, { abs: 1e-12, rel: 1e-13 });
        expect(c.theta).toBe(s.theta);
        expect(c.r).toBeCloseToArray([s.rho * Math.sin(s.phi)], { abs: 1e-12, rel: 1e-13 });
      }),
    );
  });
  it('slide "Coordonnées cartésiennes, sphériques, cylindriques": (1, 1, 5) is r = √2, θ = π/4, z = 5', () => {
    const c = cartesianToCylindrical([1, 1, 5]);
    expect([c.r, c.theta, c.z]).toBeCloseToArray([Math.SQRT2, Math.PI / 4, 5], 1e-15);
  });
  it('sets θ = 0 on the z axis, folds −π to π, never NaN, and throws on non-finite input', () => {
    expect(cartesianToCylindrical([0, 0, 7])).toEqual({ r: 0, theta: 0, z: 7 });
    expect(cartesianToCylindrical([-0, -0, -7])).toEqual({ r: 0, theta: 0, z: -7 });
    expect(cartesianToCylindrical([-1, -0, 2]).theta).toBe(Math.PI);
    fc.assert(fc.property(vecWithZeros, (p) => noNaN(cartesianToCylindrical(p))));
    expect(() => cartesianToCylindrical([0, 0, Number.NaN])).toThrow(RangeError);
  });
});

describe('tripleProduct', () => {
  it('equals det[a b c] from gl-matrix mat3.determinant and three.js Matrix3.determinant', () => {
    fc.assert(
      fc.property(vec, vec, vec, (a, b, c) => {
        // gl-matrix mat3 is column-major: columns a, b, c; three's Matrix3.set takes rows: rows a, b, c (same det)
        const gl = glMat3.determinant([...a, ...b, ...c]);
        const three = new Matrix3().set(...a, ...b, ...c).determinant();
        expect(tripleProduct(a, b, c)).toBeCloseToArray([gl], { abs: 1e-7, rel: 1e-11 });
        expect(tripleProduct(a, b, c)).toBeCloseToArray([three], { abs: 1e-7, rel: 1e-11 });
      }),
    );
  });
  it('is invariant under cyclic permutation, changes sign under a swap, and is linear in c', () => {
    fc.assert(
      fc.property(vec, vec, vec, vec, (a, b, c, d) => {
        const t = tripleProduct(a, b, c);
        const tol = { abs: 1e-7, rel: 1e-11 };
        expect(tripleProduct(b, c, a)).toBeCloseToArray([t], tol);
        expect(tripleProduct(b, a, c)).toBeCloseToArray([-t], tol);
        expect(tripleProduct(a, b, add(c, d))).toBeCloseToArray([t + tripleProduct(a, b, d)], tol);
      }),
    );
  });
  it('slide "Trièdres directs/indirects": (i∧j)·k = 1, (i∧j)·(−k) = −1, and (2i, 3j, 4k) is the box volume 24', () => {
    expect([tripleProduct(i, j, k), tripleProduct(i, j, [0, 0, -1]), tripleProduct([2, 0, 0], [0, 3, 0], [0, 0, 4])]).toEqual([1, -1, 24]);
  });
  it('is 0 for coplanar vectors and never NaN for finite ones', () => {
    fc.assert(
      fc.property(vec, vec, (a, b) => {
        expect(tripleProduct(a, b, a)).toBeCloseTo(0, 6);
        expect(Number.isFinite(tripleProduct(a, b, cross(a, b)))).toBe(true);
      }),
    );
    expect(tripleProduct([1, 2, 3], [4, 5, 6], [5, 7, 9])).toBe(0);
  });
});

describe('handedness', () => {
  it('is the sign of det[i j k] from gl-matrix mat3.determinant, for triads far from flat', () => {
    fc.assert(
      fc.property(vec, vec, vec, (a, b, c) => {
        const det = glMat3.determinant([...a, ...b, ...c]);
        fc.pre(Math.abs(det) > 1e-6 * length(a) * length(b) * length(c));
        expect(handedness(a, b, c)).toBe(det > 0 ? 'direct' : 'indirect');
      }),
    );
  });
  it('flips under a swap or a negated axis; survives positive scaling and rotations; a mirror flips it', () => {
    const unitQuat = fc.tuple(coord, coord, coord, coord).filter((q) => Math.hypot(...q) > 0.1);
    fc.assert(
      fc.property(normalVec, normalVec, normalVec, unitQuat, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (a, b, c, q, s) => {
        const h = handedness(a, b, c);
        fc.pre(h !== null && Math.abs(tripleProduct(a, b, c)) > 1e-6 * length(a) * length(b) * length(c));
        const other = h === 'direct' ? 'indirect' : 'direct';
        expect(handedness(b, a, c)).toBe(other);
        expect(handedness(a, b, scale(c, -1))).toBe(other);
        expect(handedness(scale(a, s), b, scale(c, 1 / s))).toBe(h);
        const rot = new Quaternion(...q).normalize();
        const turn = (v: Vec3): Vec3 => new Vector3(...v).applyQuaternion(rot).toArray();
        expect(handedness(turn(a), turn(b), turn(c))).toBe(h);
        const mirror = (v: Vec3): Vec3 => [-v[0], v[1], v[2]];
        expect(handedness(mirror(a), mirror(b), mirror(c))).toBe(other);
      }),
    );
  });
  it('slides: (i, j, k) is direct, (i, j, −k) and (j, i, k) indirect; the camera frame (U, V, N) of [C] is indirect', () => {
    expect([handedness(i, j, k), handedness(i, j, [0, 0, -1]), handedness(j, i, k)]).toEqual(['direct', 'indirect', 'indirect']);
    // rows of the slide's closed form [C] ("passage à un trièdre indirect pour visualisation")
    fc.assert(
      fc.property(anyAngle, polar, (t, p) => {
        const U: Vec3 = [-Math.sin(t), Math.cos(t), 0];
        const V: Vec3 = [-Math.cos(p) * Math.cos(t), -Math.cos(p) * Math.sin(t), Math.sin(p)];
        const N: Vec3 = [-Math.sin(p) * Math.cos(t), -Math.sin(p) * Math.sin(t), -Math.cos(p)];
        expect(handedness(U, V, N)).toBe('indirect');
      }),
    );
  });
  it('returns null for a flat triad: a zero or non-finite axis, coplanar axes, or coplanar up to rounding', () => {
    expect(handedness([0, 0, 0], j, k)).toBeNull();
    expect(handedness(i, [-0, 0, 0], k)).toBeNull();
    expect(handedness(i, j, [Number.NaN, 0, 1])).toBeNull();
    expect(handedness(i, j, [0, 0, Infinity])).toBeNull();
    expect(handedness(i, j, [1, 1, 0])).toBeNull();
    expect(handedness(i, j, [1, 1, 1e-13])).toBeNull(); // |triple| = 1e-13 ≤ 1e-12·‖i‖‖j‖‖k‖
    expect(handedness(i, j, [1, 1, 1e-11])).toBe('direct'); // just above the threshold
    fc.assert(
      fc.property(normalVec, normalVec, normalCoord, normalCoord, (a, b, s, t) => {
        // c in the plane of a and b: flat up to rounding (away from underflow, which can move c
        // off the plane: (−9e-323)·(0.03, −3e-14, 0) rounds to (−5e-324, 0, 0))
        expect(handedness(a, b, add(scale(a, s), scale(b, t)))).toBeNull();
      }),
    );
  });
  it('is scale-free: tiny or huge orthogonal axes are still a direct triad', () => {
    expect(handedness([1e-200, 0, 0], [0, 1e-200, 0], [0, 0, 1e-200])).toBe('direct');
    expect(handedness([1e200, 0, 0], [0, 1e200, 0], [0, 0, 1e200])).toBe('direct');
    expect(dot(cross(i, j), k)).toBe(1);
  });
});
