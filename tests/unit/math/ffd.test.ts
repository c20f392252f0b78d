import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix3, Vector3 } from 'three';
import {
  applyControlPointDelta,
  bernstein,
  bernsteinVolume,
  weightedVolume,
  bernsteinWeights,
  controlPoint,
  controlPointOffset,
  controlPointWeights,
  createLattice,
  deformJacobian,
  deformNormals,
  deformPoint,
  deformPositions,
  deformPositionsAndNormals,
  applyControlPointDeltaNormals,
  controlPointNormalBasis,
  fillBernsteinWeights,
  fillBernsteinWeightsAndDerivatives,
  localCoords,
  setControlPoint,
  type Lattice,
} from '../../../src/math/ffd';
import { cross, dot, length } from '../../../src/math/vec3';
import { deformNormal } from '../../../src/math/barr';
import { transformVec3 } from '../../../src/math/mat3';
import type { Vec3 } from '../../../src/math/types';

// ---------------------------------------------------------------------------------------------
// Independent references, written plainly.

/** n! as a double (exact up to 22!). */
function factorial(n: number): number {
  let f = 1;
  for (let q = 2; q <= n; q++) f *= q;
  return f;
}

/** The slide's B_{n,i}(u) = n!/(i!(n−i)!) uⁱ(1−u)ⁿ⁻ⁱ, with factorials. */
function bernsteinByFactorials(n: number, i: number, u: number): number {
  return (factorial(n) / (factorial(i) * factorial(n - i))) * Math.pow(u, i) * Math.pow(1 - u, n - i);
}

/** The slide's triple sum X_def = Σᵢ Σⱼ Σₖ B_{l,i}(r) B_{m,j}(s) B_{n,k}(t) P_ijk, term by term. */
function tripleSum(L: Lattice, r: number, s: number, t: number): Vec3 {
  const X = [0, 0, 0];
  for (let i = 0; i <= L.l; i++)
    for (let j = 0; j <= L.m; j++)
      for (let k = 0; k <= L.n; k++) {
        const w = bernsteinByFactorials(L.l, i, r) * bernsteinByFactorials(L.m, j, s) * bernsteinByFactorials(L.n, k, t);
        const P = controlPoint(L, i, j, k);
        for (let c = 0; c < 3; c++) X[c]! += w * P[c]!;
      }
  return X as unknown as Vec3;
}

/** (r, s, t) by the slide's formulas, divisions as written. */
function slideCoords(L: Lattice, X: Vec3): Vec3 {
  const d: Vec3 = [X[0] - L.origin[0], X[1] - L.origin[1], X[2] - L.origin[2]];
  return [
    dot(cross(L.S, L.T), d) / dot(L.R, cross(L.S, L.T)),
    dot(cross(L.R, L.T), d) / dot(L.S, cross(L.R, L.T)),
    dot(cross(L.R, L.S), d) / dot(L.T, cross(L.R, L.S)),
  ];
}

/** X0 + rR + sS + tT. */
function at(L: Lattice, r: number, s: number, t: number): Vec3 {
  return [0, 1, 2].map((c) => L.origin[c]! + r * L.R[c]! + s * L.S[c]! + t * L.T[c]!) as unknown as Vec3;
}

/** A small deterministic PRNG (mulberry32), so a lattice's jitter is reproducible from its seed. */
function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// ---------------------------------------------------------------------------------------------
// Arbitraries.

const real = (min: number, max: number) =>
  fc.integer({ min: Math.round(min * 1e9), max: Math.round(max * 1e9) }).map((k) => k / 1e9);
const vec = (a: number): fc.Arbitrary<Vec3> => fc.tuple(real(-a, a), real(-a, a), real(-a, a));
const degree = fc.integer({ min: 1, max: 5 });

/** Non-coplanar, reasonably conditioned axes: |R·(S∧T)| ≥ 0.05‖R‖‖S‖‖T‖. */
const frameArb = fc
  .tuple(vec(2), vec(2), vec(2), vec(2))
  .filter(([, R, S, T]) => Math.abs(dot(R, cross(S, T))) >= 0.05 * length(R) * length(S) * length(T) && length(R) > 0.1 && length(S) > 0.1 && length(T) > 0.1);

/** A rest lattice of random frame and degrees. */
const restLatticeArb: fc.Arbitrary<Lattice> = fc
  .tuple(frameArb, degree, degree, degree)
  .map(([[o, R, S, T], l, m, n]) => createLattice(o, R, S, T, l, m, n));

/** Every control point moved by up to `amount` in each coordinate (reproducible from a seed). */
function jitter(L: Lattice, seed: number, amount: number): Lattice {
  const rnd = prng(seed);
  const points = L.points.map((v) => v + amount * (2 * rnd() - 1));
  return { ...L, points };
}
const deformedLatticeArb = (degrees = degree): fc.Arbitrary<Lattice> =>
  fc
    .tuple(frameArb, degrees, degrees, degrees, fc.integer(), real(0.05, 0.5))
    .map(([[o, R, S, T], l, m, n, seed, amount]) => jitter(createLattice(o, R, S, T, l, m, n), seed, amount));

const unit = real(0, 1);
const param = real(-0.3, 1.3); // inside and outside the box

/** A mesh of `count` vertices at lattice parameters in [−0.3, 1.3]³ (inside and outside). */
function meshIn(L: Lattice, count: number, seed: number): { src: Float32Array; params: Vec3[] } {
  const rnd = prng(seed);
  const src = new Float32Array(count * 3);
  const params: Vec3[] = [];
  for (let v = 0; v < count; v++) {
    const p: Vec3 = [rnd() * 1.6 - 0.3, rnd() * 1.6 - 0.3, rnd() * 1.6 - 0.3];
    params.push(p);
    src.set(at(L, ...p), 3 * v);
  }
  return { src, params };
}

const f32 = (v: ArrayLike<number>) => Array.from(new Float32Array(Array.from(v)));
const isInside = (p: Vec3) => p.every((u) => u >= 0 && u <= 1);

// ---------------------------------------------------------------------------------------------

describe('bernstein', () => {
  it('equals the slide\'s factorial formula n!/(i!(n−i)!) uⁱ(1−u)ⁿ⁻ⁱ', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 15 }), fc.nat(), real(-0.5, 1.5), (n, i0, u) => {
        const i = i0 % (n + 1);
        const ref = bernsteinByFactorials(n, i, u);
        expect(Math.abs(bernstein(n, i, u) - ref)).toBeLessThanOrEqual(1e-13 * Math.max(1, Math.abs(ref)));
      }),
    );
  });

  it('a worked value by hand: B_{3,1}(1/2) = 3·(1/2)·(1/4) = 3/8, B_{2,0}(0) = 1, B_{2,2}(0) = 0', () => {
    expect([bernstein(3, 1, 0.5), bernstein(2, 0, 0), bernstein(2, 2, 0), bernstein(0, 0, 0.3)]).toBeCloseToArray([0.375, 1, 0, 1], 0);
  });

  it('is a partition of unity: Σᵢ B_{n,i}(u) = 1, each ≥ 0 on [0, 1]', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 20 }), unit, (n, u) => {
        let sum = 0;
        for (let i = 0; i <= n; i++) {
          const b = bernstein(n, i, u);
          expect(b).toBeGreaterThanOrEqual(0);
          sum += b;
        }
        expect(sum).toBeCloseTo(1, 13);
      }),
    );
  });

  it('is symmetric: B_{n,i}(u) = B_{n,n−i}(1 − u)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 15 }), fc.nat(), unit, (n, i0, u) => {
        const i = i0 % (n + 1);
        expect(bernstein(n, i, u)).toBeCloseTo(bernstein(n, n - i, 1 - u), 13);
      }),
    );
  });

  it('has linear precision Σᵢ (i/n) B_{n,i}(u) = u (why a rest lattice is the identity)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 15 }), unit, (n, u) => {
        let sum = 0;
        for (let i = 0; i <= n; i++) sum += (i / n) * bernstein(n, i, u);
        expect(sum).toBeCloseTo(u, 13);
      }),
    );
  });

  it('is 0 for i outside 0..n and throws on non-integer or negative degree/index', () => {
    expect([bernstein(3, -1, 0.4), bernstein(3, 4, 0.4), bernstein(0, 1, 0.4)]).toBeCloseToArray([0, 0, 0], 0);
    expect(() => bernstein(2.5, 1, 0.5)).toThrow(RangeError);
    expect(() => bernstein(3, 1.5, 0.5)).toThrow(RangeError);
    expect(() => bernstein(-1, 0, 0.5)).toThrow(RangeError);
    expect(() => bernstein(Number.NaN, 0, 0.5)).toThrow(RangeError);
  });

  it('bernsteinWeights(n, u) lists B_{n,0}(u) … B_{n,n}(u)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), real(-0.5, 1.5), (n, u) => {
        const ref = Array.from({ length: n + 1 }, (_, i) => bernsteinByFactorials(n, i, u));
        expect(bernsteinWeights(n, u)).toBeCloseToArray(ref, { abs: 1e-13, rel: 1e-13 });
      }),
    );
    expect(() => bernsteinWeights(1.5, 0.2)).toThrow(RangeError);
  });
});

describe('fillBernsteinWeights / bernsteinVolume', () => {
  it('fillBernsteinWeights writes the same weights as bernsteinWeights into a reused array', () => {
    const w = new Float64Array(16).fill(Number.NaN);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 15 }), real(-0.5, 1.5), (n, u) => {
        fillBernsteinWeights(w, n, u);
        expect(w.subarray(0, n + 1)).toBeCloseToArray(bernsteinWeights(n, u), 0);
      }),
    );
  });

  it("is the slide's triple sum on any control net, and throws on mismatched sizes", () => {
    fc.assert(
      fc.property(deformedLatticeArb(), unit, unit, unit, (L, r, s, t) => {
        expect(bernsteinVolume(L.points, L.l, L.m, L.n, r, s, t)).toBeCloseToArray(tripleSum(L, r, s, t), 1e-10);
      }),
      { numRuns: 100 },
    );
    expect(() => bernsteinVolume(new Float64Array(8 * 3), 1, 1, 2, 0, 0, 0)).toThrow(RangeError);
    expect(() => bernsteinVolume(new Float64Array(8 * 3), 1, 1, 0, 0, 0, 0)).toThrow(RangeError);
  });

  it('weightedVolume with the weights given is the triple sum, and bernsteinVolume to the bit', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), real(-0.5, 1.5), real(-0.5, 1.5), real(-0.5, 1.5), (L, r, s, t) => {
        const w = weightedVolume(L.points, L.l, L.m, L.n, bernsteinWeights(L.l, r), bernsteinWeights(L.m, s), bernsteinWeights(L.n, t));
        expect(w).toEqual(bernsteinVolume(L.points, L.l, L.m, L.n, r, s, t));
        expect(w).toBeCloseToArray(tripleSum(L, r, s, t), 1e-9);
      }),
      { numRuns: 100 },
    );
  });
});

describe('createLattice / controlPoint / setControlPoint', () => {
  it('places P_ijk = X0 + (i/l)R + (j/m)S + (k/n)T at ((i(m+1)+j)(n+1)+k)·3', () => {
    fc.assert(
      fc.property(restLatticeArb, (L) => {
        expect(L.points.length).toBe((L.l + 1) * (L.m + 1) * (L.n + 1) * 3);
        const expected = new Float64Array(L.points.length);
        const viaControlPoint = new Float64Array(L.points.length);
        for (let i = 0; i <= L.l; i++)
          for (let j = 0; j <= L.m; j++)
            for (let k = 0; k <= L.n; k++) {
              const o = ((i * (L.m + 1) + j) * (L.n + 1) + k) * 3;
              expect(controlPointOffset(L, i, j, k)).toBe(o);
              expected.set(at(L, i / L.l, j / L.m, k / L.n), o);
              viaControlPoint.set(controlPoint(L, i, j, k), o);
            }
        expect(L.points).toBeCloseToArray(expected, 1e-14);
        expect(viaControlPoint).toBeCloseToArray(expected, 1e-14);
      }),
      { numRuns: 60 },
    );
  });

  it('a worked example: the unit cube with l = m = n = 1 has its 8 corners, k fastest', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 1, 1, 1);
    expect(L.points).toBeCloseToArray(
      [[0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 1, 1], [1, 0, 0], [1, 0, 1], [1, 1, 0], [1, 1, 1]],
      0,
    );
  });

  it('throws for degrees that are not integers ≥ 1', () => {
    const o: Vec3 = [0, 0, 0], R: Vec3 = [1, 0, 0], S: Vec3 = [0, 1, 0], T: Vec3 = [0, 0, 1];
    expect(() => createLattice(o, R, S, T, 0, 1, 1)).toThrow(RangeError);
    expect(() => createLattice(o, R, S, T, 1, 1.5, 1)).toThrow(RangeError);
    expect(() => createLattice(o, R, S, T, 1, 1, -2)).toThrow(RangeError);
  });

  it('setControlPoint returns a new lattice with only P_ijk moved; the input is unchanged', () => {
    const L = createLattice([0, 0, 0], [2, 0, 0], [0, 1, 0], [0, 0, 1], 3, 2, 1);
    const before = Float64Array.from(L.points);
    const M = setControlPoint(L, 2, 1, 0, [9, 8, 7]);
    expect(L.points).toBeCloseToArray(before, 0);
    expect(controlPoint(M, 2, 1, 0)).toBeCloseToArray([9, 8, 7], 0);
    const o = controlPointOffset(L, 2, 1, 0);
    const rest = Array.from(M.points).filter((_, q) => q < o || q >= o + 3);
    expect(rest).toBeCloseToArray(Array.from(before).filter((_, q) => q < o || q >= o + 3), 0);
    expect(() => setControlPoint(L, 4, 0, 0, [0, 0, 0])).toThrow(RangeError);
    expect(() => controlPoint(L, 0, -1, 0)).toThrow(RangeError);
    expect(() => controlPoint(L, 0, 0, 0.5)).toThrow(RangeError);
  });
});

describe('localCoords', () => {
  it('of X0 + rR + sS + tT is (r, s, t)', () => {
    fc.assert(
      fc.property(restLatticeArb, param, param, param, (L, r, s, t) => {
        expect(localCoords(L, at(L, r, s, t))!).toBeCloseToArray([r, s, t], 1e-11);
      }),
    );
  });

  it("equals the slide's formulas and [R S T]⁻¹(X − X0) from three.js Matrix3", () => {
    fc.assert(
      fc.property(restLatticeArb, vec(3), (L, X) => {
        const rst = localCoords(L, X)!;
        expect(rst).toBeCloseToArray(slideCoords(L, X), { abs: 1e-11, rel: 1e-11 });
        const { R, S, T } = L;
        const frame = new Matrix3().set(R[0], S[0], T[0], R[1], S[1], T[1], R[2], S[2], T[2]).invert();
        const ref = new Vector3(X[0] - L.origin[0], X[1] - L.origin[1], X[2] - L.origin[2]).applyMatrix3(frame);
        expect(rst).toBeCloseToArray([ref.x, ref.y, ref.z], { abs: 1e-10, rel: 1e-10 });
      }),
    );
  });

  it('returns null for coplanar axes', () => {
    const o: Vec3 = [1, 2, 3];
    const coplanar: [Vec3, Vec3, Vec3][] = [
      [[1, 0, 0], [0, 1, 0], [1, 1, 0]],
      [[1, 0, 0], [0, 1, 0], [0, 0, 0]],
      [[1, 0, 0], [0, 1, 0], [1, 1, 1e-13]], // nearly coplanar: |R·(S∧T)| = 1e-13 ≤ 1e-12·‖R‖‖S‖‖T‖
      [[0, 0, 0], [0, 0, 0], [0, 0, 0]],
    ];
    for (const [R, S, T] of coplanar) {
      const L = createLattice(o, R, S, T, 2, 2, 2);
      expect(localCoords(L, [0, 0, 0])).toBeNull();
      expect(deformPoint(L, [0, 0, 0])).toBeNull();
    }
    // property: T in the plane of R and S
    fc.assert(
      fc.property(vec(2), vec(2), real(-2, 2), real(-2, 2), vec(1), (R, S, a, b, X) => {
        const T: Vec3 = [a * R[0] + b * S[0], a * R[1] + b * S[1], a * R[2] + b * S[2]];
        const L = createLattice([0, 0, 0], R, S, T, 1, 1, 1);
        expect(localCoords(L, X)).toBeNull();
        expect(deformPoint(L, X)).toBeNull();
      }),
    );
  });
});

describe('deformPoint', () => {
  it("equals the slide's triple Bernstein sum, written plainly with factorials", () => {
    fc.assert(
      fc.property(deformedLatticeArb(), unit, unit, unit, (L, r, s, t) => {
        const X = at(L, r, s, t);
        const rst = slideCoords(L, X);
        expect(deformPoint(L, X)!).toBeCloseToArray(tripleSum(L, ...rst), 1e-10);
      }),
      { numRuns: 200 },
    );
  });

  it('an undeformed lattice is the identity on the box, for any degrees and axes', () => {
    fc.assert(
      fc.property(restLatticeArb, unit, unit, unit, (L, r, s, t) => {
        const X = at(L, r, s, t);
        expect(deformPoint(L, X)!).toBeCloseToArray(X, 1e-11);
      }),
    );
  });

  it('leaves points outside the box where they are', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), param, param, param, (L, r, s, t) => {
        const p: Vec3 = [r, s, t];
        fc.pre(!p.every((u) => u >= -1e-6 && u <= 1 + 1e-6));
        const X = at(L, r, s, t);
        expect(deformPoint(L, X)!).toBeCloseToArray(X, 0);
      }),
    );
  });

  it('interpolates the 8 corner control points (Bézier end points)', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), (L) => {
        for (const [i, j, k] of [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 0, 1]] as Vec3[]) {
          const X = at(L, i, j, k);
          expect(deformPoint(L, X)!).toBeCloseToArray(controlPoint(L, i * L.l, j * L.m, k * L.n), 1e-10);
        }
      }),
      { numRuns: 100 },
    );
  });

  it('is affine-invariant: moving every control point by an affine map moves X_def by it', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), vec(1), vec(1), vec(1), vec(2), unit, unit, unit, (L, a, b, c, d, r, s, t) => {
        const A = (p: ArrayLike<number>): Vec3 => [0, 1, 2].map((q) => a[q]! * p[0]! + b[q]! * p[1]! + c[q]! * p[2]! + d[q]!) as unknown as Vec3;
        const moved = Float64Array.from(L.points);
        for (let o = 0; o < moved.length; o += 3) moved.set(A(L.points.subarray(o, o + 3)), o);
        const X = at(L, r, s, t);
        expect(deformPoint({ ...L, points: moved }, X)!).toBeCloseToArray(A(deformPoint(L, X)!), 1e-9);
      }),
      { numRuns: 200 },
    );
  });

  it('a worked example: lifting the middle top control point of a 3×3×3 lattice lifts the top centre by B_{2,1}(½)² Δ', () => {
    // unit cube, l = m = n = 2; P_112 (top face centre) raised by 1; at (½, ½, 1) the weight is
    // B_{2,1}(½)·B_{2,1}(½)·B_{2,2}(1) = ½·½·1 = ¼ (by hand)
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 2, 2, 2);
    const M = setControlPoint(L, 1, 1, 2, [0.5, 0.5, 2]);
    expect(deformPoint(M, [0.5, 0.5, 1])!).toBeCloseToArray([0.5, 0.5, 1.25], 1e-15);
    expect(deformPoint(M, [0.5, 0.5, 0])!).toBeCloseToArray([0.5, 0.5, 0], 1e-15);
  });

  it('the per-lattice scratch does not leak between lattices (interleaved calls)', () => {
    const A = jitter(createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3), 1, 0.2);
    const B = jitter(createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 2, 4, 1), 2, 0.2);
    const X: Vec3 = [0.3, 0.6, 0.2];
    const a1 = deformPoint(A, X)!, b1 = deformPoint(B, X)!;
    const a2 = deformPoint(A, X)!, b2 = deformPoint(B, X)!;
    expect(a2).toBeCloseToArray(a1, 0);
    expect(b2).toBeCloseToArray(b1, 0);
    expect(a1).toBeCloseToArray(tripleSum(A, ...X), 1e-12);
    expect(b1).toBeCloseToArray(tripleSum(B, ...X), 1e-12);
  });
});

describe('deformPositions', () => {
  // degrees 1..5 cover both kernels (n = 3 has its own) and the affine paths below
  it('equals deformPoint per vertex (Float32), inside and outside, and returns true', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 50, seed);
        const out = new Float32Array(src.length);
        expect(deformPositions(L, src, out)).toBe(true);
        const ref: number[] = [];
        for (let v = 0; v < 50; v++) ref.push(...deformPoint(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])!);
        expect(out).toBeCloseToArray(f32(ref), { abs: 1e-6, rel: 1e-6 });
      }),
      { numRuns: 200 },
    );
  });

  it('the 4×4×4 kernel (n = 3) agrees with the slide\'s triple sum', () => {
    fc.assert(
      fc.property(deformedLatticeArb(fc.constant(3)), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 40, seed);
        const out = new Float32Array(src.length);
        deformPositions(L, src, out);
        for (let v = 0; v < 40; v++) {
          const X: Vec3 = [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!];
          const rst = slideCoords(L, X);
          const ref = isInside(rst) ? tripleSum(L, ...rst) : X;
          expect(out.subarray(3 * v, 3 * v + 3)).toBeCloseToArray(f32(ref), { abs: 2e-6, rel: 1e-6 });
        }
      }),
      { numRuns: 100 },
    );
  });

  it('works in place (out = src) with the same result, and leaves src alone otherwise', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 40, seed);
        const copy = Float32Array.from(src);
        const out = new Float32Array(src.length);
        deformPositions(L, src, out);
        expect(src).toBeCloseToArray(copy, 0); // not aliased: src unchanged
        expect(deformPositions(L, src, src)).toBe(true);
        expect(src).toBeCloseToArray(out, 0); // aliased: same numbers
      }),
      { numRuns: 100 },
    );
  });

  it('copies vertices outside the box bit for bit', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 60, seed);
        const out = new Float32Array(src.length).fill(Number.NaN);
        deformPositions(L, src, out);
        let outside = 0;
        for (let v = 0; v < 60; v++) {
          const p = slideCoords(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!]);
          if (!p.every((u) => u >= -1e-6 && u <= 1 + 1e-6)) {
            outside++;
            expect(out.subarray(3 * v, 3 * v + 3)).toBeCloseToArray(src.subarray(3 * v, 3 * v + 3), 0);
          }
        }
        expect(outside).toBeGreaterThan(0);
        expect(Array.from(out).every(Number.isFinite)).toBe(true); // every vertex written
      }),
      { numRuns: 100 },
    );
  });

  it('the rest lattice is the identity (exactly), an affine lattice maps by its affine map', () => {
    fc.assert(
      fc.property(restLatticeArb, fc.integer(), vec(1), vec(1), vec(1), vec(1), (L, seed, a, b, c, d) => {
        const { src } = meshIn(L, 40, seed);
        const out = new Float32Array(src.length);
        expect(deformPositions(L, src, out)).toBe(true);
        expect(out).toBeCloseToArray(src, 0);
        // an affine image of the grid (a shear of the box): the affine shortcut against deformPoint
        const A = (p: ArrayLike<number>): Vec3 => [0, 1, 2].map((q) => p[q]! + 0.3 * (a[q]! * p[0]! + b[q]! * p[1]! + c[q]! * p[2]!) + d[q]!) as unknown as Vec3;
        const points = Float64Array.from(L.points);
        for (let o = 0; o < points.length; o += 3) points.set(A(L.points.subarray(o, o + 3)), o);
        const M = { ...L, points };
        deformPositions(M, src, out);
        const ref: number[] = [];
        for (let v = 0; v < 40; v++) ref.push(...deformPoint(M, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])!);
        expect(out).toBeCloseToArray(f32(ref), { abs: 1e-6, rel: 1e-6 });
        // both short cuts in place
        const inPlace = Float32Array.from(src);
        deformPositions(L, inPlace, inPlace);
        expect(inPlace).toBeCloseToArray(src, 0);
        deformPositions(M, inPlace, inPlace);
        expect(inPlace).toBeCloseToArray(out, 0);
      }),
      { numRuns: 100 },
    );
  });

  it('a small move of one inner control point is not mistaken for an affine lattice', () => {
    fc.assert(
      fc.property(restLatticeArb, fc.integer(), vec(1), (L, seed, dir) => {
        fc.pre(L.l >= 2 && L.m >= 2 && L.n >= 2 && length(dir) > 0.1);
        const P = controlPoint(L, 1, 1, 1);
        const M = setControlPoint(L, 1, 1, 1, [P[0] + 1e-3 * dir[0], P[1] + 1e-3 * dir[1], P[2] + 1e-3 * dir[2]]);
        const { src } = meshIn(L, 40, seed);
        const out = new Float32Array(src.length);
        deformPositions(M, src, out);
        const ref: number[] = [];
        for (let v = 0; v < 40; v++) ref.push(...deformPoint(M, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])!);
        expect(out).toBeCloseToArray(f32(ref), { abs: 1e-6, rel: 1e-6 });
      }),
      { numRuns: 100 },
    );
  });

  it('returns false and copies src for coplanar axes (aliased or not)', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], 3, 3, 3);
    const src = new Float32Array([0.1, 0.2, 0.3, 5, 6, 7]);
    const out = new Float32Array(6);
    expect(deformPositions(L, src, out)).toBe(false);
    expect(out).toBeCloseToArray(src, 0);
    expect(deformPositions(L, src, src)).toBe(false);
    expect(src).toBeCloseToArray([0.1, 0.2, 0.3, 5, 6, 7].map(Math.fround), 0);
  });

  it('throws for mis-sized arrays (programming errors)', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 1, 1, 1);
    expect(() => deformPositions(L, new Float32Array(4), new Float32Array(4))).toThrow(RangeError);
    expect(() => deformPositions(L, new Float32Array(6), new Float32Array(3))).toThrow(RangeError);
  });
});

describe('controlPointWeights / applyControlPointDelta (the drag fast path)', () => {
  const ijkArb = (L: Lattice) => fc.tuple(fc.integer({ min: 0, max: L.l }), fc.integer({ min: 0, max: L.m }), fc.integer({ min: 0, max: L.n }));
  const withIjk = deformedLatticeArb().chain((L) => fc.tuple(fc.constant(L), ijkArb(L), fc.integer(), vec(0.5)));

  it('weights are B_{l,i}(r)B_{m,j}(s)B_{n,k}(t) inside the box and 0 outside', () => {
    fc.assert(
      fc.property(withIjk, ([L, [i, j, k], seed]) => {
        const { src } = meshIn(L, 40, seed);
        const w = new Float32Array(40);
        expect(controlPointWeights(L, src, i, j, k, w)).toBe(true);
        for (let v = 0; v < 40; v++) {
          // classify by the Float32 vertex actually stored; skip the rare vertex within 1e-6 of a face
          const p = slideCoords(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!]);
          if (p.some((u) => Math.abs(u) < 1e-6 || Math.abs(u - 1) < 1e-6)) continue;
          const ref = isInside(p)
            ? bernsteinByFactorials(L.l, i, p[0]) * bernsteinByFactorials(L.m, j, p[1]) * bernsteinByFactorials(L.n, k, p[2])
            : 0;
          expect(w[v]!).toBeCloseTo(ref, 6);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('the weights of all control points sum to 1 at every vertex inside the box', () => {
    const L = jitter(createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 2, 3), 7, 0.1);
    const { src } = meshIn(L, 30, 11);
    const total = new Float64Array(30);
    const w = new Float32Array(30);
    for (let i = 0; i <= 3; i++)
      for (let j = 0; j <= 2; j++)
        for (let k = 0; k <= 3; k++) {
          controlPointWeights(L, src, i, j, k, w);
          w.forEach((x, v) => (total[v]! += x));
        }
    const expected = Array.from({ length: 30 }, (_, v) => (isInside(slideCoords(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])) ? 1 : 0));
    expect(expected).toContain(1);
    expect(expected).toContain(0);
    expect(total).toBeCloseToArray(expected, 1e-6);
  });

  it('base + w·Δ equals a full deformPositions after moving P_ijk by Δ', () => {
    fc.assert(
      fc.property(withIjk, ([L, [i, j, k], seed, delta]) => {
        const { src } = meshIn(L, 60, seed);
        const base = new Float32Array(src.length);
        deformPositions(L, src, base);
        const w = new Float32Array(60);
        controlPointWeights(L, src, i, j, k, w);
        const P = controlPoint(L, i, j, k);
        const moved = setControlPoint(L, i, j, k, [P[0] + delta[0], P[1] + delta[1], P[2] + delta[2]]);
        const full = new Float32Array(src.length);
        deformPositions(moved, src, full);
        const fast = new Float32Array(src.length);
        applyControlPointDelta(base, w, delta, fast);
        expect(fast).toBeCloseToArray(full, { abs: 2e-6, rel: 2e-6 });
        // in place, out = base
        applyControlPointDelta(base, w, delta, base);
        expect(base).toBeCloseToArray(fast, 0);
      }),
      { numRuns: 150 },
    );
  });

  it('applyControlPointDelta computes out = base + w Δ (by hand)', () => {
    const out = new Float32Array(6);
    applyControlPointDelta(new Float32Array([1, 2, 3, 4, 5, 6]), new Float32Array([0.5, 0]), [2, -2, 4], out);
    expect(out).toBeCloseToArray([2, 1, 5, 4, 5, 6], 0);
    expect(() => applyControlPointDelta(new Float32Array(6), new Float32Array(1), [0, 0, 0], out)).toThrow(RangeError);
  });

  it('coplanar axes: false and all weights 0 (the mesh does not move, like deformPositions)', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 0, 1], 2, 2, 2);
    const w = new Float32Array(2).fill(9);
    expect(controlPointWeights(L, new Float32Array([0.5, 0, 0.5, 0.2, 0, 0.1]), 1, 1, 1, w)).toBe(false);
    expect(w).toBeCloseToArray([0, 0], 0);
  });

  it('throws for indices outside the lattice or a short output', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 2, 2, 2);
    const src = new Float32Array(6);
    expect(() => controlPointWeights(L, src, 3, 0, 0, new Float32Array(2))).toThrow(RangeError);
    expect(() => controlPointWeights(L, src, 0, 0, 1.5, new Float32Array(2))).toThrow(RangeError);
    expect(() => controlPointWeights(L, src, 0, 0, 0, new Float32Array(1))).toThrow(RangeError);
  });
});

// ---------------------------------------------------------------------------------------------
// Normals from the Jacobian.

/** J by central differences of deformPoint (column b = (X_def(X + h e_b) − X_def(X − h e_b))/2h). */
function jacobianByDifferences(L: Lattice, X: Vec3, h = 1e-6): Float64Array {
  const J = new Float64Array(9);
  for (let b = 0; b < 3; b++) {
    const plus = [...X] as [number, number, number], minus = [...X] as [number, number, number];
    plus[b] += h;
    minus[b] -= h;
    const p = deformPoint(L, plus)!, q = deformPoint(L, minus)!;
    for (let a = 0; a < 3; a++) J[b * 3 + a] = (p[a]! - q[a]!) / (2 * h);
  }
  return J;
}
const unitVec = (v: ArrayLike<number>): Vec3 => {
  const n = Math.hypot(v[0]!, v[1]!, v[2]!);
  return [v[0]! / n, v[1]! / n, v[2]! / n];
};
/** Vertices well inside the box (parameters in [0.05, 0.95]) and their random normals. */
function innerMesh(L: Lattice, count: number, seed: number): { src: Float32Array; normals: Float32Array } {
  const rnd = prng(seed);
  const src = new Float32Array(count * 3), normals = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    src.set(at(L, 0.05 + 0.9 * rnd(), 0.05 + 0.9 * rnd(), 0.05 + 0.9 * rnd()), 3 * v);
    normals.set([2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1], 3 * v);
  }
  return { src, normals };
}
const vertex = (a: Float32Array, v: number): Vec3 => [a[3 * v]!, a[3 * v + 1]!, a[3 * v + 2]!];

describe('fillBernsteinWeightsAndDerivatives', () => {
  it('gives the weights of fillBernsteinWeights and the derivative n(B_{n−1,i−1} − B_{n−1,i}) by the factorial formula', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 12 }), unit, (n, u) => {
        const w = new Float64Array(n + 1), dw = new Float64Array(n + 1), ref = new Float64Array(n + 1);
        fillBernsteinWeightsAndDerivatives(w, dw, n, u);
        fillBernsteinWeights(ref, n, u);
        expect(w).toBeCloseToArray(ref, 1e-15);
        for (let i = 0; i <= n; i++) {
          const d = n * ((i > 0 ? bernsteinByFactorials(n - 1, i - 1, u) : 0) - (i < n ? bernsteinByFactorials(n - 1, i, u) : 0));
          expect(Math.abs(dw[i]! - d)).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(d)));
        }
      }),
    );
  });
});

describe('deformJacobian', () => {
  it('equals the finite differences of deformPoint inside the box, and I outside', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src } = innerMesh(L, 5, seed);
        for (let v = 0; v < 5; v++) {
          const X: Vec3 = [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!];
          const J = deformJacobian(L, X)!;
          const scale = Math.max(1, ...Array.from(J, Math.abs));
          expect(J).toBeCloseToArray(jacobianByDifferences(L, X), 1e-5 * scale);
        }
        const outside = at(L, 1.5, 0.5, 0.5);
        expect(deformJacobian(L, outside)).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
      }),
      { numRuns: 100 },
    );
  });

  it('is I for the rest lattice and null for coplanar axes', () => {
    fc.assert(
      fc.property(restLatticeArb, unit, unit, unit, (L, r, s, t) => {
        expect(deformJacobian(L, at(L, r, s, t))).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-9);
      }),
    );
    expect(deformJacobian(createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], 2, 2, 2), [0.1, 0.1, 0])).toBeNull();
  });
});

describe('deformNormals and deformPositionsAndNormals', () => {
  it("equal barr's deformNormal(J, n) = J̃ n on the Jacobian, normalised (Float32)", () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 30, seed); // inside and outside the box
        const rnd = prng(seed ^ 0x5bd1e995);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const out = new Float32Array(src.length);
        expect(deformNormals(L, src, normals, out)).toBe(true);
        for (let v = 0; v < 30; v++) {
          const ref = unitVec(deformNormal(deformJacobian(L, vertex(src, v))!, vertex(normals, v)));
          expect(vertex(out, v)).toBeCloseToArray(ref, 2e-6);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('are perpendicular to the deformed tangents (finite differences of deformPoint along t ⟂ n), not J n', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src, normals } = innerMesh(L, 10, seed);
        const out = new Float32Array(src.length);
        deformNormals(L, src, normals, out);
        let naiveOff = 0;
        for (let v = 0; v < 10; v++) {
          const X = vertex(src, v), n = vertex(normals, v), N = vertex(out, v);
          const t1 = unitVec(cross(n, Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
          const t2 = unitVec(cross(n, t1));
          const Jfd = jacobianByDifferences(L, X);
          for (const tangent of [t1, t2]) {
            const image = unitVec(transformVec3(Jfd, tangent));
            expect(Math.abs(dot(image, N))).toBeLessThanOrEqual(2e-5);
            naiveOff = Math.max(naiveOff, Math.abs(dot(image, unitVec(transformVec3(Jfd, n)))));
          }
          expect(length(N)).toBeCloseTo(1, 6);
        }
        expect(naiveOff).toBeGreaterThan(1e-3); // J n is off the tangent plane's normal: the wrong way
      }),
      { numRuns: 100 },
    );
  });

  it('work in place (out === src normals) with the same result, and leave the sources alone otherwise', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.integer(), (L, seed) => {
        const { src, normals } = innerMesh(L, 20, seed);
        const srcCopy = Float32Array.from(src), normalsCopy = Float32Array.from(normals);
        const outN = new Float32Array(src.length), outP = new Float32Array(src.length);
        deformNormals(L, src, normals, outN);
        expect(normals).toBeCloseToArray(normalsCopy, 0);
        expect(src).toBeCloseToArray(srcCopy, 0);
        // the combined pass: the same normals, and the positions of deformPositions (to a Float32 ulp)
        const outN2 = new Float32Array(src.length);
        expect(deformPositionsAndNormals(L, src, normals, outP, outN2)).toBe(true);
        expect(outN2).toBeCloseToArray(outN, 0);
        const ref = new Float32Array(src.length);
        deformPositions(L, src, ref);
        for (let q = 0; q < ref.length; q++) expect(Math.abs(outP[q]! - ref[q]!)).toBeLessThanOrEqual(2 ** -22 * Math.max(Math.abs(ref[q]!), 1e-3));
        // aliased
        const inPlace = Float32Array.from(normals);
        deformNormals(L, src, inPlace, inPlace);
        expect(inPlace).toBeCloseToArray(outN, 0);
        const P = Float32Array.from(src), N = Float32Array.from(normals);
        deformPositionsAndNormals(L, P, N, P, N);
        expect(P).toBeCloseToArray(outP, 0);
        expect(N).toBeCloseToArray(outN, 0);
      }),
      { numRuns: 100 },
    );
  });

  it('the rest lattice, the outside and coplanar axes keep the normals (normalised); a fold gives (0, 0, 0)', () => {
    fc.assert(
      fc.property(restLatticeArb, fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 20, seed);
        const rnd = prng(seed);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const out = new Float32Array(src.length);
        expect(deformNormals(L, src, normals, out)).toBe(true);
        for (let v = 0; v < 20; v++) expect(vertex(out, v)).toBeCloseToArray(unitVec(vertex(normals, v)), 1e-6);
      }),
      { numRuns: 50 },
    );
    const flat = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], 1, 1, 1);
    const out = new Float32Array(3);
    expect(deformNormals(flat, new Float32Array([0.5, 0.5, 0]), new Float32Array([0, 0, 2]), out)).toBe(false);
    expect(out).toBeCloseToArray([0, 0, 1], 0);
    // squash the box onto the plane z = 0: J = diag(1, 1, 0), J̃ = diag(0, 0, 1), so N ∥ z when
    // n_z ≠ 0 and N = 0 (written as 0, 0, 0) for n ⟂ z, whose tangent plane collapses to a line
    const box = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 1, 1, 1);
    const squashed = { ...box, points: box.points.map((x, q) => (q % 3 === 2 ? 0 : x)) };
    const n2 = new Float32Array(6);
    deformNormals(squashed, new Float32Array([0.3, 0.4, 0.5, 0.6, 0.2, 0.1]), new Float32Array([1, 0, 0, 0.3, 0.4, 0.5]), n2);
    expect(n2).toBeCloseToArray([0, 0, 0, 0, 0, 1], 1e-7);
  });

  it('throw for mis-sized arrays (programming errors)', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 1, 1, 1);
    expect(() => deformNormals(L, new Float32Array(4), new Float32Array(4), new Float32Array(4))).toThrow(RangeError);
    expect(() => deformNormals(L, new Float32Array(6), new Float32Array(3), new Float32Array(6))).toThrow(RangeError);
    expect(() => deformNormals(L, new Float32Array(6), new Float32Array(6), new Float32Array(3))).toThrow(RangeError);
    expect(() => deformPositionsAndNormals(L, new Float32Array(6), new Float32Array(6), new Float32Array(3), new Float32Array(6))).toThrow(RangeError);
  });
});

describe('controlPointNormalBasis and applyControlPointDeltaNormals (the normals of a drag)', () => {
  it('equal deformNormals on the lattice with P_ijk moved by Δ, inside and outside the box', () => {
    fc.assert(
      fc.property(deformedLatticeArb(), fc.nat(), fc.nat(), fc.nat(), fc.integer(), vec(0.3), (L, i0, j0, k0, seed, delta) => {
        const i = i0 % (L.l + 1), j = j0 % (L.m + 1), k = k0 % (L.n + 1);
        const { src } = meshIn(L, 30, seed);
        const rnd = prng(seed);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const basis = new Float32Array(30 * 6);
        expect(controlPointNormalBasis(L, src, normals, i, j, k, basis)).toBe(true);
        const p = controlPoint(L, i, j, k);
        const moved = setControlPoint(L, i, j, k, [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
        const full = new Float32Array(src.length), fast = new Float32Array(src.length);
        deformNormals(moved, src, normals, full);
        applyControlPointDeltaNormals(basis, delta, fast);
        for (let v = 0; v < 30; v++) {
          const J = deformJacobian(moved, vertex(src, v))!;
          const N = deformNormal(J, vertex(normals, v));
          const scale = Math.hypot(...Array.from(J)) ** 2 * Math.hypot(...vertex(normals, v));
          if (Math.hypot(...N) < 1e-3 * scale) continue; // a near-fold: the direction is ill-conditioned
          expect(vertex(fast, v)).toBeCloseToArray(vertex(full, v), 1e-4);
        }
        // Δ = 0: the normals at drag start
        const start = new Float32Array(src.length), ref = new Float32Array(src.length);
        applyControlPointDeltaNormals(basis, [0, 0, 0], start);
        deformNormals(L, src, normals, ref);
        expect(start).toBeCloseToArray(ref, 1e-4);
      }),
      { numRuns: 150 },
    );
  });

  it('throw for mis-sized arrays and indices outside the lattice', () => {
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 1, 1, 1);
    const src = new Float32Array(6), normals = new Float32Array(6);
    expect(() => controlPointNormalBasis(L, src, normals, 2, 0, 0, new Float32Array(12))).toThrow(RangeError);
    expect(() => controlPointNormalBasis(L, src, normals, 0, 0, 0, new Float32Array(11))).toThrow(RangeError);
    expect(() => applyControlPointDeltaNormals(new Float32Array(5), [0, 0, 0], new Float32Array(3))).toThrow(RangeError);
    expect(() => applyControlPointDeltaNormals(new Float32Array(12), [0, 0, 0], new Float32Array(3))).toThrow(RangeError);
  });
});
