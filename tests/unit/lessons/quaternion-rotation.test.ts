// The quaternion-rotation lesson's compute, checked against three.js (Quaternion, Euler, Vector3:
// x, y, z, w order, converted at the boundary), src/math, the annex's printed results and hand
// computations (the gimbal-lock identities, det of the Euler axes = cos(yaw)).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Euler, Quaternion, Vector3 } from 'three';
import lesson, {
  ANNEX_AXIS, ANNEX_POINT, BODY_NOSE, ORDERS, PART_OF, PARTS, SECTION_OF, SECTIONS, compute, orderText, orderedProduct, params, xyzToZxy, type Params,
} from '../../../lessons/quaternion-rotation/lesson';
import { fromPitchYawRoll, fromXYZW, inverse, mul, rotatePoint, toAxisAngle } from '../../../src/math/quaternion';
import type { Quat, Vec3 } from '../../../src/math/types';
import { defaults, parseParams, radians, serializeParams } from '../../../src/kit/params';

const rad = Math.PI / 180;
const base = defaults(params) as Params;
const at = (over: Partial<Params>): Params => ({ ...base, ...over });
const three = (axis: Vec3, deg: number) => new Quaternion().setFromAxisAngle(new Vector3(...axis).normalize(), deg * rad);
const ours = (q: Quaternion): Quat => fromXYZW(q.toArray());
const apply = (p: Vec3, ...qs: Quaternion[]): Vec3 => {
  const v = new Vector3(...p);
  for (const q of qs) v.applyQuaternion(q);
  return [v.x, v.y, v.z];
};
/** The same rotation: q = ±r. */
const sameRotation = (q: Quat, r: Quat, tol = 1e-12) => Math.abs(Math.abs(q[0] * r[0] + q[1] * r[1] + q[2] * r[2] + q[3] * r[3]) - 1) < tol;

const component = fc.integer({ min: -200, max: 200 }).map((x) => x / 100);
const axisArb = fc.tuple(component, component, component).filter((v) => Math.hypot(...v) > 0.05) as fc.Arbitrary<Vec3>;
const pointArb = fc.tuple(component, component, component) as fc.Arbitrary<Vec3>;
const angleArb = fc.integer({ min: -360, max: 360 });
const euler = fc.integer({ min: -180, max: 180 });

describe('quaternion-rotation: p′ = q p q⁻¹', () => {
  it('q and p′ are three.js’s setFromAxisAngle and applyQuaternion (axis normalised), for random inputs', () => {
    fc.assert(
      fc.property(axisArb, angleArb, pointArb, (axis, angle, point) => {
        const m = compute(at({ axis, angle, point }));
        expect(m.q).toBeCloseToArray(ours(three(axis, angle)), 1e-15);
        expect(m.pPrime).toBeCloseToArray(apply(point, three(axis, angle)), 1e-14);
        expect(m.axisUnit).toBeCloseToArray(new Vector3(...axis).normalize().toArray(), 1e-15);
        // the scalar part of q p q⁻¹ is zero up to rounding: p′ is a pure quaternion
        expect(Math.abs(m.pPrimeQuat![0])).toBeLessThan(1e-14);
        expect(m.pPrime).toEqual(rotatePoint(m.q!, point));
      }),
    );
  });

  it('p and p′ lie on the drawn circle: same distance to its centre on the axis, turned by θ about it', () => {
    fc.assert(
      fc.property(axisArb, angleArb, pointArb, (axis, angle, point) => {
        const m = compute(at({ axis, angle, point }));
        const { center, radius } = m.circle!;
        const u = m.axisUnit!;
        const a = new Vector3(...point).sub(new Vector3(...center));
        const b = new Vector3(...m.pPrime!).sub(new Vector3(...center));
        expect(a.length()).toBeCloseTo(radius, 13);
        expect(b.length()).toBeCloseTo(radius, 13);
        expect(a.dot(new Vector3(...u))).toBeCloseTo(0, 13); // the centre is the foot of the perpendicular
        if (radius > 0.1) {
          // the signed angle from a to b about u is θ modulo 360°
          const signed = Math.atan2(new Vector3().crossVectors(a, b).dot(new Vector3(...u)), a.dot(b)) / rad;
          const d = (((signed - angle) % 360) + 540) % 360 - 180;
          expect(Math.abs(d)).toBeLessThan(1e-9);
        }
      }),
    );
  });

  it('the annex’s test: (1, 1, 1) by π about (0, −√2/2, √2/2) gives Q*P = (0, −√2, √2/2, √2/2) and (−1, −1, −1)', () => {
    const p = at({ axis: [0, -1, 1], angle: 180, point: [1, 1, 1] });
    const m = compute(p);
    expect(m.qp).toBeCloseToArray([0, -Math.SQRT2, Math.SQRT1_2, Math.SQRT1_2], 1e-15);
    expect(m.pPrime).toBeCloseToArray([-1, -1, -1], 1e-15);
    const ex = lesson.exercises.find((e) => e.id === 'annex-test')!;
    if (ex.kind !== 'state') throw new Error('state exercise expected');
    expect(ex.check(p, m)).toBe(true);
    expect(ex.check(at({ axis: [0, -1, 1], angle: 90, point: [1, 1, 1] }), compute(at({ axis: [0, -1, 1], angle: 90, point: [1, 1, 1] })))).toBe(false);
    // another half-turn about an axis ⊥ (1, 1, 1) is a right answer too
    const other = at({ axis: [1, -1, 0], angle: -180, point: [1, 1, 1] });
    expect(ex.check(other, compute(other))).toBe(true);
  });

  it('θ + 360° gives −q, the same rotation (the exercise’s answer); the unnormalised axis would turn by another angle', () => {
    const a = compute(at({ angle: 90 }));
    const b = compute(at({ angle: -270 }));
    expect(b.q).toBeCloseToArray(a.q!.map((x) => -x), 1e-15);
    expect(b.pPrime).toBeCloseToArray(a.pPrime!, 1e-14);
    const ex = lesson.exercises.find((e) => e.id === 'full-turn')!;
    expect(ex.kind === 'choice' && ex.answer).toBe('same');
    // axis (0, −1, 1) of length √2 and θ = 90°: [cos 45°, sin 45° (0, −1, 1)] turns by 2 atan2(√2 sin 45°, cos 45°) = 109.47°
    const live = lesson.live!(a, at({}), 'en');
    expect(live.rawAngle).toBe(`${(2 * Math.atan2(1, Math.SQRT1_2) / rad).toFixed(2)}°`);
  });

  it('a zero axis is degenerate where it is used, and nothing reads NaN', () => {
    for (const section of SECTIONS) {
      const m = compute(at({ section, axis: [0, 0, 0] }));
      const expected = PART_OF[section] === 'euler' || PART_OF[section] === 'annex' ? null : 'axis-zero';
      expect(m.degenerate, section).toBe(expected);
      for (const k of ['q', 'qInv', 'qp', 'pPrime', 'axisUnit', 'circle', 'q2q1', 'pCompose', 'pSwapped', 'assocGap'] as const) expect(m[k]).toBeNull();
      expect(lesson.status!(m, at({ section }))?.kind ?? null).toBe(expected ? 'degenerate' : section === 'compose' ? null : null);
      expect(JSON.stringify(m)).not.toMatch(/NaN|null,null,null/);
    }
    expect(compute(at({ section: 'compose', axis2: [0, 0, 0] })).degenerate).toBe('axis2-zero');
    expect(compute(at({ section: 'rotate', axis2: [0, 0, 0] })).degenerate).toBeNull();
  });
});

describe('quaternion-rotation: composition', () => {
  it('q2(q1 p q1⁻¹)q2⁻¹ = (q2q1) p (q2q1)⁻¹ to rounding; both are three.js applying q1 then q2', () => {
    fc.assert(
      fc.property(axisArb, angleArb, axisArb, angleArb, pointArb, (axis, angle, axis2, angle2, point) => {
        const m = compute(at({ axis, angle, axis2, angle2, point }));
        const [t1, t2] = [three(axis, angle), three(axis2, angle2)];
        expect(m.q2q1).toBeCloseToArray(ours(t2.clone().multiply(t1)), 1e-15);
        expect(m.q1q2).toBeCloseToArray(ours(t1.clone().multiply(t2)), 1e-15);
        expect(m.pCompose).toBeCloseToArray(apply(point, t1, t2), 1e-14);
        expect(m.pSwapped).toBeCloseToArray(apply(point, t2, t1), 1e-14);
        expect(m.assocGap!).toBeLessThan(1e-14);
        expect(m.orderGap).toBeCloseTo(new Vector3(...apply(point, t1, t2)).distanceTo(new Vector3(...apply(point, t2, t1))), 13);
      }),
    );
  });

  it('the order matters in general; half-turns about perpendicular axes commute (q1q2 = −q2q1), the exercise', () => {
    const generic = compute(at({ axis: [1, 0, 0], angle: 90, axis2: [0, 0, 1], angle2: 90, point: [1, 1, 1] }));
    expect(generic.orderGap!).toBeGreaterThan(0.5);
    expect(generic.commute).toBe(false);
    const ex = lesson.exercises.find((e) => e.id === 'commute')!;
    if (ex.kind !== 'state') throw new Error('state exercise expected');
    const halfTurns = at({ section: 'compose', axis: [1, 0, 0], angle: 180, axis2: [0, 1, 0], angle2: -180 });
    const m = compute(halfTurns);
    expect(m.commute).toBe(true);
    expect(m.q1q2).toBeCloseToArray(m.q2q1!.map((x) => -x), 1e-15);
    expect(m.orderGap!).toBeLessThan(1e-14);
    expect(ex.check(halfTurns, m)).toBe(true);
    expect(lesson.status!(m, halfTurns)).toEqual({ kind: 'info', slot: 'commute' });
    // the same axis commutes too, but the exercise asks for different axes
    const sameAxis = at({ axis: [0, 0, 1], angle: 30, axis2: [0, 0, 2], angle2: 70 });
    expect(compute(sameAxis).commute).toBe(true);
    expect(ex.check(sameAxis, compute(sameAxis))).toBe(false);
    expect(ex.check(at({ axis: [1, 0, 0], angle: 0, axis2: [0, 1, 0], angle2: 90 }), compute(at({ axis: [1, 0, 0], angle: 0, axis2: [0, 1, 0], angle2: 90 })))).toBe(false);
  });
});

describe('quaternion-rotation: pitch, yaw, roll', () => {
  const threeOrder = (order: string) => [...order].map((c) => ({ p: 'Y', y: 'Z', r: 'X' })[c]).join('') as 'XYZ';
  it('q_pitch q_yaw q_roll is src/math fromPitchYawRoll and three.js Euler(roll, pitch, yaw, "YZX"); every order matches three.js', () => {
    fc.assert(
      fc.property(euler, euler, euler, (pitch, yaw, roll) => {
        const m = compute(at({ pitch, yaw, roll })).euler;
        expect(m.q).toEqual(fromPitchYawRoll(radians(pitch), radians(yaw), radians(roll)));
        expect(m.q).toBeCloseToArray(orderedProduct('pyr', { p: m.qPitch, y: m.qYaw, r: m.qRoll }), 1e-15);
        for (const order of ORDERS) {
          const t = new Quaternion().setFromEuler(new Euler(roll * rad, pitch * rad, yaw * rad, threeOrder(order)));
          expect(sameRotation(orderedProduct(order, { p: m.qPitch, y: m.qYaw, r: m.qRoll }), ours(t)), order).toBe(true);
        }
        expect(m.qPitch).toBeCloseToArray(ours(three([0, 1, 0], pitch)), 1e-15);
        expect(m.qYaw).toBeCloseToArray(ours(three([0, 0, 1], yaw)), 1e-15);
        expect(m.qRoll).toBeCloseToArray(ours(three([1, 0, 0], roll)), 1e-15);
      }),
    );
  });

  it('each drawn Euler axis is the axis a small change of its angle turns about; their determinant is cos(yaw)', () => {
    fc.assert(
      fc.property(euler, fc.integer({ min: -85, max: 85 }), euler, (pitch, yaw, roll) => {
        const m = compute(at({ pitch, yaw, roll })).euler;
        const h = 1e-4;
        for (const [name, dp, dy, dr] of [['pitch', h, 0, 0], ['yaw', 0, h, 0], ['roll', 0, 0, h]] as const) {
          const moved = fromPitchYawRoll((pitch + dp) * rad, (yaw + dy) * rad, (roll + dr) * rad);
          const step = toAxisAngle(mul(moved, inverse(m.q)!))!;
          expect(step.theta / rad).toBeCloseTo(h, 9);
          expect(step.axis, name).toBeCloseToArray(m.axes[name], 1e-6);
        }
        expect(m.det).toBeCloseTo(Math.cos(yaw * rad), 14);
      }),
    );
  });

  it('gimbal lock at yaw = ±90°: pitch and roll act alike (pitch + roll, pitch − roll matter), the quaternion is ordinary', () => {
    fc.assert(
      fc.property(euler, euler, fc.integer({ min: -60, max: 60 }), (pitch, roll, d) => {
        const plus = (p: number, r: number) => compute(at({ pitch: p, yaw: 90, roll: r })).euler.q;
        const minus = (p: number, r: number) => compute(at({ pitch: p, yaw: -90, roll: r })).euler.q;
        expect(sameRotation(plus(pitch, roll), fromPitchYawRoll((pitch + roll) * rad, Math.PI / 2, 0))).toBe(true);
        expect(sameRotation(minus(pitch, roll), fromPitchYawRoll((pitch - roll) * rad, -Math.PI / 2, 0))).toBe(true);
        const wrap = (x: number) => ((((x + 180) % 360) + 360) % 360) - 180;
        expect(sameRotation(plus(wrap(pitch + d), roll), plus(pitch, wrap(roll + d)))).toBe(true);
      }),
    );
    const locked = compute(at({ section: 'euler', yaw: 90 }));
    expect(locked.euler.lock).toBe('plus');
    expect(Math.abs(locked.euler.det)).toBeLessThan(1e-15);
    expect(locked.euler.axes.roll).toBeCloseToArray(locked.euler.axes.pitch, 1e-15);
    expect(lesson.status!(locked, at({ section: 'euler', yaw: 90 }))).toEqual({ kind: 'info', slot: 'gimbal-plus' });
    expect(compute(at({ yaw: -90 })).euler.lock).toBe('minus');
    // away from the lock, pitch and roll are different motions
    expect(sameRotation(compute(at({ pitch: 40, yaw: 50, roll: 20 })).euler.q, compute(at({ pitch: 30, yaw: 50, roll: 30 })).euler.q)).toBe(false);
    // the aircraft order q_yaw q_pitch q_roll locks at pitch = ±90° instead
    expect(compute(at({ order: 'ypr', pitch: 90, yaw: 10 })).euler.orderLock).toBe(true);
    expect(compute(at({ order: 'ypr', pitch: 80, yaw: 90 })).euler.orderLock).toBe(false);
    const ex = lesson.exercises.find((e) => e.id === 'lock')!;
    if (ex.kind !== 'state') throw new Error('state exercise expected');
    expect(ex.check(at({ section: 'euler', yaw: -90 }), locked)).toBe(true);
    expect(ex.check(at({ section: 'euler', pitch: 90, yaw: 0 }), locked)).toBe(false);
  });

  it('the other order gives another orientation (the angle between them), the same when the angles allow', () => {
    const m = compute(at({ pitch: 30, yaw: 50, roll: 20, order: 'rpy' })).euler;
    const r = mul(m.qOrder, inverse(m.q)!);
    expect(m.orderAngle).toBeCloseTo(toAxisAngle(r[0] < 0 ? r.map((x) => -x) as unknown as Quat : r)!.theta / rad, 9);
    expect(m.orderAngle).toBeGreaterThan(1);
    expect(compute(at({ pitch: 0, yaw: 50, roll: 0, order: 'rpy' })).euler.orderAngle).toBeLessThan(1e-6);
    expect(orderText('pyr')).toBe('q_pitch q_yaw q_roll');
  });
});

describe('quaternion-rotation: the annex', () => {
  it('xyz_to_zxy returns (y, z, x), a rotation of the axes (det +1) that sends the slides’ z to OpenGL’s y', () => {
    expect(xyzToZxy([1, 2, 3])).toEqual([2, 3, 1]);
    const cols = [xyzToZxy([1, 0, 0]), xyzToZxy([0, 1, 0]), xyzToZxy([0, 0, 1])];
    const det = new Vector3(...cols[0]!).dot(new Vector3().crossVectors(new Vector3(...cols[1]!), new Vector3(...cols[2]!)));
    expect(det).toBe(1);
    expect(xyzToZxy([0, 0, 1])).toEqual([0, 1, 0]); // up stays up
    const ex = lesson.exercises.find((e) => e.id === 'gl-up')!;
    expect(ex.kind === 'choice' && ex.answer).toBe('z');
  });

  it('the sphere is (½, ½, ½) turned by θ about (√2/2, −√2/2, 0), on its circle, and converted for OpenGL', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 3600 }).map((x) => x / 10), (phase) => {
        const a = compute(at({ phase })).annex;
        expect(a.pPrime).toBeCloseToArray(apply(ANNEX_POINT, three(ANNEX_AXIS, phase)), 1e-15);
        expect(a.gl).toEqual(xyzToZxy(a.pPrime));
        expect(new Vector3(...a.pPrime).distanceTo(new Vector3(...a.circleCenter))).toBeCloseTo(a.radius, 14);
      }),
    );
    expect(compute(at({ phase: 0 })).annex.pPrime).toBeCloseToArray(ANNEX_POINT, 1e-16);
    // (½, ½, ½)·(√2/2, −√2/2, 0) = 0: the circle is centred on O, radius √3/2
    expect(compute(at({})).annex.radius).toBeCloseTo(Math.sqrt(3) / 2, 15);
  });
});

describe('quaternion-rotation: slerp', () => {
  it('the short path is three.js’s slerpQuaternions; the long one ends at the same orientation the other way round', () => {
    fc.assert(
      fc.property(axisArb, angleArb, axisArb, angleArb, fc.integer({ min: 0, max: 100 }).map((x) => x / 100), (axis, angle, axis2, angle2, t) => {
        const s = compute(at({ axis, angle, axis2, angle2, t, path: 'short' })).slerp;
        const l = compute(at({ axis, angle, axis2, angle2, t, path: 'long' })).slerp;
        expect(s.cosOmega!).toBeGreaterThanOrEqual(0);
        expect(sameRotation(s.qb!, ours(three(axis2, angle2)))).toBe(true);
        expect(l.qb).toBeCloseToArray(s.qb!.map((x) => -x), 0);
        const expected = new Quaternion().slerpQuaternions(three(axis, angle), three(axis2, angle2), t);
        expect(sameRotation(s.q!, ours(expected), 1e-9)).toBe(true);
        expect(s.turn! + (l.turn ?? 360 - s.turn!)).toBeCloseTo(360, 9);
        // both paths start at q_a and end at the same orientation (the nose at the same place)
        if (l.path) {
          expect(l.path.nose[0]).toBeCloseToArray(s.path!.nose[0]!, 1e-14);
          expect(l.path.nose.at(-1)!).toBeCloseToArray(s.path!.nose.at(-1)!, 1e-13);
          expect(l.otherPath!.nose).toBeCloseToArray(s.path!.nose, 1e-13);
        }
        for (const n of s.path!.nose) expect(Math.hypot(...n)).toBeCloseTo(BODY_NOSE[0], 13);
      }),
    );
  });

  it('exactly opposite q_a and q_b: the long way is undefined and announced, the short way stays put', () => {
    const p = at({ section: 'slerp', axis: [1, 0, 0], angle: 180, axis2: [1, 0, 0], angle2: -180, path: 'long' });
    const m = compute(p);
    expect(m.slerp.q).toBeNull();
    expect(m.degenerate).toBe('antipodal');
    expect(lesson.status!(m, p)).toEqual({ kind: 'degenerate', slot: 'degenerate-antipodal' });
    const short = compute({ ...p, path: 'short' });
    expect(short.degenerate).toBeNull();
    expect(short.slerp.q).toBeCloseToArray(short.slerp.qa!, 1e-15);
    expect(JSON.stringify(m)).not.toMatch(/NaN/);
    const ex = lesson.exercises.find((e) => e.id === 'long-way')!;
    expect(ex.kind === 'choice' && ex.answer).toBe('other');
  });
});

describe('quaternion-rotation: the page', () => {
  it('parameters round-trip through the URL; the defaults are the annex-like first state', () => {
    fc.assert(
      fc.property(axisArb, angleArb, pointArb, euler, fc.constantFrom(...SECTIONS), (axis, angle, point, yaw, section) => {
        const p = at({ axis, angle, point, yaw, section });
        const back = parseParams(lesson.params, serializeParams(lesson.params, p));
        expect(back.values).toEqual(p);
        expect(back.notices).toEqual([]);
      }),
      { numRuns: 60 },
    );
    expect(base).toMatchObject({ section: 'rotate', axis: [0, -1, 1], angle: 90, point: [1, 1, 1] });
  });

  it('the model is structured-cloneable plain data (for a scene in a worker)', () => {
    for (const section of SECTIONS) {
      const m = compute(at({ section }));
      expect(structuredClone(m)).toEqual(m);
    }
  });

  it('every control, panel, prose slot and exercise belongs to a section, and each section shows some', () => {
    expect(Object.keys(SECTION_OF.params).sort()).toEqual(lesson.params.map((p) => p.name).sort());
    expect(Object.keys(SECTION_OF.panels).sort()).toEqual(lesson.panels.map((p) => p.name).sort());
    expect(Object.keys(SECTION_OF.prose).sort()).toEqual([...lesson.prose].sort());
    expect(Object.keys(SECTION_OF.exercises).sort()).toEqual(lesson.exercises.map((e) => e.id).sort());
    expect(lesson.steps.map((s) => s.id)).toEqual([...SECTIONS]);
    for (const s of SECTIONS) {
      expect(Object.values(SECTION_OF.panels).filter((w) => (w as readonly string[]).includes(s)).length, s).toBeGreaterThan(1);
      expect(Object.values(SECTION_OF.exercises).filter((w) => (w as readonly string[]).includes(s)).length, s).toBeGreaterThan(0);
    }
    // a panel highlighted at step k belongs to section k
    for (const p of lesson.panels) for (const k of p.steps ?? []) expect((SECTION_OF.panels as Record<string, readonly string[]>)[p.name]).toContain(SECTIONS[k]);
  });

  it('each section shows one of the five parts, in the parts’ order, and the sections of a part show the same things', () => {
    // the sections of each part follow each other, the parts in their order, each part's first section named after it (the URLs of before the split)
    expect([...new Set(SECTIONS.map((s) => PART_OF[s]))]).toEqual([...PARTS]);
    for (const part of PARTS) expect(SECTIONS.find((s) => PART_OF[s] === part)).toBe(part);
    for (const k of SECTIONS.keys()) if (k > 0) expect(PARTS.indexOf(PART_OF[SECTIONS[k]!])).toBeGreaterThanOrEqual(PARTS.indexOf(PART_OF[SECTIONS[k - 1]!]));
    // what a section shows on the page is its part's: the same list for two sections of one part
    for (const list of Object.values(SECTION_OF)) {
      for (const where of Object.values(list) as (readonly string[])[]) {
        for (const s of SECTIONS) expect(where.includes(s), s).toBe(where.some((t) => PART_OF[t as typeof s] === PART_OF[s]));
      }
    }
    // and the model says which part the scene draws
    for (const section of SECTIONS) expect(compute(at({ section })).part).toBe(PART_OF[section]);
  });
});
