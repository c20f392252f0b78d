/**
 * The Barr lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): what
 * `compute` reads and returns, the sliders' ranges it checks `amount` against, and `compute`
 * itself, pure (it runs in Node), on the deformations of deformation.ts.
 */
import { determinant3, transformVec3 } from '../../src/math/mat3';
import { cross, dot, length } from '../../src/math/vec3';
import type { Mat3, Vec3 } from '../../src/math/types';
import {
  deformer, HEIGHT, nearestFace, singularPlace, taperProfile, twistProfile,
  type DeformationKind, type DeformationSpec, type FaceId, type ProfileKind,
} from './deformation';

export interface BarrModel {
  /** The deformation as plain data: the scene rebuilds the same map from it. */
  readonly deformation: DeformationSpec;
  /** The probe P (x, y, z), before the deformation. */
  readonly P: Vec3;
  /** The face whose plane passes nearest to P; n is its outward normal. */
  readonly face: FaceId;
  /** Signed distance from P to that face's plane (0: P is on the bar's surface). */
  readonly faceDistance: number;
  readonly onSurface: boolean;
  /** P_def = (X, Y, Z), the deformed probe. */
  readonly Pdef: Vec3;
  readonly J: Mat3;
  /** J̃ = det(J)·ᵗ[J⁻¹] (for the twist, the slide's printed form). */
  readonly Jcof: Mat3;
  readonly detJ: number;
  readonly n: Vec3;
  /** J n: the normal carried like a tangent arrow (wrong). */
  readonly Jn: Vec3;
  /** N = J̃ n (right). */
  readonly N: Vec3;
  /** Angle between J n and N, degrees (null when one of them is zero). */
  readonly naiveError: number | null;
  /** The profile's value at the probe's height: r(z) for the taper, θ(z) in degrees for the twist; null otherwise. */
  readonly profileAtP: number | null;
  /** Its derivative there: r′(z), or θ′(z) in degrees per unit; null otherwise. */
  readonly slopeAtP: number | null;
  /** The profile at the top z = H: r(H), or θ(H) in degrees; for the bend, the angle the top turns by. */
  readonly top: number | null;
  /** Where det J = 0 on the bar (det J ≤ 0 somewhere: the picture keeps its last valid state), or null. */
  readonly singular: { readonly axis: 'x' | 'z'; readonly at: number } | null;
  /** Whether `amount` lies beyond the range of its deformation's slider (only from a URL). */
  readonly outsideSlider: boolean;
}

/** Each deformation's slider: its parameter and range (a in the deformation's unit, on a grid of 0.01). */
export const AMOUNT_RANGES = {
  // e_x = 1 + a from −0.5 (mirrored) to 2.5; det J = e_x ≤ 0 from a = −1 on
  scale: { name: 'amountScale', min: -1.5, max: 1.5, default: 0.5, label: { fr: 'Intensité a (échelle)', en: 'Amount a (scale)' } },
  // r(2) = 1 + 2a from −3 to 3 (linear); r = 0 on the bar from a = −0.5 (linear), −π/2 (sine)
  taper: { name: 'amountTaper', min: -2, max: 1, default: 0.3, label: { fr: 'Intensité a (effilement)', en: 'Amount a (taper)' } },
  twist: { name: 'amountTwist', min: -180, max: 180, default: 90, label: { fr: 'Intensité a (torsion, ° par unité)', en: 'Amount a (twist, ° per unit)' } },
  // the bend pinches the bar from |a| = 360/π ≈ 114.59 on: the range goes beyond, to show it
  bend: { name: 'amountBend', min: -180, max: 180, default: 45, label: { fr: 'Intensité a (flexion, ° par unité)', en: 'Amount a (bend, ° per unit)' } },
} as const satisfies Record<DeformationKind, { name: string; min: number; max: number; default: number; label: { fr: string; en: string } }>;

/** The step of every intensity: a hundredth of the deformation's unit. */
export const AMOUNT_STEP = 0.01;

/** What compute reads. */
export type BarrState = { deformation: DeformationKind; profile: ProfileKind; amount: number; probe: Vec3 };
/** Every parameter: the state and each deformation's slider. */
export type BarrParams = BarrState & { amountScale: number; amountTaper: number; amountTwist: number; amountBend: number };

/** Whether a lies within the range of that deformation's slider. */
export const withinSlider = (kind: DeformationKind, a: number): boolean => a >= AMOUNT_RANGES[kind].min && a <= AMOUNT_RANGES[kind].max;

const DEG = 180 / Math.PI;

/** The angle between u and v in degrees, or null when one is zero. */
function angleBetween(u: Vec3, v: Vec3): number | null {
  const lu = length(u), lv = length(v);
  if (!(lu > 0) || !(lv > 0)) return null;
  return Math.atan2(length(cross(u, v)), dot(u, v)) * DEG;
}

export function compute(p: BarrState): BarrModel {
  const deformation: DeformationSpec = { kind: p.deformation, profile: p.profile, amount: p.amount };
  const d = deformer(deformation);
  const P: Vec3 = [p.probe[0], p.probe[1], p.probe[2]];
  const { face, n, distance } = nearestFace(P);
  const J = d.jacobian(P);
  const Jcof = d.cofactor(P);
  const Jn = transformVec3(J, n);
  const N = transformVec3(Jcof, n);
  const z = P[2];
  let profileAtP: number | null = null, slopeAtP: number | null = null, top: number | null = null;
  if (p.deformation === 'taper') {
    const r = taperProfile(deformation);
    [profileAtP, slopeAtP, top] = [r.f(z), r.df(z), r.f(HEIGHT)];
  } else if (p.deformation === 'twist') {
    const theta = twistProfile(deformation);
    [profileAtP, slopeAtP, top] = [theta.f(z) * DEG, theta.df(z) * DEG, theta.f(HEIGHT) * DEG];
  } else if (p.deformation === 'bend') top = p.amount * HEIGHT;
  const detJ = determinant3(J);
  return {
    deformation, P, face, faceDistance: distance, onSurface: Math.abs(distance) < 1e-9,
    Pdef: d.point(P), J, Jcof, detJ, n, Jn, N,
    naiveError: angleBetween(Jn, N),
    profileAtP, slopeAtP, top,
    singular: singularPlace(deformation),
    outsideSlider: !withinSlider(p.deformation, p.amount),
  };
}
