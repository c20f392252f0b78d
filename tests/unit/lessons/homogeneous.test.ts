// The homogeneous lesson's compute against src/math, for random chains.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lesson, { compute, factorMatrix, MAX_FACTORS, stepText, type HomogeneousParams } from '../../../lessons/homogeneous/lesson';
import { corners, edges, faces, RIDGE_END } from '../../../lessons/homogeneous/house';
import { identity, multiply, product, rotationX, rotationY, rotationZ, scaling, transformHomogeneous, transformPoint, translation, transpose } from '../../../src/math/mat4';
import { fromBlocks } from '../../../src/math/projection';
import { defaults, parseParams, radians, serializeParams, type ChainStep } from '../../../src/kit/params';
import type { Mat4, Vec3 } from '../../../src/math/types';

const rad = Math.PI / 180;
const tenth = (lo: number, hi: number) => fc.integer({ min: lo * 10, max: hi * 10 }).map((x) => x / 10);
const stepArb: fc.Arbitrary<ChainStep> = fc.oneof(
  fc.tuple(tenth(-4, 4), tenth(-4, 4), tenth(-4, 4)).map((a) => ({ op: 'T', args: a })),
  fc.tuple(fc.constantFrom('Rx', 'Ry', 'Rz'), fc.integer({ min: -179, max: 180 })).map(([op, a]) => ({ op, args: [a] })),
  fc.tuple(tenth(-3, 3), tenth(-3, 3), tenth(-3, 3)).map((a) => ({ op: 'S', args: a })),
);
const vec = (lo: number, hi: number, step: number) =>
  fc.tuple(...[0, 1, 2].map(() => fc.integer({ min: lo / step, max: hi / step }).map((x) => Number((x * step).toFixed(2))))) as unknown as fc.Arbitrary<Vec3>;
const paramsArb: fc.Arbitrary<HomogeneousParams> = fc.record({
  chain: fc.array(stepArb, { maxLength: MAX_FACTORS }),
  swap: fc.constantFrom('none', '1', '2', '3', '4'),
  P: vec(-2, 2, 0.1),
  proj: fc.oneof(fc.constant([0, 0, 0] as Vec3), vec(-1, 1, 0.05)),
  E: fc.oneof(fc.constant(1), fc.integer({ min: -40, max: 40 }).map((x) => x / 20)),
});

/** The reference: each elementary matrix from src/math, degrees converted by the kit's `radians` (not via the lesson). */
function reference(step: ChainStep): Mat4 {
  const [a = 0, b = 0, c = 0] = step.args;
  if (step.op === 'T') return translation(a, b, c);
  if (step.op === 'S') return scaling(a, b, c);
  return { Rx: rotationX, Ry: rotationY, Rz: rotationZ }[step.op as 'Rx' | 'Ry' | 'Rz'](radians(a));
}
const base: HomogeneousParams = defaults(lesson.params);
const at = (over: Partial<HomogeneousParams>) => {
  const p = { ...base, ...over };
  return [p, compute(p)] as const;
};

describe('homogeneous lesson compute', () => {
  it('each Mi is src/math’s elementary matrix, and M = Mn…M1 when the last row is 0 0 0 1', () => {
    fc.assert(
      fc.property(fc.array(stepArb, { maxLength: MAX_FACTORS }), vec(-2, 2, 0.1), (chain, P) => {
        const m = compute({ ...base, chain, P, proj: [0, 0, 0], E: 1 });
        chain.forEach((s, k) => expect(m.factors[k]!.matrix).toBeCloseToArray(reference(s), 0));
        // product(A, B, C) is A·B·C as written: M3·M2·M1 is product(M3, M2, M1)
        const expected = chain.length ? product(...chain.map(reference).reverse()) : identity();
        expect(m.product).toBeCloseToArray(expected, 0);
        expect(m.M).toBeCloseToArray(expected, 0);
        expect(m.affine).toBe(true);
        // applying the factors one at a time, M1 first, gives the same point
        let q: Vec3 = P;
        for (const s of chain) q = transformPoint(reference(s), q)!;
        expect(m.point).toBeCloseToArray(q, 1e-9);
      }),
    );
  });

  it('M is fromBlocks(R, T, P, E): the product’s R and T with the learner’s last row', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const { R, T } = m.blocks;
        expect(m.M).toBeCloseToArray(fromBlocks(R, T, p.proj, p.E), 0);
        for (let i = 0; i < 3; i++) for (let j = 0; j < 4; j++) expect(m.M[j * 4 + i]).toBe(m.product[j * 4 + i]);
        expect([m.M[3], m.M[7], m.M[11], m.M[15]]).toEqual([...p.proj, p.E]);
        expect(m.Pprime).toBeCloseToArray(transformHomogeneous(m.M, [...p.P, 1]), 0);
      }),
    );
  });

  it('the row-vector form Pᵀ M1ᵀ … Mnᵀ gives the same four numbers as M P, and Mᵀ is the transpose', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        expect(m.MT).toBeCloseToArray(transpose(m.M), 1e-12);
        expect(m.PprimeT).toBeCloseToArray(m.Pprime, 1e-12);
        // the slide's identity, independently: (Mn…M1)ᵀ = M1ᵀ…Mnᵀ
        const ts = p.chain.map((s) => transpose(reference(s)));
        if (ts.length) expect(product(...ts)).toBeCloseToArray(transpose(m.product), 1e-12);
      }),
    );
  });

  it('the ghost is the chain with Mk and Mk+1 swapped; it says when they commute', () => {
    const [, m] = at({ chain: [{ op: 'Rz', args: [90] }, { op: 'T', args: [2, 0, 0] }], swap: '1' });
    expect(m.ghost!.M).toBeCloseToArray(multiply(rotationZ(90 * rad), translation(2, 0, 0)), 0);
    expect(m.M).toBeCloseToArray(multiply(translation(2, 0, 0), rotationZ(90 * rad)), 0);
    expect(m.ghost!.same).toBe(false);
    // translations commute, as do two rotations about the same axis
    expect(at({ chain: [{ op: 'T', args: [1, 0, 0] }, { op: 'T', args: [0, 2, 0] }], swap: '1' })[1].ghost!.same).toBe(true);
    expect(at({ chain: [{ op: 'Rx', args: [30] }, { op: 'Rx', args: [50] }], swap: '1' })[1].ghost!.same).toBe(true);
    expect(at({ chain: [{ op: 'Rx', args: [30] }, { op: 'Ry', args: [50] }], swap: '1' })[1].ghost!.same).toBe(false);
    // no pair to swap: no ghost
    expect(at({ chain: [{ op: 'T', args: [1, 0, 0] }], swap: '1' })[1].ghost).toBeNull();
    expect(at({ swap: 'none' })[1].ghost).toBeNull();
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        const k = p.swap === 'none' ? 0 : Number(p.swap);
        if (k === 0 || k + 1 > p.chain.length) {
          expect(m.ghost).toBeNull();
          return;
        }
        const swapped = [...p.chain];
        [swapped[k - 1], swapped[k]] = [swapped[k]!, swapped[k - 1]!];
        expect(m.ghost!.M).toBeCloseToArray(compute({ ...p, chain: swapped, swap: 'none' }).M, 1e-12);
      }),
    );
  });

  it('E44 alone divides every coordinate by E44: with E44 = 1/2 the house doubles (seen from O)', () => {
    const [, m] = at({ E: 0.5 });
    const [, ref] = at({});
    expect(m.point).toBeCloseToArray(ref.point!.map((x) => 2 * x), 1e-12);
    const [, mirror] = at({ E: -1 });
    expect(mirror.point).toBeCloseToArray(ref.point!.map((x) => -x), 1e-12);
  });

  it('announces w′ = 0 and a house torn through infinity as degenerate, a flat matrix as information; never NaN', () => {
    const [p1, flat] = at({ chain: [{ op: 'S', args: [1, 0, 1] }] });
    expect(flat.problem).toBe('singular');
    expect(lesson.status!(flat, p1)).toEqual({ kind: 'info', slot: 'singular' });
    // E44 = 0 and P = 0: w′ = 0 everywhere
    const [p2, zero] = at({ E: 0 });
    expect(zero.point).toBeNull();
    expect(lesson.status!(zero, p2)).toEqual({ kind: 'degenerate', slot: 'point-infinity' });
    // w′ = z − 1 over the house (z from 0 to 1.75) changes sign, while P at z = 1.5 has w′ = 0.5
    const [p3, torn] = at({ chain: [], P: [0, 0, 1.5], proj: [0, 0, 1], E: -1 });
    expect(torn.point).toBeCloseToArray([0, 0, 3], 1e-12);
    expect(lesson.status!(torn, p3)).toEqual({ kind: 'degenerate', slot: 'object-infinity' });
    expect(lesson.status!(compute(base), base)).toBeNull();
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        for (const v of [m.M, m.MT, m.product, m.Pprime, m.PprimeT, ...m.stages]) for (const x of v) expect(Number.isFinite(x)).toBe(true);
        if (m.point) for (const x of m.point) expect(Number.isFinite(x)).toBe(true);
        for (const s of Object.values(lesson.live!(m, p, 'fr'))) expect(s).not.toMatch(/NaN|Infinity|undefined/);
      }),
    );
  });

  it('the stages are the partial products M1, M2·M1, … ending with M', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const m = compute(p);
        expect(m.stages.length).toBe(p.chain.length);
        if (p.chain.length) expect(m.stages.at(-1)).toBeCloseToArray(m.M, 0);
        if (p.chain.length > 1) {
          const first = compute({ ...p, chain: p.chain.slice(0, 1) }).M;
          expect(m.stages[0]).toBeCloseToArray(first, 0);
        }
      }),
    );
  });

  it('the exercises are met by their intended answers only', () => {
    const ex = (id: string) => lesson.exercises.find((e) => e.id === id)!;
    const first = ex('first');
    const row = ex('row');
    if (first.kind !== 'choice' || row.kind !== 'choice') throw new Error('choice exercises expected');
    expect(first.answer).toBe('M1');
    expect(row.answer).toBe('M1T');
    const commute = ex('commute');
    const double = ex('double');
    if (commute.kind !== 'state' || double.kind !== 'state') throw new Error('state exercises expected');
    expect(commute.check(...at({ chain: [{ op: 'T', args: [1, 0, 0] }, { op: 'T', args: [0, 2, 0] }], swap: '1' }))).toBe(true);
    expect(commute.check(...at({ chain: [{ op: 'Rz', args: [30] }, { op: 'S', args: [2, 2, 1] }], swap: '1' }))).toBe(true);
    expect(commute.check(...at({ chain: [{ op: 'Rz', args: [30] }, { op: 'S', args: [2, 1, 1] }], swap: '1' }))).toBe(false);
    // the identity commutes with everything: not accepted
    expect(commute.check(...at({ chain: [{ op: 'T', args: [0, 0, 0] }, { op: 'Rz', args: [30] }], swap: '1' }))).toBe(false);
    expect(commute.check(...at({ chain: [{ op: 'T', args: [1, 0, 0] }, { op: 'T', args: [0, 2, 0] }], swap: 'none' }))).toBe(false);
    expect(commute.check(...at({}))).toBe(false);
    expect(double.check(...at({ E: 0.5 }))).toBe(true);
    expect(double.check(...at({ E: 2 }))).toBe(false);
    expect(double.check(...at({ E: 0.5, proj: [0, 0, 0.1] }))).toBe(false);
  });

  it('its parameters round-trip through the URL, chain included; the defaults are the page’s first state', () => {
    fc.assert(
      fc.property(paramsArb, (p) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.notices).toEqual([]);
        expect(back.values).toEqual(p);
      }),
    );
    expect(serializeParams(lesson.params, base)).toBe('chain=S(1.5,1,1.5);Rz(90);T(2,0,0)&swap=2&P=0.5,0,1.5&proj=0,0,0&E=1');
    expect(base.P).toEqual(RIDGE_END);
  });

  it('writes the steps as the page shows them, in each language', () => {
    expect(stepText({ op: 'T', args: [2, 0, -1.5] }, 'en')).toBe('T(2, 0, −1.50)');
    expect(stepText({ op: 'T', args: [2, 0, -1.5] }, 'fr')).toBe('T(2\u202f; 0\u202f; −1,50)'); // French: decimal comma
    expect(stepText({ op: 'Rz', args: [90] }, 'en')).toBe('Rz(90°)');
    expect(factorMatrix({ op: 'Ry', args: [90] })).toBeCloseToArray(rotationY(Math.PI / 2), 0);
  });

  it('the house is closed data: every edge joins two corners, every face is planar', () => {
    const key = (p: Vec3) => p.join(',');
    const cs = new Set(corners.map(key));
    for (const [a, b] of edges) expect(cs.has(key(a)) && cs.has(key(b))).toBe(true);
    for (const f of faces) {
      const [a, b, c] = f.corners as [Vec3, Vec3, Vec3];
      const n = [(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]), (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]), (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])];
      for (const q of f.corners) expect(Math.abs(n[0]! * (q[0] - a[0]) + n[1]! * (q[1] - a[1]) + n[2]! * (q[2] - a[2]))).toBeLessThan(1e-12);
    }
  });
});
