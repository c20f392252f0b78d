// The coordinates lesson's compute and its spherical/cylindrical editors' write-back, against
// src/math, for random points; its exercises, degenerate cases and URL round trip.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, cylindricalShown, flippedTriad, sphericalShown, type Flip } from '../../../lessons/coordinates/lesson';
import { pointFromEdit } from '../../../lessons/coordinates/editors';
import { cartesianToCylindrical, cartesianToSpherical, cylindricalToCartesian, handedness, sphericalToCartesian, tripleProduct } from '../../../src/math/coordinates';
import { determinant3, toRows3 } from '../../../src/math/mat3';
import type { Vec3 } from '../../../src/math/types';
import { clampValue, defaults, parseParams, serializeParams } from '../../../src/kit/params';

const deg = 180 / Math.PI;
// points on the parameter's grid: hundredths in [−5, 5]
const coord = fc.integer({ min: -500, max: 500 }).map((n) => n / 100);
const pointArb = fc.tuple(coord, coord, coord) as fc.Arbitrary<Vec3>;
const flipArb = fc.constantFrom<Flip>('none', 'x', 'y', 'z');
const paramsArb = fc.record({ p: pointArb, flip: flipArb });

const pSpec = lesson.params.find((s) => s.name === 'p')!;

describe('coordinates lesson compute', () => {
  it('the spherical and cylindrical forms are src/math’s, and they give P back', () => {
    fc.assert(
      fc.property(paramsArb, (params) => {
        const m = compute(params);
        expect(m.p).toEqual([...params.p]);
        expect(m.spherical).toEqual({ ...cartesianToSpherical(params.p) });
        expect(m.cylindrical).toEqual({ ...cartesianToCylindrical(params.p) });
        const s = m.spherical, c = m.cylindrical;
        expect(sphericalToCartesian(s.rho, s.theta, s.phi)).toBeCloseToArray(params.p, 1e-12);
        expect(cylindricalToCartesian(c.r, c.theta, c.z)).toBeCloseToArray(params.p, 1e-12);
        // the same azimuth in both forms; r = ρ sin φ, z = ρ cos φ
        expect(c.theta).toBe(s.theta);
        expect(c.r).toBeCloseTo(s.rho * Math.sin(s.phi), 12);
        expect(c.z).toBeCloseTo(s.rho * Math.cos(s.phi), 12);
        expect(m.foot).toEqual([params.p[0], params.p[1], 0]);
      }),
    );
  });

  it('the panels show θ and φ in degrees, in their ranges, and never NaN', () => {
    fc.assert(
      fc.property(paramsArb, (params) => {
        const m = compute(params);
        const [rho, theta, phi] = sphericalShown(m);
        const [r, theta2, z] = cylindricalShown(m);
        expect([rho, theta, phi, r, theta2, z].every(Number.isFinite)).toBe(true);
        expect(theta).toBeCloseTo(m.spherical.theta * deg, 12);
        expect(theta).toBeGreaterThan(-180);
        expect(theta).toBeLessThanOrEqual(180);
        expect(phi).toBeGreaterThanOrEqual(0);
        expect(phi).toBeLessThanOrEqual(180);
        expect([rho, r, z]).toEqual([m.spherical.rho, m.cylindrical.r, params.p[2]]);
      }),
    );
  });

  it('the triad is (i, j, k) with the chosen axis flipped; its triple product is det[i j k] and gives the handedness', () => {
    fc.assert(
      fc.property(paramsArb, (params) => {
        const m = compute(params);
        const { i, j, k } = m.triad;
        expect(m.triple).toBe(tripleProduct(i, j, k));
        expect(m.triple).toBeCloseTo(determinant3(m.triadMatrix), 15);
        expect(toRows3(m.triadMatrix)).toEqual([[i[0], j[0], k[0]], [i[1], j[1], k[1]], [i[2], j[2], k[2]]]);
        expect(m.handedness).toBe(handedness(i, j, k));
        expect(m.triple).toBe(params.flip === 'none' ? 1 : -1);
      }),
    );
    expect(flippedTriad('y')).toEqual({ i: [1, 0, 0], j: [0, -1, 0], k: [0, 0, 1] });
    expect(compute({ p: [1, 1, 1], flip: 'none' }).handedness).toBe('direct');
    expect(compute({ p: [1, 1, 1], flip: 'z' }).handedness).toBe('indirect');
  });

  it('announces the origin and the z axis as information (θ undefined), with finite values', () => {
    const origin = compute({ p: [0, 0, 0], flip: 'none' });
    expect(origin.undefinedAngles).toBe('origin');
    expect(lesson.status!(origin, { p: [0, 0, 0], flip: 'none' })).toEqual({ kind: 'info', slot: 'at-origin' });
    expect(sphericalShown(origin)).toEqual([0, 0, 0]);
    for (const z of [2.5, -1]) {
      const m = compute({ p: [0, 0, z], flip: 'x' });
      expect(m.undefinedAngles).toBe('z-axis');
      expect(lesson.status!(m, { p: [0, 0, z], flip: 'x' })).toEqual({ kind: 'info', slot: 'on-z-axis' });
      expect(sphericalShown(m)).toEqual([Math.abs(z), 0, z > 0 ? 0 : 180]);
      expect(cylindricalShown(m)).toEqual([0, 0, z]);
    }
    const off = compute({ p: [0.01, 0, 3], flip: 'none' });
    expect(off.undefinedAngles).toBeNull();
    expect(lesson.status!(off, { p: [0.01, 0, 3], flip: 'none' })).toBeNull();
  });

  it('an edit of a spherical or cylindrical field writes back the point src/math gives, and only that component changes', () => {
    const index = fc.constantFrom<0 | 1 | 2>(0, 1, 2);
    fc.assert(
      fc.property(paramsArb, index, fc.integer({ min: 0, max: 500 }), fc.integer({ min: -179, max: 180 }), (params, k, len, angle) => {
        const m = compute(params);
        const [rho, theta, phi] = sphericalShown(m);
        const s: [number, number, number] = [rho, theta, phi];
        s[k] = k === 0 ? len / 100 : k === 1 ? angle : Math.abs(angle);
        const p = pointFromEdit(m, 'spherical', k, s[k]);
        expect(p).toBeCloseToArray(sphericalToCartesian(s[0], s[1] / deg, s[2] / deg), 1e-12);
        const [r, t, z] = cylindricalShown(m);
        const c: [number, number, number] = [r, t, z];
        c[k] = k === 1 ? angle : len / 100 - (k === 2 ? 2.5 : 0);
        const q = pointFromEdit(m, 'cylindrical', k, c[k]);
        expect(q).toBeCloseToArray(cylindricalToCartesian(c[0], c[1] / deg, c[2]), 1e-12);
      }),
    );
    // ρ = 2 in the direction of P = (3, 0, 4) (θ = 0, φ = atan2(3, 4)): P becomes (1.2, 0, 1.6)
    const m = compute({ p: [3, 0, 4], flip: 'none' });
    expect(pointFromEdit(m, 'spherical', 0, 2)).toBeCloseToArray([1.2, 0, 1.6], 1e-15);
    // θ = 90° in cylindrical form keeps r = 3 and z = 4: (0, 3, 4)
    expect(pointFromEdit(m, 'cylindrical', 1, 90)).toBeCloseToArray([0, 3, 4], 1e-15);
    // the kit then snaps it onto p's grid, so the three forms stay in step
    expect(clampValue(pSpec, pointFromEdit(m, 'cylindrical', 1, 90))).toEqual([0, 3, 4]);
  });

  it('the exercises are met by their intended answers and not by wrong ones', () => {
    const ex = (id: string) => lesson.exercises.find((e) => e.id === id)!;
    const at = (p: Vec3, flip: Flip = 'none') => [{ p, flip }, compute({ p, flip })] as const;
    const minusY = ex('minus-y');
    const thetaUndefined = ex('theta-undefined');
    if (minusY.kind !== 'state' || thetaUndefined.kind !== 'state') throw new Error('state exercises expected');
    expect(minusY.check(...at([0, -3, 0]))).toBe(true);
    expect(minusY.check(...at([0, -3, 0], 'z'))).toBe(true);
    expect(minusY.check(...at([0, 3, 0]))).toBe(false);
    expect(minusY.check(...at([0, -2, 0]))).toBe(false);
    expect(minusY.check(...at([0.5, -3, 0]))).toBe(false);
    expect(thetaUndefined.check(...at([0, 0, 2]))).toBe(true);
    expect(thetaUndefined.check(...at([0, 0, -0.5]))).toBe(true);
    expect(thetaUndefined.check(...at([0, 0, 0]))).toBe(false);
    expect(thetaUndefined.check(...at([0.01, 0, 2]))).toBe(false);
    const cyclic = ex('cyclic');
    const rho = ex('rho-from-cyl');
    if (cyclic.kind !== 'choice' || rho.kind !== 'choice') throw new Error('choice exercises expected');
    // the intended answer is the only direct triad of the three, by src/math
    const I: Vec3 = [1, 0, 0], J: Vec3 = [0, 1, 0], K: Vec3 = [0, 0, 1];
    const triads: Record<string, [Vec3, Vec3, Vec3]> = { jik: [J, I, K], ikj: [I, K, J], jki: [J, K, I] };
    expect(cyclic.options.filter((o) => handedness(...triads[o]!) === 'direct')).toEqual([cyclic.answer]);
    // ρ = √(r² + z²) for a random point, and not r + z nor r·z
    const m = compute({ p: [1.2, -0.5, 2], flip: 'none' });
    const { r, z } = m.cylindrical;
    const formulas: Record<string, number> = { sum: r + z, root: Math.hypot(r, z), product: r * z };
    expect(rho.options.filter((o) => Math.abs(formulas[o]! - m.spherical.rho) < 1e-12)).toEqual([rho.answer]);
  });

  it('its parameters round-trip through the URL; the defaults are the first state', () => {
    fc.assert(
      fc.property(paramsArb, (params) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, params));
        expect(back.values).toEqual(params);
        expect(back.notices).toEqual([]);
      }),
    );
    expect(defaults(lesson.params)).toEqual({ p: [2, 1.5, 2], flip: 'none' });
    expect(parseParams(lesson.params, 'p=0,0,9&flip=w').notices.map((n) => n.kind).sort()).toEqual(['clamped', 'invalid']);
  });
});
