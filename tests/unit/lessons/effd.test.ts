// The EFFD lesson's compute against src/math and against sums written out here term by term
// (the slide's triple Bernstein sum over the 108 nodes, with the merges as the test states them),
// the box lattice's FFD sum, finite differences of the map, the twins, the P round trip and its
// canonicalisation through the store, the shared editor on this lattice (its order, merged
// points written canonically), the counted phrases, the text's figures, the exercises, the framing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, DEFAULTS, moveOf, type EffdParams } from '../../../lessons/effd/lesson';
import { BOX_DEGREE, canonicalMoves, HANDLES, HEIGHT, L, lattices, M, N, PRESETS, presetMoves, RADIUS, type Move } from '../../../lessons/effd/lattice';
import { canonicalOf, HANDLE_NODES } from '../../../lessons/effd/editor';
import { framingDistance, HOME_CAMERA, movedBox } from '../../../lessons/effd/lattice';
import { PerspectiveCamera, Vector3 } from 'three';
import { vaseRadius } from '../../../lessons/effd/mesh';
import { applyToMoves, stepNode } from '../../../src/kit/lattice-keys';
import { cylindricalControlPoint, deformJacobianCylindricalMoves, deformPointCylindrical, deformPointCylindricalMoves } from '../../../src/math/effd';
import type { Vec3 } from '../../../src/math/types';
import { createStore } from '../../../src/kit/store';
import { readUrl } from '../../../src/kit/url-sync';
import { defaults, parseParams, serializeParams } from '../../../src/kit/params';
import { jacobianFD } from '../../support/finite-differences';

// ---------------------------------------------------------------------------------------------
// References written plainly.

const factorial = (n: number): number => (n <= 1 ? 1 : n * factorial(n - 1));
/** The slide's B_{n,i}(u) = n!/(i!(n−i)!) uⁱ(1−u)ⁿ⁻ⁱ. */
const B = (n: number, i: number, u: number) => (factorial(n) / (factorial(i) * factorial(n - i))) * u ** i * (1 - u) ** (n - i);

/** The slides' merges, as the test reads them: the seam P_ljk = P_0jk, the axis P_i0k = P_00k. */
const canonical = (i: number, j: number, k: number): [number, number, number] => (j === 0 ? [0, 0, k] : i === L ? [0, j, k] : [i, j, k]);
const key = (n: readonly number[]) => n.join(',');

/** The rest node P⁰_ijk: angle 2πi/l, distance (j/m)R, height (k/n)H. */
const rest = (i: number, j: number, k: number): Vec3 => {
  const a = (2 * Math.PI * i) / L, rho = (j / M) * RADIUS;
  return [rho * Math.cos(a), rho * Math.sin(a), (k / N) * HEIGHT];
};

/** The cylindrical parameters of X: r = angle/2π in [0, 1), s = ρ/R, t = z/H. */
function rst(X: Vec3): Vec3 {
  let a = Math.atan2(X[1], X[0]);
  if (a < 0) a += 2 * Math.PI;
  const r = a / (2 * Math.PI);
  return [r < 1 ? r : 0, Math.hypot(X[0], X[1]) / RADIUS, X[2] / HEIGHT];
}

/** Σ_i B_l,i(r) [Σ_j B_m,j(s) (Σ_k B_n,k(t) Q_ijk)] over the 9 × 3 × 4 nodes, term by term. */
function tripleSum(Q: (i: number, j: number, k: number) => Vec3, [r, s, t]: Vec3): Vec3 {
  const X = [0, 0, 0];
  for (let i = 0; i <= L; i++)
    for (let j = 0; j <= M; j++)
      for (let k = 0; k <= N; k++) {
        const w = B(L, i, r) * B(M, j, s) * B(N, k, t), q = Q(i, j, k);
        for (let c = 0; c < 3; c++) X[c]! += w * q[c]!;
      }
  return X as unknown as Vec3;
}

/** ΔP_ijk from canonical moves: a node takes the move of its canonical twin. */
const moveAt = (moves: readonly Move[]) => (i: number, j: number, k: number): Vec3 => {
  const c = key(canonical(i, j, k));
  return moves.find((m) => key([m.i, m.j, m.k]) === c)?.d ?? [0, 0, 0];
};
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

// ---------------------------------------------------------------------------------------------
// Arbitraries: moves on the 0.001 grid of the P kind, on any node (twins included).

// k / (1/step), not k·step: 7/100 is the kit's 0.07, 7·0.01 is not
const grid = (min: number, max: number, step: number) => fc.integer({ min: Math.round(min / step), max: Math.round(max / step) }).map((k) => k / Math.round(1 / step) + 0);
const moveArb: fc.Arbitrary<Move> = fc.record({
  i: fc.integer({ min: 0, max: L }), j: fc.integer({ min: 0, max: M }), k: fc.integer({ min: 0, max: N }),
  d: fc.tuple(grid(-0.4, 0.4, 0.001), grid(-0.4, 0.4, 0.001), grid(-0.4, 0.4, 0.001)),
});
const nodeArb: fc.Arbitrary<Vec3> = fc.tuple(fc.integer({ min: 0, max: L }), fc.integer({ min: 0, max: M }), fc.integer({ min: 0, max: N }));
/** A probe inside the cylinder (r, s, t in range), on the probe's 0.01 grid. */
const probeArb: fc.Arbitrary<Vec3> = fc
  .tuple(grid(-RADIUS, RADIUS, 0.01), grid(-RADIUS, RADIUS, 0.01), grid(0, HEIGHT, 0.01))
  .filter(([x, y]) => Math.hypot(x, y) <= RADIUS);

const base = defaults(lesson.params) as EffdParams;
const paramsArb: fc.Arbitrary<EffdParams> = fc
  .record({ P: fc.array(moveArb, { maxLength: 8 }), select: nodeArb, probe: probeArb, sum: fc.constantFrom('moves' as const, 'slide' as const) })
  .map((p) => ({ ...base, ...p, preset: 'custom', P: canonicalMoves(p.P) }));

// ---------------------------------------------------------------------------------------------

describe('effd compute: the numbers on the page are the slides’ sums', () => {
  it('rst is the cylindrical parameters (θ/2π, ρ/R, z/H)', () => {
    fc.assert(fc.property(paramsArb, (p) => {
      expect(compute(p).rst).toBeCloseToArray(rst(p.probe), 1e-14);
    }));
  });

  it('Xdef = X + Σ B ΔP (the sum of the moves) or Σ B P (the slide as written), over the 108 nodes term by term', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const d = moveAt(m.moves);
        const expected = p.sum === 'moves' ? add(p.probe, tripleSum(d, rst(p.probe))) : tripleSum((i, j, k) => add(rest(i, j, k), d(i, j, k)), rst(p.probe));
        expect(m.Xdef).toBeCloseToArray(expected, 1e-12);
      }),
    );
  });

  it('at rest the sum of the moves leaves the vase in place, the slide’s sum does not (its rim cuts inside)', () => {
    const X: Vec3 = [-0.8, 0, 1]; // half a turn from the seam
    expect(compute({ ...base, P: [], probe: X }).Xdef).toBeCloseToArray(X, 1e-15);
    const slide = compute({ ...base, P: [], probe: X, sum: 'slide' }).Xdef;
    expect(Math.hypot(slide[0], slide[1])).toBeLessThan(0.5);
    expect(slide).toBeCloseToArray(deformPointCylindrical(lattices(new Array(HANDLES * 3).fill(0)).moved, X)!, 1e-15);
  });

  it('its Jacobian (central differences of Xdef in the probe) is src/math’s I + J_Δ', () => {
    fc.assert(
      fc.property(paramsArb.filter((p) => Math.hypot(p.probe[0], p.probe[1]) > 0.05 && Math.hypot(p.probe[0], p.probe[1]) < RADIUS - 0.01
        && p.probe[2] > 0.01 && p.probe[2] < HEIGHT - 0.01 && Math.abs(p.probe[1]) > 1e-3), (p) => {
        const moves = { ...p, sum: 'moves' as const };
        const J = deformJacobianCylindricalMoves(lattices(compute(moves).handleMoves).moves, p.probe)!;
        const fd = jacobianFD((X) => compute({ ...moves, probe: X }).Xdef, p.probe, 1e-6);
        expect(J).toBeCloseToArray(fd, 1e-5 * Math.max(1, ...Array.from(J, Math.abs)));
      }),
      { numRuns: 60 },
    );
  });

  it('the box lattice: each node takes the EFFD move at its place (corners brought onto the wall), and Xbox is the FFD sum', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const d = moveAt(m.moves), D = BOX_DEGREE;
        const node = (a: number, b: number, c: number): Vec3 => [-RADIUS + (2 * RADIUS * a) / D, -RADIUS + (2 * RADIUS * b) / D, (HEIGHT * c) / D];
        const boxNode = (a: number, b: number, c: number): Vec3 => {
          const Q = node(a, b, c), rho = Math.hypot(Q[0], Q[1]), f = rho > RADIUS ? RADIUS / rho : 1;
          const onWall: Vec3 = [Q[0] * f, Q[1] * f, Q[2]];
          return add(Q, tripleSum(d, rst(onWall)));
        };
        const nodes: Vec3[][][] = [];
        let q = 0;
        for (let a = 0; a <= D; a++) for (let b = 0; b <= D; b++) for (let c = 0; c <= D; c++, q += 3) {
          ((nodes[a] ??= [])[b] ??= [])[c] = boxNode(a, b, c);
          expect(add(node(a, b, c), [m.boxMoves[q]!, m.boxMoves[q + 1]!, m.boxMoves[q + 2]!])).toBeCloseToArray(nodes[a]![b]![c]!, 1e-12);
        }
        // Xbox: Σ B_3,a(u) B_3,b(v) B_3,c(w) Q_abc with (u, v, w) the box's parameters of X
        const X = p.probe, u = (X[0] + RADIUS) / (2 * RADIUS), v = (X[1] + RADIUS) / (2 * RADIUS), w = X[2] / HEIGHT;
        const expected = [0, 0, 0];
        for (let a = 0; a <= D; a++) for (let b = 0; b <= D; b++) for (let c = 0; c <= D; c++) {
          const wt = B(D, a, u) * B(D, b, v) * B(D, c, w), Q = nodes[a]![b]![c]!;
          for (let e = 0; e < 3; e++) expected[e]! += wt * Q[e]!;
        }
        expect(m.Xbox).toBeCloseToArray(expected, 1e-12);
      }),
      { numRuns: 40 },
    );
  }, 30_000); // 64 nodes a run, each a 108-term sum: seconds on a loaded machine

  it('the declared defaults are model.ts’s DEFAULTS (the browser tests build their expectations on them)', () => {
    expect(base).toEqual(DEFAULTS);
  });

  it('boxMoves, summed over the moved handles with weights made once, is deformPointCylindricalMoves at each node (to rounding)', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const moves = lattices(m.handleMoves).moves;
        const D = BOX_DEGREE;
        let q = 0;
        for (let a = 0; a <= D; a++) for (let b = 0; b <= D; b++) for (let c = 0; c <= D; c++, q += 3) {
          const Q: Vec3 = [-RADIUS + (2 * RADIUS * a) / D, -RADIUS + (2 * RADIUS * b) / D, (HEIGHT * c) / D];
          const rho = Math.hypot(Q[0], Q[1]), f = rho > RADIUS ? RADIUS / rho : 1;
          const X: Vec3 = [Q[0] * f, Q[1] * f, Q[2]];
          const Y = deformPointCylindricalMoves(moves, X)!;
          expect([m.boxMoves[q]!, m.boxMoves[q + 1]!, m.boxMoves[q + 2]!]).toBeCloseToArray([Y[0] - X[0], Y[1] - X[1], Y[2] - X[2]], 1e-14);
        }
      }),
      { numRuns: 30 },
    );
  });

  it('at rest the box lattice leaves the probe in place too', () => {
    const m = compute({ ...base, P: [] });
    expect(m.boxMoves.every((x) => Math.abs(x) < 1e-15)).toBe(true);
    expect(m.Xbox).toBeCloseToArray(m.probe, 1e-12);
  });
});

describe('effd: twins and merges', () => {
  it('twins always coincide: every node of a handle is at the same point, whatever the moves; the twins are the test’s merges', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const moved = lattices(m.handleMoves).moved;
        const c = key(canonical(...(m.select as [number, number, number])));
        const expectedTwins: number[][] = [];
        for (let i = 0; i <= L; i++) for (let j = 0; j <= M; j++) for (let k = 0; k <= N; k++) if (key(canonical(i, j, k)) === c) expectedTwins.push([i, j, k]);
        expect(m.twins).toEqual(expectedTwins);
        for (const t of m.twins) {
          expect(cylindricalControlPoint(moved, t[0], t[1], t[2])).toEqual(m.Psel);
          expect(compute({ ...p, select: [t[0], t[1], t[2]] }).Psel).toEqual(m.Psel);
        }
        const [i, j, k] = canonical(...(m.select as [number, number, number]));
        expect(m.Psel).toBeCloseToArray(add(rest(i, j, k), moveAt(m.moves)(i, j, k)), 1e-12);
      }),
    );
  });

  it('the seam twin of (8, j, k) is (0, j, k); an axis node has the 9 nodes of its level; 68 handles', () => {
    expect(compute({ ...base, select: [8, 2, 1] }).twins).toEqual([[0, 2, 1], [8, 2, 1]]);
    expect(compute({ ...base, select: [5, 0, 3] }).twins).toEqual(Array.from({ length: 9 }, (_, i) => [i, 0, 3]));
    expect(compute({ ...base, select: [3, 1, 2] }).twins).toEqual([[3, 1, 2]]);
    const distinct = new Set<string>();
    for (let i = 0; i <= L; i++) for (let j = 0; j <= M; j++) for (let k = 0; k <= N; k++) distinct.add(key(canonical(i, j, k)));
    expect(distinct.size).toBe(68);
    expect(HANDLES).toBe(distinct.size);
  });
});

describe('effd: P in the URL, canonical', () => {
  const start = (query: string) => {
    const opened = readUrl(lesson.params, query, lesson.steps.length);
    const frames: (() => void)[] = [];
    const store = createStore({
      specs: lesson.params, compute: lesson.compute, params: opened.params, given: opened.given, step: null,
      steps: lesson.steps.length, lang: 'en', derive: lesson.derive, schedule: (fn) => frames.push(fn),
    });
    return { store, tick: () => frames.splice(0).forEach((fn) => fn()) };
  };

  it('canonicalMoves maps every twin onto its smallest (i, j, k), drops zero moves, sorts, and is idempotent', () => {
    fc.assert(
      fc.property(fc.array(moveArb, { maxLength: 12 }), (moves) => {
        const c = canonicalMoves(moves);
        for (const m of c) expect(canonical(m.i, m.j, m.k)).toEqual([m.i, m.j, m.k]);
        expect(c.every((m) => m.d.some((x) => x !== 0))).toBe(true);
        expect(canonicalMoves(c)).toEqual(c);
        for (let q = 1; q < c.length; q++) expect(key([c[q - 1]!.i, c[q - 1]!.j, c[q - 1]!.k]) < key([c[q]!.i, c[q]!.j, c[q]!.k]) || c[q - 1]!.i < c[q]!.i).toBe(true);
      }),
    );
  });

  it('round trip: the URL the page writes opens the same state (fast-check)', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.notices).toEqual([]);
        expect(back.values.P).toEqual(p.P);
        expect(compute(back.values as EffdParams)).toEqual(compute(p));
      }),
      { numRuns: 60 },
    );
  });

  it('a P naming a twin is written under the canonical node, and the preset becomes custom', () => {
    const { store } = start('?P=8,2,1,0.3,0,0;4,0,3,0,0,0.25');
    expect(store.get().params.P).toEqual([{ i: 0, j: 0, k: 3, d: [0, 0, 0.25] }, { i: 0, j: 2, k: 1, d: [0.3, 0, 0] }]);
    expect(store.get().params.preset).toBe('custom');
    expect(moveOf(store.get().model, 8, 2, 1)).toEqual([0.3, 0, 0]);
    // the page writes back only canonical nodes
    expect(serializeParams(lesson.params, store.get().params)).toContain('P=0,0,3,0,0,0.25;0,2,1,0.3,0,0');
  });

  it('a preset’s moves are canonical as written (each handle once, under its smallest node, sorted, none zero) for any amount', () => {
    fc.assert(
      fc.property(fc.constantFrom(...PRESETS), fc.integer({ min: -1000, max: 1000 }), (preset, a) => {
        const moves = presetMoves(preset, a / 1000);
        expect(moves).toEqual(canonicalMoves(moves));
        if (preset === 'none' || a === 0) expect(moves).toEqual([]);
        else expect(moves.length).toBeGreaterThan(0);
      }),
    );
  });

  it('a preset writes its moves; moving a point makes it custom; the default is the bulge', () => {
    const { store, tick } = start('');
    expect(store.get().params.P).toEqual(presetMoves('bulge', 0.3));
    store.setParams({ preset: 'twist' });
    tick();
    expect(store.get().params.P).toEqual(presetMoves('twist', 0.3));
    store.setParams({ amount: -0.5 });
    tick();
    expect(store.get().params.P).toEqual(presetMoves('twist', -0.5));
    const s = store.get();
    store.setParams({ P: applyToMoves(s.params.P, canonicalOf(s.model.select), 'z+') });
    tick();
    expect(store.get().params.preset).toBe('custom');
    store.setParams({ preset: 'none' });
    tick();
    expect(store.get().params.P).toEqual([]);
  });

  it('the editor: a move or a reset of a seam twin is stored under the canonical node; [ ] walk the 68 points once each', () => {
    const { store, tick } = start('?preset=none&select=8,2,1');
    const s = store.get();
    expect(canonicalOf(s.model.select)).toEqual([0, 2, 1]);
    store.setParams({ P: applyToMoves(s.params.P, canonicalOf(s.model.select), 'x+') });
    tick();
    expect(store.get().params.P).toEqual([{ i: 0, j: 2, k: 1, d: [0.05, 0, 0] }]);
    expect(store.get().model.dPsel).toEqual([0.05, 0, 0]);
    // a move named under a twin, as a page's pending state could hold it, is canonical once set
    store.setParams({ P: applyToMoves(store.get().params.P, [5, 0, 3], 'z+') });
    tick();
    expect(store.get().params.P).toEqual([{ i: 0, j: 0, k: 3, d: [0, 0, 0.05] }, { i: 0, j: 2, k: 1, d: [0.05, 0, 0] }]);
    store.setParams({ P: applyToMoves(store.get().params.P, canonicalOf([8, 2, 1]), 'reset') });
    tick();
    expect(store.get().params.P).toEqual([{ i: 0, j: 0, k: 3, d: [0, 0, 0.05] }]);
    // the order: every handle once, canonical, sorted
    expect(HANDLE_NODES).toHaveLength(HANDLES);
    expect(new Set(HANDLE_NODES.map(key)).size).toBe(HANDLES);
    for (const n of HANDLE_NODES) expect(canonical(n[0], n[1], n[2])).toEqual([...n]);
    expect(HANDLE_NODES.slice(0, 5)).toEqual([[0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 0, 3], [0, 1, 0]]);
    // a twin not in the list steps from where it stands: after P8,2,1 comes the first point, before it the last
    expect(stepNode(HANDLE_NODES, [8, 2, 1], 1)).toEqual([0, 0, 0]);
    expect(stepNode(HANDLE_NODES, [8, 2, 1], -1)).toEqual([7, 2, 3]);
    expect(stepNode(HANDLE_NODES, [3, 0, 2], 1)).toEqual([3, 1, 0]); // an axis twin (3, 0, 2): after it, (3, 1, 0)
  });
});

describe('effd exercises and the text’s figures', () => {
  const choice = (id: string) => {
    const ex = lesson.exercises.find((e) => e.id === id)!;
    return ex.kind === 'choice' ? ex : null;
  };
  /** A point on the cylinder at (r, s, t). */
  const at = (r: number, s: number, t: number): Vec3 => [RADIUS * s * Math.cos(2 * Math.PI * r), RADIUS * s * Math.sin(2 * Math.PI * r), HEIGHT * t];
  const radialPush = (P: readonly Move[], r: number, s: number, t: number) => {
    const X = at(r, s, t), Y = add(X, tripleSum(moveAt(P), rst(X)));
    return (Y[0] - X[0]) * Math.cos(2 * Math.PI * r) + (Y[1] - X[1]) * Math.sin(2 * Math.PI * r);
  };
  /** Every handle of the outer ring (j = 2, every level) pushed out radially by 0.1. */
  const ring: Move[] = HANDLE_NODES.filter((n) => n[1] === M).map(([i, j, k]) => {
    const a = (2 * Math.PI * i) / L;
    return { i, j, k, d: [0.1 * Math.cos(a), 0.1 * Math.sin(a), 0] };
  });

  it('every exercise is a prediction (a choice), its answer among its options, then two typed by hand (entries)', () => {
    expect(lesson.exercises.map((e) => [e.id, e.kind])).toEqual([
      ['dome', 'choice'], ['seam', 'choice'], ['handles', 'choice'], ['double', 'choice'], ['handles-by-hand', 'entry'], ['cylinder-by-hand', 'entry'],
    ]);
    for (const e of lesson.exercises) if (e.kind === 'choice') expect(e.options).toContain(e.answer);
    expect(choice('handles')!.answer).toBe(String(HANDLES));
  });

  it('one ring pushed by 0.1: +0.100 at the seam, +0.053 half a turn away, a crease at the seam (slopes ±0.23); the bulge: 0.225 and 0.119', () => {
    expect(radialPush(ring, 0, 1, 0.5)).toBeCloseTo(0.1, 12);
    expect(radialPush(ring, 0.5, 1, 0.5)).toBeCloseTo(0.0531, 4);
    expect(compute({ ...base, preset: 'custom', P: ring, probe: at(0.5, 1, 0.5) }).Xdef[0]).toBeCloseTo(-RADIUS - 0.0531, 4);
    // the most at the seam, the least half a turn away, and nowhere the same all round
    for (const r of [0.1, 0.25, 0.4, 0.6, 0.75, 0.9]) {
      expect(radialPush(ring, r, 1, 0.5)).toBeLessThan(0.1);
      expect(radialPush(ring, r, 1, 0.5)).toBeGreaterThan(0.0531);
    }
    const e = 1e-6;
    expect((radialPush(ring, e, 1, 0.5) - radialPush(ring, 0, 1, 0.5)) / e).toBeCloseTo(-0.2343, 3);
    expect((radialPush(ring, 0, 1, 0.5) - radialPush(ring, 1 - e, 1, 0.5)) / e).toBeCloseTo(0.2343, 3);
    const bulge = presetMoves('bulge', 0.3);
    expect(radialPush(bulge, 0, 1, 0.5)).toBeCloseTo(0.225, 12);
    expect(radialPush(bulge, 0.5, 1, 0.5)).toBeCloseTo(0.1194, 4);
  });

  it('the slide’s sum at rest brings the wall half a turn from the seam to 0.53 of the radius', () => {
    const m = compute({ ...base, preset: 'none', P: [], sum: 'slide', probe: [-RADIUS, 0, 1] });
    expect(-m.Xdef[0] / RADIUS).toBeCloseTo(0.5308, 4);
  });

  it('dome: the top axis point weighs (1 − s)² t³: lifted by 0.3, the centre rises 0.3, the rim of the top (ρ = 0.55) 0.088', () => {
    const lift = { ...base, preset: 'custom' as const, P: [{ i: 0, j: 0, k: N, d: [0, 0, 0.3] as Vec3 }] };
    expect(vaseRadius(HEIGHT)).toBeCloseTo(0.55, 12);
    expect(compute({ ...lift, probe: [0, 0, HEIGHT] }).Xdef[2] - HEIGHT).toBeCloseTo(0.3, 12);
    const rim = compute({ ...lift, probe: [0.55, 0, HEIGHT] }).Xdef[2] - HEIGHT;
    expect(rim).toBeCloseTo(0.3 * (1 - 0.55 / RADIUS) ** 2, 12);
    expect(rim).toBeCloseTo(0.088, 3);
    expect((1 - 0.55 / RADIUS) ** 2).toBeCloseTo(0.29, 2);
    fc.assert(fc.property(probeArb, (X) => {
      const [, s, t] = rst(X);
      expect(compute({ ...lift, probe: X }).Xdef[2] - X[2]).toBeCloseTo(0.3 * (1 - s) ** 2 * t ** 3, 12);
    }));
    expect(choice('dome')!.answer).toBe('dome');
  });

  it('seam: pushing P8,2,1 is pushing P0,2,1 (one P entry under (0, 2, 1)): the same surface on both sides of the seam', () => {
    const a = compute({ ...base, preset: 'custom', P: canonicalMoves([{ i: 8, j: 2, k: 1, d: [0.25, 0, 0] }]), probe: at(0.02, 1, 1 / 3) });
    expect(a.moves).toEqual([{ i: 0, j: 2, k: 1, d: [0.25, 0, 0] }]);
    const before = compute({ ...base, preset: 'custom', P: a.moves, probe: at(0.98, 1, 1 / 3) });
    // mirror images across the seam (the plane y = 0)
    expect([before.Xdef[0], -before.Xdef[1], before.Xdef[2]]).toBeCloseToArray(a.Xdef, 1e-12);
    expect(choice('seam')!.answer).toBe('both');
  });

  it('double: the amount doubled doubles X_def − X (linear in ΔP), exactly (0.15625 → 0.3125 at the starting probe); not with Σ B P', () => {
    const shift = (amount: number, sum: 'moves' | 'slide', probe: Vec3 = base.probe) => {
      const m = compute({ ...base, amount, P: presetMoves('bulge', amount), sum, probe });
      return m.Xdef.map((x, c) => x - probe[c]!);
    };
    expect(shift(0.3, 'moves')).toBeCloseToArray([0.15625, 0, 0], 1e-12);
    expect(shift(0.6, 'moves')).toBeCloseToArray([0.3125, 0, 0], 1e-12);
    fc.assert(fc.property(fc.integer({ min: 1, max: 500 }), (k) => {
      const a = k / 1000;
      expect(shift(2 * a, 'moves')).toBeCloseToArray(shift(a, 'moves').map((x) => 2 * x), 1e-12);
    }), { numRuns: 20 });
    // the slide's sum gives the point back at rest on the seam (the starting probe's r = 0), not elsewhere: its gap adds on
    expect(shift(0.6, 'slide')).toBeCloseToArray(shift(0.3, 'slide').map((x) => 2 * x), 1e-12);
    const away: Vec3 = [-1, 0, 1];
    expect(Math.abs(shift(0.6, 'slide', away)[0]! - 2 * shift(0.3, 'slide', away)[0]!)).toBeGreaterThan(0.1);
    expect(choice('double')!.answer).toBe('double');
  });
});

describe('effd: what the page shows', () => {
  it('counts are pluralised: « n’est fondu avec aucun autre nœud », « l’un des 2 nœuds », « aucun point de contrôle n’est déplacé »', () => {
    const live = (p: Partial<EffdParams>, lang: 'fr' | 'en') => {
      const params = { ...base, ...p } as EffdParams;
      return lesson.live!(compute(params), params, lang);
    };
    expect(live({ select: [3, 1, 2] }, 'fr').twinsOf).toBe('n’est fondu avec aucun autre nœud');
    expect(live({ select: [8, 2, 1] }, 'fr').twinsOf).toBe('est l’un des 2 nœuds fondus en un seul point\u202f: P0,2,1, P8,2,1');
    expect(live({ select: [8, 2, 1] }, 'en').twinsOf).toBe('is one of 2 nodes merged into one point: P0,2,1, P8,2,1');
    expect(live({ preset: 'none', P: [] }, 'fr').moved).toBe('aucun point de contrôle n’est déplacé');
    expect(live({ preset: 'custom', P: [{ i: 0, j: 2, k: 1, d: [0.1, 0, 0] }] }, 'fr').moved).toBe('1 point de contrôle est déplacé');
    expect(live({}, 'en').moved).toBe(`${presetMoves('bulge', 0.3).length} control points are moved`);
  });

  it('the undeformed object: hidden by default, shown with undeformed=show (the scene reads it)', () => {
    expect(compute(base).undeformed).toBe(false);
    const p = { ...base, undeformed: 'show' as const };
    expect(lesson.sceneModel!(compute(p)).undeformed).toBe(true);
    expect(serializeParams(lesson.params, p)).toMatch(/undeformed=show/);
  });

  it('the starting camera: far enough back for each lattice to fit its half of the canvas, on a phone too', () => {
    const m = compute(base);
    const nodes = lattices(m.handleMoves).moved.points, boxPoints = movedBox(m.boxMoves).points;
    const pts = (a: ArrayLike<number>): Vec3[] => Array.from({ length: a.length / 3 }, (_, q) => [a[3 * q]!, a[3 * q + 1]!, a[3 * q + 2]!]);
    const all = [...pts(nodes), ...pts(boxPoints)];
    const wide = Math.hypot(...HOME_CAMERA.position.map((x, c) => x - HOME_CAMERA.target[c]!));
    for (const [w, h] of [[364, 364], [364, 273], [1200, 700], [1920, 1080]] as const) {
      const d = framingDistance(all, HOME_CAMERA.position, HOME_CAMERA.target, 40, w / 2 / h);
      expect(d).toBeGreaterThanOrEqual(wide - 1e-12);
      const back = HOME_CAMERA.position.map((x, c) => x - HOME_CAMERA.target[c]!).map((x) => x / wide);
      const place = (camera: PerspectiveCamera) => {
        camera.up.set(0, 0, 1);
        camera.position.set(...(HOME_CAMERA.target.map((x, c) => x + back[c]! * d) as [number, number, number]));
        camera.lookAt(...HOME_CAMERA.target);
        camera.updateMatrixWorld();
        camera.updateProjectionMatrix();
        return camera;
      };
      // the left half: the whole canvas's frustum shifted by a quarter of its width (scene.ts)
      const main = new PerspectiveCamera(40, w / h, 0.1, 100);
      main.setViewOffset(1, 1, 0.25, 0, 1, 1);
      place(main);
      for (const p of pts(nodes)) {
        const v = new Vector3(...p).project(main);
        expect(v.x, `${w}×${h}`).toBeGreaterThanOrEqual(-1);
        expect(v.x).toBeLessThanOrEqual(0);
        expect(Math.abs(v.y)).toBeLessThanOrEqual(1);
      }
      // the right half: its own camera at the same pose, the half's aspect
      const right = place(new PerspectiveCamera(40, w / 2 / h, 0.1, 100));
      for (const p of pts(boxPoints)) {
        const v = new Vector3(...p).project(right);
        expect(Math.max(Math.abs(v.x), Math.abs(v.y)), `${w}×${h}`).toBeLessThanOrEqual(1);
      }
    }
    // a phone's square canvas moves the camera back; a projector's keeps the wide pose
    expect(framingDistance(all, HOME_CAMERA.position, HOME_CAMERA.target, 40, 182 / 364)).toBeGreaterThan(wide + 1);
    expect(framingDistance(all, HOME_CAMERA.position, HOME_CAMERA.target, 40, 960 / 1080)).toBeCloseTo(wide, 12);
  });
});
