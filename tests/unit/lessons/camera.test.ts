// The camera lesson's compute against src/math, for random parameters.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute } from '../../../lessons/camera/lesson';
import { cameraMatrix, cameraPosition } from '../../../src/math/camera';
import { invert, multiply, transformPoint } from '../../../src/math/mat4';
import { mat4 as glMat4 } from 'gl-matrix';
import { PerspectiveCamera } from 'three';
import { defaults, parseParams, radians, serializeParams } from '../../../src/kit/params';
import { CONVENTIONS } from '../../../src/math/pipeline';

const rad = Math.PI / 180;
const paramsArb = fc.record({
  rho: fc.integer({ min: 10, max: 200 }).map((x) => x / 10),
  theta: fc.integer({ min: -180, max: 180 }),
  phi: fc.integer({ min: 0, max: 180 }),
  conv: fc.constantFrom(...CONVENTIONS),
});

describe('camera lesson compute', () => {
  it('C is the closed form of src/math and equals the product of the four factors', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        expect(m.C).toBeCloseToArray(cameraMatrix(p.rho, radians(p.theta), radians(p.phi)), 0);
        expect(m.product).toBeCloseToArray(m.C, 1e-14 * p.rho);
        expect(m.maxDiff).toBeLessThan(1e-14 * p.rho);
        expect(m.position).toBeCloseToArray(cameraPosition(p.rho, radians(p.theta), radians(p.phi)), 0);
      }),
    );
  });

  it('the frame of the last step is the closed form’s U, V, N at the camera; the frame is left-handed', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        // step 5, the product Mu·Ru·Rz·T; step 6, the closed form's rows themselves
        const product = m.stepFrames[4]!;
        const closed = m.stepFrames[5]!;
        expect(m.stepFrames).toHaveLength(lesson.steps.length);
        const rows = [0, 1, 2].map((i) => [m.C[i], m.C[4 + i], m.C[8 + i]]);
        expect([product.U, product.V, product.N]).toBeCloseToArray(rows, 1e-14);
        expect([closed.U, closed.V, closed.N]).toBeCloseToArray(rows, 0);
        expect(product.origin).toBeCloseToArray(m.position, 0);
        expect(closed.origin).toBeCloseToArray(m.position, 0);
        expect(m.handedness).toBeCloseTo(-1, 12);
        // the camera sees its own position at the origin of the CCS, and O at depth ρ along N
        expect(transformPoint(m.C, m.position)).toBeCloseToArray([0, 0, 0], 1e-13 * p.rho);
        expect(transformPoint(m.C, [0, 0, 0])).toBeCloseToArray([0, 0, p.rho], 1e-13 * p.rho);
      }),
    );
  });

  it('each step frame is the partial product: after T the world axes at C, after Rz·T still k as third axis', () => {
    const m = compute({ rho: 5, theta: 40, phi: 70 });
    expect([m.stepFrames[0]!.U, m.stepFrames[0]!.V, m.stepFrames[0]!.N]).toBeCloseToArray([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 0);
    expect([m.stepFrames[1]!.U, m.stepFrames[1]!.V, m.stepFrames[1]!.N]).toBeCloseToArray([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 0);
    expect(m.stepFrames[2]!.N).toBeCloseToArray([0, 0, 1], 1e-15);
    // after Rz the second axis is horizontal, along OC projected on Oxy: (cos θ, sin θ, 0)
    expect(m.stepFrames[2]!.V).toBeCloseToArray([Math.cos(40 * rad), Math.sin(40 * rad), 0], 1e-15);
    // Ru aims the third axis at O; Mu then only flips the first axis
    expect(m.stepFrames[3]!.N).toBeCloseToArray(m.stepFrames[4]!.N, 1e-15);
    expect(m.stepFrames[3]!.U).toBeCloseToArray(m.stepFrames[4]!.U.map((x) => -x), 1e-15);
  });

  it('flags the poles φ = 0 and φ = 180° (as information: C stays defined, U comes from θ)', () => {
    expect(compute({ rho: 3, theta: 25, phi: 0 }).pole).toBe('north');
    expect(compute({ rho: 3, theta: 25, phi: 180 }).pole).toBe('south');
    expect(compute({ rho: 3, theta: 25, phi: 90 }).pole).toBeNull();
    const m = compute({ rho: 3, theta: 25, phi: 0 });
    expect(invert(m.C)).not.toBeNull();
    expect([m.C[0], m.C[4], m.C[8]]).toBeCloseToArray([-Math.sin(25 * rad), Math.cos(25 * rad), 0], 1e-15);
    expect(lesson.status!(m, { rho: 3, theta: 25, phi: 0, conv: 'course' })).toEqual({ kind: 'info', slot: 'pole-north' });
    for (const v of Object.values(m)) if (v instanceof Float64Array) for (const x of v) expect(Number.isFinite(x)).toBe(true);
  });

  it('the exercises are met exactly by their intended answers', () => {
    const look = lesson.exercises.find((e) => e.id === 'look-minus-x')!;
    const down = lesson.exercises.find((e) => e.id === 'straight-down')!;
    if (look.kind !== 'state' || down.kind !== 'state') throw new Error('state exercises expected');
    const at = (theta: number, phi: number) => [{ rho: 8, theta, phi, conv: 'course' as const }, compute({ rho: 8, theta, phi })] as const;
    expect(look.check(...at(0, 90))).toBe(true);
    expect(look.check(...at(180, 90))).toBe(false);
    expect(look.check(...at(0, 60))).toBe(false);
    expect(down.check(...at(0, 0))).toBe(true);
    expect(down.check(...at(90, 0))).toBe(false);
    expect(down.check(...at(0, 5))).toBe(false);
  });

  it('its parameters round-trip through the URL and the defaults are the page’s first state', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
      }),
    );
    expect(defaults(lesson.params)).toEqual({ rho: 8, theta: 30, phi: 60, conv: 'course' });
  });

  it('the three.js view matrix diag(1,1,−1,1)·C is right-handed and looks down its −z at O', () => {
    const m = compute({ rho: 6, theta: -50, phi: 35 });
    const flip = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
    const view = multiply(flip, m.C);
    const O = transformPoint(view, [0, 0, 0])!;
    expect(O).toBeCloseToArray([0, 0, -6], 1e-13);
  });
});

describe('camera lesson: the conventions (conv)', () => {
  const Yp = (p: readonly number[]) => [p[1]!, p[2]!, p[0]!] as [number, number, number];
  const offPole = paramsArb.filter((p) => p.phi > 0 && p.phi < 180);

  it('View is C for the course, and for opengl and webgpu gl-matrix’s lookAt(Y·C, O, y-up) and three.js’s camera.matrixWorldInverse', () => {
    fc.assert(
      fc.property(offPole, (p) => {
        const m = compute(p);
        expect(m.conv).toBe(p.conv);
        if (p.conv === 'course') {
          expect(m.View).toBeCloseToArray(m.C, 0);
          return;
        }
        const eye = Yp(m.position);
        expect(m.View).toBeCloseToArray(glMat4.lookAt(new Float64Array(16), eye, [0, 0, 0], [0, 1, 0]), 1e-12 * p.rho);
        const cam = new PerspectiveCamera();
        cam.position.set(...eye);
        cam.lookAt(0, 0, 0);
        cam.updateMatrixWorld(true);
        expect(m.View).toBeCloseToArray(Array.from(cam.matrixWorldInverse.elements), 1e-9 * p.rho);
      }),
    );
  });

  it('S and Y are the factors that change: S flips the depth, Y is the annex’s (x, y, z) → (y, z, x); a point keeps x, y and gets the opposite depth', () => {
    const point = fc.tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }));
    fc.assert(
      fc.property(paramsArb, point, (p, P) => {
        const m = compute(p);
        expect(Array.from(m.S)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
        expect(transformPoint(m.Y, P)).toBeCloseToArray(Yp(P), 0);
        // the three.js view multiplies S·C: what the inset is drawn with, in the z-up scene
        const inCourse = transformPoint(m.C, P)!;
        const viewOf = (conv: 'opengl' | 'webgpu') => compute({ ...p, conv }).View;
        for (const conv of ['opengl', 'webgpu'] as const) {
          const gl = transformPoint(viewOf(conv), Yp(P))!;
          expect(gl).toBeCloseToArray([inCourse[0], inCourse[1], -inCourse[2]], 1e-12 * (p.rho + 10));
        }
        // S·Mu is a half-turn about V (det +1): no mirror left in OpenGL's camera
        expect(Array.from(multiply(m.S, m.Mu))).toEqual([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]);
      }),
    );
  });

  it('the default state is the course’s, and conv changes no other panel', () => {
    const d = defaults(lesson.params);
    expect(d.conv).toBe('course');
    fc.assert(
      fc.property(paramsArb, (p) => {
        const course = compute({ ...p, conv: 'course' });
        const other = compute(p);
        for (const panel of lesson.panels.filter((x) => x.name !== 'View')) expect(panel.value(other), panel.name).toEqual(panel.value(course));
      }),
    );
  });
});
