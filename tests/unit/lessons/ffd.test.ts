// The FFD lesson's compute against independent references: the slide's r, s, t by its cross
// products (written here), X_def by a direct triple Bernstein sum with factorials (written here),
// the mesh normals against central finite differences of the deformation (the Jacobian) and the
// cofactor rule; property tests with fast-check; the URL's P round trip; derive (presets,
// degree changes, the selection kept within the degrees); the presets; the exercises (every
// maximum accepted); the counted phrases; the starting camera's framing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PerspectiveCamera, Vector3 } from 'three';
import lesson, { compute, derive, type FfdModel, type FfdParams } from '../../../lessons/ffd/lesson';
import {
  boxCorners, buildLattice, DEFAULT_FRAME, DEFAULT_PROBE, framingDistance, HOME_CAMERA, latticeEdges, latticeKey, matchingPreset, moveAt, pointIndex,
  pointIndices, presetMoves, PRESETS, restPoint, withMove, type Frame, type Move,
} from '../../../lessons/ffd/lattice';
import { degreeChange } from '../../../lessons/ffd/parts';
import { controlPoint, deformJacobian, deformPoint, deformPositionsAndNormals } from '../../../src/math/ffd';
import { cofactor3, transformVec3 } from '../../../src/math/mat3';
import { add, cross, dot, normalize, scale, sub } from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/types';
import { defaults, parseParams, serializeParams, withLatticeMove } from '../../../src/kit/params';
import { createStore } from '../../../src/kit/store';
import { readUrl, urlQuery } from '../../../src/kit/url-sync';
import { jacobianFD } from '../../support/finite-differences';

const DEFAULTS = defaults(lesson.params) as unknown as FfdParams;
const params = (patch: Partial<FfdParams>): FfdParams => ({ ...DEFAULTS, ...patch });

// ---- independent references, written out as the slides write them -----------------------------

const factorial = (n: number): number => (n <= 1 ? 1 : n * factorial(n - 1));
/** B_{n,i}(u) = n!/(i!(n−i)!) uⁱ (1−u)ⁿ⁻ⁱ, literally. */
const B = (n: number, i: number, u: number) => (factorial(n) / (factorial(i) * factorial(n - i))) * u ** i * (1 - u) ** (n - i);
/** The slide's r, s, t: r = (S∧T)·(X−X0) / R·(S∧T), and so on. */
function slideRst(f: Frame, X: Vec3): Vec3 {
  const d = sub(X, f.X0);
  return [dot(cross(f.S, f.T), d) / dot(f.R, cross(f.S, f.T)), dot(cross(f.R, f.T), d) / dot(f.S, cross(f.R, f.T)), dot(cross(f.R, f.S), d) / dot(f.T, cross(f.R, f.S))];
}
/** The slide's nested sum Σ_i B_l,i(r) [Σ_j B_m,j(s) (Σ_k B_n,k(t) P_ijk)], with P_ijk = rest + d. */
function slideXdef(f: Frame, moves: readonly Move[], X: Vec3): Vec3 {
  const [r, s, t] = slideRst(f, X);
  let out: Vec3 = [0, 0, 0];
  for (let i = 0; i <= f.l; i++) {
    let inner: Vec3 = [0, 0, 0];
    for (let j = 0; j <= f.m; j++) {
      let innermost: Vec3 = [0, 0, 0];
      for (let k = 0; k <= f.n; k++) innermost = add(innermost, scale(add(restPoint(f, i, j, k), moveAt(moves, i, j, k)), B(f.n, k, t)));
      inner = add(inner, scale(innermost, B(f.m, j, s)));
    }
    out = add(out, scale(inner, B(f.l, i, r)));
  }
  return out;
}

// ---- arbitraries on the controls' grids --------------------------------------------------------

const hundredths = (min: number, max: number) => fc.integer({ min: min * 100, max: max * 100 }).map((k) => k / 100);
const thousandths = (min: number, max: number) => fc.integer({ min: min * 1000, max: max * 1000 }).map((k) => k / 1000);
const vecArb = (min: number, max: number): fc.Arbitrary<Vec3> => fc.tuple(hundredths(min, max), hundredths(min, max), hundredths(min, max));
const degreeArb = fc.integer({ min: 1, max: 5 });
/** A box: the default edges sheared by small amounts (never coplanar). */
const frameArb: fc.Arbitrary<Frame> = fc.record({
  X0: vecArb(-2, 0), R: fc.tuple(hundredths(2, 4), hundredths(-0.5, 0.5), hundredths(-0.5, 0.5)),
  S: fc.tuple(hundredths(-0.5, 0.5), hundredths(2, 3), hundredths(-0.5, 0.5)), T: fc.tuple(hundredths(-0.8, 0.8), hundredths(-0.5, 0.5), hundredths(1.5, 2.5)),
  l: degreeArb, m: degreeArb, n: degreeArb,
}) as fc.Arbitrary<Frame>;
const moveArb = fc.record({
  i: fc.integer({ min: 0, max: 5 }), j: fc.integer({ min: 0, max: 5 }), k: fc.integer({ min: 0, max: 5 }),
  d: fc.tuple(thousandths(-0.4, 0.4), thousandths(-0.4, 0.4), thousandths(-0.4, 0.4)),
});
const movesArb = fc.array(moveArb, { maxLength: 8 }).map((ms) => ms.reduce<Move[]>((acc, mv) => withMove(acc, mv.i, mv.j, mv.k, mv.d), []));
/** A point inside the box (by its r, s, t). */
const insideArb = (f: Frame) => fc.tuple(fc.double({ min: 0.02, max: 0.98, noNaN: true }), fc.double({ min: 0.02, max: 0.98, noNaN: true }), fc.double({ min: 0.02, max: 0.98, noNaN: true }))
  .map(([r, s, t]) => add(add(add(f.X0, scale(f.R, r)), scale(f.S, s)), scale(f.T, t)));
const caseArb = frameArb.chain((f) => fc.record({ f: fc.constant(f), moves: movesArb, X: insideArb(f) }));
const withFrame = (f: Frame, moves: readonly Move[], probe: Vec3): FfdParams =>
  params({ X0: f.X0, R: f.R, S: f.S, T: f.T, l: f.l, m: f.m, n: f.n, P: moves, probe, preset: 'custom' });

describe('ffd lesson compute', () => {
  it('rst is the slide’s cross-product formula; X_def the slide’s nested Bernstein sum', () => {
    fc.assert(
      fc.property(caseArb, ({ f, moves, X }) => {
        const m = compute(withFrame(f, moves, X));
        expect(m.rst).toBeCloseToArray(slideRst(f, X), 1e-12);
        const applied = moves.filter((mv) => mv.i <= f.l && mv.j <= f.m && mv.k <= f.n);
        expect(m.Xdef).toBeCloseToArray(slideXdef(f, applied, X), 1e-12);
        expect(m.inside).toBe(true);
      }),
      { numRuns: 150 },
    );
  });

  it('the Bernstein weights are the literal B_n,i, sum to 1, and the selected point’s weight is their product', () => {
    fc.assert(
      fc.property(caseArb, fc.tuple(fc.integer({ min: 0, max: 5 }), fc.integer({ min: 0, max: 5 }), fc.integer({ min: 0, max: 5 })), ({ f, moves, X }, sel) => {
        const m = compute({ ...withFrame(f, moves, X), select: sel });
        const [r, s, t] = slideRst(f, X);
        const w = m.weights!;
        expect(w.r).toBeCloseToArray(Array.from({ length: f.l + 1 }, (_, i) => B(f.l, i, r)), 1e-12);
        expect(w.s).toBeCloseToArray(Array.from({ length: f.m + 1 }, (_, j) => B(f.m, j, s)), 1e-12);
        expect(w.t).toBeCloseToArray(Array.from({ length: f.n + 1 }, (_, k) => B(f.n, k, t)), 1e-12);
        for (const row of [w.r, w.s, w.t]) expect(row.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
        const [i, j, k] = m.selected;
        expect(m.selected).toEqual([Math.min(sel[0], f.l), Math.min(sel[1], f.m), Math.min(sel[2], f.n)]);
        expect(m.selectedWeight!).toBeCloseTo(B(f.l, i, r) * B(f.m, j, s) * B(f.n, k, t), 12);
        expect(m.selectedPoint).toBeCloseToArray(add(restPoint(f, i, j, k), moveAt(moves, i, j, k)), 1e-12);
        // the heaviest points: every largest product, found by brute force
        let best = -1;
        for (let a = 0; a <= f.l; a++) for (let b = 0; b <= f.m; b++) for (let c = 0; c <= f.n; c++) best = Math.max(best, B(f.l, a, r) * B(f.m, b, s) * B(f.n, c, t));
        const ties: number[][] = [];
        for (let a = 0; a <= f.l; a++) for (let b = 0; b <= f.m; b++) for (let c = 0; c <= f.n; c++) {
          if (B(f.l, a, r) * B(f.m, b, s) * B(f.n, c, t) >= best * (1 - 1e-9)) ties.push([a, b, c]);
        }
        expect(m.heaviest).toEqual(ties);
        // i = ⌊(l+1)r⌋ is one of them (r < 1 here)
        expect(m.heaviest).toContainEqual([Math.floor((f.l + 1) * r), Math.floor((f.m + 1) * s), Math.floor((f.n + 1) * t)]);
      }),
      { numRuns: 100 },
    );
  });

  it('the rest lattice deforms nothing; outside the box the probe stays and has no weights', () => {
    const rest = compute(params({ preset: 'rest', P: [] }));
    expect(rest.Xdef).toBeCloseToArray(rest.X, 1e-12);
    const out = compute(params({ probe: [3, 0, 1] }));
    expect(out.inside).toBe(false);
    expect(out.Xdef).toEqual([3, 0, 1]);
    expect([out.weights, out.selectedWeight, out.heaviest]).toEqual([null, null, null]);
    expect(lesson.status!(out, params({ probe: [3, 0, 1] }))).toEqual({ kind: 'info', slot: 'outside' });
  });

  it('coplanar edges: no r, s, t, no X_def, a degenerate status, never NaN', () => {
    const p = params({ T: [1.8, 1.2, 0] }); // T = R/2 + S/2: in the plane of R and S
    const m = compute(p);
    expect([m.coplanar, m.rst, m.Xdef, m.weights]).toEqual([true, null, null, null]);
    expect(lesson.status!(m, p)).toEqual({ kind: 'degenerate', slot: 'coplanar' });
    expect(JSON.stringify(m)).not.toMatch(/NaN|null,null,null\]/);
  });

  it('moves beyond the degrees are ignored (kept in P, listed), the others apply', () => {
    const P = [{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] as Vec3 }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] as Vec3 }];
    const p = params({ preset: 'custom', P, l: 2 });
    const m = compute(p);
    expect(m.moves).toEqual([P[0]]);
    expect(m.ignored).toEqual([P[1]]);
    expect(lesson.status!(m, p)).toEqual({ kind: 'info', slot: 'ignored-one' });
    expect(m.Xdef).toBeCloseToArray(slideXdef({ ...DEFAULT_FRAME, l: 2 }, [P[0]!], m.X), 1e-12);
    expect(lesson.live!(m, p, 'en').ignoredList).toBe('P303');
    const two = params({ preset: 'custom', P: [...P, { i: 2, j: 2, k: 2, d: [0, 0.1, 0] }], l: 1 });
    expect(lesson.status!(compute(two), two)).toEqual({ kind: 'info', slot: 'ignored-other' });
  });

  it('the model is small plain data (the mesh stays in the worker): under 16 KB with every point moved', () => {
    const all: Move[] = [];
    for (let i = 0; i <= 5; i++) for (let j = 0; j <= 5; j++) for (let k = 0; k <= 5; k++) all.push({ i, j, k, d: [-1.234, 2.345, -3.456] });
    const m = compute(params({ l: 5, m: 5, n: 5, P: all, preset: 'custom' }));
    expect(JSON.stringify(structuredClone(m)).length).toBeLessThan(16 * 1024);
  });
});

describe('the mesh normals: the FFD Jacobian by finite differences, and N = J̃ n', () => {
  it('deformJacobian (what the mesh kernel uses) is the central difference of X_def, on the lesson’s lattices', () => {
    fc.assert(
      fc.property(caseArb, ({ f, moves, X }) => {
        const lattice = buildLattice(f, moves);
        const fd = jacobianFD((x) => deformPoint(lattice, x)!, X, 1e-5);
        expect(deformJacobian(lattice, X)).toBeCloseToArray(fd, { abs: 1e-6, rel: 1e-6 });
      }),
      { numRuns: 60 },
    );
  });

  it('the scene’s normals are the cofactor matrix of the finite-difference Jacobian times n, normalised', () => {
    fc.assert(
      fc.property(caseArb, fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: 0.2, max: 1, noNaN: true })), ({ f, moves, X }, n0) => {
        const lattice = buildLattice(f, moves);
        const n = normalize(n0)!;
        const outP = new Float32Array(3), outN = new Float32Array(3);
        deformPositionsAndNormals(lattice, new Float32Array(X), new Float32Array(n), outP, outN);
        const J = jacobianFD((x) => deformPoint(lattice, x)!, X, 1e-5);
        const N = normalize(transformVec3(cofactor3(J), n))!;
        expect(Array.from(outN)).toBeCloseToArray(N, 1e-4);
        expect(Array.from(outP)).toBeCloseToArray(slideXdef(f, moves.filter((mv) => mv.i <= f.l && mv.j <= f.m && mv.k <= f.n), X), 1e-4);
      }),
      { numRuns: 60 },
    );
  });
});

describe('the URL: P and the rest round-trip', () => {
  it('P=i,j,k,dx,dy,dz;… restores the moves exactly, and any state serialises back to itself', () => {
    const back = parseParams(lesson.params, 'P=3,0,3,0,0,0.4;1,1,1,0.2,0,0&l=2');
    expect(back.values.P).toEqual([{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] }]);
    fc.assert(
      fc.property(movesArb, degreeArb, vecArb(-2, 2), (P, l, probe) => {
        const p = params({ P, l, probe, preset: 'custom' });
        const again = parseParams(lesson.params, serializeParams(lesson.params, p as never));
        expect(again.values).toEqual(p);
        expect(again.notices).toEqual([]);
      }),
      { numRuns: 100 },
    );
  });

  it('withMove keeps the order of the kit’s withLatticeMove (the scene and the page agree on the key)', () => {
    fc.assert(
      fc.property(movesArb, moveArb, (moves, mv) => {
        const ours = withMove(moves, mv.i, mv.j, mv.k, mv.d);
        expect(ours).toEqual(withLatticeMove(moves, mv.i, mv.j, mv.k, mv.d).map((x) => ({ i: x.i, j: x.j, k: x.k, d: [...x.d] })));
        expect(latticeKey(DEFAULT_FRAME, ours, 'teapot')).toBe(latticeKey(DEFAULT_FRAME, withLatticeMove(moves, mv.i, mv.j, mv.k, mv.d), 'teapot'));
      }),
    );
  });
});

describe('derive: presets and degrees', () => {
  const start = (query: string) => {
    const opened = readUrl(lesson.params, query, lesson.steps.length);
    const frames: (() => void)[] = [];
    const store = createStore<FfdParams, FfdModel>({
      specs: lesson.params, compute, params: opened.params as unknown as FfdParams, given: opened.given, step: null,
      steps: lesson.steps.length, lang: 'en', derive, schedule: (fn) => frames.push(fn),
    });
    return { store, tick: () => frames.splice(0).forEach((fn) => fn()) };
  };

  it('the default state is the bulge preset, its moves in P', () => {
    const { store } = start('');
    expect(store.get().params.preset).toBe('bulge');
    expect(store.get().params.P).toEqual(presetMoves('bulge', DEFAULT_FRAME));
  });

  it('choosing a preset writes its moves; moving a point makes it "your own points"; the moves of a preset select it', () => {
    const { store, tick } = start('');
    store.setParams({ preset: 'twist' });
    tick();
    expect(store.get().params.P).toEqual(presetMoves('twist', DEFAULT_FRAME));
    store.setParams({ P: withMove(store.get().params.P, 0, 0, 0, [0.1, 0, 0]) });
    tick();
    expect(store.get().params.preset).toBe('custom');
    store.setParams({ P: presetMoves('bend', DEFAULT_FRAME) });
    tick();
    expect(store.get().params.preset).toBe('bend');
    store.setParams({ P: [] });
    tick();
    expect(store.get().params.preset).toBe('rest');
  });

  it('"your own points" chosen with a preset\'s moves stays so, and the URL it writes opens on it again (the fuzz test found it did not)', () => {
    const { store } = start('preset=custom');
    expect(store.get().params.preset).toBe('custom');
    expect(store.get().params.P).toEqual(presetMoves('bulge', DEFAULT_FRAME));
    const written = urlQuery(lesson.params, { ...store.get(), present: false }, lesson.steps.length);
    expect(start(written).store.get().params.preset).toBe('custom');
    // points with another preset named: the points decide
    const twist = urlQuery(lesson.params, { ...store.get(), params: { ...store.get().params, preset: 'twist' }, present: false }, lesson.steps.length);
    expect(start(twist).store.get().params.preset).toBe('bulge');
  });

  it('a new degree recomputes a chosen preset, and keeps your own points (those beyond it ignored)', () => {
    const { store, tick } = start('');
    store.setParams({ n: 2 });
    tick();
    expect(store.get().params.P).toEqual(presetMoves('bulge', { ...DEFAULT_FRAME, n: 2 }));
    const own = [{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] as Vec3 }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] as Vec3 }];
    const b = start('?P=1,1,1,0.2,0,0;3,0,3,0,0,0.4');
    expect(b.store.get().params.preset).toBe('custom');
    b.store.setParams({ l: 2 });
    b.tick();
    const s = b.store.get();
    expect(s.params.P).toEqual(own);
    expect(s.model.ignored).toEqual([own[1]]);
    expect(degreeChange({ l: 3, m: 3, n: 3 }, s.params, s.model)!.map((x) => x.slot)).toEqual(['degree-ignored-one', 'degree-kept-one']);
    expect(degreeChange({ l: 2, m: 3, n: 3 }, s.params, s.model)).toBeNull();
  });

  it('the selection stays within the degrees: select=5,5,5 on a 3 × 3 × 3 lattice is 3,3,3, in the parameter (the control, the URL) too', () => {
    const { store, tick } = start('?select=5,5,5');
    expect(store.get().params.select).toEqual([3, 3, 3]);
    expect(store.get().model.selected).toEqual([3, 3, 3]);
    // a lower degree brings the selection in; a higher one leaves it
    store.setParams({ m: 1 });
    tick();
    expect(store.get().params.select).toEqual([3, 1, 3]);
    store.setParams({ m: 4 });
    tick();
    expect(store.get().params.select).toEqual([3, 1, 3]);
    // typed beyond the degrees: what is used
    store.setParams({ select: [0, 5, 2] });
    tick();
    expect(store.get().params.select).toEqual([0, 4, 2]);
    const b = start('?l=2&select=5,1,5');
    expect(b.store.get().params.select).toEqual([2, 1, 3]);
  });

  it('P in the URL wins over a preset given with it', () => {
    expect(start('?preset=twist&P=0,0,0,0,0,1').store.get().params).toMatchObject({ preset: 'custom', P: [{ i: 0, j: 0, k: 0, d: [0, 0, 1] }] });
    expect(start('?preset=twist').store.get().params.P).toEqual(presetMoves('twist', DEFAULT_FRAME));
  });
});

describe('presets', () => {
  it('each preset, on any box and degrees, is on the grid, moves only what it says, and is recognised', () => {
    fc.assert(
      fc.property(frameArb, (f) => {
        for (const name of PRESETS) {
          const moves = presetMoves(name, f);
          // (a bulge needs a middle layer: with n = 1 it moves nothing, and is the rest lattice)
          expect(matchingPreset(f, moves)).toBe(moves.length || name === 'rest' ? name : 'rest');
          if (name !== 'rest' && !(name === 'bulge' && f.n === 1)) expect(moves.length).toBeGreaterThan(0);
          for (const mv of moves) {
            expect(mv.d.every((x) => Math.abs(Math.round(x * 1000) - x * 1000) < 1e-6)).toBe(true);
            if (name === 'bulge' || name === 'twist') expect(Math.abs(dot(mv.d, normalize(f.T)!))).toBeLessThan(2e-3); // across the axis only
            if (name === 'bulge') expect(mv.k > 0 && mv.k < f.n).toBe(true);
            if (name === 'twist' || name === 'bend') expect(mv.k).toBeGreaterThan(0); // the bottom layer stays
          }
        }
        expect(presetMoves('rest', f)).toEqual([]);
      }),
      { numRuns: 60 },
    );
  });

  it('the twist turns the top layer by 60° about the box’s axis', () => {
    const f = DEFAULT_FRAME, centre: Vec3 = [0, 0, 0];
    for (const mv of presetMoves('twist', f).filter((x) => x.k === f.n)) {
      const rest = restPoint(f, mv.i, mv.j, mv.k), moved = add(rest, mv.d);
      const a = Math.atan2(rest[1] - centre[1], rest[0] - centre[0]), b = Math.atan2(moved[1] - centre[1], moved[0] - centre[0]);
      expect((((b - a) * 180) / Math.PI + 360) % 360).toBeCloseTo(60, 1);
    }
  });
});

describe('the lattice helpers', () => {
  it('pointIndex is the order of lattice.points; latticeEdges join neighbours only', () => {
    fc.assert(
      fc.property(frameArb, (f) => {
        const lattice = buildLattice(f, []);
        const count = (f.l + 1) * (f.m + 1) * (f.n + 1);
        for (let h = 0; h < count; h++) {
          const [i, j, k] = pointIndices(f, h);
          expect(pointIndex(f, i, j, k)).toBe(h);
          expect(controlPoint(lattice, i, j, k)).toBeCloseToArray(restPoint(f, i, j, k), 1e-12);
        }
        const edges = latticeEdges(f);
        expect(edges.length / 2).toBe(f.l * (f.m + 1) * (f.n + 1) + (f.l + 1) * f.m * (f.n + 1) + (f.l + 1) * (f.m + 1) * f.n);
        for (let e = 0; e < edges.length; e += 2) {
          const a = pointIndices(f, edges[e]!), b = pointIndices(f, edges[e + 1]!);
          expect(Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2])).toBe(1);
        }
      }),
      { numRuns: 30 },
    );
  });
});

describe('exercises: none is met by the defaults or by a preset; each is met where it should be', () => {
  const check = (id: string, p: FfdParams) => {
    const ex = lesson.exercises.find((e) => e.id === id)!;
    return ex.kind === 'state' && ex.check(p, compute(p));
  };
  const presetStates = PRESETS.map((name) => params({ preset: name, P: presetMoves(name, DEFAULT_FRAME) }));

  it('not met at the defaults nor with any preset', () => {
    expect(DEFAULTS.probe).toEqual(DEFAULT_PROBE);
    for (const id of ['centre', 'heaviest', 'lift']) {
      expect(check(id, DEFAULTS), `${id} at the defaults`).toBe(false);
      for (const p of presetStates) expect(check(id, p), `${id} with ${p.preset}`).toBe(false);
    }
  });

  it('centre: the probe at X0 + (R + S + T)/2, on a leaning box too', () => {
    expect(check('centre', params({ probe: [0, 0, 0.8] }))).toBe(true);
    expect(check('centre', params({ T: [0.8, 0, 1.8], probe: [0.4, 0, 0.8] }))).toBe(true);
    expect(check('centre', params({ T: [0.8, 0, 1.8], probe: [0, 0, 0.8] }))).toBe(false);
  });

  it('heaviest: selecting a point of largest weight; at the centre every one of the 8 that tie is right', () => {
    const m = compute(DEFAULTS);
    expect(m.heaviest).toEqual([[0, 0, 0]]);
    expect(check('heaviest', params({ select: [0, 0, 0] }))).toBe(true);
    expect(check('heaviest', params({ select: [1, 0, 0] }))).toBe(false);
    // the probe at the centre: r = s = t = 1/2, B_3,1 = B_3,2 = 0.375 on each axis
    const centre: Vec3 = [0, 0, 0.8];
    const c = compute(params({ probe: centre }));
    expect(c.rst).toBeCloseToArray([0.5, 0.5, 0.5], 1e-12);
    expect(c.heaviest).toHaveLength(8);
    for (const i of [1, 2]) for (const j of [1, 2]) for (const k of [1, 2]) {
      expect(c.heaviest).toContainEqual([i, j, k]);
      expect(check('heaviest', params({ probe: centre, select: [i, j, k] })), `P${i}${j}${k}`).toBe(true);
    }
    for (const sel of [[0, 1, 1], [1, 1, 3], [3, 2, 1]] as Vec3[]) expect(check('heaviest', params({ probe: centre, select: sel }))).toBe(false);
    expect(lesson.live!(c, params({ probe: centre }), 'en').heaviest).toBe('8 points tie for the heaviest: P111, P112, P121, P122, P211, P212, P221, P222');
    expect(lesson.live!(m, DEFAULTS, 'fr').heaviest).toBe('le point le plus lourd est P000');
  });

  it('the text’s figures: B_3,0(0.2) = 0.512 > B_3,1(0.2) = 0.384 although 1/3 is nearer to 0.2 than 0; i = ⌊(n+1)u⌋', () => {
    expect(B(3, 0, 0.2)).toBeCloseTo(0.512, 12);
    expect(B(3, 1, 0.2)).toBeCloseTo(0.384, 12);
    expect(B(3, 1, 0.5)).toBeCloseTo(0.375, 12);
    fc.assert(fc.property(fc.integer({ min: 1, max: 8 }), fc.double({ min: 0, max: 0.999, noNaN: true }), (n, u) => {
      const w = Array.from({ length: n + 1 }, (_, i) => B(n, i, u));
      const top = Math.max(...w);
      expect(w[Math.floor((n + 1) * u)]!).toBeGreaterThanOrEqual(top * (1 - 1e-12));
    }));
  });

  it('linear precision and the partition of unity: Σ B_l,i(r) = 1 and Σ (i/l) B_l,i(r) = r (the rest identity)', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), (l, r) => {
      let sum = 0, mean = 0;
      for (let i = 0; i <= l; i++) [sum, mean] = [sum + B(l, i, r), mean + (i / l) * B(l, i, r)];
      expect(sum).toBeCloseTo(1, 12);
      expect(mean).toBeCloseTo(r, 12);
    }));
  });

  it('lift: one point moved by (0, 0, 0.1/w) lifts the probe by 0.1', () => {
    const m = compute(params({ preset: 'rest', P: [], select: [2, 1, 2] }));
    const dz = Math.round((0.1 / m.selectedWeight!) * 1000) / 1000;
    expect(check('lift', params({ preset: 'custom', P: [{ i: 2, j: 1, k: 2, d: [0, 0, dz] }] }))).toBe(true);
    expect(check('lift', params({ preset: 'custom', P: [{ i: 2, j: 1, k: 2, d: [0, 0, dz * 2] }] }))).toBe(false);
  });
});

describe('what the page shows', () => {
  it('counts are pluralised: « 1 point est déplacé », « aucun n’est ignoré », “1 point is moved”', () => {
    const one = params({ preset: 'custom', P: [{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] }] });
    const live = (p: FfdParams, lang: 'fr' | 'en') => lesson.live!(compute(p), p, lang);
    expect([live(one, 'fr').moved, live(one, 'fr').ignored]).toEqual(['1 point est déplacé', 'aucun n’est ignoré']);
    expect([live(one, 'en').moved, live(one, 'en').ignored]).toEqual(['1 point is moved', 'none is ignored']);
    const none = params({ preset: 'rest', P: [] });
    expect(live(none, 'fr').moved).toBe('aucun point n’est déplacé');
    expect(live(DEFAULTS, 'en').moved).toBe(`${presetMoves('bulge', DEFAULT_FRAME).length} points are moved`);
    expect(live(DEFAULTS, 'fr').count).toBe('64 points de contrôle');
    expect(live(params({ l: 5, m: 5, n: 5 }), 'fr').count).toBe('216 points de contrôle');
    // the degree notes choose their slot by the count
    const b = params({ preset: 'custom', P: [{ i: 1, j: 1, k: 1, d: [0.2, 0, 0] }, { i: 3, j: 0, k: 3, d: [0, 0, 0.4] }], l: 2 });
    expect(degreeChange({ l: 3, m: 3, n: 3 }, b, compute(b))!.map((x) => x.slot)).toEqual(['degree-ignored-one', 'degree-kept-one']);
  });

  it('the undeformed object: hidden by default, shown with undeformed=show', () => {
    expect(compute(DEFAULTS).undeformed).toBe(false);
    expect(compute(params({ undeformed: 'show' })).undeformed).toBe(true);
    expect(serializeParams(lesson.params, params({ undeformed: 'show' }))).toMatch(/undeformed=show/);
  });

  it('the starting camera frames the whole lattice (the box and the default bulge’s points beyond it), on a phone’s narrow view as on a wide one', () => {
    const lattice = buildLattice(DEFAULT_FRAME, presetMoves('bulge', DEFAULT_FRAME)).points;
    const framed: Vec3[] = [...boxCorners(DEFAULT_FRAME)];
    for (let q = 0; q < lattice.length; q += 3) framed.push([lattice[q]!, lattice[q + 1]!, lattice[q + 2]!]);
    for (const aspect of [390 / 292, 16 / 9, 1, 0.6]) {
      const d = framingDistance(framed, HOME_CAMERA.position, HOME_CAMERA.target, 40, aspect);
      const back = normalize(sub(HOME_CAMERA.position, HOME_CAMERA.target))!;
      const camera = new PerspectiveCamera(40, aspect, 0.1, 100);
      camera.up.set(0, 0, 1);
      camera.position.set(...add(HOME_CAMERA.target, scale(back, d)));
      camera.lookAt(...HOME_CAMERA.target);
      camera.updateMatrixWorld();
      for (const p of framed) {
        const v = new Vector3(...p).project(camera);
        expect(Math.max(Math.abs(v.x), Math.abs(v.y)), `aspect ${aspect}`).toBeLessThanOrEqual(0.92 + 1e-9);
      }
      // never nearer than the wide screen's pose
      expect(d).toBeGreaterThanOrEqual(Math.hypot(...sub(HOME_CAMERA.position, HOME_CAMERA.target)) - 1e-12);
    }
    // a phone's square view must move back: the wide pose cuts the bulge's points; a projector's keeps it
    const wide = Math.hypot(...sub(HOME_CAMERA.position, HOME_CAMERA.target));
    expect(framingDistance(framed, HOME_CAMERA.position, HOME_CAMERA.target, 40, 1)).toBeGreaterThan(wide + 0.5);
    expect(framingDistance(framed, HOME_CAMERA.position, HOME_CAMERA.target, 40, 1920 / 700)).toBeCloseTo(wide, 12);
  });
});
