// The quaternion-algebra lesson's compute against src/math, three.js and hand computations; the
// multiplication table against Hamilton's rules as the slide writes them; the annex's port
// against the digits the slide shows the Python program printing.
import fc from 'fast-check';
import { Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import lesson, { bracketText, compute, hamiltonText, pairText, type AlgebraModel } from '../../../lessons/quaternion-algebra/lesson';
import { cellsOf, ruleOf, TABLE, tableProduct, term, unitText, type Unit } from '../../../lessons/quaternion-algebra/hamilton';
import { annexInputs, annexInverse, printLines, PRINTED, PRINTED_LINES, pyFloat, runAnnex } from '../../../lessons/quaternion-algebra/annex';
import { PRESETS } from '../../../lessons/quaternion-algebra/page';
import { add, conjugate, fromAxisAngle, inverse, mul, norm, rotatePoint, toXYZW } from '../../../src/math/quaternion';
import { cross } from '../../../src/math/vec3';
import type { Quat } from '../../../src/math/types';
import { clampValue, defaults, parseParams, serializeParams } from '../../../src/kit/params';

const [pSpec, qSpec] = lesson.params;
/** A quaternion on the controls' grid: components k/100 in [−2, 2]. */
const component = fc.integer({ min: -200, max: 200 }).map((k) => k / 100);
const gridQuat: fc.Arbitrary<Quat> = fc.tuple(component, component, component, component);
const nonZero = gridQuat.filter((q) => q.some((x) => x !== 0));

/** Every number in the model (walking arrays and objects), to check that none is NaN. */
function numbers(x: unknown): number[] {
  if (typeof x === 'number') return [x];
  if (Array.isArray(x) || ArrayBuffer.isView(x)) return Array.from(x as ArrayLike<unknown>).flatMap(numbers);
  if (x && typeof x === 'object') return Object.values(x).flatMap(numbers);
  return [];
}

/** three.js's Hamilton product, x, y, z, w order, converted back to scalar first. */
function threeMul(p: Quat, q: Quat): Quat {
  const a = new Quaternion(...toXYZW(p));
  const b = new Quaternion(...toXYZW(q));
  const r = a.multiply(b); // a·b, Hamilton's convention
  return [r.w, r.x, r.y, r.z];
}

describe('quaternion-algebra compute', () => {
  it('pq, qp, p + q, q̄, ‖q‖, q⁻¹ are src/math’s, and pq is three.js’s product too', () => {
    fc.assert(
      fc.property(gridQuat, nonZero, (p, q) => {
        const m = compute({ p, q });
        expect(m.pq).toEqual(mul(p, q));
        expect(m.qp).toEqual(mul(q, p));
        expect(m.sum).toEqual(add(p, q));
        expect(m.qConj).toEqual(conjugate(q));
        expect(m.qNorm).toBe(norm(q));
        expect(m.qInv).toEqual(inverse(q));
        expect(m.pq).toBeCloseToArray(threeMul(p, q), 1e-14);
        expect(m.qp).toBeCloseToArray(threeMul(q, p), 1e-14);
      }),
    );
  });

  it('the slide’s product formula [p0q0 − p⃗·q⃗, q0p⃗ + p0q⃗ + p⃗∧q⃗], written out by hand', () => {
    // p = [1, (1, 0.5, 0)], q = [0.5, (0, 1, 1)]: p⃗·q⃗ = 0.5, p⃗∧q⃗ = (0.5, −1, 1)
    const m = compute({ p: [1, 1, 0.5, 0], q: [0.5, 0, 1, 1] });
    expect(m.cross).toEqual([0.5, -1, 1]);
    // scalar 1·0.5 − 0.5 = 0; vector 0.5(1, 0.5, 0) + 1(0, 1, 1) ± (0.5, −1, 1)
    expect(m.common).toEqual([0.5, 1.25, 1]);
    expect(m.pq).toEqual([0, 1, 0.25, 2]);
    expect(m.qp).toEqual([0, 0, 2.25, 0]);
    expect(m.diff).toEqual([0, 1, -2, 2]);
    expect(m.commute).toBe(false);
  });

  it('pq − qp = [0, 2 p⃗∧q⃗], and pq, qp are common ± p⃗∧q⃗, to rounding', () => {
    fc.assert(
      fc.property(gridQuat, gridQuat, (p, q) => {
        const m = compute({ p, q });
        const c = cross([p[1], p[2], p[3]], [q[1], q[2], q[3]]);
        expect(m.diff).toBeCloseToArray([0, 2 * c[0], 2 * c[1], 2 * c[2]], 1e-14);
        expect(m.diffGap).toBeLessThan(1e-14);
        expect([m.pq[1], m.pq[2], m.pq[3]]).toBeCloseToArray(m.common.map((s, k) => s + c[k]!), 1e-14);
        expect([m.qp[1], m.qp[2], m.qp[3]]).toBeCloseToArray(m.common.map((s, k) => s - c[k]!), 1e-14);
        expect(m.pq[0]).toBe(m.qp[0]);
      }),
    );
  });

  it('q q⁻¹ = [1, (0, 0, 0)] and ‖pq‖ = ‖p‖‖q‖ for every non-zero q', () => {
    fc.assert(
      fc.property(gridQuat, nonZero, (p, q) => {
        const m = compute({ p, q });
        expect(m.qqInv).toBeCloseToArray([1, 0, 0, 0], 1e-15);
        expect(m.qqInvGap!).toBeLessThan(1e-15);
        expect(norm(m.pq)).toBeCloseTo(m.pNorm * m.qNorm, 13);
        // q⁻¹ = q̄/‖q‖², by hand
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(m.qInv).toBeCloseToArray(conjugate(q).map((x) => x / n2), { rel: 1e-15 });
      }),
    );
  });

  it('the annex’s complex-pair product equals Hamilton’s (measured gap at rounding level)', () => {
    fc.assert(
      fc.property(gridQuat, gridQuat, (p, q) => {
        const m = compute({ p, q });
        expect(m.complexPair).toBeCloseToArray(m.pq, 1e-14);
        expect(m.pairGap).toBeLessThan(1e-14);
      }),
    );
  });

  it('q p q⁻¹ rotates p⃗ as src/math’s rotatePoint does, with the angle and axis the view draws', () => {
    fc.assert(
      fc.property(gridQuat, nonZero, (p, q) => {
        const m = compute({ p, q });
        const r = rotatePoint(q, [p[1], p[2], p[3]])!;
        expect(m.qpqInv!.slice(1)).toBeCloseToArray(r, 1e-13);
        expect(m.qpqInv![0]).toBeCloseTo(p[0], 13); // the scalar part is left alone
        if (m.rotation) {
          const back = fromAxisAngle(m.rotation.axis, m.rotation.theta)!;
          expect(back).toBeCloseToArray(q.map((x) => x / norm(q)), 1e-14);
        }
      }),
    );
  });

  it('q = 0 has no inverse: null (shown —), status degenerate, and no NaN anywhere in the model', () => {
    const m = compute({ p: [1, 1, 0.5, 0], q: [0, 0, 0, 0] });
    expect(m.qInv).toBeNull();
    expect(m.qqInv).toBeNull();
    expect(m.qqInvGap).toBeNull();
    expect(m.qpqInv).toBeNull();
    expect(m.rotation).toBeNull();
    expect(lesson.status!(m, { p: [1, 1, 0.5, 0], q: [0, 0, 0, 0] })).toEqual({ kind: 'degenerate', slot: 'status-q-zero' });
    for (const x of numbers(m)) expect(Number.isFinite(x)).toBe(true);
    for (const panel of lesson.panels) {
      const v = panel.value(m);
      if (v !== null) for (const x of numbers(v)) expect(Number.isFinite(x), panel.name).toBe(true);
    }
    // p = 0 is fine: every product is 0, and q still has its inverse
    const z = compute({ p: [0, 0, 0, 0], q: [0.5, 0, 1, 1] });
    expect(z.pq).toEqual([0, 0, 0, 0]);
    expect(z.qInv).not.toBeNull();
  });

  it('parallel vector parts commute (status info), others do not', () => {
    const m = compute({ p: [1, 0.5, 1, 0], q: [0.5, 1, 2, 0] });
    expect(m.commute).toBe(true);
    expect(m.pq).toBeCloseToArray(m.qp, 1e-15);
    expect(lesson.status!(m, { p: [1, 0.5, 1, 0], q: [0.5, 1, 2, 0] })).toEqual({ kind: 'info', slot: 'status-commute' });
    fc.assert(
      fc.property(gridQuat, gridQuat, fc.integer({ min: -20, max: 20 }), (p, q, k) => {
        // q⃗ = (k/10) p⃗ (parallel) always commutes; random pairs commute exactly when p⃗∧q⃗ = 0
        const parallel: Quat = [q[0], (k / 10) * p[1], (k / 10) * p[2], (k / 10) * p[3]];
        expect(compute({ p, q: parallel }).commute).toBe(true);
        const c = cross([p[1], p[2], p[3]], [q[1], q[2], q[3]]);
        expect(compute({ p, q }).commute).toBe(Math.hypot(...c) < 1e-9);
      }),
    );
  });

  it('the model is plain, structured-cloneable data (for a scene in a worker)', () => {
    const m = compute({ p: [1, 1, 0.5, 0], q: [0.5, 0, 1, 1] });
    expect(structuredClone(m)).toEqual(m);
    const zero = compute({ p: [1, 1, 0.5, 0], q: [0, 0, 0, 0] });
    expect(structuredClone(zero)).toEqual(zero);
  });
});

describe('Hamilton’s table (hamilton.ts)', () => {
  const e = (k: Unit): Quat => [k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0, k === 3 ? 1 : 0];
  it('holds the slide’s rules: i² = j² = k² = −1, ij = −ji = k, jk = −kj = i, ki = −ik = j', () => {
    const text = (r: Unit, c: Unit) => unitText(TABLE[r]![c]!);
    expect([text(1, 1), text(2, 2), text(3, 3)]).toEqual(['−1', '−1', '−1']);
    expect([text(1, 2), text(2, 1)]).toEqual(['k', '−k']);
    expect([text(2, 3), text(3, 2)]).toEqual(['i', '−i']);
    expect([text(3, 1), text(1, 3)]).toEqual(['j', '−j']);
    for (let k = 0; k < 4; k++) expect([text(0, k as Unit), text(k as Unit, 0)]).toEqual([unitText({ sign: 1, unit: k as Unit }), unitText({ sign: 1, unit: k as Unit })]);
    expect(ruleOf(0, 2)).toBe('neutral');
    expect(ruleOf(3, 3)).toBe('square');
    expect(ruleOf(3, 1)).toBe('pair');
  });

  it('each cell is src/math’s product of the two units, and each unit gets exactly four cells', () => {
    for (let r = 0; r < 4; r++) {
      for (let c = 0; c < 4; c++) {
        const t = TABLE[r]![c]!;
        const expected = [0, 0, 0, 0];
        expected[t.unit] = t.sign;
        expect(mul(e(r as Unit), e(c as Unit))).toEqual(expected);
      }
    }
    for (let u = 0; u < 4; u++) expect(cellsOf(u as Unit)).toHaveLength(4);
  });

  it('expanding pq over the sixteen cells gives src/math’s mul (Hamilton’s rules and nothing else)', () => {
    fc.assert(
      fc.property(gridQuat, gridQuat, (p, q) => {
        expect(tableProduct(p, q)).toBeCloseToArray(mul(p, q), 1e-14);
        // a cell's term is p_r q_c with the sign of its rule
        expect(term(p, q, 1, 2)).toEqual({ value: p[1] * q[2], unit: 3 });
        expect(term(p, q, 2, 1)).toEqual({ value: -p[2] * q[1], unit: 3 });
      }),
    );
  });
});

describe('the annex’s test (annex.ts)', () => {
  it('prints exactly the digits on the slide “Quaternions : Affichage”', () => {
    const run = runAnnex();
    expect(run.qp).toEqual(PRINTED.qp);
    expect(run.result).toEqual(PRINTED.result);
    expect(run.point).toEqual(PRINTED.point);
    expect(run.gap).toBe(0);
    expect(run.lines).toEqual(PRINTED_LINES);
    expect(PRINTED_LINES).toEqual([
      'Q*P:(0.0)+(-1.4142135623730951)i+(0.7071067811865477)j+(0.7071067811865477)k',
      'Q*P*Q^1:(0.0)+(-1.0000000000000002)i+(-1.0000000000000002)j+(-1.0000000000000002)k',
      'result:(-1.0000000000000002, -1.0000000000000002, -1.0000000000000002)',
    ]);
  });

  it('the numbers are the worked example: Q·P = (0, −√2, √2/2, √2/2) and (1,1,1) goes to (−1,−1,−1)', () => {
    const { p, q, axis, theta } = annexInputs();
    // fromAxisAngle normalises the axis with Math.hypot: one unit in the last place apart
    expect(q).toBeCloseToArray(fromAxisAngle(axis, theta)!, 2.3e-16);
    expect(mul(q, p)).toBeCloseToArray([0, -Math.SQRT2, Math.SQRT1_2, Math.SQRT1_2], 1e-15);
    expect(rotatePoint(q, [1, 1, 1])).toBeCloseToArray([-1, -1, -1], 1e-15);
    // src/math's inverse rounds differently from the Python class, by a few units in the last place only
    expect(annexInverse(q)).toBeCloseToArray(inverse(q)!, 1e-15);
    expect(annexInverse([0, 0, 0, 0])).toBeNull();
  });

  it('formats floats as Python’s str() does', () => {
    expect([pyFloat(0), pyFloat(-0), pyFloat(-1), pyFloat(0.5), pyFloat(6.123233995736766e-17)]).toEqual(['0.0', '-0.0', '-1.0', '0.5', '6.123233995736766e-17']);
    expect(printLines([1, 0, 0, 0], [0, 1, 2, 3], [1, 2, 3])[2]).toBe('result:(1.0, 2.0, 3.0)');
  });

  it('with the annex preset on the 0.01 grid, q p q⁻¹ is still (−1, −1, −1) and qp is Q·P scaled by ‖q‖', () => {
    const preset = PRESETS.find((x) => x.id === 'annex')!;
    const m = compute({ p: preset.p, q: preset.q });
    expect(m.qpqInv).toBeCloseToArray([0, -1, -1, -1], 1e-15);
    expect(m.qp).toBeCloseToArray(PRINTED.qp.map((x) => x * m.qNorm), 1e-15);
    expect(m.qNorm).toBeCloseTo(0.71 * Math.SQRT2, 15);
  });
});

describe('quaternion-algebra declaration', () => {
  it('its examples are on the controls’ grid and do what their names say', () => {
    for (const preset of PRESETS) {
      expect(clampValue(pSpec, preset.p), preset.id).toEqual(preset.p);
      expect(clampValue(qSpec, preset.q), preset.id).toEqual(preset.q);
    }
    const at = (id: string): AlgebraModel => {
      const x = PRESETS.find((s) => s.id === id)!;
      return compute({ p: x.p, q: x.q });
    };
    expect(at('ij').pq).toEqual([0, 0, 0, 1]);
    expect(at('ij').qp).toEqual([0, 0, 0, -1]);
    expect(at('parallel').commute).toBe(true);
    expect(at('unit').qInv).toBeCloseToArray(at('unit').qConj, 1e-15);
    expect(at('zero').qInv).toBeNull();
  });

  it('the exercises are met by their intended answers and not by others', () => {
    const [ji, commute, unit, difference] = lesson.exercises;
    if (ji?.kind !== 'choice' || difference?.kind !== 'choice') throw new Error('choice exercises expected');
    if (commute?.kind !== 'state' || unit?.kind !== 'state') throw new Error('state exercises expected');
    // ji = −k: row j, column i of the table
    expect(unitText(TABLE[2]![1]!)).toBe('−k');
    expect(ji.answer).toBe('minus-k');
    // pq − qp has scalar part 0 always
    expect(difference.answer).toBe('pure');
    const check = (ex: typeof commute, p: Quat, q: Quat) => ex.check({ p, q }, compute({ p, q }));
    const p0: Quat = [1, 0.5, 0.5, 1.5]; // the default p
    // q⃗ a multiple of p⃗ = (0.5, 0.5, 1.5), any q0
    expect(check(commute, p0, [0.3, 0.2, 0.2, 0.6])).toBe(true);
    expect(check(commute, p0, [-2, -0.5, -0.5, -1.5])).toBe(true);
    expect(check(commute, p0, [0.5, 0, 0, 0])).toBe(false); // q⃗ = 0: commutes, but trivially
    expect(check(commute, p0, [0.5, -0.5, 1, 0.5])).toBe(false); // the default q
    expect(check(commute, [1, 0.5, 1, 0], [0.5, 1, 2, 0])).toBe(false); // parallel, but p was changed
    // no example button answers either exercise
    for (const x of PRESETS) expect(check(commute, x.p, x.q) || check(unit, x.p, x.q), x.id).toBe(false);
    expect(check(unit, p0, [0.5, 0.5, 0.5, 0.5])).toBe(true);
    expect(check(unit, p0, [0.1, -0.1, 0.7, 0.7])).toBe(true);
    expect(check(unit, p0, [0.2, 0.4, -0.4, 0.8])).toBe(true);
    expect(check(unit, p0, [0.6, 0, 0.8, 0])).toBe(false); // unit, but two components are 0
    expect(check(unit, p0, [-1, 0, 0, 0])).toBe(false);
    expect(check(unit, p0, [0.5, 0.5, 0.5, 0.51])).toBe(false);
    expect(check(unit, p0, [0, 0, 0, 0])).toBe(false);
  });

  it('its parameters round-trip through the URL; the zero quaternion is a valid value', () => {
    fc.assert(
      fc.property(gridQuat, gridQuat, (p, q) => {
        const back = parseParams(lesson.params, serializeParams(lesson.params, { p, q }));
        expect(back.values).toEqual({ p, q });
        expect(back.notices).toEqual([]);
      }),
    );
    expect(defaults(lesson.params)).toEqual({ p: [1, 0.5, 0.5, 1.5], q: [0.5, -0.5, 1, 0.5] });
    expect(parseParams(lesson.params, 'q=0,0,0,0').notices).toEqual([]);
  });

  it('writes p and q both ways, [q0, q⃗] and q0 + q1 i + q2 j + q3 k, and as the annex’s pair', () => {
    expect(bracketText([1, 1, 0.5, 0], 'en')).toBe('[1, (1, 0.50, 0)]');
    expect(bracketText([1, 1, 0.5, 0], 'fr')).toBe('[1\u202f; (1\u202f; 0,50\u202f; 0)]'); // French: decimal comma
    expect(hamiltonText([1, 1, 0.5, 0], 'en')).toBe('1 + i + 0.50 j');
    expect(hamiltonText([1, 1, 0.5, 0], 'fr')).toBe('1 + i + 0,50 j');
    expect(hamiltonText([0, -1, 0, 2], 'en')).toBe('−i + 2 k');
    expect(hamiltonText([0, 0, 0, 0], 'en')).toBe('0');
    expect(hamiltonText([-0.5, 0, 0, -1], 'en')).toBe('−0.50 − k');
    expect(pairText([1, 1, 0.5, -2], 'en')).toBe('a = 1 + 1 i, b = 0.50 − 2 i');
    expect(pairText([1, 1, 0.5, -2], 'fr')).toBe('a = 1 + 1 i\u202f; b = 0,50 − 2 i');
  });
});
