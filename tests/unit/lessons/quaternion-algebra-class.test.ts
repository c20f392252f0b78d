// The rest of the annex's class ("Quaternions : Classe": __abs__, inverse, __div__, __pow__), ported
// in lessons/quaternion-algebra/annex.ts, against the class itself: every expected string below is
// what `python3 tests/support/annex_class.py` prints (Python 3.11.7; the slide's class with its
// accessors and __truediv__ = __div__), digit for digit, and against src/math's divide and power.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  annexAbs, annexDivide, annexInputs, annexInverse, annexPower, classLines, printLines, printQuaternion, PRINTED_LINES, pyFloat,
} from '../../../lessons/quaternion-algebra/annex';
import { compute } from '../../../lessons/quaternion-algebra/lesson';
import { complexPairMul, divide, inverse, mul, norm, power, vectorPart } from '../../../src/math/quaternion';
import type { Quat } from '../../../src/math/types';

const component = fc.integer({ min: -200, max: 200 }).map((k) => k / 100);
const gridQuat: fc.Arbitrary<Quat> = fc.tuple(component, component, component, component);
const nonZero = gridQuat.filter((q) => q.some((x) => x !== 0));

describe('the annex’s class, its own test (slides "Quaternions : Tests", "Quaternions : Affichage")', () => {
  const { p, q } = annexInputs();
  const qp = complexPairMul(q, p);

  it('Q*P, Q*P*Q^1 and result print the slide’s lines, 1.0000000000000002 included', () => {
    const result = complexPairMul(qp, annexInverse(q)!);
    expect(printLines(qp, result, vectorPart(result))).toEqual(PRINTED_LINES);
    expect(PRINTED_LINES).toEqual([
      'Q*P:(0.0)+(-1.4142135623730951)i+(0.7071067811865477)j+(0.7071067811865477)k',
      'Q*P*Q^1:(0.0)+(-1.0000000000000002)i+(-1.0000000000000002)j+(-1.0000000000000002)k',
      'result:(-1.0000000000000002, -1.0000000000000002, -1.0000000000000002)',
    ]);
  });

  it('abs, inverse, / and ** on the test’s P and Q print what Python prints', () => {
    expect(pyFloat(annexAbs(p))).toBe('1.7320508075688774'); // hypot(1, √2 rounded): one ulp above √3's 1.7320508075688772
    expect(pyFloat(annexAbs(q))).toBe('1.0');
    expect(printQuaternion(annexInverse(q)!)).toBe('(6.123233995736766e-17)+(-0.0)i+(0.7071067811865476)j+(-0.7071067811865476)k');
    // (Q*P)/Q is Q*P*Q^1 written with the class's division: the same digits as the slide's line
    expect(printQuaternion(annexDivide(qp, q)!)).toBe('(0.0)+(-1.0000000000000002)i+(-1.0000000000000002)j+(-1.0000000000000002)k');
    expect(printQuaternion(annexPower(q, 2) as Quat)).toBe('(-1.0000000000000002)+(0.0)i+(-8.659560562354934e-17)j+(8.659560562354934e-17)k');
    expect(annexPower(q, -1)).toBe(1); // the loop runs zero times: Python's q**-1 is the integer 1
  });
});

describe('classLines: the page’s Python session on p and q', () => {
  it('the lesson’s default p and q', () => {
    expect(classLines([1, 0.5, 0.5, 1.5], [0.5, -0.5, 1, 0.5])).toEqual([
      '>>> abs(q)', '1.3228756555322954',
      '>>> q.inverse()', '(0.2857142857142857)+(0.2857142857142857)i+(-0.5714285714285714)j+(-0.2857142857142857)k',
      '>>> p/q', '(0.857142857142857)+(1.1428571428571428)i+(0.14285714285714285)j+(-0.2857142857142857)k',
      '>>> (p/q)*q', '(0.9999999999999999)+(0.5)i+(0.4999999999999999)j+(1.4999999999999998)k',
      '>>> q**2', '(-1.25)+(-0.5)i+(1.0)j+(0.5)k',
      '>>> q**3', '(-2.125)+(0.375)i+(-0.75)j+(-0.375)k',
      '>>> q**0', '1',
    ]);
  });

  it('q = 0: the errors Python raises', () => {
    expect(classLines([1, 0.5, 0.5, 1.5], [0, 0, 0, 0])).toEqual([
      '>>> abs(q)', '0.0',
      '>>> q.inverse()', 'ZeroDivisionError: complex division by zero',
      '>>> p/q', 'ZeroDivisionError: float division by zero',
      '>>> (p/q)*q', 'ZeroDivisionError: float division by zero',
      '>>> q**2', '(0.0)+(0.0)i+(0.0)j+(0.0)k',
      '>>> q**3', '(0.0)+(0.0)i+(0.0)j+(0.0)k',
      '>>> q**0', '1',
    ]);
  });

  it('the example button "the annex’s p and q" (√2/2 rounded to 0.71)', () => {
    expect(classLines([0, 1, 1, 1], [0, 0, -0.71, 0.71])).toEqual([
      '>>> abs(q)', '1.0040916292848974',
      '>>> q.inverse()', '(0.0)+(-0.0)i+(0.7042253521126762)j+(-0.7042253521126762)k',
      '>>> p/q', '(0.0)+(-1.4084507042253525)i+(0.7042253521126762)j+(0.7042253521126762)k',
      '>>> (p/q)*q', '(0.0)+(1.0000000000000002)i+(1.0000000000000002)j+(1.0000000000000002)k',
      '>>> q**2', '(-1.0082)+(0.0)i+(0.0)j+(0.0)k',
      '>>> q**3', '(-0.0)+(0.0)i+(0.715822)j+(-0.715822)k',
      '>>> q**0', '1',
    ]);
  });

  it('the model carries the session of its own p and q', () => {
    const p: Quat = [1, 0.5, 0.5, 1.5];
    const q: Quat = [0.6, 0, 0.8, 0];
    expect(compute({ p, q }).classLines).toEqual(classLines(p, q));
  });
});

describe('the port agrees with src/math (abs = norm, / = divide, ** = power)', () => {
  it('to rounding, on the controls’ grid', () => {
    fc.assert(
      fc.property(gridQuat, nonZero, fc.integer({ min: 0, max: 5 }), (p, q, n) => {
        expect(annexAbs(q)).toBeCloseTo(norm(q), 12);
        expect(annexInverse(q)!).toBeCloseToArray(inverse(q)!, 1e-12);
        expect(annexDivide(p, q)!).toBeCloseToArray(divide(p, q)!, 1e-12);
        const scale = Math.max(1, norm(q) ** n);
        if (n > 0) expect(annexPower(q, n) as Quat).toBeCloseToArray(power(q, n)!, 1e-12 * scale);
        else expect(power(q, n)).toEqual([1, 0, 0, 0]);
      }),
    );
  });

  it('the annex divides on the right: p/q is p q⁻¹, and differs from q⁻¹ p when p⃗ ∧ q⃗ ≠ 0', () => {
    const p: Quat = [1, 0.5, 0.5, 1.5];
    const q: Quat = [0.5, -0.5, 1, 0.5];
    expect(annexDivide(p, q)!).toBeCloseToArray(mul(p, inverse(q)!), 1e-15);
    const left = mul(inverse(q)!, p);
    expect(Math.max(...annexDivide(p, q)!.map((x, k) => Math.abs(x - left[k]!)))).toBeGreaterThan(0.5);
  });
});

describe('pyFloat writes floats as Python’s repr does', () => {
  it('exponents below 1e-4 and from 1e16, two digits at least', () => {
    expect([1.5e-5, 1e-4, 0.00012, 1e16, 123456789012345680000, 1e300, -2.5e-7].map(pyFloat)).toEqual([
      '1.5e-05', '0.0001', '0.00012', '1e+16', '1.2345678901234568e+20', '1e+300', '-2.5e-07',
    ]);
  });
});
