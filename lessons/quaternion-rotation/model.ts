/**
 * The quaternion rotation lesson's model, shared by the page (lesson.ts) and the worker
 * (scene.ts): what `compute` reads and returns, and `compute` itself, pure (it runs in Node),
 * on the constants of constants.ts. compute returns plain data (arrays, numbers, strings, null):
 * structured-cloneable.
 */
import {
  dot as qdot, fromAxisAngle, fromPitchYawRoll, fromVector, inverse, mul, norm as qnorm, rotatePoint, scale as qscale, slerp, vectorPart,
} from '../../src/math/quaternion';
import { cross, dot, length as vlength, normalize, scale, sub } from '../../src/math/vec3';
import type { Quat, Vec3 } from '../../src/math/types';
import { degrees, radians } from '../../src/kit/params';
import { ANNEX_AXIS, ANNEX_POINT, BODY_NOSE, BODY_WING, PART_OF, SLERP_SAMPLES, type Order, type Part, type Section } from './constants';

/** What `compute` reads: the values of lesson.ts's `params` (angles in degrees). */
export interface Params {
  section: Section;
  axis: Vec3;
  angle: number;
  point: Vec3;
  axis2: Vec3;
  angle2: number;
  pitch: number;
  yaw: number;
  roll: number;
  order: Order;
  play: 'play' | 'pause';
  speed: number;
  phase: number;
  t: number;
  path: 'short' | 'long';
}

/** The annex's `xyz_to_zxy`, as its Python writes it: `x,y,z=point; z,x,y=x,y,z; return x,y,z`, i.e. (y, z, x). */
export function xyzToZxy(point: Vec3): Vec3 {
  let [x, y, z] = point;
  [z, x, y] = [x, y, z];
  return [x, y, z];
}

export interface EulerModel {
  /** The three angles as given, in degrees. */
  pitch: number;
  yaw: number;
  roll: number;
  qPitch: Quat;
  qYaw: Quat;
  qRoll: Quat;
  /** q_pitch q_yaw q_roll: src/math fromPitchYawRoll, the slide's order. */
  q: Quat;
  /** The product in the chosen other order. */
  qOrder: Quat;
  order: Order;
  /** The angle (degrees) of the rotation that takes the slide's orientation to the other order's: 2 acos |q·q_other|. */
  orderAngle: number;
  /**
   * The world axes each angle turns about at this orientation, for the slide's order
   * (q_pitch outermost): pitch about j, yaw about R_pitch k, roll about R_pitch R_yaw i.
   */
  axes: { pitch: Vec3; yaw: Vec3; roll: Vec3 };
  /** det(a_pitch, a_yaw, a_roll) = cos(yaw): 0 exactly when two Euler axes coincide (gimbal lock). */
  det: number;
  /** The slide's order is locked (yaw = ±90°): pitch and roll turn about the same axis. */
  lock: 'plus' | 'minus' | null;
  /** The other order is locked (its middle angle is ±90°). */
  orderLock: boolean;
}

export interface SlerpModel {
  /** The interpolation parameter, 0 … 1. */
  t: number;
  qa: Quat | null;
  /** q_b as the path uses it: +q2 or −q2 (short: the one with q_a·q_b ≥ 0). */
  qb: Quat | null;
  /** q_a·q_b = cos Ω. */
  cosOmega: number | null;
  /** Ω in degrees, the angle between q_a and q_b on the unit sphere of quaternions. */
  omega: number | null;
  /** slerp(q_a, q_b, t); null for exactly opposite q_a and q_b. */
  q: Quat | null;
  /** The nose and wing tip of the plane along the chosen path, t = 0 … 1. */
  path: { nose: Vec3[]; wing: Vec3[] } | null;
  /** The same along the other path (the other sign of q_b). */
  otherPath: { nose: Vec3[]; wing: Vec3[] } | null;
  /** The rotation angle (degrees) the chosen path turns through in all: 2Ω. */
  turn: number | null;
}

export interface RotationModel {
  section: Section;
  /** The part the section belongs to: what the scene draws. */
  part: Part;
  // -- rotate
  axis: Vec3;
  /** q̂ = axis/‖axis‖; null for a zero axis. */
  axisUnit: Vec3 | null;
  /** θ in radians. */
  theta: number;
  q: Quat | null;
  qInv: Quat | null;
  p: Vec3;
  /** p = [0, p⃗]. */
  pQuat: Quat;
  /** q p (the annex prints it as Q*P), then p' = q p q⁻¹ as a quaternion, then its vector part. */
  qp: Quat | null;
  pPrimeQuat: Quat | null;
  pPrime: Vec3 | null;
  /** The circle p travels: centre (p·q̂) q̂ on the axis, radius the distance from the axis. */
  circle: { center: Vec3; radius: number } | null;
  // -- compose
  axis2: Vec3;
  axis2Unit: Vec3 | null;
  theta2: number;
  q2: Quat | null;
  q2q1: Quat | null;
  q1q2: Quat | null;
  /** q1 p q1⁻¹, then q2 (…) q2⁻¹: one rotation after the other. */
  p1: Vec3 | null;
  pCompose: Vec3 | null;
  /** (q2q1) p (q2q1)⁻¹: the product first. */
  pProduct: Vec3 | null;
  /** q2 p q2⁻¹, then (q1q2) p (q1q2)⁻¹: the other order. */
  p2: Vec3 | null;
  pSwapped: Vec3 | null;
  /** ‖q2(q1 p q1⁻¹)q2⁻¹ − (q2q1)p(q2q1)⁻¹‖: rounding only (associativity). */
  assocGap: number | null;
  /** ‖(q2q1)p(q2q1)⁻¹ − (q1q2)p(q1q2)⁻¹‖: the order matters. */
  orderGap: number | null;
  /** q2q1 = ±q1q2: the two rotations commute (the same rotation either way). */
  commute: boolean | null;
  euler: EulerModel;
  annex: {
    /** θ of the animation, radians (the URL's `phase`, degrees). */
    theta: number;
    /** The same in degrees, as the parameter holds it (the scene's animation starts from it). */
    phase: number;
    playing: boolean;
    /** Degrees per second. */
    speed: number;
    q: Quat;
    pPrime: Vec3;
    /** xyz_to_zxy(p⃗′): the same point in the annex's y-up OpenGL frame. */
    gl: Vec3;
    circleCenter: Vec3;
    radius: number;
  };
  slerp: SlerpModel;
  /** What cannot be computed in the part shown. */
  degenerate: 'axis-zero' | 'axis2-zero' | 'antipodal' | null;
}

/** The product of the three elementary quaternions in the given order (left to right as written). */
export function orderedProduct(order: Order, f: { p: Quat; y: Quat; r: Quat }): Quat {
  const [a, b, c] = [...order] as ('p' | 'y' | 'r')[];
  return mul(mul(f[a!], f[b!]), f[c!]);
}

const EPS = 1e-9;

function eulerOf(p: Params): EulerModel {
  const [pitch, yaw, roll] = [radians(p.pitch), radians(p.yaw), radians(p.roll)];
  const f = {
    p: [Math.cos(pitch / 2), 0, Math.sin(pitch / 2), 0] as Quat,
    y: [Math.cos(yaw / 2), 0, 0, Math.sin(yaw / 2)] as Quat,
    r: [Math.cos(roll / 2), Math.sin(roll / 2), 0, 0] as Quat,
  };
  const q = fromPitchYawRoll(pitch, yaw, roll);
  const qOrder = orderedProduct(p.order, f);
  const c = Math.min(1, Math.abs(qdot(q, qOrder)));
  const axes = {
    pitch: [0, 1, 0] as Vec3,
    yaw: rotatePoint(f.p, [0, 0, 1])!,
    roll: rotatePoint(mul(f.p, f.y), [1, 0, 0])!,
  };
  const det = dot(axes.pitch, cross(axes.yaw, axes.roll));
  const middle = p.order[1] === 'p' ? p.pitch : p.order[1] === 'y' ? p.yaw : p.roll;
  return {
    pitch: p.pitch, yaw: p.yaw, roll: p.roll,
    qPitch: f.p, qYaw: f.y, qRoll: f.r, q, qOrder, order: p.order,
    orderAngle: degrees(2 * Math.acos(c)),
    axes, det,
    lock: p.yaw === 90 ? 'plus' : p.yaw === -90 ? 'minus' : null,
    orderLock: Math.abs(middle) === 90,
  };
}

function pathOf(qa: Quat, qb: Quat): { nose: Vec3[]; wing: Vec3[] } | null {
  const nose: Vec3[] = [];
  const wing: Vec3[] = [];
  for (let k = 0; k <= SLERP_SAMPLES; k++) {
    const s = slerp(qa, qb, k / SLERP_SAMPLES);
    if (s === null) return null;
    nose.push(rotatePoint(s, BODY_NOSE)!);
    wing.push(rotatePoint(s, BODY_WING)!);
  }
  return { nose, wing };
}

function slerpOf(q1: Quat | null, q2: Quat | null, p: Params): SlerpModel {
  if (q1 === null || q2 === null) return { t: p.t, qa: null, qb: null, cosOmega: null, omega: null, q: null, path: null, otherPath: null, turn: null };
  const shortB = qdot(q1, q2) >= 0 ? q2 : qscale(q2, -1);
  const longB = qscale(shortB, -1);
  const qb = p.path === 'short' ? shortB : longB;
  const other = p.path === 'short' ? longB : shortB;
  const cosOmega = qdot(q1, qb);
  // the same Ω as src/math slerp: atan2(‖b − (a·b)a‖, a·b), accurate at every angle
  const omega = Math.atan2(qnorm([qb[0] - cosOmega * q1[0], qb[1] - cosOmega * q1[1], qb[2] - cosOmega * q1[2], qb[3] - cosOmega * q1[3]]), cosOmega);
  const q = slerp(q1, qb, p.t);
  return {
    t: p.t, qa: q1, qb, cosOmega, omega: degrees(omega), q,
    path: pathOf(q1, qb), otherPath: pathOf(q1, other),
    turn: q === null ? null : degrees(2 * omega),
  };
}

const distance = (a: Vec3 | null, b: Vec3 | null): number | null => (a && b ? vlength(sub(a, b)) : null);

export function compute(p: Params): RotationModel {
  const theta = radians(p.angle);
  const theta2 = radians(p.angle2);
  const q = fromAxisAngle(p.axis, theta);
  const q2 = fromAxisAngle(p.axis2, theta2);
  const qInv = q ? inverse(q) : null;
  const pQuat = fromVector(p.point);
  const qp = q ? mul(q, pQuat) : null;
  const pPrimeQuat = qp && qInv ? mul(qp, qInv) : null;
  const pPrime = pPrimeQuat ? vectorPart(pPrimeQuat) : null;
  const axisUnit = normalize(p.axis);
  const circle = axisUnit ? (() => {
    const center = scale(axisUnit, dot(p.point, axisUnit));
    return { center, radius: vlength(sub(p.point, center)) };
  })() : null;

  const q2q1 = q && q2 ? mul(q2, q) : null;
  const q1q2 = q && q2 ? mul(q, q2) : null;
  const p1 = q ? rotatePoint(q, p.point) : null;
  const pCompose = q2 && p1 ? rotatePoint(q2, p1) : null;
  const pProduct = q2q1 ? rotatePoint(q2q1, p.point) : null;
  const p2 = q2 ? rotatePoint(q2, p.point) : null;
  const pSwapped = q1q2 ? rotatePoint(q1q2, p.point) : null;
  const commute = q2q1 && q1q2 ? Math.abs(Math.abs(qdot(q2q1, q1q2)) - 1) < EPS : null;

  const annexTheta = radians(p.phase);
  const annexQ = fromAxisAngle(ANNEX_AXIS, annexTheta)!;
  const annexP = rotatePoint(annexQ, ANNEX_POINT)!;
  const annexCenter = scale(ANNEX_AXIS, dot(ANNEX_POINT, ANNEX_AXIS));

  const slerpModel = slerpOf(q, q2, p);
  const part = PART_OF[p.section];
  const needs1 = part === 'rotate' || part === 'compose' || part === 'slerp';
  const needs2 = part === 'compose' || part === 'slerp';
  let degenerate: RotationModel['degenerate'] = null;
  if (needs1 && q === null) degenerate = 'axis-zero';
  else if (needs2 && q2 === null) degenerate = 'axis2-zero';
  else if (part === 'slerp' && slerpModel.q === null) degenerate = 'antipodal';

  return {
    section: p.section,
    part,
    axis: p.axis, axisUnit, theta, q, qInv, p: p.point, pQuat, qp, pPrimeQuat, pPrime, circle,
    axis2: p.axis2, axis2Unit: normalize(p.axis2), theta2, q2, q2q1, q1q2, p1, pCompose, pProduct, p2, pSwapped,
    assocGap: distance(pCompose, pProduct), orderGap: distance(pProduct, pSwapped), commute,
    euler: eulerOf(p),
    annex: { theta: annexTheta, phase: p.phase, playing: p.play === 'play', speed: p.speed, q: annexQ, pPrime: annexP, gl: xyzToZxy(annexP), circleCenter: annexCenter, radius: vlength(sub(ANNEX_POINT, annexCenter)) },
    slerp: slerpModel,
    degenerate,
  };
}
