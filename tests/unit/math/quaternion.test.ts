import fc from 'fast-check';
import { mat3 as glMat3, mat4 as glMat4, quat as glQuat, vec3 as glVec3, vec4 as glVec4 } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { fromRows, product, rotationX, rotationY, rotationZ, scaling, transformPoint, translation } from '../../../src/math/mat4';
import {
  add,
  complexPairMul,
  conjugate,
  divide,
  dot,
  fromAxisAngle,
  fromComplexPair,
  fromMatrix,
  fromPitchYawRoll,
  fromVector,
  fromXYZW,
  identity,
  inverse,
  isRotationMatrix,
  mul,
  mulInto,
  norm,
  normalize,
  power,
  rotatePoint,
  rotatePointUnit,
  rotatePointUnitInto,
  scale,
  slerp,
  sub,
  toAxisAngle,
  toComplexPair,
  toMatrix,
  toXYZW,
  vectorPart,
  type MatrixPivot,
} from '../../../src/math/quaternion';
import type { Mat4, Quat, Vec3 } from '../../../src/math/types';

const PI = Math.PI;
// fc.double spreads its values evenly over the REPRESENTABLE doubles, so most of its draws are
// tiny (1e-300) or at the bounds; geometry wants the interval covered evenly as well. `real`
// mixes both: 4 draws in 5 uniform over [min, max], 1 in 5 from fc.double (extremes, subnormals).
const real = (min: number, max: number) =>
  fc.oneof(
    { arbitrary: fc.noBias(fc.integer({ min: 0, max: 2 ** 30 })).map((k) => min + ((max - min) * k) / 2 ** 30), weight: 4 },
    { arbitrary: fc.double({ min, max, noNaN: true }), weight: 1 },
  );
const SQRT1_2 = Math.SQRT1_2;

// ---- generators ----------------------------------------------------------------------------
const coord = (m: number) => real(-m, m);
const quatArb = fc
  .tuple(coord(10), coord(10), coord(10), coord(10))
  .filter((q) => Math.hypot(...q) > 1e-2) as fc.Arbitrary<Quat>;
const unitQuatArb = quatArb.map((q) => normalize(q)!);
const pointArb = fc.tuple(coord(100), coord(100), coord(100)) as fc.Arbitrary<Vec3>;
const axisArb = fc.tuple(coord(10), coord(10), coord(10)).filter((a) => Math.hypot(...a) > 1e-2) as fc.Arbitrary<Vec3>;
const angleArb = real(-2 * PI, 2 * PI);
const scaleArb = real(0.05, 20);

// ---- references: three.js and gl-matrix, both x,y,z,w ---------------------------------------
const toThree = (q: Quat) => new Quaternion(...toXYZW(q));
const fromThree = (q: Quaternion): Quat => fromXYZW(q.toArray());
const glm = (q: Quat) => Float64Array.from(toXYZW(q));
const fromGlm = (v: ArrayLike<number>): Quat => fromXYZW(v);
const glOut = () => new Float64Array(4);

// q or −q: both represent the same rotation; compare with the sign that fits.
const upToSign = (q: Quat, ref: Quat): Quat => (dot(q, ref) < 0 ? scale(q, -1) : q);

const finite = (xs: ArrayLike<number>) => Array.from(xs).every(Number.isFinite);

describe('Hamilton table (slide "Quaternions : Définition")', () => {
  const one: Quat = [1, 0, 0, 0], i: Quat = [0, 1, 0, 0], j: Quat = [0, 0, 1, 0], k: Quat = [0, 0, 0, 1];
  const minus = (q: Quat) => scale(q, -1);
  it('ii = jj = kk = ijk = −1', () => {
    expect([mul(i, i), mul(j, j), mul(k, k), mul(mul(i, j), k)]).toBeCloseToArray([minus(one), minus(one), minus(one), minus(one)], 0);
  });
  it('ij = −ji = k, jk = −kj = i, ki = −ik = j', () => {
    expect([mul(i, j), mul(j, i), mul(j, k), mul(k, j), mul(k, i), mul(i, k)]).toBeCloseToArray(
      [k, minus(k), i, minus(i), j, minus(j)],
      0,
    );
  });
  it('[1, (0,0,0)] is neutral on both sides', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        expect([mul(identity(), q), mul(q, identity())]).toBeCloseToArray([q, q], 0);
      }),
    );
  });
});

describe('add, sub, scale, dot', () => {
  it('agree with gl-matrix quat.add, vec4.subtract, quat.scale, quat.dot (x,y,z,w converted)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, coord(5), (p, q, s) => {
        expect(add(p, q)).toBeCloseToArray(fromGlm(glQuat.add(glOut(), glm(p), glm(q))), 0);
        expect(sub(p, q)).toBeCloseToArray(fromGlm(glVec4.subtract(glOut(), glm(p), glm(q))), 0);
        expect(scale(q, s)).toBeCloseToArray(fromGlm(glQuat.scale(glOut(), glm(q), s)), 0);
        expect([dot(p, q)]).toBeCloseToArray([glQuat.dot(glm(p), glm(q))], 1e-12);
      }),
    );
  });
  it('satisfy p + q − q = p and the slide form [p0 + q0, p⃗ + q⃗] (properties)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        expect(sub(add(p, q), q)).toBeCloseToArray(p, 1e-14);
        expect(add(p, q)).toBeCloseToArray([p[0] + q[0], ...vectorPart(p).map((x, n) => x + vectorPart(q)[n]!)], 0);
      }),
    );
  });
});

describe('mul and mulInto', () => {
  it('agree with gl-matrix quat.multiply and three.js Quaternion.multiply', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        const ref = fromGlm(glQuat.multiply(glOut(), glm(p), glm(q)));
        expect(mul(p, q)).toBeCloseToArray(ref, 1e-12);
        expect(mul(p, q)).toBeCloseToArray(fromThree(toThree(p).multiply(toThree(q))), 1e-12);
        expect(mulInto(new Float64Array(4), p, q)).toBeCloseToArray(mul(p, q), 0);
      }),
    );
  });

  it('is the slide formula [p0q0 − p⃗·q⃗, q0p⃗ + p0q⃗ + p⃗∧q⃗] via three.js Vector3 dot/cross', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        const pv = new Vector3(p[1], p[2], p[3]), qv = new Vector3(q[1], q[2], q[3]);
        const v = qv.clone().multiplyScalar(p[0]).add(pv.clone().multiplyScalar(q[0])).add(pv.clone().cross(qv));
        expect(mul(p, q)).toBeCloseToArray([p[0] * q[0] - pv.dot(qv), v.x, v.y, v.z], 1e-12);
      }),
    );
  });

  it('is associative, not commutative, and ‖pq‖ = ‖p‖‖q‖ (properties)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, quatArb, (p, q, r) => {
        expect(mul(mul(p, q), r)).toBeCloseToArray(mul(p, mul(q, r)), { abs: 1e-11, rel: 1e-13 });
        expect([norm(mul(p, q))]).toBeCloseToArray([norm(p) * norm(q)], { rel: 1e-14 });
        // pq − qp = 2[0, p⃗∧q⃗]: the only difference is the cross product's sign
        const pv = vectorPart(p), qv = vectorPart(q);
        const cross: Vec3 = [pv[1] * qv[2] - pv[2] * qv[1], pv[2] * qv[0] - pv[0] * qv[2], pv[0] * qv[1] - pv[1] * qv[0]];
        expect(sub(mul(p, q), mul(q, p))).toBeCloseToArray([0, ...cross.map((x) => 2 * x)], 1e-11);
      }),
    );
  });

  it('mulInto writes into out, returns it, accepts out aliasing p or q, leaves inputs alone', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        const expected = mul(p, q);
        const out = [9, 9, 9, 9];
        expect(mulInto(out, p, q)).toBe(out);
        expect(out).toBeCloseToArray(expected, 0);
        const aliasP = [...p];
        mulInto(aliasP, aliasP, q);
        expect(aliasP).toBeCloseToArray(expected, 0);
        const aliasQ = Float64Array.from(q);
        mulInto(aliasQ, p, aliasQ);
        expect(aliasQ).toBeCloseToArray(expected, 0);
        expect([p, q]).toBeCloseToArray([[...p], [...q]], 0);
      }),
    );
  });
});

describe('conjugate, norm, inverse, normalize (slide "Groupe algébrique")', () => {
  it('agree with gl-matrix quat.conjugate / length / invert / normalize and three.js conjugate', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        expect(conjugate(q)).toBeCloseToArray(fromGlm(glQuat.conjugate(glOut(), glm(q))), 0);
        expect(conjugate(q)).toBeCloseToArray(fromThree(toThree(q).conjugate()), 0);
        expect([norm(q)]).toBeCloseToArray([glQuat.length(glm(q))], { rel: 1e-15 });
        expect(inverse(q)).toBeCloseToArray(fromGlm(glQuat.invert(glOut(), glm(q))), { abs: 1e-12, rel: 1e-14 });
        expect(normalize(q)).toBeCloseToArray(fromGlm(glQuat.normalize(glOut(), glm(q))), 1e-15);
      }),
    );
  });

  it('q q⁻¹ = q⁻¹ q = [1, (0,0,0)], q q̄ = [‖q‖², 0], unit q: q⁻¹ = q̄ (properties)', () => {
    fc.assert(
      fc.property(quatArb, unitQuatArb, (q, u) => {
        expect(mul(q, inverse(q)!)).toBeCloseToArray([1, 0, 0, 0], 1e-14);
        expect(mul(inverse(q)!, q)).toBeCloseToArray([1, 0, 0, 0], 1e-14);
        expect(mul(q, conjugate(q))).toBeCloseToArray([norm(q) ** 2, 0, 0, 0], { abs: 1e-12, rel: 1e-14 });
        expect(inverse(u)).toBeCloseToArray(conjugate(u), 1e-15);
        expect([norm(normalize(q)!)]).toBeCloseToArray([1], 1e-15);
      }),
    );
  });

  it('do not underflow for tiny but representable q (hypot)', () => {
    const tiny: Quat = [3e-200, 4e-200, 0, 0];
    expect([norm(tiny)]).toBeCloseToArray([5e-200], { rel: 1e-15 });
    expect(normalize(tiny)).toBeCloseToArray([0.6, 0.8, 0, 0], 1e-15);
    const inv = inverse(tiny)!;
    expect(mul(tiny, inv)).toBeCloseToArray([1, 0, 0, 0], 1e-15);
  });

  it('return null for the zero quaternion, a subnormal norm whose inverse overflows, or NaN', () => {
    expect(inverse([0, 0, 0, 0])).toBeNull();
    expect(normalize([0, 0, 0, 0])).toBeNull();
    expect(inverse([5e-324, 0, 0, 0])).toBeNull();
    expect(inverse([NaN, 0, 0, 1])).toBeNull();
    expect(normalize([Infinity, 0, 0, 1])).toBeNull();
  });
});

describe('fromAxisAngle and toAxisAngle (slide "Quaternions et rotations")', () => {
  it('agree with gl-matrix quat.setAxisAngle and three.js setFromAxisAngle (unit axis given to them)', () => {
    fc.assert(
      fc.property(axisArb, angleArb, (axis, theta) => {
        const l = Math.hypot(...axis);
        const unit: Vec3 = [axis[0] / l, axis[1] / l, axis[2] / l];
        const q = fromAxisAngle(axis, theta)!;
        expect(q).toBeCloseToArray(fromGlm(glQuat.setAxisAngle(glOut(), unit, theta)), 1e-15);
        expect(q).toBeCloseToArray(fromThree(new Quaternion().setFromAxisAngle(new Vector3(...unit), theta)), 1e-15);
      }),
    );
  });

  it('is the slide formula [cos θ/2, sin θ/2 q⃗] and unit (properties)', () => {
    fc.assert(
      fc.property(axisArb, angleArb, scaleArb, (axis, theta, s) => {
        const q = fromAxisAngle(axis, theta)!;
        expect([norm(q)]).toBeCloseToArray([1], 1e-15);
        expect([q[0]]).toBeCloseToArray([Math.cos(theta / 2)], 0);
        // the axis length does not matter
        expect(fromAxisAngle([axis[0] * s, axis[1] * s, axis[2] * s], theta)).toBeCloseToArray(q, 1e-15);
      }),
    );
  });

  it('toAxisAngle inverts fromAxisAngle exactly (not up to sign) and matches gl-matrix getAxisAngle', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const u = normalize(q)!;
        const aa = toAxisAngle(q)!;
        expect(aa.theta).toBeGreaterThanOrEqual(0);
        expect(aa.theta).toBeLessThanOrEqual(2 * PI);
        expect(fromAxisAngle(aa.axis, aa.theta)).toBeCloseToArray(u, 1e-14);
        if (Math.abs(u[0]) < 0.99) {
          // gl-matrix uses acos(w): fine away from w = ±1
          const axis = new Float64Array(3);
          const rad = glQuat.getAxisAngle(axis, glm(u));
          expect([...aa.axis, aa.theta]).toBeCloseToArray([...axis, rad], 1e-12);
        }
      }),
    );
  });

  it('gives axis i for the identity rotation (θ = 0), and θ = 2π for −1', () => {
    expect(toAxisAngle([2, 0, 0, 0])).toEqual({ axis: [1, 0, 0], theta: 0 });
    const minusOne = toAxisAngle([-1, 0, 0, 0])!;
    expect([...minusOne.axis, minusOne.theta]).toBeCloseToArray([1, 0, 0, 2 * PI], 0);
  });

  it('return null for a zero axis, a zero quaternion, non-finite input', () => {
    expect(fromAxisAngle([0, 0, 0], 1)).toBeNull();
    expect(fromAxisAngle([NaN, 0, 1], 1)).toBeNull();
    expect(fromAxisAngle([0, 0, 1], Infinity)).toBeNull();
    expect(toAxisAngle([0, 0, 0, 0])).toBeNull();
    expect(toAxisAngle([NaN, 0, 0, 0])).toBeNull();
  });
});

describe('rotatePoint and rotatePointUnit (p\' = q p q⁻¹)', () => {
  it('agree with three.js Vector3.applyQuaternion and gl-matrix vec3.transformQuat (q normalised for them)', () => {
    fc.assert(
      fc.property(quatArb, pointArb, (q, p) => {
        const u = normalize(q)!;
        const three = new Vector3(...p).applyQuaternion(toThree(u)).toArray();
        const gl = glVec3.transformQuat(new Float64Array(3), p, glm(u));
        expect(rotatePoint(q, p)).toBeCloseToArray(three, 1e-12);
        expect(rotatePoint(q, p)).toBeCloseToArray(gl, 1e-12);
        expect(rotatePointUnit(u, p)).toBeCloseToArray(gl, 1e-12);
      }),
    );
  });

  it('agrees with transformPoint(toMatrix(q), p) for any non-zero q (also non-unit)', () => {
    fc.assert(
      fc.property(quatArb, pointArb, (q, p) => {
        expect(rotatePoint(q, p)).toBeCloseToArray(transformPoint(toMatrix(q), p)!, 1e-12);
      }),
    );
  });

  it('q and −q rotate alike; the scale of q does not matter; lengths are kept', () => {
    fc.assert(
      fc.property(quatArb, pointArb, scaleArb, (q, p, s) => {
        const r = rotatePoint(q, p)!;
        expect(rotatePoint(scale(q, -1), p)).toBeCloseToArray(r, 1e-12);
        expect(rotatePoint(scale(q, s), p)).toBeCloseToArray(r, 1e-12);
        expect([Math.hypot(...r)]).toBeCloseToArray([Math.hypot(...p)], 1e-12);
      }),
    );
  });

  it('composes: rotatePoint(q2, rotatePoint(q1, p)) = rotatePoint(q2 q1, p) (slide "Enchaînement")', () => {
    fc.assert(
      fc.property(quatArb, quatArb, pointArb, (q1, q2, p) => {
        expect(rotatePoint(q2, rotatePoint(q1, p)!)).toBeCloseToArray(rotatePoint(mul(q2, q1), p)!, 1e-11);
      }),
    );
  });

  it('rotatePointUnit equals rotatePoint for unit q (its fast form)', () => {
    fc.assert(
      fc.property(unitQuatArb, pointArb, (u, p) => {
        expect(rotatePointUnit(u, p)).toBeCloseToArray(rotatePoint(u, p)!, 1e-12);
      }),
    );
  });

  it('rotatePointUnitInto equals rotatePointUnit (and rotatePoint) bit for bit, into out, aliasing p allowed', () => {
    fc.assert(
      fc.property(unitQuatArb, pointArb, (u, p) => {
        const expected = rotatePointUnit(u, p);
        const out = [9, 9, 9];
        expect(rotatePointUnitInto(out, u, p)).toBe(out);
        expect(out).toBeCloseToArray(expected, 0);
        expect(out).toBeCloseToArray(rotatePoint(u, p)!, 1e-12);
        const alias = Float64Array.from(p);
        rotatePointUnitInto(alias, Float64Array.from(u), alias);
        expect(alias).toBeCloseToArray(expected, 0);
      }),
    );
  });

  it('rotates by θ about the axis: a quarter turn about k takes i to j', () => {
    expect(rotatePoint(fromAxisAngle([0, 0, 1], PI / 2)!, [1, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(rotatePoint(fromAxisAngle([1, 0, 0], PI / 2)!, [0, 1, 0])).toBeCloseToArray([0, 0, 1], 1e-15);
  });

  it('returns null for the zero quaternion and never NaN', () => {
    expect(rotatePoint([0, 0, 0, 0], [1, 2, 3])).toBeNull();
    expect(rotatePoint([1, 0, 0, 0], [NaN, 0, 0])).toBeNull();
    fc.assert(
      fc.property(fc.tuple(coord(1), coord(1), coord(1), coord(1)), pointArb, (q, p) => {
        const r = rotatePoint(q, p);
        if (r !== null) expect(finite(r)).toBe(true);
        else expect(Math.hypot(...q)).toBe(0);
      }),
    );
  });
});

describe("the annex's worked example (slide \"Quaternions : Tests / Affichage\")", () => {
  // The annex: p = [0, 1, 1, 1], θ = π, axis (0, −√2/2, √2/2), built as the Python test builds it.
  const p: Quat = [0, 1, 1, 1];
  const s = Math.sin(PI / 2);
  const q: Quat = [Math.cos(PI / 2), s * 0, s * -Math.SQRT2 / 2, s * Math.SQRT2 / 2];
  // The values printed by `python quaternions.py` on the slide.
  const printedQP: Quat = [0.0, -1.4142135623730951, 0.7071067811865477, 0.7071067811865477];
  const printedQPQinv: Quat = [0.0, -1.0000000000000002, -1.0000000000000002, -1.0000000000000002];

  it('Q·P = (0, −√2, √2/2, √2/2) and Q·P·Q⁻¹ = (0, −1, −1, −1), as printed', () => {
    const qp = mul(q, p);
    expect(qp).toBeCloseToArray(printedQP, 1e-15);
    expect(mul(qp, inverse(q)!)).toBeCloseToArray(printedQPQinv, 1e-15);
    // the annex's own multiplication, on complex pairs
    const qpc = complexPairMul(q, p);
    expect(qpc).toBeCloseToArray(printedQP, 1e-15);
    expect(complexPairMul(qpc, inverse(q)!)).toBeCloseToArray(printedQPQinv, 1e-15);
  });

  it('rotates the point (1, 1, 1) to (−1, −1, −1), also through fromAxisAngle and the matrix', () => {
    const qa = fromAxisAngle([0, -SQRT1_2, SQRT1_2], PI)!;
    expect(qa).toBeCloseToArray(q, 2e-16);
    expect(rotatePoint(qa, [1, 1, 1])).toBeCloseToArray([-1, -1, -1], 1e-15);
    expect(rotatePointUnit(qa, [1, 1, 1])).toBeCloseToArray([-1, -1, -1], 1e-15);
    expect(transformPoint(toMatrix(qa), [1, 1, 1])).toBeCloseToArray([-1, -1, -1], 1e-15);
  });

  it("the annex's animation: axis (√2/2, −√2/2, 0) keeps the point's distance to the axis", () => {
    const point: Vec3 = [0.5, 0.5, 0.5];
    for (const theta of [0.3, 1, 2.5]) {
      const r = rotatePoint(fromAxisAngle([SQRT1_2, -SQRT1_2, 0], theta)!, point)!;
      // component along the axis is kept (here 0.5·(√2/2 − √2/2) = 0)
      expect([SQRT1_2 * r[0] - SQRT1_2 * r[1]]).toBeCloseToArray([0], 1e-15);
      expect([Math.hypot(...r)]).toBeCloseToArray([Math.hypot(...point)], 1e-15);
    }
  });
});

describe('toMatrix (slide "Conversion Quaternion/Matrice de rotation")', () => {
  it('agrees with three.js makeRotationFromQuaternion and gl-matrix mat4.fromQuat for unit q', () => {
    fc.assert(
      fc.property(unitQuatArb, (u) => {
        const three = Float64Array.from(new Matrix4().makeRotationFromQuaternion(toThree(u)).elements);
        expect(toMatrix(u)).toBeCloseToArray(three, 1e-15 * 4);
        expect(toMatrix(u)).toBeCloseToArray(glMat4.fromQuat(new Float64Array(16), glm(u)), 1e-15 * 4);
      }),
    );
  });

  it('is the general form: 3×3 block ‖q‖²R, M44 = ‖q‖², zeros elsewhere in row/column 4', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const n2 = norm(q) ** 2;
        const u = normalize(q)!;
        const m = toMatrix(q);
        const r = toMatrix(u);
        const expected = Float64Array.from(r, (x) => x * n2);
        expected[15] = n2;
        expect(m).toBeCloseToArray(expected, { abs: 1e-12, rel: 1e-13 });
        // the slide's alternative form M11 = ‖q‖² − 2(q2² + q3²), …
        const [q0, q1, q2, q3] = q;
        expect([m[0]!, m[5]!, m[10]!]).toBeCloseToArray(
          [n2 - 2 * (q2 * q2 + q3 * q3), n2 - 2 * (q1 * q1 + q3 * q3), n2 - 2 * (q1 * q1 + q2 * q2)],
          { abs: 1e-12, rel: 1e-13 },
        );
        expect([m[3]!, m[7]!, m[11]!, m[12]!, m[13]!, m[14]!]).toEqual([0, 0, 0, 0, 0, 0]);
        expect([m[15]!]).toBeCloseToArray([q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3], 0);
      }),
    );
  });

  it('is a rotation matrix for unit q, maps products to products: M(pq) = M(p)M(q)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, (p, q) => {
        expect(isRotationMatrix(toMatrix(p), 1e-14)).toBe(true);
        expect(toMatrix(mul(p, q))).toBeCloseToArray(product(toMatrix(p), toMatrix(q)), 1e-14);
      }),
    );
  });
});

describe('fromMatrix (slide "Conversion Matrice de rotation/Quaternion", four cases)', () => {
  // Random unit quaternions hit each case about a quarter of the time; add the cases the slide
  // singles out: angles near π about axes near i, j, k (M11, M22, M33) and small angles (trace).
  const near = (e: Vec3) =>
    fc
      .tuple(coord(0.05), coord(0.05), coord(0.05), real(PI - 0.2, PI))
      .map(([a, b, c, th]) => fromAxisAngle([e[0] + a, e[1] + b, e[2] + c], th)!);
  const smallAngle = fc.tuple(axisArb, coord(0.3)).map(([a, th]) => fromAxisAngle(a, th)!);
  const rotationQuatArb = fc.oneof(unitQuatArb, near([1, 0, 0]), near([0, 1, 0]), near([0, 0, 1]), smallAngle);

  it('returns q or −q for unit q, exercising EVERY pivot', () => {
    const seen = new Set<MatrixPivot>();
    fc.assert(
      fc.property(rotationQuatArb, (u) => {
        const r = fromMatrix(toMatrix(u))!;
        seen.add(r.pivot);
        expect(upToSign(r.q, u)).toBeCloseToArray(u, 1e-14);
        expect([norm(r.q)]).toBeCloseToArray([1], 1e-15);
      }),
      { numRuns: 600 },
    );
    expect([...seen].sort()).toEqual(['M11', 'M22', 'M33', 'trace']);
  });

  it('takes the case of the largest of Trace, M11, M22, M33 (checked independently)', () => {
    fc.assert(
      fc.property(rotationQuatArb, (u) => {
        const m = toMatrix(u);
        const candidates: [MatrixPivot, number][] = [['trace', m[0]! + m[5]! + m[10]!], ['M11', m[0]!], ['M22', m[5]!], ['M33', m[10]!]];
        const best = candidates.reduce((a, b) => (b[1] > a[1] ? b : a));
        const r = fromMatrix(m)!;
        expect(r.pivot).toBe(best[0]);
        // the pivot component is the positive one, ≥ 1/2
        const index = { trace: 0, M11: 1, M22: 2, M33: 3 }[r.pivot];
        expect(r.q[index]).toBeGreaterThanOrEqual(0.5 - 1e-15);
      }),
    );
  });

  it('agrees with three.js setFromRotationMatrix and gl-matrix quat.fromMat3 up to sign', () => {
    fc.assert(
      fc.property(rotationQuatArb, (u) => {
        const m = toMatrix(u);
        const q = fromMatrix(m)!.q;
        const three = fromThree(new Quaternion().setFromRotationMatrix(new Matrix4().fromArray(Array.from(m))));
        const gl = fromGlm(glQuat.fromMat3(glOut(), glMat3.fromMat4(new Float64Array(9), m)));
        expect(upToSign(q, three)).toBeCloseToArray(three, 1e-14);
        expect(upToSign(q, gl)).toBeCloseToArray(gl, 1e-14);
      }),
    );
  });

  it('gives the slide example cases: identity -> trace, half turns about i, j, k -> M11, M22, M33', () => {
    expect(fromMatrix(toMatrix([1, 0, 0, 0]))).toEqual({ q: [1, 0, 0, 0], pivot: 'trace' });
    expect(fromMatrix(rotationX(PI))!.pivot).toBe('M11');
    expect(fromMatrix(rotationY(PI))!.pivot).toBe('M22');
    expect(fromMatrix(rotationZ(PI))!.pivot).toBe('M33');
    expect(fromMatrix(rotationZ(PI))!.q).toBeCloseToArray([0, 0, 0, 1], 1e-16);
    // a tie Trace = M11 (= 1 for a rotation about i by angle π/2... trace = 1 + 2cos) resolves to Trace:
    // rotation by π/2 about i: M11 = 1, Trace = 1 + 0 + 0 = 1.
    const tie = fromRows([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]);
    expect(fromMatrix(tie)!.pivot).toBe('trace');
    expect(fromMatrix(tie)!.q).toBeCloseToArray([Math.cos(PI / 4), Math.sin(PI / 4), 0, 0], 1e-16);
  });

  it('still gives a number for a non-rotation matrix (detected separately), null for NaN/∞', () => {
    const r = fromMatrix(scaling(2, 3, 4));
    expect(r).not.toBeNull();
    expect(finite(r!.q)).toBe(true);
    expect(isRotationMatrix(scaling(2, 3, 4))).toBe(false);
    expect(fromMatrix(Float64Array.from({ length: 16 }, () => NaN))).toBeNull();
    const inf = toMatrix([1, 0, 0, 0]);
    inf[4] = Infinity;
    expect(fromMatrix(inf)).toBeNull();
    fc.assert(
      fc.property(fc.array(coord(1e6), { minLength: 16, maxLength: 16 }), (a) => {
        const res = fromMatrix(Float64Array.from(a));
        expect(res).not.toBeNull();
        expect(finite(res!.q)).toBe(true);
      }),
    );
  });
});

describe('isRotationMatrix', () => {
  it('accepts rotations (ours and three.js makeRotationAxis)', () => {
    fc.assert(
      fc.property(unitQuatArb, axisArb, angleArb, (u, axis, theta) => {
        expect(isRotationMatrix(toMatrix(u))).toBe(true);
        const l = Math.hypot(...axis);
        const m: Mat4 = Float64Array.from(new Matrix4().makeRotationAxis(new Vector3(axis[0] / l, axis[1] / l, axis[2] / l), theta).elements);
        expect(isRotationMatrix(m)).toBe(true);
      }),
    );
  });

  it('rejects mirrors, scalings, non-unit toMatrix(q), translations, projective rows, shears, NaN', () => {
    expect(isRotationMatrix(scaling(-1, 1, 1))).toBe(false); // det −1: orthonormal but indirect
    expect(isRotationMatrix(scaling(1, 1, 1.001))).toBe(false);
    expect(isRotationMatrix(toMatrix([2, 0, 0, 0]))).toBe(false);
    expect(isRotationMatrix(translation(0, 0, 1))).toBe(false);
    expect(isRotationMatrix(fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0.5, 1]]))).toBe(false);
    expect(isRotationMatrix(fromRows([[1, 0.1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]))).toBe(false);
    expect(isRotationMatrix(Float64Array.from({ length: 16 }, () => NaN))).toBe(false);
    fc.assert(
      fc.property(unitQuatArb, real(1.001, 3), (u, s) => {
        expect(isRotationMatrix(toMatrix(scale(u, s)))).toBe(false);
      }),
    );
  });
});

describe('fromPitchYawRoll (slide "Enchaînement de rotations": q = q_pitch q_yaw q_roll)', () => {
  it('agrees with three.js Euler(roll, pitch, yaw, "YZX") (q = q_y q_z q_x)', () => {
    fc.assert(
      fc.property(angleArb, angleArb, angleArb, (pitch, yaw, roll) => {
        const three = fromThree(new Quaternion().setFromEuler(new Euler(roll, pitch, yaw, 'YZX')));
        expect(fromPitchYawRoll(pitch, yaw, roll)).toBeCloseToArray(three, 1e-15 * 4);
      }),
    );
  });

  it('has the matrix R_y(pitch)·R_z(yaw)·R_x(roll): roll first, then yaw, then pitch', () => {
    fc.assert(
      fc.property(angleArb, angleArb, angleArb, (pitch, yaw, roll) => {
        const expected = product(rotationY(pitch), rotationZ(yaw), rotationX(roll));
        expect(toMatrix(fromPitchYawRoll(pitch, yaw, roll))).toBeCloseToArray(expected, 1e-14);
      }),
    );
  });

  it('reduces to one axis at a time: roll about i, pitch about j, yaw about k', () => {
    expect(fromPitchYawRoll(0, 0, 0.7)).toBeCloseToArray(fromAxisAngle([1, 0, 0], 0.7)!, 0);
    expect(fromPitchYawRoll(0.7, 0, 0)).toBeCloseToArray(fromAxisAngle([0, 1, 0], 0.7)!, 0);
    expect(fromPitchYawRoll(0, 0.7, 0)).toBeCloseToArray(fromAxisAngle([0, 0, 1], 0.7)!, 0);
    expect(finite(fromPitchYawRoll(1e300, -1e300, 0))).toBe(true);
  });
});

describe('slerp (great arc from a to b as given)', () => {
  it('agrees with gl-matrix quat.slerp when a·b ≥ 0, and slerp(a, −b) when a·b < 0 (gl-matrix flips)', () => {
    fc.assert(
      fc.property(unitQuatArb, unitQuatArb, real(0, 1), (a, b, t) => {
        fc.pre(1 - Math.abs(dot(a, b)) > 1e-5); // outside gl-matrix's linear fallback
        const gl = fromGlm(glQuat.slerp(glOut(), glm(a), glm(b), t));
        const ours = dot(a, b) >= 0 ? slerp(a, b, t) : slerp(a, scale(b, -1), t);
        expect(ours).toBeCloseToArray(gl, 1e-12);
        // three.js Quaternion.slerp takes the short way as well
        expect(ours).toBeCloseToArray(fromThree(toThree(a).slerp(toThree(b), t)), 1e-12);
      }),
    );
  });

  it('starts at â, ends at b̂, stays unit, moves at constant angular speed (properties)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, real(-0.5, 1.5), (a, b, t) => {
        const ua = normalize(a)!, ub = normalize(b)!;
        fc.pre(norm(add(ua, ub)) > 1e-6);
        expect(slerp(a, b, 0)).toBeCloseToArray(ua, 1e-14);
        expect(slerp(a, b, 1)).toBeCloseToArray(ub, 1e-14);
        const s = slerp(a, b, t)!;
        expect([norm(s)]).toBeCloseToArray([1], 1e-14);
        // the angle from â grows linearly: angle(â, s) = |t|·Ω for t ∈ [0, 1]
        const omega = Math.acos(Math.min(1, Math.max(-1, dot(ua, ub))));
        if (t >= 0 && t <= 1 && omega > 1e-3 && omega < PI - 1e-3) {
          const angle = 2 * Math.atan2(norm(sub(s, ua)), norm(add(s, ua)));
          expect([angle]).toBeCloseToArray([t * omega], 1e-12);
        }
      }),
    );
  });

  it('turns at constant speed about a fixed axis: slerp(q(α), q(β), t) = q(α + t(β − α)), long way included', () => {
    // Independent reference: q(θ) = [cos θ/2, sin θ/2 n] runs along one great circle, and the
    // arc from q(α) to q(β) is of 4D angle |β − α|/2 ≤ π when |β − α| < 2π; small steps too.
    const stepArb = fc.oneof(real(-6.2, 6.2), real(-1e-3, 1e-3), real(-1e-7, 1e-7));
    fc.assert(
      fc.property(axisArb, real(-PI, PI), stepArb, real(-0.5, 1.5), (n, alpha, step, t) => {
        const qa = fromAxisAngle(n, alpha)!, qb = fromAxisAngle(n, alpha + step)!;
        expect(slerp(qa, qb, t)).toBeCloseToArray(fromAxisAngle(n, alpha + t * step)!, 1e-14);
      }),
    );
  });

  it('slerp(a, −b) is the other arc: both halves meet at the ends, rotations agree only at t = 0, 1', () => {
    const a = fromAxisAngle([0, 0, 1], 0)!;
    const b = fromAxisAngle([0, 0, 1], PI / 2)!; // a quarter turn about k
    const short = slerp(a, b, 0.5)!;
    const long = slerp(a, scale(b, -1), 0.5)!;
    // the short way passes through the eighth turn, the long way through the opposite 3/8 turn back
    expect(rotatePoint(short, [1, 0, 0])).toBeCloseToArray([SQRT1_2, SQRT1_2, 0], 1e-15);
    expect(rotatePoint(long, [1, 0, 0])).toBeCloseToArray([-SQRT1_2, -SQRT1_2, 0], 1e-15);
    expect(rotatePoint(slerp(a, scale(b, -1), 1)!, [1, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
  });

  it('falls back to linear interpolation when a ≈ b (no 0/0)', () => {
    const a = normalize([1, 2, 3, 4])!;
    expect(slerp(a, a, 0.3)).toBeCloseToArray(a, 2e-16);
    const b = normalize([1, 2, 3, 4 + 1e-12])!;
    expect(finite(slerp(a, b, 0.5)!)).toBe(true);
    expect(slerp(a, b, 0.5)).toBeCloseToArray(a, 1e-12);
  });

  it('returns null for a zero input, exact antipodes a = −b, or a non-finite t; never NaN', () => {
    const a: Quat = [1, 2, 3, 4];
    expect(slerp([0, 0, 0, 0], a, 0.5)).toBeNull();
    expect(slerp(a, [0, 0, 0, 0], 0.5)).toBeNull();
    expect(slerp(a, scale(a, -1), 0.5)).toBeNull();
    expect(slerp(a, scale(a, -3), 0.5)).toBeNull(); // −3a normalises to −â within rounding
    // just off the antipode the arc is defined (if ill-conditioned): a unit quaternion
    const offAntipode = slerp(a, add(scale(a, -1), [0, 1e-6, 0, 0]), 0.5)!;
    expect([norm(offAntipode)]).toBeCloseToArray([1], 1e-9);
    expect(slerp(a, a, NaN)).toBeNull();
    fc.assert(
      fc.property(quatArb, quatArb, real(-2, 3), (p, q, t) => {
        const s = slerp(p, q, t);
        if (s !== null) expect(finite(s)).toBe(true);
      }),
    );
  });
});

describe('toXYZW, fromXYZW', () => {
  it('match three.js Quaternion(x, y, z, w).toArray() and round-trip', () => {
    fc.assert(
      fc.property(quatArb, (q) => {
        const t = new Quaternion(q[1], q[2], q[3], q[0]);
        expect(toXYZW(q)).toBeCloseToArray(t.toArray(), 0);
        expect(fromXYZW(t.toArray())).toBeCloseToArray(q, 0);
        expect(fromXYZW(toXYZW(q))).toBeCloseToArray(q, 0);
      }),
    );
  });
  it('put the scalar last: toXYZW([1, 2, 3, 4]) = [2, 3, 4, 1]', () => {
    expect(toXYZW([1, 2, 3, 4])).toEqual([2, 3, 4, 1]);
    expect(fromXYZW(Float32Array.of(2, 3, 4, 1))).toEqual([1, 2, 3, 4]);
  });
});

describe("complexPairMul and the complex pair (the annex's class)", () => {
  it('equals mul (and so gl-matrix quat.multiply)', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        expect(complexPairMul(p, q)).toBeCloseToArray(mul(p, q), 1e-12);
        expect(complexPairMul(p, q)).toBeCloseToArray(fromGlm(glQuat.multiply(glOut(), glm(p), glm(q))), 1e-12);
      }),
    );
  });
  it('splits q = a + b j with a = q0 + q1 i, b = q2 + q3 i, and back', () => {
    expect(toComplexPair([1, 2, 3, 4])).toEqual({ a: { re: 1, im: 2 }, b: { re: 3, im: 4 } });
    fc.assert(
      fc.property(quatArb, (q) => {
        expect(fromComplexPair(toComplexPair(q))).toBeCloseToArray(q, 0);
      }),
    );
  });
  it('reproduces the Hamilton table through the complex pairs (j z = conj(z) j)', () => {
    const i: Quat = [0, 1, 0, 0], j: Quat = [0, 0, 1, 0], k: Quat = [0, 0, 0, 1];
    expect([complexPairMul(i, j), complexPairMul(j, i), complexPairMul(j, j), complexPairMul(k, k)]).toBeCloseToArray(
      [k, scale(k, -1), [-1, 0, 0, 0], [-1, 0, 0, 0]],
      0,
    );
  });
});

describe('fromVector, vectorPart, identity', () => {
  it('p = [0, p⃗] and back', () => {
    fc.assert(
      fc.property(pointArb, (p) => {
        expect(fromVector(p)).toEqual([0, ...p]);
        expect(vectorPart(fromVector(p))).toEqual(p);
      }),
    );
    expect(identity()).toEqual([1, 0, 0, 0]);
    expect(toThree(identity()).equals(new Quaternion())).toBe(true); // three's identity is (0,0,0,1)
  });
});

describe('divide and power (the annex\'s class: __div__, __pow__)', () => {
  it('p / q is p q⁻¹: gl-matrix quat.multiply(p, quat.invert(q)), and (p / q) q = p', () => {
    fc.assert(
      fc.property(quatArb, quatArb, (p, q) => {
        const d = divide(p, q)!;
        const ref = fromGlm(glQuat.multiply(glOut(), glm(p), glQuat.invert(glOut(), glm(q))));
        const size = Math.max(1, norm(p) / norm(q));
        expect(d).toBeCloseToArray(ref, 1e-12 * size);
        expect(mul(d, q)).toBeCloseToArray(p, 1e-12 * Math.max(1, norm(p)));
        expect(divide(q, q)!).toBeCloseToArray(identity(), 1e-14);
      }),
    );
  });

  it('the divisor is on the right: p / q = q⁻¹ p only when the vector parts are parallel', () => {
    const p: Quat = [1, 0.5, 0.5, 1.5];
    const q: Quat = [0.5, -0.5, 1, 0.5];
    expect(divide(p, q)!).not.toBeCloseToArray(mul(inverse(q)!, p), 1e-3);
    const parallel: Quat = [2, 1, 1, 3]; // vector part 2 × p⃗'s
    expect(divide(p, parallel)!).toBeCloseToArray(mul(inverse(parallel)!, p), 1e-15);
  });

  it('q = 0 has no inverse: divide and negative powers return null, q⁰ is still 1', () => {
    expect(divide([1, 2, 3, 4], [0, 0, 0, 0])).toBeNull();
    expect(power([0, 0, 0, 0], -1)).toBeNull();
    expect(power([0, 0, 0, 0], 0)).toEqual([1, 0, 0, 0]);
    expect(power([0, 0, 0, 0], 3)).toEqual([0, 0, 0, 0]);
  });

  it('a non-integer exponent is an argument of the wrong kind', () => {
    expect(() => power([1, 0, 0, 0], 0.5)).toThrow(RangeError);
    expect(() => power([1, 0, 0, 0], Number.NaN)).toThrow(RangeError);
  });

  it('qⁿ of a rotation quaternion turns n times as far: three.js setFromAxisAngle(u, nθ)', () => {
    fc.assert(
      fc.property(axisArb, angleArb, fc.integer({ min: -6, max: 6 }), (axis, theta, n) => {
        const u = new Vector3(...axis).normalize();
        const ref = fromThree(new Quaternion().setFromAxisAngle(u, n * theta));
        expect(power(fromAxisAngle(axis, theta)!, n)!).toBeCloseToArray(ref, 1e-12);
      }),
    );
  });

  it('qᵐ⁺ⁿ = qᵐ qⁿ, ‖qⁿ‖ = ‖q‖ⁿ, q¹ = q, q⁻¹ = inverse(q)', () => {
    const small = fc.tuple(coord(1.5), coord(1.5), coord(1.5), coord(1.5)).filter((q) => Math.hypot(...q) > 0.3) as fc.Arbitrary<Quat>;
    fc.assert(
      fc.property(small, fc.integer({ min: -4, max: 4 }), fc.integer({ min: -4, max: 4 }), (q, m, n) => {
        const size = Math.max(1, norm(q), 1 / norm(q)) ** (Math.abs(m) + Math.abs(n));
        expect(power(q, m + n)!).toBeCloseToArray(mul(power(q, m)!, power(q, n)!), 1e-12 * size);
        expect(norm(power(q, n)!)).toBeCloseTo(norm(q) ** n, 10);
        expect(power(q, 1)).toEqual(mul(identity(), q));
        expect(power(q, -1)!).toBeCloseToArray(inverse(q)!, 1e-15 * size);
      }),
    );
  });
});
