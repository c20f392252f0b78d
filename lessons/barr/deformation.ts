/**
 * The barr lesson's deformations as plain data and the functions both sides build from it:
 * `compute` (lesson.ts, on the page) and the scene (scene.ts, in the worker) turn the same
 * `DeformationSpec` into the same point map and Jacobian, from src/math/barr.ts. This file
 * imports only src/math, so the worker's chunk carries no text or formulas.
 *
 * The object is an octagonal prism (a cylinder with eight flat sides), standing on the ground:
 * its side faces lie on the planes n_k·P = APOTHEM, n_k = (cos kπ/4, sin kπ/4, 0), and it spans
 * 0 ≤ z ≤ HEIGHT, the range on which the profiles are defined. Flat faces show what a curved
 * deformation does to a plane, and the eight edges make a twist visible.
 *
 * What `amount` (a) means, in every case (a profile's shape g has g(0) = 0, so the base z = 0 never moves):
 * - scale: the slide's "transformation d'échelle" with e_x = 1 + a, e_y = e_z = 1 (no profile);
 * - taper: r(z) = 1 + a·g(z) (a per length unit);
 * - twist: θ(z) = a·g(z), a in DEGREES per length unit;
 * - bend (Barr 1984, going further than the slides): the bar's axis bends towards +x (a > 0) with
 *   curvature k = a·π/180 radians per length unit, a in degrees per unit (its top turns by
 *   a·HEIGHT degrees; the radius is 1/k); no profile.
 * The shapes: linear g = z; quadratic g = z²/H (same top value, slow start); sine
 * g = (H/π)·sin(πz/H) (back to 0 at the top: a waist or a barrel, a twist that comes back).
 */
import {
  bend, bendJacobian, linearProfile, sinusoidProfile, taper, taperJacobian, twist, twistCofactor, twistJacobian,
  type BendParams, type Profile,
} from '../../src/math/barr';
import { cofactor3, fromRows3, multiply3, transpose3 } from '../../src/math/mat3';
import type { Mat3, Vec3 } from '../../src/math/types';

export type DeformationKind = 'scale' | 'taper' | 'twist' | 'bend';
export type ProfileKind = 'linear' | 'quadratic' | 'sine';

/** A deformation as plain data: what crosses to the worker. */
export interface DeformationSpec {
  readonly kind: DeformationKind;
  readonly profile: ProfileKind;
  /** In the unit of the kind (see the file's header). */
  readonly amount: number;
}

/** Height of the prism: it spans 0 ≤ z ≤ HEIGHT. */
export const HEIGHT = 2;
/** Distance from the axis Oz to each side face. */
export const APOTHEM = 0.5;
/** Number of side faces. */
export const SIDES = 8;

const toRadians = (deg: number): number => (deg / 180) * Math.PI;

/** The profile shape g(z) and g′(z) (g in length units, g(0) = 0). */
export function profileShape(kind: ProfileKind): { g(z: number): number; dg(z: number): number } {
  switch (kind) {
    case 'linear':
      return { g: (z) => z, dg: () => 1 };
    case 'quadratic':
      return { g: (z) => (z * z) / HEIGHT, dg: (z) => (2 * z) / HEIGHT };
    case 'sine':
      return { g: (z) => (HEIGHT / Math.PI) * Math.sin((Math.PI * z) / HEIGHT), dg: (z) => Math.cos((Math.PI * z) / HEIGHT) };
  }
}

/** f(z) = base + rate·g(z) as a src/math Profile (linear and sine from src/math's own makers). */
function profileOf(kind: ProfileKind, base: number, rate: number): Profile {
  if (kind === 'linear') return linearProfile(base, rate);
  if (kind === 'sine') return sinusoidProfile(base, (rate * HEIGHT) / Math.PI, Math.PI / HEIGHT);
  return { f: (z) => base + (rate * z * z) / HEIGHT, df: (z) => (2 * rate * z) / HEIGHT };
}

/** The taper's r(z) = 1 + a·g(z). */
export const taperProfile = (s: DeformationSpec): Profile => profileOf(s.profile, 1, s.amount);
/** The twist's θ(z) = a·g(z), in radians (a is in degrees per unit). */
export const twistProfile = (s: DeformationSpec): Profile => profileOf(s.profile, 0, toRadians(s.amount));
/** Barr's bend parameters: curvature k = a·π/180 (a in degrees per unit, k in radians per unit), bending the whole height, base fixed. */
export const bendParams = (s: DeformationSpec): BendParams => ({ k: toRadians(s.amount), ymin: 0, ymax: HEIGHT, y0: 0 });

// The bend of src/math works along y in the y–z plane; the bar stands along z and bends towards x.
// Bend coordinates q = (y, z, x) = B p (a cyclic permutation), so P_def = Bᵀ bend(B p) and J = Bᵀ J_b B.
const B = fromRows3([[0, 1, 0], [0, 0, 1], [1, 0, 0]]);
const Bt = transpose3(B);

/** A deformation: the point map P → P_def and its Jacobian J = ∂(X, Y, Z)/∂(x, y, z). */
export interface Deformer {
  point(p: Vec3): Vec3;
  jacobian(p: Vec3): Mat3;
  /** The cofactor matrix J̃ = det(J)·ᵗ[J⁻¹]; for the twist the slide's printed form. */
  cofactor(p: Vec3): Mat3;
}

/** The deformation that `spec` describes, from src/math/barr.ts. */
export function deformer(spec: DeformationSpec): Deformer {
  switch (spec.kind) {
    case 'scale': {
      const e = 1 + spec.amount;
      const J = fromRows3([[e, 0, 0], [0, 1, 0], [0, 0, 1]]);
      return { point: ([x, y, z]) => [e * x, y, z], jacobian: () => J, cofactor: () => cofactor3(J) };
    }
    case 'taper': {
      const r = taperProfile(spec);
      return { point: (p) => taper(p, r), jacobian: (p) => taperJacobian(p, r), cofactor: (p) => cofactor3(taperJacobian(p, r)) };
    }
    case 'twist': {
      const theta = twistProfile(spec);
      return { point: (p) => twist(p, theta), jacobian: (p) => twistJacobian(p, theta), cofactor: (p) => twistCofactor(p, theta) };
    }
    case 'bend': {
      const b = bendParams(spec);
      const jacobian = (p: Vec3): Mat3 => multiply3(Bt, multiply3(bendJacobian([p[1], p[2], p[0]], b), B));
      return {
        point: ([x, y, z]) => {
          const q = bend([y, z, x], b);
          return [q[2], q[0], q[1]];
        },
        jacobian,
        cofactor: (p) => cofactor3(jacobian(p)),
      };
    }
  }
}

/** The faces of the prism, in the order ties are settled: the eight sides, then the top and the bottom. */
export type FaceId = `side-${0 | 1 | 2 | 3 | 4 | 5 | 6 | 7}` | 'top' | 'bottom';

/** The outward unit normal of side face k: (cos kπ/4, sin kπ/4, 0), with exact 0 and ±1 on the axes. */
export function sideNormal(k: number): Vec3 {
  const exact = [1, 0, -1, 0];
  if (k % 2 === 0) return [exact[(k / 2) % 4]!, exact[(k / 2 + 3) % 4]!, 0];
  const h = Math.SQRT1_2;
  return [k === 1 || k === 7 ? h : -h, k === 1 || k === 3 ? h : -h, 0];
}

/**
 * The face whose plane passes nearest to P, in the signed sense: the largest of the signed
 * distances n_f·P − d_f (≤ 0 for every face when P is inside; 0 for the face P lies on).
 * Its outward normal is the lesson's n at the probe: the normal of the surface through P
 * parallel to that face; on the prism's surface, the object's own normal.
 */
export function nearestFace(p: Vec3): { face: FaceId; n: Vec3; distance: number } {
  let best: { face: FaceId; n: Vec3; distance: number } | null = null;
  const consider = (face: FaceId, n: Vec3, distance: number) => {
    if (best === null || distance > best.distance) best = { face, n, distance };
  };
  for (let k = 0; k < SIDES; k++) {
    const n = sideNormal(k);
    consider(`side-${k}` as FaceId, n, n[0] * p[0] + n[1] * p[1] - APOTHEM);
  }
  consider('top', [0, 0, 1], p[2] - HEIGHT);
  consider('bottom', [0, 0, -1], -p[2]);
  return best!;
}

/**
 * Where det J ≤ 0 on the prism, if anywhere (the lesson does not draw it: the last valid picture is kept):
 * - scale: e_x = 1 + a ≤ 0 flattens the prism onto the plane x = 0 (e_x = 0) or mirrors it (e_x < 0, det J < 0);
 * - taper: r(z) = 0 at the lowest such z in [0, H]: that slice is squeezed to a point (det J = r²);
 * - bend: det J = 1 − k·x = 0 on the slab where the inner side reaches the centre of the bend, x = 1/k;
 * - twist: never (det J = 1).
 * @returns the coordinate of the first place where det J = 0 (z for the taper, x otherwise), or null when
 *   det J > 0 everywhere on the prism.
 */
export function singularPlace(spec: DeformationSpec): { axis: 'x' | 'z'; at: number } | null {
  const a = spec.amount;
  switch (spec.kind) {
    case 'scale':
      return 1 + a <= 0 ? { axis: 'x', at: 0 } : null;
    case 'twist':
      return null;
    case 'bend': {
      if (a === 0) return null;
      const x = 1 / toRadians(a);
      return Math.abs(x) <= APOTHEM ? { axis: 'x', at: x } : null;
    }
    case 'taper': {
      // r(z) = 1 + a·g(z) = 0 ⇔ g(z) = −1/a; g rises from 0 on [0, H] (sine: up to its peak H/π at H/2)
      if (a === 0) return null;
      const target = -1 / a;
      if (!(target > 0)) return null;
      let z: number;
      if (spec.profile === 'linear') z = target;
      else if (spec.profile === 'quadratic') z = Math.sqrt(target * HEIGHT);
      else {
        const s = (target * Math.PI) / HEIGHT;
        if (s > 1) return null;
        z = (HEIGHT / Math.PI) * Math.asin(s);
      }
      return z <= HEIGHT ? { axis: 'z', at: z } : null;
    }
  }
}
