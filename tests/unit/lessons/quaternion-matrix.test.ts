// The quaternion ⇄ matrix lesson's compute, against src/math, against three.js (x, y, z, w order)
// and against hand computations of the slides' formulas.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from 'three';
import lesson, { compute, matrixFromColumns, orthonormality, params, status, type Params, type QuaternionMatrixModel } from '../../../lessons/quaternion-matrix/lesson';
import { caseLines, caseQuaternion, CASES, distanceUpToSign, halfTurnSweep, SWEEP_DELTAS } from '../../../lessons/quaternion-matrix/cases';
import { fromMatrix, normalize, toMatrix } from '../../../src/math/quaternion';
import { transformPoint } from '../../../src/math/mat4';
import { defaults, parseParams, serializeParams } from '../../../src/kit/params';
import { formatNumber } from '../../../src/kit/format';
import { deltaText } from '../../../lessons/quaternion-matrix/card';
import type { Quat, Vec3 } from '../../../src/math/types';

const rad = Math.PI / 180;
const base = defaults(params) as unknown as Params;
const withParams = (p: Partial<Params>): Params => ({ ...base, ...p });
const block = (m: Float64Array) => [0, 1, 2, 4, 5, 6, 8, 9, 10].map((k) => m[k]!);
/** three.js's rotation matrix of a unit quaternion given scalar first, as our column-major array. */
const threeMatrix = (q: Quat) => new Matrix4().makeRotationFromQuaternion(new Quaternion(q[1], q[2], q[3], q[0])).elements;

const quatArb = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.integer({ min: -2000, max: 2000 })))
  .filter((xs) => xs.some((x) => x !== 0))
  .map((xs) => xs.map((x) => x / 1000) as unknown as Quat);

/** Every number anywhere in the model (typed arrays, arrays, objects). */
function numbersOf(x: unknown, out: number[] = []): number[] {
  if (typeof x === 'number') out.push(x);
  else if (x instanceof Float64Array || Array.isArray(x)) for (const v of x) numbersOf(v, out);
  else if (x && typeof x === 'object') for (const v of Object.values(x)) numbersOf(v, out);
  return out;
}

describe('q → M: the slide’s general form', () => {
  it('M is toMatrix(q); for any non-zero q its block is ‖q‖² times three.js’s rotation of q/‖q‖ and M44 = ‖q‖²', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const m = compute(withParams({ mode: 'quaternion', q }));
        const n2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
        expect(m.M).toBeCloseToArray(toMatrix(q), 0);
        const unit = normalize(q)!;
        const e = threeMatrix(unit);
        expect(block(m.M)).toBeCloseToArray(block(Float64Array.from(e)).map((x) => x * n2), 1e-14 * Math.max(1, n2));
        expect(m.M[15]).toBeCloseTo(n2, 14);
        expect(m.normSq).toBeCloseTo(n2, 14);
        // as a homogeneous matrix it is the rotation: transformPoint divides by w
        const p: Vec3 = [0.3, -1.2, 2];
        expect(transformPoint(m.M, p)).toBeCloseToArray(new Vector3(...p).applyQuaternion(new Quaternion(unit[1], unit[2], unit[3], unit[0])).toArray(), 1e-13);
        expect(m.R).toBeCloseToArray(threeMatrix(unit), 1e-14);
      }),
    );
  });

  it('the default q = [0.9, −0.3, 0.1, 0.3] gives the matrix worked by hand from the slide’s entries', () => {
    const m = compute(base);
    // M11 = q0² + q1² − q2² − q3² = .81 + .09 − .01 − .09 = .8; M12 = 2q1q2 − 2q0q3 = −.06 − .54 = −.6;
    // M13 = 2q1q3 + 2q0q2 = −.18 + .18 = 0; M21 = 2q1q2 + 2q0q3 = −.06 + .54 = .48; …
    const rows = [
      [0.8, -0.6, 0, 0],
      [0.48, 0.64, 0.6, 0],
      [-0.36, -0.48, 0.8, 0],
      [0, 0, 0, 1],
    ];
    const colMajor = [0, 1, 2, 3].flatMap((j) => rows.map((r) => r[j]!));
    expect(m.M).toBeCloseToArray(colMajor, 1e-15);
    expect(m.candidates).toBeCloseToArray([2.24, 0.8, 0.64, 0.8], 1e-15);
    expect(m.pivot).toBe('trace');
    expect(m.qBack).toBeCloseToArray([0.9, -0.3, 0.1, 0.3], 1e-15);
    expect(m.angle! / rad).toBeCloseTo((2 * Math.acos(0.9)) / rad, 12);
    expect(status(m)).toBeNull();
  });

  it('q = [2, 0, 0, 0] gives 4·I₄ (exercise 4’s answer), still the identity transformation', () => {
    const m = compute(withParams({ mode: 'quaternion', q: [2, 0, 0, 0] }));
    expect(m.M).toBeCloseToArray([4, 0, 0, 0, 0, 4, 0, 0, 0, 0, 4, 0, 0, 0, 0, 4], 0);
    expect(m.qBack).toBeCloseToArray([1, 0, 0, 0], 0);
    expect(status(m)).toEqual({ kind: 'info', slot: 'status-non-unit' });
    const ex = lesson.exercises.find((e) => e.id === 'scale')!;
    expect(ex.kind === 'choice' && ex.answer).toBe('four');
  });
});

describe('M → q: the four cases', () => {
  it('the round trip gives q/‖q‖ or its opposite, with the pivot component positive; sign says which', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const m = compute(withParams({ mode: 'quaternion', q }));
        const unit = normalize(q)!;
        expect(m.roundTrip!).toBeLessThan(1e-15);
        expect(m.errPivot!).toBeLessThan(1e-15);
        const k = { trace: 0, M11: 1, M22: 2, M33: 3 }[m.pivot!];
        expect(m.qBack![k]).toBeGreaterThan(0);
        expect(m.qBack).toBeCloseToArray(unit.map((x) => x * m.sign!), 1e-15);
        expect(m.sign).toBe(unit[k]! > 0 ? 1 : -1);
      }),
    );
  });

  it('the pivot is the largest component of q in size (the argument of the text)', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const unit = normalize(q)!;
        const sizes = unit.map(Math.abs);
        const largest = Math.max(...sizes);
        // only when the largest is clear of the others (a tie may go either way by rounding)
        fc.pre(sizes.filter((s) => s > largest - 1e-9).length === 1);
        const m = compute(withParams({ mode: 'quaternion', q }));
        expect(m.pivot).toBe(CASES[sizes.indexOf(largest)]);
      }),
    );
  });

  it('caseQuaternion of the pivot case is fromMatrix’s answer to the last bit; every case agrees up to sign on a rotation', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const R = toMatrix(normalize(q)!);
        const { q: qm, pivot } = fromMatrix(R)!;
        expect(caseQuaternion(R, pivot)).toEqual(qm);
        for (const c of CASES) {
          const byCase = caseQuaternion(R, c);
          // a case whose component is not tiny gives the same rotation
          if (byCase && Math.abs(byCase[{ trace: 0, M11: 1, M22: 2, M33: 3 }[c]]) > 0.1) expect(distanceUpToSign(byCase, qm)).toBeLessThan(1e-14);
        }
      }),
    );
  });

  it('the case lines substitute the entries and end on the components of qBack', () => {
    const m = compute(base);
    const lines = caseLines(m.R!, 'trace', (x) => String(x));
    expect(lines.map((l) => l.component)).toEqual([0, 1, 2, 3]);
    expect(lines[0]!.numbers).toBe(`½√(${m.candidates![0]} + 1)`);
    expect(lines[1]!.numbers).toBe(`(${m.R![6]} − ${m.R![9]}) / (4 × ${m.qBack![0]})`);
    expect(lines[1]!.formula).toBe('(M₃₂ − M₂₃) / 4q₀');
    expect(lines.map((l) => l.value)).toEqual([...m.qBack!]);
    const m22 = caseLines(m.R!, 'M22', (x) => String(x));
    expect(m22[0]!.formula).toBe('½√(2M₂₂ − Trace + 1)');
    expect(m22.map((l) => l.component)).toEqual([2, 0, 1, 3]);
    // a negative entry is parenthesised after an operator, but not a tiny one printed as 0
    const half = compute(withParams({ mode: 'axis', axis: [0, -1, 1], theta: 180 })).R!;
    const printed = caseLines(half, 'M22', (x) => formatNumber(x, 4));
    expect(printed[0]!.numbers).toBe('½√(2 × 0 − (−1) + 1)');
    expect(printed.map((l) => l.numbers).join(' ')).not.toMatch(/\(0\)/);
  });

  it('the annex’s example: π about (0, −√2/2, √2/2) takes the M22 case, maps (1,1,1) to (−1,−1,−1), and the Trace case fails', () => {
    const m = compute(withParams({ mode: 'axis', axis: [0, -1, 1], theta: 180 }));
    const s = Math.SQRT1_2;
    expect(m.q).toBeCloseToArray([0, 0, -s, s], 1e-15);
    expect(transformPoint(m.M, [1, 1, 1])).toBeCloseToArray([-1, -1, -1], 1e-15);
    // Trace = −1, M11 = −1, M22 = M33 = 0: the tie goes to M22, the earlier in the slide's order
    expect(m.candidates).toBeCloseToArray([-1, -1, 0, 0], 1e-15);
    expect(m.pivot).toBe('M22');
    expect(m.errPivot!).toBeLessThan(1e-15);
    expect(m.qTrace === null || m.errTrace! > 0.1).toBe(true);
    expect(status(m)).toEqual({ kind: 'info', slot: 'status-half-turn' });
  });

  it('a half-turn about k takes the M33 case (exercise 2’s answer)', () => {
    const m = compute(withParams({ mode: 'axis', axis: [0, 0, 1], theta: 180 }));
    expect(m.candidates).toBeCloseToArray([-1, -1, -1, 1], 1e-15);
    expect(m.pivot).toBe('M33');
    const ex = lesson.exercises.find((e) => e.id === 'half-turn-k')!;
    expect(ex.kind === 'choice' && ex.answer).toBe(m.pivot);
  });
});

describe('the other inputs', () => {
  it('axis and angle: q is three.js’s setFromAxisAngle, scalar first', () => {
    const arb = fc.record({
      axis: fc.tuple(fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 })).filter((a) => a.some((x) => x !== 0)),
      theta: fc.integer({ min: -36000, max: 36000 }).map((x) => x / 100),
    });
    fc.assert(
      fc.property(arb, ({ axis, theta }) => {
        const a = axis.map((x) => x / 100) as unknown as Vec3;
        const m = compute(withParams({ mode: 'axis', axis: a, theta }));
        const t = new Quaternion().setFromAxisAngle(new Vector3(...a).normalize(), theta * rad);
        expect(m.q).toBeCloseToArray([t.w, t.x, t.y, t.z], 1e-15);
        expect(block(m.M)).toBeCloseToArray(block(Float64Array.from(threeMatrix(m.q!))), 1e-14);
      }),
    );
  });

  it('pitch, yaw, roll: the matrix is R_y(pitch)·R_z(yaw)·R_x(roll) (roll first), from three.js’s elementary rotations', () => {
    const angle = fc.integer({ min: -1800, max: 1800 }).map((x) => x / 10);
    fc.assert(
      fc.property(angle, angle, angle, (pitch, yaw, roll) => {
        const m = compute(withParams({ mode: 'euler', pitch, yaw, roll }));
        const e = new Matrix4().makeRotationY(pitch * rad).multiply(new Matrix4().makeRotationZ(yaw * rad)).multiply(new Matrix4().makeRotationX(roll * rad)).elements;
        expect(m.M).toBeCloseToArray(e, 1e-14);
      }),
    );
  });

  it('a typed matrix: the default columns (120° about (1,1,1)) give q = ½(1, 1, 1, 1), worked by hand', () => {
    const m = compute(withParams({ mode: 'matrix' }));
    // Trace = M11 = M22 = M33 = 0: a four-way tie, the Trace case; q0 = ½√1, q1 = (M32 − M23)/2 = (1 − 0)/2 …
    expect(m.candidates).toEqual([0, 0, 0, 0]);
    expect(m.pivot).toBe('trace');
    expect(m.q).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(m.qBack).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(m.roundTrip).toBe(0);
    expect(m.errTrace).toBeNull(); // no true q is known for a typed matrix
    expect(m.angle! / rad).toBeCloseTo(120, 12);
  });

  it('a typed rotation rounded to four decimals is accepted and found to about 10⁻⁴', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const unit = normalize(q)!;
        const e = threeMatrix(unit);
        const col = (j: number) => [0, 1, 2].map((i) => Math.round(e[j * 4 + i]! * 1e4) / 1e4) as unknown as Vec3;
        const m = compute(withParams({ mode: 'matrix', c1: col(0), c2: col(1), c3: col(2) }));
        expect(m.problem).toBeNull();
        expect(distanceUpToSign(m.q!, unit)).toBeLessThan(5e-4);
        expect(m.roundTrip!).toBeLessThan(5e-4);
      }),
    );
  });

  it('a typed matrix that is not a rotation is refused, with the reason, and nothing reads NaN', () => {
    const stretched = compute(withParams({ mode: 'matrix', c1: [0, 1.2, 0] }));
    expect(stretched.problem).toBe('not-orthonormal');
    expect(stretched.qBack).toBeNull();
    expect(stretched.q).toBeNull();
    expect(stretched.orthoError).toBeCloseTo(0.44, 12);
    expect(status(stretched)).toEqual({ kind: 'degenerate', slot: 'status-not-orthonormal' });
    const mirror = compute(withParams({ mode: 'matrix', c1: [0, -1, 0] }));
    expect(mirror.problem).toBe('mirror');
    expect(mirror.det).toBe(-1);
    expect(status(mirror)).toEqual({ kind: 'degenerate', slot: 'status-mirror' });
    for (const m of [stretched, mirror]) expect(numbersOf(m).every(Number.isFinite)).toBe(true);
  });

  it('orthonormality agrees with isRotationMatrix’s verdict at the typed tolerance', () => {
    const m = matrixFromColumns([0.6, 0.8, 0], [-0.8, 0.6, 0], [0, 0, 1]);
    expect(orthonormality(m)).toEqual({ det: 1, orthoError: expect.any(Number) });
    expect(orthonormality(m).orthoError).toBeLessThan(1e-15);
  });

  it('an axis from the URL keeps its direction: axis=1,2,2 is the unit axis (1, 2, 2)/3, not clamped to (1, 1, 1)', () => {
    const read = parseParams(params, 'mode=axis&axis=1,2,2&theta=90');
    expect(read.notices).toEqual([]);
    const m = compute(read.values as unknown as Params);
    const s = Math.sin(Math.PI / 4);
    expect(m.q![0]).toBeCloseTo(Math.cos(Math.PI / 4), 12);
    [1 / 3, 2 / 3, 2 / 3].forEach((a, k) => expect(m.q![k + 1]).toBeCloseTo(s * a, 12));
  });

  it('the zero quaternion and the zero axis are degenerate: M is the zero matrix, no quaternion, no NaN', () => {
    const zero = compute(withParams({ mode: 'quaternion', q: [0, 0, 0, 0] }));
    expect(zero.problem).toBe('zero-q');
    expect(zero.M).toBeCloseToArray(new Float64Array(16), 0);
    expect(zero.normSq).toBe(0);
    expect([zero.q, zero.qBack, zero.R, zero.rotation, zero.pivot]).toEqual([null, null, null, null, null]);
    expect(status(zero)).toEqual({ kind: 'degenerate', slot: 'status-zero-q' });
    const noAxis = compute(withParams({ mode: 'axis', axis: [0, 0, 0] }));
    expect(noAxis.problem).toBe('zero-axis');
    expect(status(noAxis)).toEqual({ kind: 'degenerate', slot: 'status-zero-axis' });
    for (const m of [zero, noAxis]) expect(numbersOf(m).every(Number.isFinite)).toBe(true);
  });
});

describe('precision near a half-turn', () => {
  const axisArb = fc.tuple(fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 }), fc.integer({ min: -100, max: 100 }))
    .filter((a) => a.some((x) => x !== 0))
    .map((a) => a.map((x) => x / 100) as unknown as Vec3);

  it('the pivot stays at rounding level at every δ; the Trace case loses its digits as δ → 0', () => {
    fc.assert(
      fc.property(axisArb, (axis) => {
        const rows = halfTurnSweep(axis);
        expect(rows.map((r) => r.delta)).toEqual([...SWEEP_DELTAS]);
        for (const r of rows) expect(r.errPivot!).toBeLessThan(1e-15);
        // 170°: both fine
        expect(rows[0]!.errTrace!).toBeLessThan(1e-13);
        // δ = 10⁻⁶°: q0² ≈ 8·10⁻¹⁷ is below the rounding of Trace + 1: nothing is left (or it divides by 0)
        const late = rows.find((r) => r.delta === 1e-6)!;
        expect(late.errTrace === null || late.errTrace > 1e-6).toBe(true);
        // the true q0 = sin(δ/2)
        for (const r of rows.slice(0, -1)) expect(r.q0!).toBeCloseTo(Math.sin((r.delta * rad) / 2), 15);
      }),
    );
  });

  it('the live errors measure the current rotation: fine at 90°, off at 179.99° for the Trace case only', () => {
    const at = (theta: number) => compute(withParams({ mode: 'axis', axis: [0.3, 0.5, -0.8], theta }));
    expect(at(90).errTrace!).toBeLessThan(1e-15);
    expect(at(179.99).errTrace!).toBeGreaterThan(1e-11);
    expect(at(179.99).errPivot!).toBeLessThan(1e-15);
    expect(status(at(179.99))).toEqual({ kind: 'info', slot: 'status-half-turn' });
    expect(status(at(90))).toBeNull();
  });
});

describe('the lesson as a page', () => {
  it('its model is plain, structured-cloneable data (the scene may live in a worker)', () => {
    for (const p of [base, withParams({ mode: 'matrix' }), withParams({ mode: 'quaternion', q: [0, 0, 0, 0] })]) {
      const m = compute(p);
      expect(structuredClone(m)).toEqual(m);
    }
  });

  it('every parameter survives the URL, the typed matrix included', () => {
    const p = withParams({ mode: 'matrix', c1: [0.6, 0.8, 0], c2: [-0.8, 0.6, 0], c3: [0, 0, 1], theta: 179.99 });
    const back = parseParams(params, serializeParams(params, p as never)).values as unknown as Params;
    expect(back).toEqual(p);
  });

  it('the exercises are met by their intended answers and not by the default', () => {
    const state = (id: string) => {
      const ex = lesson.exercises.find((e) => e.id === id)!;
      if (ex.kind !== 'state') throw new Error('a state exercise');
      return (p: Params) => ex.check(p as never, compute(p) as QuaternionMatrixModel);
    };
    const minus = state('minus-q');
    expect(minus(base)).toBe(false);
    expect(minus(withParams({ mode: 'quaternion', q: [-0.8, 0.2, -0.4, -0.4] }))).toBe(true);
    expect(minus(withParams({ mode: 'axis', axis: [0, 0, 1], theta: 300 }))).toBe(true);
    const m22 = state('pivot-M22');
    expect(m22(base)).toBe(false);
    expect(m22(withParams({ mode: 'axis', axis: [0, 1, 0], theta: 170 }))).toBe(true);
    expect(m22(withParams({ mode: 'matrix', c1: [0, 1.2, 0] }))).toBe(false);
  });
});

describe('the study table’s δ column', () => {
  it('writes each δ of the sweep with the page’s decimal mark: 0,1° in French, 0.1° in English', () => {
    expect(SWEEP_DELTAS.map((d) => deltaText(d, 'fr'))).toEqual(['10°', '1°', '0,1°', '0,01°', '10⁻³°', '10⁻⁴°', '10⁻⁵°', '10⁻⁶°', '10⁻⁷°', '0']);
    expect(SWEEP_DELTAS.map((d) => deltaText(d, 'en')).slice(0, 5)).toEqual(['10°', '1°', '0.1°', '0.01°', '10⁻³°']);
  });
});
