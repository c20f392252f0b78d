// cameraPlane: the slide "Calcul du plan de caméra (U, V)" and its two cases, against gl-matrix's
// mat4.lookAt (an independent construction: its rows are U, V and −N, OpenGL's camera looking
// along −z), the closed form's rows (slide "Matrice de Caméra"), and properties of any camera plane.
import fc from 'fast-check';
import { mat4 as glMat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { cameraFrame, cameraPlane, cameraPosition } from '../../../src/math/camera';
import type { Vec3 } from '../../../src/math/types';
import { add, cross, dot, length, scale } from '../../../src/math/vec3';

const PI = Math.PI;
const coord = (m: number) => fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true });
const vecArb = fc.tuple(coord(50), coord(50), coord(50)) as fc.Arbitrary<Vec3>;
/** Far from the vertical: ‖N ∧ k‖ ≥ 1e-3 ‖N‖, so U is well defined. */
const notVertical = (v: Vec3) => Math.hypot(v[0], v[1]) >= 1e-3 * length(v) && length(v) > 1e-6;
/** A chosen direction gl-matrix can take: it returns the identity when ‖eye − center‖ < 1e-6. */
const directionArb = vecArb.filter((v) => notVertical(v) && length(v) > 1e-2);

/** gl-matrix's lookAt rows: x = U, y = V, z = −N (three.js and OpenGL look along −z). */
function glLookAt(eye: Vec3, center: Vec3): { U: Vec3; V: Vec3; N: Vec3 } {
  const m = glMat4.lookAt(new Float64Array(16), eye, center, [0, 0, 1]); // Float64: gl-matrix's default arrays are Float32
  const row = (i: number): Vec3 => [m[i]!, m[4 + i]!, m[8 + i]!];
  return { U: row(0), V: row(1), N: scale(row(2), -1) };
}

describe('cameraPlane, case 1: position OC, default direction CO', () => {
  it('is gl-matrix lookAt(C, O, k), and the rows of the closed form for C = ρ(sin φ cos θ, sin φ sin θ, cos φ)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.1, max: 100, noNaN: true }), fc.double({ min: -PI, max: PI, noNaN: true }), fc.double({ min: 0.01, max: PI - 0.01, noNaN: true }), (rho, theta, phi) => {
        const C = cameraPosition(rho, theta, phi);
        const plane = cameraPlane(C)!;
        expect(plane.case).toBe('default');
        const ref = glLookAt(C, [0, 0, 0]);
        const closed = cameraFrame(theta, phi);
        for (const axis of ['U', 'V', 'N'] as const) {
          expect(plane[axis]).toBeCloseToArray(ref[axis], 1e-9);
          expect(plane[axis]).toBeCloseToArray(closed[axis], 1e-9);
        }
      }),
    );
  });

  it('C = (0, −8, 0): N = +y, U = N ∧ k = +x, V = U ∧ N = +k (up)', () => {
    const plane = cameraPlane([0, -8, 0])!;
    expect(plane.N).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(plane.U).toBeCloseToArray([1, 0, 0], 1e-15); // N ∧ k = (1, 0, 0)
    expect(plane.V).toBeCloseToArray([0, 0, 1], 1e-15); // U ∧ N = k: up
  });
});

describe('cameraPlane, case 2: position OC, chosen direction N', () => {
  it('is gl-matrix lookAt(C, C + N, k), whatever the length of N', () => {
    fc.assert(
      fc.property(vecArb, directionArb, fc.double({ min: 0.01, max: 100, noNaN: true }), (C, N, s) => {
        const plane = cameraPlane(C, N)!;
        expect(plane.case).toBe('chosen');
        const ref = glLookAt(C, add(C, N));
        for (const axis of ['U', 'V', 'N'] as const) expect(plane[axis]).toBeCloseToArray(ref[axis], 1e-9);
        const scaled = cameraPlane(C, scale(N, s))!;
        for (const axis of ['U', 'V', 'N'] as const) expect(scaled[axis]).toBeCloseToArray(plane[axis], 1e-12);
      }),
    );
  });

  it('choosing N = CO/‖CO‖ gives case 1 back', () => {
    fc.assert(
      fc.property(vecArb.filter(notVertical), (C) => {
        const byDefault = cameraPlane(C)!;
        const chosen = cameraPlane(C, scale(C, -1 / length(C)))!;
        for (const axis of ['U', 'V', 'N'] as const) expect(chosen[axis]).toBeCloseToArray(byDefault[axis], 1e-12);
      }),
    );
  });
});

describe('cameraPlane, both cases: a camera plane', () => {
  it('U, V unit, perpendicular to each other and to N; U horizontal; V upward; left-handed (U ∧ V = −N)', () => {
    fc.assert(
      fc.property(vecArb, fc.option(vecArb, { nil: undefined }), (C, chosen) => {
        const N = chosen ?? scale(C, -1);
        fc.pre(notVertical(N));
        const { U, V, N: n } = cameraPlane(C, chosen)!;
        for (const v of [U, V, n]) expect(length(v)).toBeCloseTo(1, 12);
        expect(Math.abs(dot(U, V)) + Math.abs(dot(U, n)) + Math.abs(dot(V, n))).toBeLessThan(1e-12);
        expect(Math.abs(U[2])).toBeLessThan(1e-12);
        expect(V[2]).toBeGreaterThan(0);
        expect(cross(U, V)).toBeCloseToArray(scale(n, -1), 1e-12);
      }),
    );
  });

  it('degenerate cases: no direction (C = O, N = 0) or N ∥ k (straight down or up) give null', () => {
    expect(cameraPlane([0, 0, 0])).toBeNull();
    expect(cameraPlane([1, 2, 3], [0, 0, 0])).toBeNull();
    expect(cameraPlane([0, 0, 5])).toBeNull(); // above O, looking down: N = −k
    expect(cameraPlane([0, 0, -5])).toBeNull(); // below O, looking up
    expect(cameraPlane([1, 2, 3], [0, 0, -2])).toBeNull();
    expect(cameraPlane(cameraPosition(8, 0.3, PI))).toBeNull(); // sin π ≈ 1.2e-16: as vertical as φ = π
    expect(cameraPlane([1e-7, 0, 5])).not.toBeNull(); // 2e-8 rad off the vertical: still defined
  });
});
