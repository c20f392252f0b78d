/**
 * The annex's Python class and test ("Quaternions : Classe", "Quaternions : Tests",
 * "Quaternions : Affichage"), ported line for line so that the page can print the same digits.
 *
 * The class keeps a quaternion as two complex numbers, q = a + b j with a = q0 + q1 i,
 * b = q2 + q3 i. Its product is src/math's `complexPairMul` (c = a a' − b conj(b'),
 * d = a b' + b conj(a')): the same float operations as Python's complex arithmetic.
 * Its inverse is NOT src/math's `inverse`: Python divides conj(q) by abs(q)**2 with
 * abs(q) = hypot(abs(a), abs(b)), where src/math divides twice by ‖q‖ (no underflow for tiny q).
 * Both are correct; they differ by one rounding (4e-16 here), so the port keeps Python's order
 * to print the slide's last digits.
 * Python's abs() and math.hypot are correctly rounded; V8's Math.hypot is not always (it gives
 * 1.0000000000000002 for |−√2/2 + √2/2 i|, where Python gives 1.0), so the port takes a
 * two-term hypot as √(x² + y²), which rounds like Python's for the annex's numbers (and cannot
 * overflow for numbers of this size).
 * The rest of the class (`__abs__`, `__rmul__`, `__div__`, `__pow__`) is ported the same way, and
 * `classLines` prints what a Python session would print for the page's p and q.
 */
import { complexPairMul, fromComplexPair, toComplexPair, vectorPart, type Complex } from '../../src/math/quaternion';
import type { Quat, Vec3 } from '../../src/math/types';

/** hypot(x, y) as √(x² + y²): see the header (why not Math.hypot). */
export const hypot2 = (x: number, y: number): number => Math.sqrt(x * x + y * y);

/** The annex's `inverse`: conjugate, then a and b divided by abs(self)**2. */
export function annexInverse(q: Quat): Quat | null {
  const { a, b } = toComplexPair(q);
  const abs = hypot2(hypot2(a.re, a.im), hypot2(b.re, b.im));
  const n2 = abs ** 2;
  if (!(n2 > 0) || !Number.isFinite(n2)) return null;
  // conjugate(): (conj(a), −b); Python's complex / float divides each part by the float
  return fromComplexPair({ a: { re: a.re / n2, im: -a.im / n2 }, b: { re: -b.re / n2, im: -b.im / n2 } });
}

// Python's complex times a real k: k becomes complex(k, 0) and the full product is taken
// (CPython's _Py_c_prod), which decides the sign of the zeros it prints.
const timesReal = (z: Complex, k: number): Complex => ({ re: z.re * k - z.im * 0, im: z.re * 0 + z.im * k });

/** The annex's `__abs__`: hypot(abs(a), abs(b)), the module ‖q‖ (src/math's `norm`) in Python's order. */
export function annexAbs(q: Quat): number {
  const { a, b } = toComplexPair(q);
  return hypot2(hypot2(a.re, a.im), hypot2(b.re, b.im));
}

/** The annex's `__rmul__`: k·q as Quaternion(a*k, b*k). */
export function annexScale(q: Quat, k: number): Quat {
  const { a, b } = toComplexPair(q);
  return fromComplexPair({ a: timesReal(a, k), b: timesReal(b, k) });
}

/**
 * The annex's `__div__`: `self*(1./abs(other)**2*other.conjugate())`, i.e. p q̄/‖q‖² = p q⁻¹
 * (the divisor on the right: src/math's `divide`).
 * @returns null where Python raises ZeroDivisionError (abs(q) = 0)
 */
export function annexDivide(p: Quat, q: Quat): Quat | null {
  const n2 = annexAbs(q) ** 2;
  if (!(n2 > 0) || !Number.isFinite(n2)) return null;
  const { a, b } = toComplexPair(q);
  const conj = fromComplexPair({ a: { re: a.re, im: -a.im }, b: { re: -b.re, im: -b.im } });
  return complexPairMul(p, annexScale(conj, 1 / n2));
}

/**
 * The annex's `__pow__`: `r=1` then n times `r=r*self`. The first `1*self` is `__rmul__`, the
 * others `__mul__`. For n ≤ 0 the loop never runs and Python returns the integer 1, not a
 * quaternion (so q**-1 is 1, not q⁻¹): the port returns the number 1 there too.
 */
export function annexPower(q: Quat, n: number): Quat | 1 {
  let r: Quat | 1 = 1;
  for (let k = 0; k < n; k++) r = r === 1 ? annexScale(q, 1) : complexPairMul(r, q);
  return r;
}

/** The test's inputs, computed as the annex computes them. */
export function annexInputs(): { p: Quat; q: Quat; axis: Vec3; theta: number } {
  const theta = Math.PI;
  const axis: Vec3 = [0.0, -Math.sqrt(2) / 2, Math.sqrt(2) / 2];
  const q0 = Math.cos(theta / 2);
  const s = Math.sin(theta / 2);
  return { p: [0, 1, 1, 1], q: [q0, s * axis[0], s * axis[1], s * axis[2]], axis, theta };
}

/** What the slide "Quaternions : Affichage" shows the program printing, digit for digit. */
export const PRINTED = Object.freeze({
  qp: Object.freeze([0.0, -1.4142135623730951, 0.7071067811865477, 0.7071067811865477]) as Quat,
  result: Object.freeze([0.0, -1.0000000000000002, -1.0000000000000002, -1.0000000000000002]) as Quat,
  point: Object.freeze([-1.0000000000000002, -1.0000000000000002, -1.0000000000000002]) as Vec3,
});

export interface AnnexRun {
  p: Quat;
  q: Quat;
  /** q*p, printed "Q*P". */
  qp: Quat;
  /** (q*p)*q.inverse(), printed "Q*P*Q^1". */
  result: Quat;
  /** result.get_point(), printed "result". */
  point: Vec3;
  /** The largest |ours − printed| over the ten printed numbers. */
  gap: number;
  /** The three lines as the program prints them, from our numbers. */
  lines: string[];
}

/**
 * Python's str() of a float: the shortest digits that round-trip (as JavaScript's), written as
 * Python writes them: "0.0" and "-1.0" for whole numbers, and an exponent of at least two digits
 * below 1e-4 or from 1e16 on ("1.5e-05", "1e+16"), where JavaScript writes 0.000015 and 1e16 in full.
 */
export function pyFloat(x: number): string {
  if (Object.is(x, -0)) return '-0.0';
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'nan' : x > 0 ? 'inf' : '-inf';
  if (x === 0) return '0.0';
  const [digits, exp] = x.toExponential().split('e') as [string, string];
  const e = Number(exp);
  if (e < -4 || e >= 16) return `${digits}e${e < 0 ? '-' : '+'}${String(Math.abs(e)).padStart(2, '0')}`;
  return Number.isInteger(x) ? x.toFixed(1) : String(x);
}

/** A quaternion the way the slide's output shows it: (q0)+(q1)i+(q2)j+(q3)k. */
export function printQuaternion(q: Quat): string {
  return `(${pyFloat(q[0])})+(${pyFloat(q[1])})i+(${pyFloat(q[2])})j+(${pyFloat(q[3])})k`;
}

/** The three printed lines: `Q*P:…`, `Q*P*Q^1:…`, `result:(x, y, z)`. */
export function printLines(qp: Quat, result: Quat, point: Vec3): string[] {
  return [`Q*P:${printQuaternion(qp)}`, `Q*P*Q^1:${printQuaternion(result)}`, `result:(${point.map(pyFloat).join(', ')})`];
}

/** Run the annex's test with its own numbers. */
export function runAnnex(): AnnexRun {
  const { p, q } = annexInputs();
  const qp = complexPairMul(q, p);
  // q = [cos(π/2), …] is not zero: the inverse exists
  const result = complexPairMul(qp, annexInverse(q)!);
  const point = vectorPart(result);
  const ours = [...qp, ...result, ...point];
  const printed = [...PRINTED.qp, ...PRINTED.result, ...PRINTED.point];
  const gap = Math.max(...ours.map((x, k) => Math.abs(x - printed[k]!)));
  return { p, q, qp, result, point, gap, lines: printLines(qp, result, point) };
}

/** The printed lines as they appear on the slide. */
export const PRINTED_LINES: readonly string[] = Object.freeze(printLines(PRINTED.qp, PRINTED.result, PRINTED.point));

/** Python's repr() of what the port returns: a quaternion as the class prints it, the integer 1 as 1. */
const pyValue = (x: Quat | 1): string => (x === 1 ? '1' : printQuaternion(x));

/**
 * The rest of the annex's class on two quaternions, as an interactive Python session would print
 * it: abs(q), q.inverse(), p/q, (p/q)*q, q**2, q**3 and q**0 (one ">>> expression" line, then its
 * value). Where Python would raise (q = 0), the line is the error Python prints.
 * @param p the page's p
 * @param q the page's q
 */
export function classLines(p: Quat, q: Quat): string[] {
  const inv = annexInverse(q);
  const div = annexDivide(p, q);
  const lines: [string, string][] = [
    ['abs(q)', pyFloat(annexAbs(q))],
    ['q.inverse()', inv === null ? 'ZeroDivisionError: complex division by zero' : printQuaternion(inv)],
    ['p/q', div === null ? 'ZeroDivisionError: float division by zero' : printQuaternion(div)],
    ['(p/q)*q', div === null ? 'ZeroDivisionError: float division by zero' : printQuaternion(complexPairMul(div, q))],
    ['q**2', pyValue(annexPower(q, 2))],
    ['q**3', pyValue(annexPower(q, 3))],
    ['q**0', pyValue(annexPower(q, 0))],
  ];
  return lines.flatMap(([expr, value]) => [`>>> ${expr}`, value]);
}
