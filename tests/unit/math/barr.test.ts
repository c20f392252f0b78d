import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3 as glMat3, vec3 as glVec3 } from 'gl-matrix';
import { Matrix3, Vector3 } from 'three';
import {
  bend,
  bendJacobian,
  constantProfile,
  deformNormal,
  linearProfile,
  sinusoidProfile,
  smoothstepProfile,
  taper,
  taperJacobian,
  twist,
  twistCofactor,
  twistJacobian,
  type BendParams,
  type Profile,
} from '../../../src/math/barr';
import { cofactor3, determinant3, fromRows3, invert3, toRows3, transformVec3, transpose3 } from '../../../src/math/mat3';
import { rotationZ, scaling, transformPoint } from '../../../src/math/mat4';
import { cross, dot } from '../../../src/math/vec3';
import type { Mat3, Vec3 } from '../../../src/math/types';
import { jacobianFD } from '../../support/finite-differences';

// Numbers on a 1e-9 grid: random, but free of subnormal corner cases.
const real = (min: number, max: number) =>
  fc.integer({ min: Math.round(min * 1e9), max: Math.round(max * 1e9) }).map((k) => k / 1e9);
const point: fc.Arbitrary<Vec3> = fc.tuple(real(-2, 2), real(-2, 2), real(-2, 2));
const direction: fc.Arbitrary<Vec3> = fc
  .tuple(real(-1, 1), real(-1, 1), real(-1, 1))
  .filter((v) => Math.hypot(...v) > 1e-3);

/** Random profiles of every maker, with their parameters (so a failure names them). */
const profileArb: fc.Arbitrary<{ name: string; p: Profile }> = fc.oneof(
  real(-3, 3).map((c) => ({ name: `constant(${c})`, p: constantProfile(c) })),
  fc.tuple(real(-2, 2), real(-2, 2)).map(([a, b]) => ({ name: `linear(${a}, ${b})`, p: linearProfile(a, b) })),
  fc.tuple(real(-2, 2), real(-1, 1), real(-2, 2), real(-2, 2)).map(([mean, amp, w, ph]) => ({
    name: `sinusoid(${mean}, ${amp}, ${w}, ${ph})`,
    p: sinusoidProfile(mean, amp, w, ph),
  })),
  fc.tuple(real(-2, 0), real(0.5, 2), real(-2, 2), real(-2, 2)).map(([z0, z1, f0, f1]) => ({
    name: `smoothstep(${z0}, ${z1}, ${f0}, ${f1})`,
    p: smoothstepProfile(z0, z1, f0, f1),
  })),
);

/** Tolerance ~1e-7 relative to the size of the Jacobian, as the brief asks. */
function fdTol(J: Mat3): { abs: number; rel: number } {
  let s = 1;
  for (const v of J) s = Math.max(s, Math.abs(v));
  return { abs: 1e-7 * s, rel: 1e-7 };
}

/** A profile's smoothstep kinks (u = 0, 1) are C¹ but not C²: keep FD probes off them. */
function nearKink(z: number, name: string): boolean {
  const m = /^smoothstep\(([^,]+), ([^,]+),/.exec(name);
  if (!m) return false;
  return Math.abs(z - Number(m[1])) < 1e-4 || Math.abs(z - Number(m[2])) < 1e-4;
}

const finite = (v: ArrayLike<number>) => Array.from(v).every(Number.isFinite);

describe('profiles', () => {
  it('df is the exact derivative of f (central finite differences)', () => {
    fc.assert(
      fc.property(profileArb, real(-3, 3), ({ name, p }, z) => {
        fc.pre(!nearKink(z, name));
        const h = 1e-6;
        const fd = (p.f(z + h) - p.f(z - h)) / (2 * h);
        expect(Math.abs(p.df(z) - fd)).toBeLessThanOrEqual(1e-7 * Math.max(1, Math.abs(fd)));
      }),
    );
  });

  it('take the values of their formulas', () => {
    expect([constantProfile(2.5).f(7), constantProfile(2.5).df(7)]).toBeCloseToArray([2.5, 0], 0);
    // a + b z at z = 3 with a = 1, b = 0.5: 2.5 (by hand)
    expect([linearProfile(1, 0.5).f(3), linearProfile(1, 0.5).df(3)]).toBeCloseToArray([2.5, 0.5], 0);
    const s = smoothstepProfile(0, 2, 1, 3);
    // ends, midpoint (3u² − 2u³ = 1/2 at u = 1/2), flat tangents at the ends, constant outside
    expect([s.f(0), s.f(1), s.f(2), s.f(-5), s.f(9)]).toBeCloseToArray([1, 2, 3, 1, 3], 1e-15);
    expect([s.df(0), s.df(2), s.df(-5), s.df(9), s.df(1)]).toBeCloseToArray([0, 0, 0, 0, (2 * 6 * 0.25) / 2], 1e-15);
    const w = sinusoidProfile(1, 0.5, Math.PI, 0);
    expect([w.f(0.5), w.df(0)]).toBeCloseToArray([1.5, 0.5 * Math.PI], 1e-15);
  });

  it('smoothstepProfile throws when z0 = z1 (wrong argument, not geometry)', () => {
    expect(() => smoothstepProfile(1, 1, 0, 1)).toThrow(RangeError);
  });
});

describe('taper', () => {
  it('is diag(r, r, 1)·p with r = f(z) (slide), against gl-matrix vec3.transformMat3', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: r }, p) => {
        const k = r.f(p[2]);
        // column-major diag(r, r, 1); fromValues would round to Float32, so set a Float64Array
        const m = glMat3.set(new Float64Array(9), k, 0, 0, 0, k, 0, 0, 0, 1);
        const ref = glVec3.transformMat3(new Float64Array(3), Float64Array.from(p), m);
        expect(taper(p, r)).toBeCloseToArray(ref, 1e-15);
      }),
    );
  });

  it('with a constant r is the scaling diag(r, r, 1) of mat4 (slide "Transformation d\'échelle")', () => {
    fc.assert(
      fc.property(real(-3, 3), point, (c, p) => {
        expect(taper(p, constantProfile(c))).toBeCloseToArray(transformPoint(scaling(c, c, 1), p)!, 1e-15);
      }),
    );
  });

  it('taperJacobian is [r 0 r′x; 0 r r′y; 0 0 1] and matches central finite differences', () => {
    fc.assert(
      fc.property(profileArb, point, ({ name, p: r }, p) => {
        fc.pre(!nearKink(p[2], name));
        const J = taperJacobian(p, r);
        expect(J).toBeCloseToArray(jacobianFD((q) => taper(q, r), p), fdTol(J));
      }),
    );
    // a worked value by hand: r = 1 + 2z at (3, 4, 0.5): r = 2, r′ = 2
    expect(toRows3(taperJacobian([3, 4, 0.5], linearProfile(1, 2)))).toBeCloseToArray(
      [[2, 0, 6], [0, 2, 8], [0, 0, 1]],
      0,
    );
  });

  it('det(taperJacobian) = r² (areas of slices scale by r²)', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: r }, p) => {
        const k = r.f(p[2]);
        expect(determinant3(taperJacobian(p, r))).toBeCloseTo(k * k, 12);
      }),
    );
  });
});

describe('twist', () => {
  it('turns each slice by θ(z) about z: three.js Vector3.applyAxisAngle', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: th }, p) => {
        const ref = new Vector3(...p).applyAxisAngle(new Vector3(0, 0, 1), th.f(p[2]));
        expect(twist(p, th)).toBeCloseToArray([ref.x, ref.y, ref.z], 1e-14);
      }),
    );
  });

  it('with a constant θ is the rotation R_z(θ) of mat4 (slide "Rotation autour d\'un axe")', () => {
    fc.assert(
      fc.property(real(-4, 4), point, (a, p) => {
        expect(twist(p, constantProfile(a))).toBeCloseToArray(transformPoint(rotationZ(a), p)!, 1e-14);
      }),
    );
  });

  it('keeps z and the distance to the axis', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: th }, p) => {
        const q = twist(p, th);
        expect(q[2]).toBe(p[2]);
        expect(Math.hypot(q[0], q[1])).toBeCloseTo(Math.hypot(p[0], p[1]), 13);
      }),
    );
  });

  it('twistJacobian matches central finite differences', () => {
    fc.assert(
      fc.property(profileArb, point, ({ name, p: th }, p) => {
        fc.pre(!nearKink(p[2], name));
        const J = twistJacobian(p, th);
        expect(J).toBeCloseToArray(jacobianFD((q) => twist(q, th), p), fdTol(J));
      }),
    );
  });

  it('twistJacobian is the slide\'s "on en déduit" form [cos θ −sin θ −θ′Y; sin θ cos θ θ′X; 0 0 1]', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: th }, p) => {
        const [X, Y] = twist(p, th);
        const a = th.f(p[2]), d = th.df(p[2]);
        const slide = [
          [Math.cos(a), -Math.sin(a), -d * Y],
          [Math.sin(a), Math.cos(a), d * X],
          [0, 0, 1],
        ];
        expect(toRows3(twistJacobian(p, th))).toBeCloseToArray(slide, 1e-14);
      }),
    );
  });

  it('det(twistJacobian) = 1: the twist preserves volume (slide "Remarques sur le calcul de déformation")', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: th }, p) => {
        expect(determinant3(twistJacobian(p, th))).toBeCloseTo(1, 13);
      }),
    );
  });

  it('twistCofactor is the slide\'s J̃ and equals cofactor3(twistJacobian) = ᵗ[J⁻¹]', () => {
    fc.assert(
      fc.property(profileArb, point, ({ p: th }, p) => {
        const J = twistJacobian(p, th);
        const Jt = twistCofactor(p, th);
        expect(Jt).toBeCloseToArray(cofactor3(J), 1e-14);
        // det J = 1, so J̃ = ᵗ[J⁻¹] (slide "Calcul de normale après déformation": [J⁻¹] = ᵗ[J̃])
        expect(Jt).toBeCloseToArray(transpose3(invert3(J)!), 1e-12);
        // the slide's rows, with x, y recovered from the deformed X, Y as the slide writes them
        const [X, Y] = twist(p, th);
        const a = th.f(p[2]), d = th.df(p[2]);
        const x = X * Math.cos(a) + Y * Math.sin(a);
        const y = -X * Math.sin(a) + Y * Math.cos(a);
        expect([x, y]).toBeCloseToArray([p[0], p[1]], 1e-14);
        expect(toRows3(Jt)).toBeCloseToArray(
          [[Math.cos(a), -Math.sin(a), 0], [Math.sin(a), Math.cos(a), 0], [d * y, -d * x, 1]],
          1e-13,
        );
      }),
    );
  });
});

describe('deformNormal', () => {
  // Jacobians of every kind the lessons use, plus arbitrary (possibly singular) matrices.
  const jacobianArb: fc.Arbitrary<Mat3> = fc.oneof(
    fc.tuple(profileArb, point).map(([{ p: r }, p]) => taperJacobian(p, r)),
    fc.tuple(profileArb, point).map(([{ p: th }, p]) => twistJacobian(p, th)),
    fc.tuple(point, point, point).map((rows) => fromRows3(rows)),
  );

  it('is orthogonal to J·t for every tangent t ⟂ n', () => {
    fc.assert(
      fc.property(jacobianArb, direction, direction, (J, n, w) => {
        const t = cross(n, w); // a tangent: t ⟂ n
        const N = deformNormal(J, n);
        const Jt = transformVec3(J, t);
        const scaleOf = Math.max(1, Math.hypot(...N) * Math.hypot(...Jt));
        expect(Math.abs(dot(N, Jt))).toBeLessThanOrEqual(1e-12 * scaleOf);
      }),
    );
  });

  it('equals det(J)·ᵗ[J⁻¹]·n with three.js Matrix3.invert().transpose() when J is invertible', () => {
    fc.assert(
      fc.property(jacobianArb, direction, (J, n) => {
        const det = determinant3(J);
        fc.pre(Math.abs(det) > 1e-2);
        const m = new Matrix3().fromArray(Array.from(J)).invert().transpose().multiplyScalar(det);
        const ref = new Vector3(...n).applyMatrix3(m);
        expect(deformNormal(J, n)).toBeCloseToArray([ref.x, ref.y, ref.z], { abs: 1e-10, rel: 1e-10 });
      }),
    );
  });

  it('gives (J t₁)∧(J t₂) for n = t₁∧t₂: the normal of the deformed tangent plane', () => {
    fc.assert(
      fc.property(jacobianArb, direction, direction, (J, t1, t2) => {
        const N = deformNormal(J, cross(t1, t2));
        const ref = cross(transformVec3(J, t1), transformVec3(J, t2));
        expect(N).toBeCloseToArray(ref, { abs: 1e-11, rel: 1e-11 });
      }),
    );
  });

  it('is the slide\'s twist normal N = J̃ n (det J = 1, so no scaling)', () => {
    // a uniform twist of 1 rad per unit at (1, 0, 0): θ = 0, θ′ = 1, J̃ = [1 0 0; 0 1 0; 0 −1 1] (by hand);
    // the normal n = (0, 1, 0) of the plane y = 0 becomes (0, 1, −1): the twisted plane leans.
    const th = linearProfile(0, 1);
    expect(deformNormal(twistJacobian([1, 0, 0], th), [0, 1, 0])).toBeCloseToArray([0, 1, -1], 1e-15);
    expect(transformVec3(twistCofactor([1, 0, 0], th), [0, 1, 0])).toBeCloseToArray([0, 1, -1], 1e-15);
  });

  it('stays finite when det J = 0; zero where the tangent plane collapses, true normal otherwise', () => {
    // taper with r = z at z = 0: the slice z = 0 shrinks to a point (a cone's tip), J = [0 0 x; 0 0 y; 0 0 1]
    const r = linearProfile(0, 1);
    const J = taperJacobian([0.3, -0.7, 0], r);
    expect(invert3(J)).toBeNull();
    for (const n of [[0, 0, 1], [1, 0, 0], [0.2, -0.4, 0.9]] as Vec3[]) {
      const N = deformNormal(J, n);
      expect(finite(N)).toBe(true);
      expect(N).toBeCloseToArray([0, 0, 0], 0);
    }
    // a flattening diag(1, 1, 0): the plane z = const keeps its normal k, a vertical plane loses it
    const flat = fromRows3([[1, 0, 0], [0, 1, 0], [0, 0, 0]]);
    expect(deformNormal(flat, [0, 0, 2])).toBeCloseToArray([0, 0, 2], 0);
    expect(deformNormal(flat, [1, 0, 0])).toBeCloseToArray([0, 0, 0], 0);
  });

  it('never returns NaN for the taper through r = 0 (property)', () => {
    fc.assert(
      fc.property(point, direction, real(-2, 2), (p, n, b) => {
        // r = b (z − p.z) vanishes exactly at the probe's height
        const r: Profile = { f: (z) => b * (z - p[2]), df: () => b };
        const N = deformNormal(taperJacobian(p, r), n);
        expect(finite(N)).toBe(true);
      }),
    );
  });
});

describe('bend (Barr 1984)', () => {
  const bendArb: fc.Arbitrary<BendParams> = fc
    .tuple(real(-1.5, 1.5), real(-1, 0), real(0, 1.5), fc.option(real(-1, 1), { nil: undefined }))
    .map(([k, ymin, ymax, y0]) => (y0 === undefined ? { k, ymin, ymax } : { k, ymin, ymax, y0 }));

  /** Barr's formulas written plainly with 1/k (k ≠ 0): the independent reference. */
  function barrReference(p: Vec3, b: BendParams): Vec3 {
    const [x, y, z] = p;
    const y0 = b.y0 ?? b.ymin;
    const yhat = y < b.ymin ? b.ymin : y > b.ymax ? b.ymax : y;
    const th = b.k * (yhat - y0);
    const C = Math.cos(th), S = Math.sin(th), R = 1 / b.k;
    if (y < b.ymin) return [x, -S * (z - R) + y0 + C * (y - b.ymin), C * (z - R) + R + S * (y - b.ymin)];
    if (y > b.ymax) return [x, -S * (z - R) + y0 + C * (y - b.ymax), C * (z - R) + R + S * (y - b.ymax)];
    return [x, -S * (z - R) + y0, C * (z - R) + R];
  }

  it("matches Barr's formulas written with 1/k", () => {
    fc.assert(
      fc.property(bendArb, point, (b, p) => {
        fc.pre(Math.abs(b.k) > 0.05); // 1/k loses digits as k → 0; the stable form is tested below
        expect(bend(p, b)).toBeCloseToArray(barrReference(p, b), 1e-12);
      }),
    );
  });

  it('k = 0 is the identity, and small k tends to it', () => {
    fc.assert(
      fc.property(bendArb, point, (b, p) => {
        expect(bend(p, { ...b, k: 0 })).toBeCloseToArray(p, 1e-15);
        expect(bendJacobian(p, { ...b, k: 0 })).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
        const q = bend(p, { ...b, k: 1e-9 });
        expect(q).toBeCloseToArray(p, 1e-8);
      }),
    );
  });

  it('bendJacobian matches central finite differences away from y = ymin, ymax', () => {
    fc.assert(
      fc.property(bendArb, point, (b, p) => {
        fc.pre(Math.abs(p[1] - b.ymin) > 1e-4 && Math.abs(p[1] - b.ymax) > 1e-4);
        const J = bendJacobian(p, b);
        expect(J).toBeCloseToArray(jacobianFD((q) => bend(q, b), p), fdTol(J));
      }),
    );
  });

  it('is continuous across y = ymin and y = ymax, keeps x, and det J = 1 − k̂ z', () => {
    fc.assert(
      fc.property(bendArb, point, (b, p) => {
        for (const edge of [b.ymin, b.ymax]) {
          const below = bend([p[0], edge - 1e-9, p[2]], b), above = bend([p[0], edge + 1e-9, p[2]], b);
          expect(below).toBeCloseToArray(above, 1e-8);
        }
        expect(bend(p, b)[0]).toBe(p[0]);
        const inside = p[1] >= b.ymin && p[1] <= b.ymax;
        expect(determinant3(bendJacobian(p, b))).toBeCloseTo(inside ? 1 - b.k * p[2] : 1, 12);
      }),
    );
  });

  it('bends the line z = 0 of the region onto the circle of radius 1/k about (y0, 1/k)', () => {
    const b = { k: 0.5, ymin: 0, ymax: 3, y0: 1 };
    for (const y of [0, 0.5, 1, 2, 3]) {
      const [, Y, Z] = bend([0, y, 0], b);
      expect(Math.hypot(Y - 1, Z - 2)).toBeCloseTo(2, 14);
      // arc length from y0 is kept: the angle swept is k(y − y0)
      expect(Math.atan2(Y - 1, -(Z - 2))).toBeCloseTo(0.5 * (y - 1), 14);
    }
  });

  it('throws on ymin > ymax (wrong argument)', () => {
    expect(() => bend([0, 0, 0], { k: 1, ymin: 1, ymax: 0 })).toThrow(RangeError);
    expect(() => bendJacobian([0, 0, 0], { k: 1, ymin: 1, ymax: 0 })).toThrow(RangeError);
  });

  it('deformNormal of the bend stays orthogonal to the deformed tangents', () => {
    fc.assert(
      fc.property(bendArb, point, direction, direction, (b, p, n, w) => {
        const J = bendJacobian(p, b);
        const t = cross(n, w);
        expect(Math.abs(dot(deformNormal(J, n), transformVec3(J, t)))).toBeLessThanOrEqual(1e-12 * 100);
      }),
    );
  });
});
