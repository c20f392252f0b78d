/**
 * The EFFD mesh kernels of src/math/kernels/ (effd-deform, effd-normals, effd-drag, vertex-tables)
 * against the slide's forms of src/math/effd.ts: deformPointCylindrical(Moves) per vertex, the
 * plain triple sum's partials over every node, the handle's weight as the sum of its nodes'
 * Bernstein products; with and without a caller's workspace, through sequences of handle drags.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  createCylindricalLattice, createEffdWorkspace, cylindricalLocalCoords, deformNormalsCylindrical, deformPointCylindrical,
  deformPointCylindricalMoves, deformPositionsAndNormalsCylindrical, deformPositionsAndNormalsCylindricalMoves, deformPositionsCylindrical,
  deformPositionsCylindricalMoves, displacementLattice, handleCount, handleNodes, handleNormalBasis, handleNormalBasisMoves, handlePosition,
  handleWeights, moveHandle, withHandles, type AxisMerge, type CylindricalLattice, type EffdWorkspace,
} from '../../../../src/math/effd';
import { applyControlPointDeltaNormals, bernstein } from '../../../../src/math/ffd';
import { dot, length } from '../../../../src/math/vec3';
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
const mergeArb: fc.Arbitrary<AxisMerge> = fc.constantFrom('whole-axis', 'caps');
const latticeArb: fc.Arbitrary<CylindricalLattice> = fc
  .tuple(vec(2), real(0.3, 2), fc.constantFrom(-1.5, 0.7, 2), fc.integer({ min: 3, max: 8 }), fc.integer({ min: 1, max: 3 }), fc.integer({ min: 1, max: 4 }), mergeArb, fc.integer(), real(0.05, 0.3))
  .map(([c, radius, height, l, m, n, am, seed, amount]) => {
    const rest = createCylindricalLattice(c, radius, height, l, m, n, am), rnd = prng(seed);
    return withHandles(rest, rest.handles.map((x) => x + amount * (2 * rnd() - 1)));
  });

/** Vertices at r ∈ [0, 1), s ∈ [0, 1.3], t ∈ [−0.3, 1.3] (inside and outside), one exactly on the axis; random unit normals. */
function meshIn(L: CylindricalLattice, count: number, seed: number): { src: Float32Array; normals: Float32Array } {
  const rnd = prng(seed), c = L.baseCenter;
  const src = new Float32Array(count * 3), normals = new Float32Array(count * 3);
  for (let v = 0; v < count; v++) {
    const a = 2 * Math.PI * rnd(), rho = v === 0 ? 0 : L.radius * rnd() * 1.3, t = v === 0 ? 0.5 : rnd() * 1.6 - 0.3;
    src.set([c[0] + rho * Math.cos(a), c[1] + rho * Math.sin(a), c[2] + t * L.height], 3 * v);
    const n = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5], len = Math.hypot(...n) || 1;
    normals.set(n.map((x) => x / len), 3 * v);
  }
  return { src, normals };
}
const vertex = (a: Float32Array, v: number): Vec3 => [a[3 * v]!, a[3 * v + 1]!, a[3 * v + 2]!];
const scaleOf = (L: CylindricalLattice) => Math.max(1, ...Array.from(L.points, Math.abs));
/** The slide's (r, s, t) clamped as the kernels clamp them, or null outside. */
function params(L: CylindricalLattice, X: Vec3): Vec3 | null {
  const [r, s, t] = cylindricalLocalCoords(L, X)!;
  if (!(s <= 1 + 1e-9 && t >= -1e-9 && t <= 1 + 1e-9)) return null;
  return [r, Math.min(1, s), Math.min(1, Math.max(0, t))];
}
const dB = (n: number, i: number, u: number) => n * (bernstein(n - 1, i - 1, u) - bernstein(n - 1, i, u));
/** The partials of the slide's sum over every node, term by term, in the kernels' order (∂/∂s, ∂/∂r, ∂/∂t). */
function slidePartials(L: CylindricalLattice, [r, s, t]: Vec3): number[] {
  const M = new Array<number>(9).fill(0);
  for (let i = 0; i <= L.l; i++)
    for (let j = 0; j <= L.m; j++)
      for (let k = 0; k <= L.n; k++) {
        const q = ((i * (L.m + 1) + j) * (L.n + 1) + k) * 3;
        const g = [bernstein(L.l, i, r) * dB(L.m, j, s) * bernstein(L.n, k, t), dB(L.l, i, r) * bernstein(L.m, j, s) * bernstein(L.n, k, t),
          bernstein(L.l, i, r) * bernstein(L.m, j, s) * dB(L.n, k, t)];
        for (let e = 0; e < 3; e++) for (let c = 0; c < 3; c++) M[3 * e + c]! += g[e]! * L.points[q + c]!;
      }
  return M;
}
/** The kept partials equal the slide's at every inside vertex off the axis, to 1e-12 of the net's size. */
function expectPartialsOfSlide(L: CylindricalLattice, src: Float32Array, ws: EffdWorkspace): void {
  const t = ws.tables!;
  expect(t.points).toEqual(L.points);
  for (let v = 0; v < src.length / 3; v++) {
    const p = params(L, vertex(src, v));
    expect(t.inside[v] === 0).toBe(p === null);
    if (t.inside[v] !== 1) continue;
    const ref = slidePartials(L, p!);
    for (let q = 0; q < 9; q++) expect(Math.abs(t.partials![9 * v + q]! - ref[q]!)).toBeLessThanOrEqual(1e-12 * scaleOf(L) * (L.l + 1));
  }
}
/** Handle h moved by a small random step. */
function dragHandle(L: CylindricalLattice, rnd: () => number): CylindricalLattice {
  const h = Math.floor(rnd() * handleCount(L)), P = handlePosition(L, h);
  return moveHandle(L, h, [P[0] + 0.2 * (rnd() - 0.5), P[1] + 0.2 * (rnd() - 0.5), P[2] + 0.2 * (rnd() - 0.5)]);
}

describe('kernels/effd-deform: the mesh positions', () => {
  it('equal deformPointCylindrical(Moves) per vertex (Float32), the same with a workspace, in place too', () => {
    const ws = createEffdWorkspace();
    fc.assert(
      fc.property(latticeArb, fc.integer(), (L, seed) => {
        const { src } = meshIn(L, 25, seed);
        const moves = displacementLattice(L);
        for (const [deform, point, lattice] of [[deformPositionsCylindrical, deformPointCylindrical, L], [deformPositionsCylindricalMoves, deformPointCylindricalMoves, moves]] as const) {
          const a = new Float32Array(src.length), b = new Float32Array(src.length), copy = Float32Array.from(src);
          deform(lattice, src, a);
          deform(lattice, src, b, ws);
          expect(b).toEqual(a);
          for (let v = 0; v < 25; v++) {
            const ref = point(lattice, vertex(src, v))!;
            for (let c = 0; c < 3; c++) expect(Math.abs(a[3 * v + c]! - ref[c]!)).toBeLessThanOrEqual(5e-7 * (scaleOf(L) + Math.abs(ref[c]!)));
          }
          deform(lattice, copy, copy, ws); // aliased
          expect(copy).toEqual(a);
        }
      }),
      { numRuns: 40 },
    );
  });

  it('degenerate: a zero radius or height copies the mesh and returns false', () => {
    const L = createCylindricalLattice([0, 0, 0], 0, 1, 4, 2, 3);
    const src = Float32Array.of(0.1, 0.2, 0.3), out = new Float32Array(3);
    expect(deformPositionsCylindrical(L, src, out, createEffdWorkspace())).toBe(false);
    expect(out).toEqual(src);
    expect(deformPositionsCylindricalMoves(createCylindricalLattice([0, 0, 0], 1, 0, 4, 2, 3), src, out)).toBe(false);
  });
});

describe('kernels/effd-normals and effd-drag: the same numbers with a workspace, the slide\'s partials kept', () => {
  it('a full normals pass gives the same arrays with a workspace and keeps the slide\'s partials once a drag start has made the tables', () => {
    fc.assert(
      fc.property(latticeArb, fc.integer(), (L, seed) => {
        const { src, normals } = meshIn(L, 25, seed);
        const ws = createEffdWorkspace(), moves = displacementLattice(L);
        const p0 = new Float32Array(src.length), n0 = new Float32Array(src.length), p1 = new Float32Array(src.length), n1 = new Float32Array(src.length);
        handleWeights(L, src, 0, new Float32Array(25), ws); // makes the tables
        deformPositionsAndNormalsCylindrical(L, src, normals, p0, n0);
        deformPositionsAndNormalsCylindrical(L, src, normals, p1, n1, ws);
        expect([p1, n1]).toEqual([p0, n0]);
        expectPartialsOfSlide(L, src, ws);
        deformPositionsAndNormalsCylindricalMoves(moves, src, normals, p0, n0);
        deformPositionsAndNormalsCylindricalMoves(moves, src, normals, p1, n1, ws);
        expect([p1, n1]).toEqual([p0, n0]);
        expectPartialsOfSlide(moves, src, ws);
        deformNormalsCylindrical(L, src, normals, n0);
        deformNormalsCylindrical(L, src, normals, n1, ws);
        expect(n1).toEqual(n0);
      }),
      { numRuns: 30 },
    );
  });

  it('handleWeights is Σ over the handle\'s nodes of B_l,i(r)B_m,j(s)B_n,k(t) (Float32), 0 outside, with and without a workspace', () => {
    fc.assert(
      fc.property(latticeArb, fc.integer(), fc.nat(), (L, seed, pick) => {
        const { src } = meshIn(L, 25, seed);
        const h = pick % handleCount(L), nodes = handleNodes(L, h);
        const a = new Float32Array(25), b = new Float32Array(25), ws = createEffdWorkspace();
        handleWeights(L, src, h, a);
        handleWeights(L, src, h, b, ws);
        for (let v = 0; v < 25; v++) {
          const p = params(L, vertex(src, v));
          const ref = p === null ? 0 : nodes.reduce((x, [i, j, k]) => x + bernstein(L.l, i, p[0]) * bernstein(L.m, j, p[1]) * bernstein(L.n, k, p[2]), 0);
          expect(Math.abs(a[v]! - ref)).toBeLessThanOrEqual(1.2e-7 * ref + 1e-15);
          expect(Math.abs(b[v]! - ref)).toBeLessThanOrEqual(1.2e-7 * ref + 1e-15);
        }
      }),
      { numRuns: 60 },
    );
  });

  it('through a sequence of handle drags the kept partials stay the slide\'s to 1e-12, and the basis equals the one without a workspace', () => {
    fc.assert(
      fc.property(latticeArb, fc.integer(), fc.boolean(), vec(0.2), (L0, seed, sumOfMoves, delta) => {
        const { src, normals } = meshIn(L0, 20, seed);
        const ws = createEffdWorkspace(), rnd = prng(seed);
        const a = new Float32Array(20 * 6), b = new Float32Array(20 * 6);
        const basis = sumOfMoves ? handleNormalBasisMoves : handleNormalBasis;
        let L = L0;
        const h = Math.floor(rnd() * handleCount(L));
        for (let d = 0; d < 4; d++) {
          L = dragHandle(L, rnd);
          const lattice = sumOfMoves ? displacementLattice(L) : L;
          expect(basis(lattice, src, normals, h, a)).toBe(true);
          expect(basis(lattice, src, normals, h, b, ws)).toBe(true);
          expectPartialsOfSlide(lattice, src, ws);
          for (let v = 0; v < 20; v++) {
            const big = Math.max(...Array.from(a.subarray(6 * v, 6 * v + 6), Math.abs));
            for (let q = 0; q < 6; q++) expect(Math.abs(b[6 * v + q]! - a[6 * v + q]!)).toBeLessThanOrEqual(2e-6 * big);
          }
        }
        // and the drag frame from the workspace's basis equals a full pass on the moved lattice
        const P = handlePosition(L, h);
        const moved = moveHandle(L, h, [P[0] + delta[0], P[1] + delta[1], P[2] + delta[2]]);
        const byFrame = new Float32Array(src.length), full = new Float32Array(src.length), pos = new Float32Array(src.length);
        applyControlPointDeltaNormals(b, delta, byFrame);
        if (sumOfMoves) deformPositionsAndNormalsCylindricalMoves(displacementLattice(moved), src, normals, pos, full);
        else deformNormalsCylindrical(moved, src, normals, full);
        for (let v = 0; v < 20; v++) {
          const x = vertex(byFrame, v), y = vertex(full, v);
          if (length(x) === 0 || length(y) === 0) continue; // a fold: no normal either way
          expect(dot(x, y)).toBeGreaterThan(1 - 1e-3);
        }
      }),
      { numRuns: 30 },
    );
  });

  it('degenerate: a zero radius gives zero weights and a basis that keeps the normals, false, with a workspace too', () => {
    const L = createCylindricalLattice([0, 0, 0], 0, 1, 4, 2, 3);
    const src = Float32Array.of(0, 0, 0.5, 1, 0, 0.5), normals = Float32Array.of(0, 0, 2, 1, 0, 0);
    const w = new Float32Array(2).fill(9), basis = new Float32Array(12).fill(9), ws = createEffdWorkspace();
    expect(handleWeights(L, src, 1, w, ws)).toBe(false);
    expect(Array.from(w)).toEqual([0, 0]);
    expect(handleNormalBasisMoves(L, src, normals, 1, basis, ws)).toBe(false);
    expect(Array.from(basis)).toEqual([0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0]);
    expect(() => handleWeights(L, src, handleCount(L), w, ws)).toThrow(RangeError);
  });
});
