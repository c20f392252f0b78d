// Tests of src/math/vec3.ts. References: gl-matrix 3.4.4 `vec3` (written into Float64Array
// outputs so nothing is rounded to float32) and three.js 0.187 `Vector3`; the slides'
// triads (i, j, k) and the look-at formula U = N∧k/‖N∧k‖.
import fc from 'fast-check';
import { vec3 as glVec3 } from 'gl-matrix';
import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/math/types';
import { add, cross, dot, length, normalize, scale, sub } from '../../../src/math/vec3';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);
// vectors at least 1e-3 long, for directions
const nonZeroVec = vec.filter((v) => Math.hypot(...v) > 1e-3);
const scalar = fc.double({ min: -100, max: 100, noNaN: true });

const i: Vec3 = [1, 0, 0];
const j: Vec3 = [0, 1, 0];
const k: Vec3 = [0, 0, 1];

/** gl-matrix writing into a fresh Float64Array(3). */
function gl(f: (out: Float64Array) => unknown): number[] {
  const out = new Float64Array(3);
  f(out);
  return Array.from(out);
}
const three = (v: Vec3) => new Vector3(...v);
const allFinite = (v: readonly number[]) => v.every(Number.isFinite);

describe('add', () => {
  it('matches gl-matrix vec3.add and three.js Vector3.add', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(add(u, v)).toBeCloseToArray(gl((o) => glVec3.add(o, u, v)), 0);
        expect(add(u, v)).toBeCloseToArray(three(u).add(three(v)).toArray(), 0);
      }),
    );
  });
  it('is commutative, has 0 as neutral element, and sub undoes it', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(add(u, v)).toEqual(add(v, u));
        expect(add(u, [0, 0, 0])).toBeCloseToArray(u, 0);
        expect(sub(add(u, v), v)).toBeCloseToArray(u, 1e-12);
      }),
    );
  });
  it('slide "Transformation de repères": O + 1·U + 2·V + 3·N is the frame point (1, 2, 3)', () => {
    // with U = i, V = j, N = k and O = (10, 20, 30), the world point is (11, 22, 33)
    const p = add(add(add([10, 20, 30], i), scale(j, 2)), scale(k, 3));
    expect(p).toBeCloseToArray([11, 22, 33], 0);
  });
  it('never returns NaN for finite inputs', () => {
    fc.assert(fc.property(vec, vec, (u, v) => allFinite(add(u, v))));
  });
});

describe('sub', () => {
  it('matches gl-matrix vec3.subtract and three.js Vector3.sub', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(sub(u, v)).toBeCloseToArray(gl((o) => glVec3.subtract(o, u, v)), 0);
        expect(sub(u, v)).toBeCloseToArray(three(u).sub(three(v)).toArray(), 0);
      }),
    );
  });
  it('is u + (−1)·v exactly and anti-commutative', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(sub(u, v)).toBeCloseToArray(add(u, scale(v, -1)), 0);
        expect(sub(u, v)).toBeCloseToArray(scale(sub(v, u), -1), 0);
      }),
    );
  });
  it('slide "direction de visée par défaut": CO = O − C points from the camera to O', () => {
    // camera at C = (0, 0, 5) above O: the viewing direction CO is straight down, length ρ = 5
    expect(sub([0, 0, 0], [0, 0, 5])).toBeCloseToArray([0, 0, -5], 0);
  });
  it('never returns NaN for finite inputs', () => {
    fc.assert(fc.property(vec, vec, (u, v) => allFinite(sub(u, v))));
  });
});

describe('scale', () => {
  it('matches gl-matrix vec3.scale and three.js Vector3.multiplyScalar', () => {
    fc.assert(
      fc.property(vec, scalar, (u, s) => {
        expect(scale(u, s)).toBeCloseToArray(gl((o) => glVec3.scale(o, u, s)), 0);
        expect(scale(u, s)).toBeCloseToArray(three(u).multiplyScalar(s).toArray(), 0);
      }),
    );
  });
  it('multiplies the length by |s| and distributes over add', () => {
    fc.assert(
      fc.property(vec, vec, scalar, (u, v, s) => {
        expect(length(scale(u, s))).toBeCloseTo(Math.abs(s) * length(u), 9);
        expect(scale(add(u, v), s)).toBeCloseToArray(add(scale(u, s), scale(v, s)), { abs: 1e-9, rel: 1e-12 });
      }),
    );
  });
  it('slide "Transformation d\'échelle" with eₓ = e_y = e_z = 2 doubles every coordinate', () => {
    expect(scale([1, -2, 3], 2)).toBeCloseToArray([2, -4, 6], 0);
  });
  it('never returns NaN for finite inputs', () => {
    fc.assert(fc.property(vec, scalar, (u, s) => allFinite(scale(u, s))));
  });
});

describe('dot', () => {
  it('matches gl-matrix vec3.dot and three.js Vector3.dot', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(dot(u, v)).toBeCloseTo(glVec3.dot(u, v), 9);
        expect(dot(u, v)).toBeCloseTo(three(u).dot(three(v)), 9);
      }),
    );
  });
  it('is symmetric, dot(u, u) = ‖u‖², and |u·v| ≤ ‖u‖‖v‖ (Cauchy–Schwarz)', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(dot(u, v)).toBe(dot(v, u));
        expect(dot(u, u)).toBeCloseTo(length(u) ** 2, 7);
        expect(Math.abs(dot(u, v))).toBeLessThanOrEqual(length(u) * length(v) * (1 + 1e-12) + 1e-12);
      }),
    );
  });
  it('slide "Repère orthonormé": i·i = j·j = k·k = 1 and i·j = i·k = j·k = 0', () => {
    expect([dot(i, i), dot(j, j), dot(k, k), dot(i, j), dot(i, k), dot(j, k)]).toBeCloseToArray([1, 1, 1, 0, 0, 0], 0);
  });
  it('never returns NaN for finite inputs', () => {
    fc.assert(fc.property(vec, vec, (u, v) => Number.isFinite(dot(u, v))));
  });
});

describe('cross', () => {
  it('matches gl-matrix vec3.cross and three.js Vector3.cross', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        expect(cross(u, v)).toBeCloseToArray(gl((o) => glVec3.cross(o, u, v)), 1e-9);
        expect(cross(u, v)).toBeCloseToArray(three(u).cross(three(v)).toArray(), 1e-9);
      }),
    );
  });
  it('is anti-commutative, orthogonal to both factors, and ‖u∧v‖² = ‖u‖²‖v‖² − (u·v)² (Lagrange)', () => {
    fc.assert(
      fc.property(vec, vec, (u, v) => {
        const w = cross(u, v);
        expect(w).toBeCloseToArray(scale(cross(v, u), -1), 0);
        const tol = 1e-10 * (1 + length(u) * length(v)) * Math.max(1, length(u), length(v));
        expect(Math.abs(dot(w, u))).toBeLessThanOrEqual(tol);
        expect(Math.abs(dot(w, v))).toBeLessThanOrEqual(tol);
        const lagrange = dot(u, u) * dot(v, v) - dot(u, v) ** 2;
        expect(dot(w, w)).toBeCloseToArray([lagrange], { abs: 1e-6, rel: 1e-9 });
      }),
    );
  });
  it('slide "Trièdres directs/indirects": i∧j = k, j∧k = i, k∧i = j, and j∧i = −k', () => {
    expect([cross(i, j), cross(j, k), cross(k, i), cross(j, i)]).toBeCloseToArray([k, i, j, [0, 0, -1]], 0);
  });
  it('slide "Choix de direction de visée": N∧k for N = i is −j', () => {
    // N = (1,0,0): N∧k = (0·1 − 0·0, 0·0 − 1·1, 1·0 − 0·0) = (0, −1, 0)
    expect(cross(i, k)).toBeCloseToArray([0, -1, 0], 0);
  });
  it('is the zero vector (not NaN) for parallel vectors', () => {
    fc.assert(
      fc.property(vec, scalar, (u, s) => {
        const w = cross(u, scale(u, s));
        expect(allFinite(w)).toBe(true);
        expect(w).toBeCloseToArray([0, 0, 0], 1e-9);
      }),
    );
  });
});

describe('length', () => {
  it('matches gl-matrix vec3.length and three.js Vector3.length', () => {
    fc.assert(
      fc.property(vec, (u) => {
        expect(length(u)).toBeCloseTo(glVec3.length(u), 12);
        expect(length(u)).toBeCloseTo(three(u).length(), 12);
      }),
    );
  });
  it('is non-negative, homogeneous and satisfies the triangle inequality', () => {
    fc.assert(
      fc.property(vec, vec, scalar, (u, v, s) => {
        expect(length(u)).toBeGreaterThanOrEqual(0);
        expect(length(scale(u, s))).toBeCloseTo(Math.abs(s) * length(u), 9);
        expect(length(add(u, v))).toBeLessThanOrEqual((length(u) + length(v)) * (1 + 1e-12));
      }),
    );
  });
  it('slide "Repère orthonormé": ‖i‖ = 1; and ‖(3, 4, 12)‖ = 13', () => {
    expect([length(i), length([3, 4, 12])]).toBeCloseToArray([1, 13], 0);
  });
  it('neither overflows nor underflows where √(x² + y² + z²) would', () => {
    // naive: (1e200)² = Infinity and (1e-200)² = 0; the true values are √2·1e200 and 1e-200
    expect(length([1e200, 1e200, 0])).toBeCloseToArray([Math.SQRT2 * 1e200], { rel: 1e-15 });
    expect(length([1e-200, 0, 0])).toBe(1e-200);
    expect(length([0, 0, 0])).toBe(0);
  });
});

describe('normalize', () => {
  it('matches gl-matrix vec3.normalize and three.js Vector3.normalize', () => {
    fc.assert(
      fc.property(nonZeroVec, (u) => {
        const n = normalize(u);
        expect(n).not.toBeNull();
        expect(n!).toBeCloseToArray(gl((o) => glVec3.normalize(o, u)), 1e-12);
        expect(n!).toBeCloseToArray(three(u).normalize().toArray(), 1e-12);
      }),
    );
  });
  it('gives a unit vector of the same direction, and is idempotent', () => {
    fc.assert(
      fc.property(nonZeroVec, (u) => {
        const n = normalize(u)!;
        expect(length(n)).toBeCloseTo(1, 14);
        expect(dot(n, u)).toBeCloseTo(length(u), 10); // same direction: n·u = ‖u‖
        expect(normalize(n)!).toBeCloseToArray(n, 1e-15);
      }),
    );
  });
  it('slide "Choix de direction de visée": U = N∧k/‖N∧k‖ for N = (1, 1, 0)/√2 is (1, −1, 0)/√2', () => {
    const N: Vec3 = [Math.SQRT1_2, Math.SQRT1_2, 0];
    expect(normalize(cross(N, k))!).toBeCloseToArray([Math.SQRT1_2, -Math.SQRT1_2, 0], 1e-15);
  });
  it('returns null for the zero vector (±0) and for non-finite vectors, never NaN', () => {
    expect(normalize([0, 0, 0])).toBeNull();
    expect(normalize([-0, 0, -0])).toBeNull();
    expect(normalize([Number.NaN, 1, 0])).toBeNull();
    expect(normalize([Infinity, 0, 0])).toBeNull();
    // N ∥ k: the look-at slide's N∧k is zero, so U is undefined
    expect(normalize(cross([0, 0, 2], k))).toBeNull();
    // a tiny but non-zero vector still has a direction
    expect(normalize([1e-300, 0, 0])).toEqual([1, 0, 0]);
  });
});
