/**
 * The FFD mesh kernels of src/math/kernels/ (ffd-deform, ffd-normals, ffd-drag, vertex-tables)
 * against the slide's forms of src/math/ffd.ts: deformPoint per vertex, deformJacobian's partials,
 * bernstein's weights; with and without a caller's workspace, through sequences of drags.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  applyControlPointDeltaNormals, bernstein, controlPoint, controlPointNormalBasis, controlPointWeights, createFfdWorkspace, createLattice,
  deformJacobian, deformNormals, deformPoint, deformPositions, localCoords, deformPositionsAndNormals, setControlPoint, type FfdWorkspace, type Lattice,
} from '../../../../src/math/ffd';
import { affineGrid, coplanarAxes, fillDual, isRestLattice, isRestState } from '../../../../src/math/kernels/ffd-frame';
import { MAX_UPDATES } from '../../../../src/math/kernels/vertex-tables';
import { cross, dot, length } from '../../../../src/math/vec3';
import type { Vec3 } from '../../../../src/math/types';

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
const real = (min: number, max: number) => fc.integer({ min: Math.round(min * 1e9), max: Math.round(max * 1e9) }).map((k) => k / 1e9);
const vec = (a: number): fc.Arbitrary<Vec3> => fc.tuple(real(-a, a), real(-a, a), real(-a, a));
const frameArb = fc
  .tuple(vec(2), vec(2), vec(2), vec(2))
  .filter(([, R, S, T]) => Math.abs(dot(R, cross(S, T))) >= 0.05 * length(R) * length(S) * length(T) && length(R) > 0.1 && length(S) > 0.1 && length(T) > 0.1);
const latticeArb = (degree = fc.integer({ min: 1, max: 4 })): fc.Arbitrary<Lattice> =>
  fc.tuple(frameArb, degree, degree, degree, fc.integer(), real(0.05, 0.4)).map(([[o, R, S, T], l, m, n, seed, amount]) => {
    const L = createLattice(o, R, S, T, l, m, n), rnd = prng(seed);
    return { ...L, points: L.points.map((x) => x + amount * (2 * rnd() - 1)) };
  });

/** A mesh at lattice parameters in [−0.3, 1.3]³ (inside and outside), with random unit normals. */
function meshIn(L: Lattice, count: number, seed: number): { src: Float32Array; normals: Float32Array } {
  const rnd = prng(seed);
  const src = new Float32Array(count * 3), normals = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    const r = rnd() * 1.6 - 0.3, s = rnd() * 1.6 - 0.3, t = rnd() * 1.6 - 0.3;
    for (let c = 0; c < 3; c++) src[3 * v + c] = L.origin[c]! + r * L.R[c]! + s * L.S[c]! + t * L.T[c]!;
    const n = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5], len = Math.hypot(...n) || 1;
    normals.set(n.map((x) => x / len), 3 * v);
  }
  return { src, normals };
}
const vertex = (a: Float32Array, v: number): Vec3 => [a[3 * v]!, a[3 * v + 1]!, a[3 * v + 2]!];
const scaleOf = (L: Lattice) => Math.max(1, ...Array.from(L.points, Math.abs), ...L.R.map(Math.abs), ...L.S.map(Math.abs), ...L.T.map(Math.abs));

/** The slide's partials ∂X/∂r, ∂X/∂s, ∂X/∂t at X from deformJacobian: J = M·D, so M = J·[R S T]; null outside. */
function slidePartials(L: Lattice, X: Vec3): number[] | null {
  const J = deformJacobian(L, X)!;
  const M: number[] = [];
  for (const E of [L.R, L.S, L.T]) for (let a = 0; a < 3; a++) M.push(J[a]! * E[0] + J[3 + a]! * E[1] + J[6 + a]! * E[2]);
  return M;
}
/** The moved node (i, j, k) of a drag, and the lattice after it. */
function drag(L: Lattice, rnd: () => number): Lattice {
  const i = Math.floor(rnd() * (L.l + 1)), j = Math.floor(rnd() * (L.m + 1)), k = Math.floor(rnd() * (L.n + 1));
  const P = controlPoint(L, i, j, k);
  return setControlPoint(L, i, j, k, [P[0] + 0.3 * (rnd() - 0.5), P[1] + 0.3 * (rnd() - 0.5), P[2] + 0.3 * (rnd() - 0.5)]);
}
/** The workspace's kept partials equal the slide's at every inside vertex, to 1e-12 of the lattice's size. */
function expectPartialsOfSlide(L: Lattice, src: Float32Array, ws: FfdWorkspace): void {
  const t = ws.tables!;
  expect(t.points).toEqual(L.points);
  const tol = 1e-12 * scaleOf(L);
  for (let v = 0; v < src.length / 3; v++) {
    if (t.inside[v] === 0) {
      expect(deformPoint(L, vertex(src, v))).toEqual(vertex(src, v).map((x) => x)); // outside: the identity
      continue;
    }
    const ref = slidePartials(L, vertex(src, v))!;
    for (let q = 0; q < 9; q++) expect(Math.abs(t.partials![9 * v + q]! - ref[q]!)).toBeLessThanOrEqual(tol);
  }
}

describe('kernels/ffd-deform: deformPositions', () => {
  it('equals deformPoint per vertex (Float32), with and without a workspace, and in place (out = src) the same numbers', () => {
    const ws = createFfdWorkspace();
    fc.assert(
      fc.property(latticeArb(), fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 30, seed);
        const copy = Float32Array.from(src), a = new Float32Array(src.length), b = new Float32Array(src.length);
        expect(deformPositions(L, src, a)).toBe(true);
        expect(deformPositions(L, src, b, ws)).toBe(true);
        expect(b).toEqual(a);
        expect(src).toEqual(copy); // not aliased: src unchanged
        for (let v = 0; v < 30; v++) {
          const ref = deformPoint(L, vertex(src, v))!;
          for (let c = 0; c < 3; c++) expect(Math.abs(a[3 * v + c]! - ref[c]!)).toBeLessThanOrEqual(4e-7 * scaleOf(L));
        }
        expect(deformPositions(L, src, src, ws)).toBe(true); // aliased
        expect(src).toEqual(a);
      }),
      { numRuns: 60 },
    );
  });

  it('its array-free short-cut tests decide as fillDual, affineGrid and isRestState (rest, near rest, affine, moved, coplanar)', () => {
    fc.assert(
      fc.property(latticeArb(), fc.constantFrom(0, 1e-14, 1e-10, 0.1), fc.boolean(), fc.boolean(), (L0, amount, affine, flat) => {
        const rest = createLattice(L0.origin, L0.R, L0.S, flat ? [L0.R[0] + L0.S[0], L0.R[1] + L0.S[1], L0.R[2] + L0.S[2]] : L0.T, L0.l, L0.m, L0.n);
        const rnd = prng(Math.round(amount * 1e15) + 3);
        // an affine map of the rest grid (still affine, not the rest state) or a jitter of every point
        const L = affine ? { ...rest, points: rest.points.map((x, q) => x * (1 + amount) + (q % 3) * amount) } : { ...rest, points: rest.points.map((x) => x + amount * (2 * rnd() - 1)) };
        const dual = new Float64Array(9), aff = new Float64Array(12);
        expect(coplanarAxes(L)).toBe(!fillDual(L, dual));
        expect(isRestLattice(L)).toBe(affineGrid(L, aff) && isRestState(L, aff));
      }),
    );
  });

  it('degenerate: coplanar axes copy the mesh and return false; an empty mesh is fine; a wrong-size net throws', () => {
    const flat = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], 2, 2, 2);
    const src = Float32Array.of(0.1, 0.2, 0.3, 0.5, 0.5, 0.5), out = new Float32Array(6);
    expect(deformPositions(flat, src, out, createFfdWorkspace())).toBe(false);
    expect(out).toEqual(src);
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3);
    expect(deformPositions(L, new Float32Array(0), new Float32Array(0))).toBe(true);
    expect(() => deformPositions({ ...L, points: new Float64Array(5) }, src, out)).toThrow(RangeError);
  });
});

describe('kernels/ffd-normals: a workspace changes no number', () => {
  it('deformNormals and deformPositionsAndNormals give the same arrays with a workspace (with drag tables or not) as without', () => {
    fc.assert(
      fc.property(latticeArb(), fc.integer(), (L, seed) => {
        const { src, normals } = meshIn(L, 25, seed);
        const ws = createFfdWorkspace();
        const n0 = new Float32Array(src.length), p0 = new Float32Array(src.length), n1 = new Float32Array(src.length), p1 = new Float32Array(src.length);
        deformPositionsAndNormals(L, src, normals, p0, n0);
        deformPositionsAndNormals(L, src, normals, p1, n1, ws); // no tables yet: nothing kept
        expect([p1, n1]).toEqual([p0, n0]);
        controlPointWeights(L, src, 0, 0, 0, new Float32Array(25), ws); // makes the tables
        const L2 = drag(drag(L, prng(seed)), prng(seed + 1));
        deformPositionsAndNormals(L2, src, normals, p0, n0);
        deformPositionsAndNormals(L2, src, normals, p1, n1, ws); // keeps the partials of L2
        expect([p1, n1]).toEqual([p0, n0]);
        expectPartialsOfSlide(L2, src, ws);
        deformNormals(L, src, normals, n0);
        deformNormals(L, src, normals, n1, ws);
        expect(n1).toEqual(n0);
        expectPartialsOfSlide(L, src, ws);
      }),
      { numRuns: 40 },
    );
  });
});

describe('kernels/ffd-drag: the drag start equals the slide\'s form, with and without a workspace', () => {
  it('controlPointWeights is B_l,i(r)·B_m,j(s)·B_n,k(t) (Float32 of the slide\'s product), 0 outside, both ways', () => {
    fc.assert(
      fc.property(latticeArb(), fc.integer(), fc.nat(), (L, seed, pick) => {
        const { src } = meshIn(L, 30, seed);
        const i = pick % (L.l + 1), j = (pick >> 3) % (L.m + 1), k = (pick >> 6) % (L.n + 1);
        const a = new Float32Array(30), b = new Float32Array(30), ws = createFfdWorkspace();
        controlPointWeights(L, src, i, j, k, a);
        controlPointWeights(L, src, i, j, k, b, ws);
        for (let v = 0; v < 30; v++) {
          const rst = localCoords(L, vertex(src, v))!; // the slide's (r, s, t), inside within 1e-9 (then clamped)
          const inside = rst.every((u) => u >= -1e-9 && u <= 1 + 1e-9);
          expect(ws.tables!.inside[v]).toBe(inside ? 1 : 0);
          if (!inside) {
            expect([a[v], b[v]]).toEqual([0, 0]);
            continue;
          }
          const [r, s, t] = rst.map((u) => Math.min(1, Math.max(0, u))) as [number, number, number];
          const ref = bernstein(L.l, i, r) * bernstein(L.m, j, s) * bernstein(L.n, k, t);
          expect(Math.abs(a[v]! - ref)).toBeLessThanOrEqual(1.2e-7 * ref + 1e-300);
          expect(Math.abs(b[v]! - ref)).toBeLessThanOrEqual(1.2e-7 * ref + 1e-300);
        }
      }),
      { numRuns: 60 },
    );
  });

  it('through a sequence of drags, the kept partials stay the slide\'s to 1e-12 (updated by the moved node, afresh after a preset)', () => {
    fc.assert(
      fc.property(latticeArb(), fc.integer(), fc.array(fc.boolean(), { minLength: 1, maxLength: 8 }), (L0, seed, presets) => {
        const { src, normals } = meshIn(L0, 20, seed);
        const ws = createFfdWorkspace(), basis = new Float32Array(20 * 6), w = new Float32Array(20), rnd = prng(seed);
        let L = L0;
        for (const preset of presets) {
          L = preset ? { ...L, points: L.points.map((x) => x + 0.1 * (rnd() - 0.5)) } : drag(L, rnd);
          expect(controlPointWeights(L, src, 1, 0, 1, w, ws)).toBe(true);
          expect(controlPointNormalBasis(L, src, normals, 1, 0, 1, basis, ws)).toBe(true);
          expectPartialsOfSlide(L, src, ws);
        }
      }),
      { numRuns: 40 },
    );
  });

  it(`stays the slide's after more than MAX_UPDATES (${MAX_UPDATES}) drags in a row (then made afresh)`, () => {
    let L = createLattice([0.1, -0.2, 0.3], [1.2, 0.1, 0], [0, 0.9, 0.2], [0.1, 0, 1.1], 3, 3, 3);
    const { src, normals } = meshIn(L, 40, 7);
    const ws = createFfdWorkspace(), basis = new Float32Array(40 * 6), rnd = prng(11);
    for (let d = 0; d < MAX_UPDATES + 6; d++) {
      L = drag(L, rnd);
      controlPointNormalBasis(L, src, normals, 2, 1, 3, basis, ws);
      expect(ws.tables!.updates).toBeLessThanOrEqual(MAX_UPDATES);
    }
    expectPartialsOfSlide(L, src, ws);
  });

  it('the basis with a workspace equals the one without (Float32) and its drag frames equal deformNormals of the moved lattice', () => {
    fc.assert(
      fc.property(latticeArb(), fc.integer(), vec(0.3), (L0, seed, delta) => {
        const { src, normals } = meshIn(L0, 25, seed);
        const ws = createFfdWorkspace(), rnd = prng(seed);
        const a = new Float32Array(25 * 6), b = new Float32Array(25 * 6);
        let L = L0;
        for (let d = 0; d < 3; d++) {
          L = drag(L, rnd);
          controlPointNormalBasis(L, src, normals, 0, 1, 0, a);
          controlPointNormalBasis(L, src, normals, 0, 1, 0, b, ws);
          for (let v = 0; v < 25; v++) {
            const big = Math.max(...Array.from(a.subarray(6 * v, 6 * v + 6), Math.abs));
            for (let q = 0; q < 6; q++) expect(Math.abs(b[6 * v + q]! - a[6 * v + q]!)).toBeLessThanOrEqual(1e-6 * big);
          }
        }
        const P = controlPoint(L, 0, 1, 0);
        const moved = setControlPoint(L, 0, 1, 0, [P[0] + delta[0], P[1] + delta[1], P[2] + delta[2]]);
        const byFrame = new Float32Array(src.length), full = new Float32Array(src.length);
        applyControlPointDeltaNormals(b, delta, byFrame);
        deformNormals(moved, src, normals, full);
        for (let v = 0; v < 25; v++) {
          const x = vertex(byFrame, v), y = vertex(full, v);
          if (length(y) === 0 || length(x) === 0) continue; // a fold: no normal either way
          expect(dot(x, y)).toBeGreaterThan(1 - 1e-4);
        }
      }),
      { numRuns: 40 },
    );
  });

  it('rebuilds its tables for another mesh, a mesh changed in place, another frame or other degrees (never stale numbers)', () => {
    const ws = createFfdWorkspace();
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3);
    const cases: [Lattice, number][] = [[L, 1], [L, 2], [createLattice([0, 0, 0], [1.5, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3), 2], [createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 2, 3, 4), 2]];
    const { src, normals } = meshIn(L, 30, 3);
    for (const [lattice, seed] of cases) {
      const mesh = seed === 1 ? src : meshIn(lattice, 30, seed).src;
      const moved = drag(lattice, prng(seed));
      const a = new Float32Array(30 * 6), b = new Float32Array(30 * 6), wa = new Float32Array(30), wb = new Float32Array(30);
      controlPointWeights(moved, mesh, 1, 1, 1, wa);
      controlPointWeights(moved, mesh, 1, 1, 1, wb, ws);
      controlPointNormalBasis(moved, mesh, normals, 1, 1, 1, a);
      controlPointNormalBasis(moved, mesh, normals, 1, 1, 1, b, ws);
      expect(wb).toBeCloseToArray(wa, { rel: 1e-6 });
      expect(b).toBeCloseToArray(a, { rel: 1e-5 });
      expectPartialsOfSlide(moved, mesh, ws);
    }
    // the same array changed in place
    src[0]! += 0.25;
    const a = new Float32Array(30), b = new Float32Array(30);
    controlPointWeights(L, src, 1, 1, 1, a);
    controlPointWeights(L, src, 1, 1, 1, b, ws);
    expect(b).toBeCloseToArray(a, { rel: 1e-6 });
    ws.release();
    expect(ws.tables).toBeNull();
  });

  it('degenerate: coplanar axes give zero weights, a basis that keeps the normals, and false, with a workspace too', () => {
    const flat = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], 2, 2, 2);
    const src = Float32Array.of(0.1, 0.2, 0.3, 5, 5, 5), normals = Float32Array.of(0, 0, 2, 1, 0, 0);
    const w = new Float32Array(2).fill(9), basis = new Float32Array(12).fill(9), ws = createFfdWorkspace();
    expect(controlPointWeights(flat, src, 1, 1, 1, w, ws)).toBe(false);
    expect(Array.from(w)).toEqual([0, 0]);
    expect(controlPointNormalBasis(flat, src, normals, 1, 1, 1, basis, ws)).toBe(false);
    expect(Array.from(basis)).toEqual([0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0]);
    // every vertex outside the box: weights 0, identity bases
    const L = createLattice([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], 3, 3, 3);
    const far = Float32Array.of(2, 2, 2, -1, 0.5, 0.5);
    expect(controlPointWeights(L, far, 1, 1, 1, w, ws)).toBe(true);
    expect(Array.from(w)).toEqual([0, 0]);
    expect(controlPointNormalBasis(L, far, normals, 1, 1, 1, basis, ws)).toBe(true);
    expect(Array.from(basis)).toEqual([0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0]);
    expect(() => controlPointNormalBasis(L, far, normals, 4, 0, 0, basis, ws)).toThrow(RangeError);
  });
});
