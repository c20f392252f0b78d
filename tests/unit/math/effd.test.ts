import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Cylindrical } from 'three';
import {
  createCylindricalLattice,
  cylindricalControlPoint,
  cylindricalLocalCoords,
  cylindricalWeights,
  deformJacobianCylindrical,
  deformNormalsCylindrical,
  deformPointCylindrical,
  deformPositionsAndNormalsCylindrical,
  deformPositionsCylindrical,
  deformJacobianCylindricalMoves,
  deformPointCylindricalMoves,
  deformPositionsAndNormalsCylindricalMoves,
  deformPositionsCylindricalMoves,
  displacementLattice,
  handleNormalBasisMoves,
  handleCount,
  handleNormalBasis,
  handleWeights,
  handleNodes,
  handleOf,
  handlePosition,
  moveHandle,
  type AxisMerge,
  type CylindricalLattice,
  withHandles,
} from '../../../src/math/effd';
import { applyControlPointDelta, applyControlPointDeltaNormals, weightedVolume } from '../../../src/math/ffd';
import type { Vec3 } from '../../../src/math/types';
import { deformNormal } from '../../../src/math/barr';
import { transformVec3 } from '../../../src/math/mat3';
import { jacobianFD } from '../../support/finite-differences';

// ---------------------------------------------------------------------------------------------
// Independent references, written plainly.

function factorial(n: number): number {
  let f = 1;
  for (let q = 2; q <= n; q++) f *= q;
  return f;
}
/** The slide's B_{n,i}(u) = n!/(i!(n−i)!) uⁱ(1−u)ⁿ⁻ⁱ. */
const B = (n: number, i: number, u: number) => (factorial(n) / (factorial(i) * factorial(n - i))) * u ** i * (1 - u) ** (n - i);

/**
 * Cylindrical parameters by three.js Cylindrical, whose axis is y (y-up) and whose θ = atan2(x, z):
 * feeding it (dy, dz, dx) makes its θ our angle atan2(dy, dx) about the z-up axis.
 */
function threeParams(L: CylindricalLattice, X: Vec3): Vec3 {
  const c = L.baseCenter;
  const cyl = new Cylindrical().setFromCartesianCoords(X[1] - c[1], X[2] - c[2], X[0] - c[0]);
  const theta = cyl.theta < 0 ? cyl.theta + 2 * Math.PI : cyl.theta;
  return [theta / (2 * Math.PI), cyl.radius / L.radius, cyl.y / L.height];
}

/** The slide's triple sum over the lattice's nodes, term by term. */
function tripleSum(L: CylindricalLattice, r: number, s: number, t: number): Vec3 {
  const X = [0, 0, 0];
  for (let i = 0; i <= L.l; i++)
    for (let j = 0; j <= L.m; j++)
      for (let k = 0; k <= L.n; k++) {
        const w = B(L.l, i, r) * B(L.m, j, s) * B(L.n, k, t);
        const P = cylindricalControlPoint(L, i, j, k);
        for (let c = 0; c < 3; c++) X[c]! += w * P[c]!;
      }
  return X as unknown as Vec3;
}

/** The point at cylindrical parameters (r, s, t). */
function at(L: CylindricalLattice, r: number, s: number, t: number): Vec3 {
  const a = 2 * Math.PI * r, c = L.baseCenter;
  return [c[0] + s * L.radius * Math.cos(a), c[1] + s * L.radius * Math.sin(a), c[2] + t * L.height];
}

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

const dist = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const f32 = (v: ArrayLike<number>) => Array.from(new Float32Array(Array.from(v)));

// ---------------------------------------------------------------------------------------------
// Arbitraries.

const real = (min: number, max: number) =>
  fc.integer({ min: Math.round(min * 1e9), max: Math.round(max * 1e9) }).map((k) => k / 1e9);
const vec = (a: number): fc.Arbitrary<Vec3> => fc.tuple(real(-a, a), real(-a, a), real(-a, a));
const mergeArb: fc.Arbitrary<AxisMerge> = fc.constantFrom('whole-axis', 'caps');

const restArb = (merge: fc.Arbitrary<AxisMerge> = mergeArb): fc.Arbitrary<CylindricalLattice> =>
  fc
    .tuple(vec(2), real(0.3, 2), real(0.3, 2), fc.integer({ min: 3, max: 8 }), fc.integer({ min: 1, max: 4 }), fc.integer({ min: 1, max: 4 }), merge)
    .map(([c, radius, height, l, m, n, am]) => createCylindricalLattice(c, radius, height, l, m, n, am));

/** Every handle moved by up to `amount` per coordinate (reproducible from a seed). */
function jitter(L: CylindricalLattice, seed: number, amount: number): CylindricalLattice {
  const rnd = prng(seed);
  return withHandles(L, L.handles.map((x) => x + amount * (2 * rnd() - 1)));
}
const deformedArb = (merge: fc.Arbitrary<AxisMerge> = mergeArb): fc.Arbitrary<CylindricalLattice> =>
  fc.tuple(restArb(merge), fc.integer(), real(0.05, 0.4)).map(([L, seed, amount]) => jitter(L, seed, amount));

const unit = real(0, 1);
const angleParam = real(0, 0.999999);

/** Vertices at cylindrical parameters r ∈ [0, 1), s ∈ [0, 1.3], t ∈ [−0.3, 1.3]: inside and outside. */
function meshIn(L: CylindricalLattice, count: number, seed: number): Float32Array {
  const rnd = prng(seed);
  const src = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) src.set(at(L, rnd(), rnd() * 1.3, rnd() * 1.6 - 0.3), 3 * v);
  return src;
}

// ---------------------------------------------------------------------------------------------

describe('createCylindricalLattice: nodes, handles and merges', () => {
  it('places the rest P_ijk at angle 2πi/l, distance (j/m)·radius, height (k/n)·height', () => {
    fc.assert(
      fc.property(restArb(), (L) => {
        const got: number[] = [], expected: number[] = [];
        for (let i = 0; i <= L.l; i++)
          for (let j = 0; j <= L.m; j++)
            for (let k = 0; k <= L.n; k++) {
              got.push(...cylindricalControlPoint(L, i, j, k));
              expected.push(...at(L, i / L.l, j / L.m, k / L.n));
            }
        expect(got).toBeCloseToArray(expected, 1e-14);
      }),
      { numRuns: 100 },
    );
  });

  it('merges the seam P_ljk = P_0jk and the axis as chosen; counts the handles', () => {
    fc.assert(
      fc.property(restArb(), (L) => {
        const { l, m, n } = L;
        const seam: number[][] = [], axis: number[][] = [];
        for (let j = 0; j <= m; j++) for (let k = 0; k <= n; k++) seam.push([handleOf(L, l, j, k), handleOf(L, 0, j, k)]);
        // the slide's two merges on the axis: s = 0 and t = 0, s = 0 and t = 1
        for (let i = 0; i <= l; i++) axis.push([handleOf(L, i, 0, 0), handleOf(L, i, 0, n)]);
        expect(seam.map(([a]) => a)).toEqual(seam.map(([, b]) => b));
        expect(axis).toEqual(axis.map(() => [handleOf(L, 0, 0, 0), handleOf(L, 0, 0, n)]));
        const levelSizes = [];
        for (let k = 1; k < n; k++) levelSizes.push(new Set(Array.from({ length: l }, (_, i) => handleOf(L, i, 0, k))).size);
        expect(levelSizes).toEqual(levelSizes.map(() => (L.axisMerge === 'whole-axis' ? 1 : l)));
        // counted by hand: 1 + l·m handles per level (whole axis); with caps only, l on the inner axis levels
        const expected = L.axisMerge === 'whole-axis' ? (n + 1) * (1 + l * m) : (n + 1) * l * m + 2 + (n - 1) * l;
        expect(handleCount(L)).toBe(expected);
        // nodes off the seam and off the merged axis each have a handle of their own
        const free = new Set<number>();
        for (let i = 0; i < l; i++) for (let j = 1; j <= m; j++) for (let k = 0; k <= n; k++) free.add(handleOf(L, i, j, k));
        expect(free.size).toBe(l * m * (n + 1));
      }),
      { numRuns: 100 },
    );
  });

  it('handleNodes partitions the nodes, agrees with handleOf, and every node sits at its handle', () => {
    fc.assert(
      fc.property(deformedArb(), (L) => {
        const owners: number[] = [], ownersExpected: number[] = [];
        const at_: number[] = [], atExpected: number[] = [];
        const seen = new Set<string>();
        for (let h = 0; h < handleCount(L); h++) {
          const nodes = handleNodes(L, h);
          expect(nodes.length).toBeGreaterThan(0);
          const hp = handlePosition(L, h);
          for (const [i, j, k] of nodes) {
            owners.push(handleOf(L, i, j, k));
            ownersExpected.push(h);
            at_.push(...cylindricalControlPoint(L, i, j, k));
            atExpected.push(...hp);
            seen.add(`${i},${j},${k}`);
          }
        }
        expect(owners).toEqual(ownersExpected);
        expect(at_).toBeCloseToArray(atExpected, 0);
        expect(owners.length).toBe((L.l + 1) * (L.m + 1) * (L.n + 1)); // every node once …
        expect(seen.size).toBe(owners.length); // … and no node twice
      }),
      { numRuns: 100 },
    );
  });

  it('withHandles equals moving each handle in turn, and checks its length', () => {
    fc.assert(
      fc.property(restArb(), fc.integer(), (L, seed) => {
        const rnd = prng(seed);
        const target = L.handles.map((x) => x + rnd() - 0.5);
        let M = L;
        for (let h = 0; h < handleCount(L); h++) M = moveHandle(M, h, [target[3 * h]!, target[3 * h + 1]!, target[3 * h + 2]!]);
        const W = withHandles(L, target);
        expect(W.points).toBeCloseToArray(M.points, 0);
        target[0] = 99; // copied, not kept
        expect(W.handles[0]).not.toBe(99);
      }),
      { numRuns: 30 },
    );
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => withHandles(L, new Float64Array(3))).toThrow(RangeError);
  });

  it('a worked example: l = 4, m = 1, n = 1 has 2·(1 + 4) = 10 handles; the bottom centre binds 5 nodes', () => {
    const L = createCylindricalLattice([0, 0, 0], 1, 2, 4, 1, 1);
    expect(handleCount(L)).toBe(10);
    expect(handleNodes(L, handleOf(L, 0, 0, 0))).toEqual([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0]]);
    expect(handleNodes(L, handleOf(L, 0, 1, 1))).toEqual([[0, 1, 1], [4, 1, 1]]); // the seam
    expect(handlePosition(L, handleOf(L, 1, 1, 1))).toBeCloseToArray([0, 1, 2], 1e-15); // quarter turn, top rim
  });

  it('throws for degrees out of range and an unknown axisMerge (wrong arguments)', () => {
    expect(() => createCylindricalLattice([0, 0, 0], 1, 1, 2, 1, 1)).toThrow(RangeError);
    expect(() => createCylindricalLattice([0, 0, 0], 1, 1, 4, 0, 1)).toThrow(RangeError);
    expect(() => createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1.5)).toThrow(RangeError);
    expect(() => createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1, 'none' as AxisMerge)).toThrow(RangeError);
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => handleOf(L, 5, 0, 0)).toThrow(RangeError);
    expect(() => handlePosition(L, handleCount(L))).toThrow(RangeError);
    expect(() => moveHandle(L, -1, [0, 0, 0])).toThrow(RangeError);
    expect(() => handleNodes(L, 0.5)).toThrow(RangeError);
  });
});

describe('moveHandle', () => {
  it('moves every node merged into the handle, and nothing else; the input is unchanged', () => {
    fc.assert(
      fc.property(deformedArb(), fc.nat(), vec(3), (L, h0, p) => {
        const h = h0 % handleCount(L);
        const before = Float64Array.from(L.points);
        const M = moveHandle(L, h, p);
        expect(L.points).toBeCloseToArray(before, 0);
        expect(handleCount(M)).toBe(handleCount(L));
        const got: number[] = [], expected: number[] = [];
        for (let i = 0; i <= L.l; i++)
          for (let j = 0; j <= L.m; j++)
            for (let k = 0; k <= L.n; k++) {
              got.push(...cylindricalControlPoint(M, i, j, k));
              expected.push(...(handleOf(L, i, j, k) === h ? p : cylindricalControlPoint(L, i, j, k)));
            }
        expect(got).toBeCloseToArray(expected, 0);
      }),
      { numRuns: 100 },
    );
  });

  it('moving the merged bottom centre moves the whole bottom of the axis: all P_i00 follow', () => {
    const L = createCylindricalLattice([1, 2, 3], 1, 1, 5, 2, 2);
    const M = moveHandle(L, handleOf(L, 3, 0, 0), [1, 2, 2]);
    for (let i = 0; i <= 5; i++) expect(cylindricalControlPoint(M, i, 0, 0)).toBeCloseToArray([1, 2, 2], 0);
    // and the bottom of the axis (s = 0, t = 0) follows, from whatever angle it is approached
    for (const r of [0, 0.2, 0.7]) expect(deformPointCylindrical(M, at(M, r, 1e-12, 0))!).toBeCloseToArray([1, 2, 2], 1e-9);
  });
});

describe('cylindricalLocalCoords', () => {
  it('of the point at (r, s, t) is (r, s, t)', () => {
    fc.assert(
      fc.property(restArb(), angleParam, real(0.01, 2), real(-1, 2), (L, r, s, t) => {
        const rst = cylindricalLocalCoords(L, at(L, r, s, t))!;
        // r is periodic: compare on the circle
        const dr = Math.abs(rst[0] - r);
        expect(Math.min(dr, 1 - dr)).toBeLessThan(1e-12 / s);
        expect([rst[1], rst[2]]).toBeCloseToArray([s, t], 1e-12);
      }),
    );
  });

  it('equals three.js Cylindrical (axis swapped to z-up), r in [0, 1)', () => {
    fc.assert(
      fc.property(restArb(), vec(4), (L, X) => {
        const rst = cylindricalLocalCoords(L, X)!;
        expect(rst[0]).toBeGreaterThanOrEqual(0);
        expect(rst[0]).toBeLessThan(1);
        const ref = threeParams(L, X);
        const dr = Math.abs(rst[0] - ref[0]);
        expect(Math.min(dr, 1 - dr)).toBeLessThan(1e-13);
        expect([rst[1], rst[2]]).toBeCloseToArray([ref[1], ref[2]], 1e-13);
      }),
    );
  });

  it('gives r = 0 on the axis, and null for a degenerate cylinder', () => {
    const L = createCylindricalLattice([1, 1, 0], 2, 4, 4, 1, 1);
    expect(cylindricalLocalCoords(L, [1, 1, 2])!).toBeCloseToArray([0, 0, 0.5], 0);
    for (const [radius, height] of [[0, 1], [-1, 1], [1, 0], [Number.NaN, 1], [1, Number.POSITIVE_INFINITY]]) {
      const D = createCylindricalLattice([0, 0, 0], radius!, height!, 4, 1, 1);
      expect(cylindricalLocalCoords(D, [0.1, 0, 0.1])).toBeNull();
      expect(deformPointCylindrical(D, [0.1, 0, 0.1])).toBeNull();
      const src = new Float32Array([0.1, 0, 0.1]);
      const out = new Float32Array(3);
      expect(deformPositionsCylindrical(D, src, out)).toBe(false);
      expect(out).toBeCloseToArray(src, 0);
    }
  });
});

describe('deformPointCylindrical', () => {
  it("equals the slide's triple sum over the nodes (parameters from three.js)", () => {
    fc.assert(
      fc.property(deformedArb(), angleParam, unit, unit, (L, r, s, t) => {
        const X = at(L, r, s, t);
        const [rr, ss, tt] = threeParams(L, X);
        expect(deformPointCylindrical(L, X)!).toBeCloseToArray(tripleSum(L, rr, ss, tt), 1e-10);
      }),
      { numRuns: 200 },
    );
  });

  it('leaves points outside the cylinder where they are', () => {
    fc.assert(
      fc.property(deformedArb(), angleParam, real(0, 2), real(-1, 2), (L, r, s, t) => {
        fc.pre(s > 1 + 1e-6 || t < -1e-6 || t > 1 + 1e-6);
        const X = at(L, r, s, t);
        expect(deformPointCylindrical(L, X)!).toBeCloseToArray(X, 0);
      }),
    );
  });

  describe('at rest (what holds, since the rest lattice is not the identity)', () => {
    it('is not the identity: l = 4, a quarter turn on the rim goes to (28, 96)/256 of the radius', () => {
      // by hand: B_{4,i}(1/4) = (81, 108, 54, 12, 1)/256 on the square's nodes (1,0), (0,1), (−1,0), (0,−1), (1,0)
      const L = createCylindricalLattice([0, 0, 0], 2, 1, 4, 1, 1);
      expect(deformPointCylindrical(L, [0, 2, 0.5])!).toBeCloseToArray([(2 * 28) / 256, (2 * 96) / 256, 0.5], 1e-14);
    });

    it('keeps heights, maps the axis to itself and angle 0 to itself, and stays inside the cylinder', () => {
      fc.assert(
        fc.property(restArb(), angleParam, unit, unit, (L, r, s, t) => {
          const X = at(L, r, s, t);
          const Y = deformPointCylindrical(L, X)!;
          expect(Y[2]).toBeCloseTo(X[2], 12);
          expect(deformPointCylindrical(L, at(L, r, 0, t))!).toBeCloseToArray(at(L, 0, 0, t), 1e-12);
          expect(deformPointCylindrical(L, at(L, 0, s, t))!).toBeCloseToArray(at(L, 0, s, t), 1e-12);
          const c = L.baseCenter;
          expect(Math.hypot(Y[0] - c[0], Y[1] - c[1])).toBeLessThanOrEqual(s * L.radius * (1 + 1e-12) + 1e-12);
        }),
      );
    });

    it('is linear along each ray from the axis and respects the mirror y → −y', () => {
      fc.assert(
        fc.property(restArb(), angleParam, unit, unit, (L, r, s, t) => {
          const axis = at(L, 0, 0, t);
          const rim = deformPointCylindrical(L, at(L, r, 1, t))!;
          const inner = deformPointCylindrical(L, at(L, r, s, t))!;
          expect(inner).toBeCloseToArray([0, 1, 2].map((q) => axis[q]! + s * (rim[q]! - axis[q]!)), 1e-12);
          fc.pre(r > 0);
          const mirrored = deformPointCylindrical(L, at(L, 1 - r, s, t))!;
          const c = L.baseCenter;
          expect(mirrored).toBeCloseToArray([inner[0], 2 * c[1] - inner[1], inner[2]], 1e-12);
        }),
      );
    });
  });

  describe('after moving the handles', () => {
    it('is continuous across the seam: angles ±ε map close', () => {
      fc.assert(
        fc.property(deformedArb(), unit, unit, (L, s, t) => {
          const eps = 1e-7;
          const a = deformPointCylindrical(L, at(L, eps, s, t))!;
          const b = deformPointCylindrical(L, at(L, 1 - eps, s, t))!;
          expect(dist(a, b)).toBeLessThan(1e-4);
        }),
      );
    });

    it('with the whole axis merged, is continuous across the axis: near-axis points from any angle map close', () => {
      fc.assert(
        fc.property(deformedArb(fc.constant<AxisMerge>('whole-axis')), angleParam, angleParam, unit, (L, r1, r2, t) => {
          const a = deformPointCylindrical(L, at(L, r1, 1e-9, t))!;
          const b = deformPointCylindrical(L, at(L, r2, 1e-9, t))!;
          expect(dist(a, b)).toBeLessThan(1e-6);
          // and the axis lands on the merged axis handles' Bézier curve Σₖ B_{n,k}(t) A_k
          const A = [0, 0, 0];
          for (let k = 0; k <= L.n; k++) {
            const P = cylindricalControlPoint(L, 0, 0, k);
            for (let q = 0; q < 3; q++) A[q]! += B(L.n, k, t) * P[q]!;
          }
          expect(deformPointCylindrical(L, at(L, r1, 0, t))!).toBeCloseToArray(A, 1e-12);
        }),
      );
    });

    it('with only the caps merged, moving an inner axis node tears the axis (why whole-axis is the default)', () => {
      const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 2, 2, 'caps');
      const M = moveHandle(L, handleOf(L, 1, 0, 1), [0.5, 0.5, 0.5]);
      const near = (r: number, t: number) => deformPointCylindrical(M, at(M, r, 1e-9, t))!;
      expect(dist(near(0, 0.5), near(0.25, 0.5))).toBeGreaterThan(0.05); // torn at mid height
      expect(dist(near(0, 0), near(0.25, 0))).toBeLessThan(1e-6); // the merged bottom centre holds
      expect(dist(near(0, 1), near(0.25, 1))).toBeLessThan(1e-6); // and the top centre
    });

    it('moving every handle by Δ moves every inside point by Δ; a z-lift of all handles lifts the mesh', () => {
      fc.assert(
        fc.property(deformedArb(), vec(1), real(-1, 1), angleParam, unit, unit, (L, delta, dz, r, s, t) => {
          const shift = (M: CylindricalLattice, d: Vec3) => withHandles(M, M.handles.map((x, q) => x + d[q % 3]!));
          const X = at(L, r, s, t);
          const Y = deformPointCylindrical(L, X)!;
          expect(deformPointCylindrical(shift(L, delta), X)!).toBeCloseToArray([Y[0] + delta[0], Y[1] + delta[1], Y[2] + delta[2]], 1e-12);
          expect(deformPointCylindrical(shift(L, [0, 0, dz]), X)!).toBeCloseToArray([Y[0], Y[1], Y[2] + dz], 1e-12);
        }),
        { numRuns: 100 },
      );
    });
  });
});

describe('deformPositionsCylindrical', () => {
  it('equals deformPointCylindrical per vertex (Float32), inside and outside, and returns true', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const src = meshIn(L, 50, seed);
        const out = new Float32Array(src.length);
        expect(deformPositionsCylindrical(L, src, out)).toBe(true);
        const ref: number[] = [];
        for (let v = 0; v < 50; v++) ref.push(...deformPointCylindrical(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])!);
        expect(out).toBeCloseToArray(f32(ref), { abs: 1e-6, rel: 1e-6 });
      }),
      { numRuns: 150 },
    );
  });

  it('works in place (out = src) with the same result, leaves src alone otherwise, copies outside vertices exactly', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const src = meshIn(L, 50, seed);
        const copy = Float32Array.from(src);
        const out = new Float32Array(src.length).fill(Number.NaN);
        deformPositionsCylindrical(L, src, out);
        expect(src).toBeCloseToArray(copy, 0);
        expect(Array.from(out).every(Number.isFinite)).toBe(true);
        for (let v = 0; v < 50; v++) {
          const p = threeParams(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!]);
          if (p[1] > 1 + 1e-6 || p[2] < -1e-6 || p[2] > 1 + 1e-6) {
            expect(out.subarray(3 * v, 3 * v + 3)).toBeCloseToArray(src.subarray(3 * v, 3 * v + 3), 0);
          }
        }
        expect(deformPositionsCylindrical(L, src, src)).toBe(true);
        expect(src).toBeCloseToArray(out, 0);
      }),
      { numRuns: 100 },
    );
  });

  it("the folded kernel equals the slide's sum over every node to within one Float32 ulp (any n, both merges)", () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const src = meshIn(L, 40, seed);
        const out = new Float32Array(src.length);
        deformPositionsCylindrical(L, src, out);
        for (let v = 0; v < 40; v++) {
          const X: Vec3 = [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!];
          const p = cylindricalLocalCoords(L, X)!;
          const inside = p[1] <= 1 && p[2] >= 0 && p[2] <= 1;
          if (!inside) continue;
          const ref = tripleSum(L, p[0], p[1], p[2]);
          for (let c = 0; c < 3; c++) {
            // one ulp of a Float32 near ref (2⁻²³ relative), plus the cancellation of ~1e-15 absolute
            expect(Math.abs(out[3 * v + c]! - ref[c]!)).toBeLessThanOrEqual(2 ** -23 * Math.abs(ref[c]!) + 1e-14);
          }
        }
      }),
      { numRuns: 150 },
    );
  });

  it('a hand-built net whose seam and axis do not coincide still gets the plain sum over all nodes', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const rnd = prng(seed);
        const points = L.points.map((x) => x + 0.05 * (2 * rnd() - 1)); // every node on its own
        const M: CylindricalLattice = { ...L, points };
        const src = meshIn(M, 40, seed);
        const out = new Float32Array(src.length);
        deformPositionsCylindrical(M, src, out);
        const ref: number[] = [];
        for (let v = 0; v < 40; v++) ref.push(...deformPointCylindrical(M, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!])!);
        expect(out).toBeCloseToArray(f32(ref), { abs: 1e-6, rel: 1e-6 });
      }),
      { numRuns: 100 },
    );
  });

  it('throws for mis-sized arrays (programming errors)', () => {
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => deformPositionsCylindrical(L, new Float32Array(5), new Float32Array(5))).toThrow(RangeError);
    expect(() => deformPositionsCylindrical(L, new Float32Array(6), new Float32Array(3))).toThrow(RangeError);
  });
});

describe('handleWeights (the drag fast path, with ffd applyControlPointDelta)', () => {
  it('base + w·Δ equals a full deformPositionsCylindrical after moving the handle by Δ', () => {
    fc.assert(
      fc.property(deformedArb(), fc.nat(), fc.integer(), vec(0.5), (L, h0, seed, delta) => {
        const h = h0 % handleCount(L);
        const src = meshIn(L, 50, seed);
        const base = new Float32Array(src.length);
        deformPositionsCylindrical(L, src, base);
        const w = new Float32Array(50);
        expect(handleWeights(L, src, h, w)).toBe(true);
        const p = handlePosition(L, h);
        const full = new Float32Array(src.length);
        deformPositionsCylindrical(moveHandle(L, h, [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]), src, full);
        const fast = new Float32Array(src.length);
        applyControlPointDelta(base, w, delta, fast);
        expect(fast).toBeCloseToArray(full, { abs: 2e-6, rel: 2e-6 });
      }),
      { numRuns: 150 },
    );
  });

  it('is the sum of the Bernstein products over the merged nodes; all handles sum to 1 inside', () => {
    const L = jitter(createCylindricalLattice([0, 0, 0], 1, 1, 5, 2, 2), 3, 0.1);
    const src = meshIn(L, 30, 5);
    const total = new Float64Array(30);
    const w = new Float32Array(30);
    for (let h = 0; h < handleCount(L); h++) {
      handleWeights(L, src, h, w);
      for (let v = 0; v < 30; v++) {
        const [r, s, t] = threeParams(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!]);
        const inside = s <= 1 && t >= 0 && t <= 1;
        let ref = 0;
        if (inside) for (const [i, j, k] of handleNodes(L, h)) ref += B(L.l, i, r) * B(L.m, j, s) * B(L.n, k, t);
        expect(w[v]!).toBeCloseTo(ref, 6);
        total[v]! += w[v]!;
      }
    }
    const expected = Array.from({ length: 30 }, (_, v) => {
      const [, s, t] = threeParams(L, [src[3 * v]!, src[3 * v + 1]!, src[3 * v + 2]!]);
      return s <= 1 && t >= 0 && t <= 1 ? 1 : 0;
    });
    expect(expected).toContain(0);
    expect(expected).toContain(1);
    expect(total).toBeCloseToArray(expected, 1e-6);
  });

  it('degenerate cylinder: false and zero weights; unknown handle or short output throws', () => {
    const D = createCylindricalLattice([0, 0, 0], 0, 1, 4, 1, 1);
    const w = new Float32Array(1).fill(5);
    expect(handleWeights(D, new Float32Array([0, 0, 0.5]), 0, w)).toBe(false);
    expect(w).toBeCloseToArray([0], 0);
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => handleWeights(L, new Float32Array(3), handleCount(L), w)).toThrow(RangeError);
    expect(() => handleWeights(L, new Float32Array(6), 0, w)).toThrow(RangeError);
  });
});

// ---------------------------------------------------------------------------------------------
// Normals from the Jacobian.

function jacobianByDifferences(L: CylindricalLattice, X: Vec3, h = 1e-6): Float64Array {
  const J = new Float64Array(9);
  for (let b = 0; b < 3; b++) {
    const plus = [...X] as [number, number, number], minus = [...X] as [number, number, number];
    plus[b] += h;
    minus[b] -= h;
    const p = deformPointCylindrical(L, plus)!, q = deformPointCylindrical(L, minus)!;
    for (let a = 0; a < 3; a++) J[b * 3 + a] = (p[a]! - q[a]!) / (2 * h);
  }
  return J;
}
const unitVec = (v: ArrayLike<number>): Vec3 => {
  const n = Math.hypot(v[0]!, v[1]!, v[2]!);
  return [v[0]! / n, v[1]! / n, v[2]! / n];
};
const vertex = (a: Float32Array, v: number): Vec3 => [a[3 * v]!, a[3 * v + 1]!, a[3 * v + 2]!];
const crossV = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dotV = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** Vertices strictly inside (r away from the seam, s in [0.1, 0.95], t in [0.05, 0.95]) with random normals. */
function innerMesh(L: CylindricalLattice, count: number, seed: number): { src: Float32Array; normals: Float32Array } {
  const rnd = prng(seed);
  const src = new Float32Array(count * 3), normals = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    src.set(at(L, 0.02 + 0.96 * rnd(), 0.1 + 0.85 * rnd(), 0.05 + 0.9 * rnd()), 3 * v);
    normals.set([2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1], 3 * v);
  }
  return { src, normals };
}

describe('deformJacobianCylindrical', () => {
  it('equals the finite differences of deformPointCylindrical inside, I outside, null on the axis', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const { src } = innerMesh(L, 5, seed);
        for (let v = 0; v < 5; v++) {
          const X = vertex(src, v);
          const J = deformJacobianCylindrical(L, X)!;
          const scale = Math.max(1, ...Array.from(J, Math.abs));
          expect(J).toBeCloseToArray(jacobianByDifferences(L, X), 2e-5 * scale);
        }
        expect(deformJacobianCylindrical(L, at(L, 0.3, 1.5, 0.5))).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
        expect(deformJacobianCylindrical(L, at(L, 0, 0, 0.5))).toBeNull();
      }),
      { numRuns: 100 },
    );
  });
});

describe('deformNormalsCylindrical and deformPositionsAndNormalsCylindrical', () => {
  it("equal barr's deformNormal(J, n) = J̃ n on the Jacobian, normalised (Float32), inside and outside", () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const src = meshIn(L, 30, seed);
        const rnd = prng(seed ^ 0x5bd1e995);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const out = new Float32Array(src.length);
        expect(deformNormalsCylindrical(L, src, normals, out)).toBe(true);
        for (let v = 0; v < 30; v++) {
          const J = deformJacobianCylindrical(L, vertex(src, v));
          if (J === null) continue; // on the axis
          const N = deformNormal(J, vertex(normals, v));
          // skip near-folds, where the direction of a tiny N is ill-conditioned
          const scale = Math.hypot(...Array.from(J)) ** 2 * Math.hypot(...vertex(normals, v));
          if (Math.hypot(...N) < 1e-3 * scale) continue;
          expect(vertex(out, v)).toBeCloseToArray(unitVec(N), 1e-5);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('are perpendicular to the deformed tangents (finite differences), at rest too (the rest lattice is not the identity)', () => {
    fc.assert(
      fc.property(fc.oneof(restArb(), deformedArb()), fc.integer(), (L, seed) => {
        const { src, normals } = innerMesh(L, 10, seed);
        const out = new Float32Array(src.length);
        deformNormalsCylindrical(L, src, normals, out);
        for (let v = 0; v < 10; v++) {
          const X = vertex(src, v), n = vertex(normals, v), N = vertex(out, v);
          const t1 = unitVec(crossV(n, Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
          const t2 = unitVec(crossV(n, t1));
          const Jfd = jacobianByDifferences(L, X);
          const images = [t1, t2].map((tangent) => transformVec3(Jfd, tangent));
          fc.pre(Math.hypot(...crossV(images[0]!, images[1]!)) > 1e-3); // not a fold
          for (const image of images) expect(Math.abs(dotV(unitVec(image), N))).toBeLessThanOrEqual(5e-5);
        }
      }),
      { numRuns: 100 },
    );
  });

  it('work in place, share the positions of deformPositionsCylindrical (to a Float32 ulp), leave the sources alone', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const src = meshIn(L, 30, seed);
        const rnd = prng(seed);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const srcCopy = Float32Array.from(src), normalsCopy = Float32Array.from(normals);
        const outN = new Float32Array(src.length), outP = new Float32Array(src.length), outN2 = new Float32Array(src.length);
        deformNormalsCylindrical(L, src, normals, outN);
        expect(deformPositionsAndNormalsCylindrical(L, src, normals, outP, outN2)).toBe(true);
        expect(src).toBeCloseToArray(srcCopy, 0);
        expect(normals).toBeCloseToArray(normalsCopy, 0);
        expect(outN2).toBeCloseToArray(outN, 0);
        const ref = new Float32Array(src.length);
        deformPositionsCylindrical(L, src, ref);
        for (let q = 0; q < ref.length; q++) expect(Math.abs(outP[q]! - ref[q]!)).toBeLessThanOrEqual(2 ** -22 * Math.max(Math.abs(ref[q]!), 1e-3));
        const inPlace = Float32Array.from(normals);
        deformNormalsCylindrical(L, src, inPlace, inPlace);
        expect(inPlace).toBeCloseToArray(outN, 0);
        const P = Float32Array.from(src), N = Float32Array.from(normals);
        deformPositionsAndNormalsCylindrical(L, P, N, P, N);
        expect(P).toBeCloseToArray(outP, 0);
        expect(N).toBeCloseToArray(outN, 0);
      }),
      { numRuns: 100 },
    );
  });

  it('a vertex on the axis (a cap centre) gets the normal just off the axis, at the angle π/l', () => {
    fc.assert(
      fc.property(deformedArb(fc.constant('whole-axis')), real(0.05, 0.95), (L, t) => {
        const onAxis = at(L, 0, 0, t);
        const near = at(L, 0.5 / L.l, 1e-4, t);
        const src = new Float32Array([...onAxis, ...near]);
        const normals = new Float32Array([0, 0, 1, 0, 0, 1]);
        const out = new Float32Array(6);
        deformNormalsCylindrical(L, src, normals, out);
        expect(Array.from(out).every(Number.isFinite)).toBe(true);
        fc.pre(Math.hypot(out[3]!, out[4]!, out[5]!) > 0.5);
        expect(out.subarray(0, 3)).toBeCloseToArray(out.subarray(3, 6), 1e-2);
      }),
      { numRuns: 100 },
    );
  });

  it('degenerate cylinder: false and the normals normalised; mis-sized arrays throw', () => {
    const D = createCylindricalLattice([0, 0, 0], 0, 1, 4, 1, 1);
    const out = new Float32Array(3);
    expect(deformNormalsCylindrical(D, new Float32Array([0, 0, 0.5]), new Float32Array([0, 3, 4]), out)).toBe(false);
    expect(out).toBeCloseToArray([0, 0.6, 0.8], 1e-7);
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => deformNormalsCylindrical(L, new Float32Array(6), new Float32Array(3), new Float32Array(6))).toThrow(RangeError);
    expect(() => deformPositionsAndNormalsCylindrical(L, new Float32Array(6), new Float32Array(6), new Float32Array(3), new Float32Array(6))).toThrow(RangeError);
  });
});

describe('handleNormalBasis (the normals of a drag, with ffd applyControlPointDeltaNormals)', () => {
  it('equals deformNormalsCylindrical after moving the handle by Δ (merged handles included)', () => {
    fc.assert(
      fc.property(deformedArb(), fc.nat(), fc.integer(), vec(0.3), (L, h0, seed, delta) => {
        const h = h0 % handleCount(L);
        const src = meshIn(L, 30, seed);
        const rnd = prng(seed);
        const normals = Float32Array.from({ length: src.length }, () => 2 * rnd() - 1);
        const basis = new Float32Array(30 * 6);
        expect(handleNormalBasis(L, src, normals, h, basis)).toBe(true);
        const p = handlePosition(L, h);
        const moved = moveHandle(L, h, [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
        const full = new Float32Array(src.length), fast = new Float32Array(src.length);
        deformNormalsCylindrical(moved, src, normals, full);
        applyControlPointDeltaNormals(basis, delta, fast);
        for (let v = 0; v < 30; v++) {
          const J = deformJacobianCylindrical(moved, vertex(src, v));
          if (J === null) continue;
          const N = deformNormal(J, vertex(normals, v));
          const scale = Math.hypot(...Array.from(J)) ** 2 * Math.hypot(...vertex(normals, v));
          if (Math.hypot(...N) < 1e-3 * scale) continue; // a near-fold
          expect(vertex(fast, v)).toBeCloseToArray(vertex(full, v), 1e-4);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('a degenerate cylinder keeps the normals; an unknown handle or a short output throws', () => {
    const D = createCylindricalLattice([0, 0, 0], 0, 1, 4, 1, 1);
    const basis = new Float32Array(6), out = new Float32Array(3);
    expect(handleNormalBasis(D, new Float32Array([0, 0, 0.5]), new Float32Array([0, 3, 4]), 0, basis)).toBe(false);
    applyControlPointDeltaNormals(basis, [1, 2, 3], out);
    expect(out).toBeCloseToArray([0, 0.6, 0.8], 1e-7);
    const L = createCylindricalLattice([0, 0, 0], 1, 1, 4, 1, 1);
    expect(() => handleNormalBasis(L, new Float32Array(3), new Float32Array(3), handleCount(L), basis)).toThrow(RangeError);
    expect(() => handleNormalBasis(L, new Float32Array(6), new Float32Array(6), 0, basis)).toThrow(RangeError);
  });
});

describe('the sum applied to the moves: X + Σ B ΔP (displacementLattice and the …Moves functions)', () => {
  it('displacementLattice holds P − P⁰ per handle; its twins share their move', () => {
    fc.assert(
      fc.property(deformedArb(), (L) => {
        const D = displacementLattice(L);
        const rest = createCylindricalLattice(L.baseCenter, L.radius, L.height, L.l, L.m, L.n, L.axisMerge);
        for (let h = 0; h < handleCount(L); h++) {
          const p = handlePosition(L, h), q = handlePosition(rest, h);
          expect(handlePosition(D, h)).toBeCloseToArray([p[0] - q[0], p[1] - q[1], p[2] - q[2]], 1e-12);
        }
      }),
      { numRuns: 50 },
    );
  });

  it('is the identity on an unmoved lattice (where the slide sum on P⁰ is not), X outside', () => {
    fc.assert(
      fc.property(restArb(), unit, unit, unit, (L, r, s, t) => {
        const D = displacementLattice(L);
        const X = at(L, r, s, t);
        expect(deformPointCylindricalMoves(D, X)).toBeCloseToArray(X, 1e-12);
        const far = at(L, r, 1.5, t);
        expect(deformPointCylindricalMoves(D, far)).toEqual(far);
      }),
      { numRuns: 100 },
    );
  });

  it('cylindricalWeights: the Bernstein weights at X’s (r, s, t), outside and degenerate said; the moves’ sum rebuilt from them', () => {
    fc.assert(
      fc.property(deformedArb(), angleParam, unit, unit, (L, r, s, t) => {
        const X = at(L, r, s, t);
        const w = cylindricalWeights(L, X);
        if (w === null || w === 'outside') throw new Error('X inside a sound cylinder');
        const rst = threeParams(L, X);
        expect(w[0]).toBeCloseToArray(Array.from({ length: L.l + 1 }, (_, i) => B(L.l, i, rst[0])), 1e-12);
        expect(w[1]).toBeCloseToArray(Array.from({ length: L.m + 1 }, (_, j) => B(L.m, j, rst[1])), 1e-12);
        expect(w[2]).toBeCloseToArray(Array.from({ length: L.n + 1 }, (_, k) => B(L.n, k, rst[2])), 1e-12);
        const D = displacementLattice(L);
        const d = weightedVolume(D.points, D.l, D.m, D.n, w[0], w[1], w[2]);
        expect([X[0] + d[0], X[1] + d[1], X[2] + d[2]]).toEqual(deformPointCylindricalMoves(D, X));
        expect(cylindricalWeights(L, at(L, r, 1.5, t))).toBe('outside');
        expect(cylindricalWeights(L, at(L, r, s, 1.5))).toBe('outside');
      }),
      { numRuns: 100 },
    );
    const flat = createCylindricalLattice([0, 0, 0], 0, 1, 4, 1, 1);
    expect(cylindricalWeights(flat, [0.1, 0, 0.5])).toBeNull();
  });

  it('equals X + (the triple sum on P) − (the triple sum on P⁰), term by term', () => {
    fc.assert(
      fc.property(deformedArb(), angleParam, unit, unit, (L, r, s, t) => {
        const rest = createCylindricalLattice(L.baseCenter, L.radius, L.height, L.l, L.m, L.n, L.axisMerge);
        const X = at(L, r, s, t);
        const rst = threeParams(L, X);
        const a = tripleSum(L, rst[0], rst[1], rst[2]), b = tripleSum(rest, rst[0], rst[1], rst[2]);
        expect(deformPointCylindricalMoves(displacementLattice(L), X)).toBeCloseToArray([X[0] + a[0] - b[0], X[1] + a[1] - b[1], X[2] + a[2] - b[2]], 1e-9);
      }),
      { numRuns: 150 },
    );
  });

  it('the mesh kernel equals the point function per vertex (Float32), in place too', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const D = displacementLattice(L);
        const src = meshIn(L, 40, seed);
        const out = new Float32Array(src.length);
        expect(deformPositionsCylindricalMoves(D, src, out)).toBe(true);
        const expected: number[] = [];
        for (let v = 0; v < 40; v++) expected.push(...deformPointCylindricalMoves(D, vertex(src, v))!);
        expect(out).toBeCloseToArray(f32(expected), 2e-6 * Math.max(1, ...expected.map(Math.abs)));
        const inPlace = Float32Array.from(src);
        deformPositionsCylindricalMoves(D, inPlace, inPlace);
        expect(inPlace).toBeCloseToArray(out, 0);
      }),
      { numRuns: 100 },
    );
  });

  it('its Jacobian is I + J_Δ: the finite differences of the point function', () => {
    fc.assert(
      fc.property(deformedArb(), fc.integer(), (L, seed) => {
        const D = displacementLattice(L);
        const { src } = innerMesh(L, 5, seed);
        for (let v = 0; v < 5; v++) {
          const X = vertex(src, v);
          const J = deformJacobianCylindricalMoves(D, X)!;
          const Jfd = jacobianFD((p) => deformPointCylindricalMoves(D, p)!, X);
          expect(J).toBeCloseToArray(Jfd, 2e-5 * Math.max(1, ...Array.from(J, Math.abs)));
        }
        expect(deformJacobianCylindricalMoves(D, at(L, 0.3, 1.5, 0.5))).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
      }),
      { numRuns: 100 },
    );
  });

  it('normals: J̃ n with J = I + J_Δ, normalised; at rest the normals are kept', () => {
    fc.assert(
      fc.property(fc.oneof(restArb(), deformedArb()), fc.integer(), (L, seed) => {
        const D = displacementLattice(L);
        const { src, normals } = innerMesh(L, 20, seed);
        const outP = new Float32Array(src.length), outN = new Float32Array(src.length);
        expect(deformPositionsAndNormalsCylindricalMoves(D, src, normals, outP, outN)).toBe(true);
        const ref = new Float32Array(src.length);
        deformPositionsCylindricalMoves(D, src, ref);
        expect(outP).toBeCloseToArray(ref, 4e-6 * Math.max(1, ...Array.from(ref, Math.abs)));
        for (let v = 0; v < 20; v++) {
          const J = deformJacobianCylindricalMoves(D, vertex(src, v))!;
          const N = deformNormal(J, vertex(normals, v));
          const scale = Math.hypot(...Array.from(J)) ** 2 * Math.hypot(...vertex(normals, v));
          if (Math.hypot(...N) < 1e-3 * scale) continue;
          expect(vertex(outN, v)).toBeCloseToArray(unitVec(N), 1e-5);
        }
      }),
      { numRuns: 100 },
    );
    const rest = displacementLattice(createCylindricalLattice([0, 0, 0], 1, 2, 8, 2, 3));
    const { src, normals } = innerMesh(rest, 20, 7);
    const outP = new Float32Array(src.length), outN = new Float32Array(src.length);
    deformPositionsAndNormalsCylindricalMoves(rest, src, normals, outP, outN);
    for (let v = 0; v < 20; v++) expect(vertex(outN, v)).toBeCloseToArray(unitVec(vertex(normals, v)), 1e-6);
  });

  it('handleNormalBasisMoves with applyControlPointDeltaNormals equals a full pass after the move', () => {
    fc.assert(
      fc.property(deformedArb(), fc.nat(), fc.integer(), vec(0.3), (L, h0, seed, delta) => {
        const D = displacementLattice(L);
        const h = h0 % handleCount(D);
        const { src, normals } = innerMesh(L, 20, seed);
        const basis = new Float32Array(20 * 6);
        expect(handleNormalBasisMoves(D, src, normals, h, basis)).toBe(true);
        const p = handlePosition(D, h);
        const moved = moveHandle(D, h, [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
        const fullP = new Float32Array(src.length), full = new Float32Array(src.length), fast = new Float32Array(src.length);
        deformPositionsAndNormalsCylindricalMoves(moved, src, normals, fullP, full);
        applyControlPointDeltaNormals(basis, delta, fast);
        for (let v = 0; v < 20; v++) {
          const J = deformJacobianCylindricalMoves(moved, vertex(src, v))!;
          const N = deformNormal(J, vertex(normals, v));
          const scale = Math.hypot(...Array.from(J)) ** 2 * Math.hypot(...vertex(normals, v));
          if (Math.hypot(...N) < 1e-3 * scale) continue;
          expect(vertex(fast, v)).toBeCloseToArray(vertex(full, v), 1e-4);
        }
      }),
      { numRuns: 100 },
    );
  });
});
